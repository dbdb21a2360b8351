"""Interrupts, memory and concurrency: Ctrl-C stops a long solve_many quickly, memory
stays flat over many calls, and batch calls from many threads agree."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import textwrap
import threading
import time

import numpy as np
import pytest

import fcgrasp


# The child installs Python's Ctrl-C handler itself: a test suite started as a
# background job of a shell without job control (as CI may run it) inherits SIGINT as
# ignored, and then a child of it ignores the signal, which is the right behaviour and
# not the one under test.
_LONG_SOLVE_MANY = textwrap.dedent(
    """
    import signal, sys, time
    signal.signal(signal.SIGINT, signal.default_int_handler)
    import fcgrasp
    shapes = [fcgrasp.shapes.get("circle")] * 5000
    print("ready", flush=True)
    try:
        fcgrasp.solve_many(shapes, seed=1, generations=300)
    except KeyboardInterrupt:
        print("interrupted", time.monotonic(), flush=True)
        sys.exit(0)
    print("finished", flush=True)
    sys.exit(1)
    """
)


def _interrupt_long_solve_many(**popen: object) -> None:
    child = subprocess.Popen([sys.executable, "-c", _LONG_SOLVE_MANY], stdout=subprocess.PIPE, text=True, **popen)
    try:
        assert child.stdout.readline().strip() == "ready"
        time.sleep(1.0)  # well into the work (5000 shapes take minutes)
        sent = time.monotonic()
        child.send_signal(signal.SIGINT)
        out, _ = child.communicate(timeout=30)
    finally:
        if child.poll() is None:  # a failed run must not keep computing
            child.kill()
            child.communicate()
    assert child.returncode == 0, out
    word, stamp = out.split()
    assert word == "interrupted"
    assert float(stamp) - sent < 1.0


@pytest.mark.skipif(os.name != "posix", reason="SIGINT delivery to a child is POSIX")
def test_sigint_stops_a_long_solve_many_within_a_second():
    _interrupt_long_solve_many()


@pytest.mark.skipif(os.name != "posix", reason="SIGINT delivery to a child is POSIX")
def test_sigint_stops_solve_many_even_when_the_suite_was_started_with_sigint_ignored():
    # What happened in a CI run started from a background job: the child inherited
    # SIG_IGN, so the signal never reached Python and the run finished.
    _interrupt_long_solve_many(preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_IGN))


_NUMPY_VERSION_HOOK = textwrap.dedent(
    """
    import os, signal, sys
    signal.signal(signal.SIGINT, signal.default_int_handler)
    fired = []
    def hook(frame, event, arg):
        # Ctrl-C the moment numpy's version is read: the numpy crate does that the
        # first time it touches an array, and panicked when it failed.
        if event == "call" and frame.f_code.co_filename.endswith(os.path.join("numpy", "lib", "_version.py")):
            fired.append(frame.f_code.co_name)
            sys.setprofile(None)
            signal.raise_signal(signal.SIGINT)
    """
)


def _run_child(script: str) -> str:
    out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=60)
    return out.stdout.strip() + out.stderr


def test_the_first_array_call_of_a_process_reads_no_numpy_version():
    # fcgrasp initialises the numpy crate when it is imported, so a Ctrl-C during a
    # process's first call cannot land in that initialisation.
    script = _NUMPY_VERSION_HOOK + textwrap.dedent(
        """
        import fcgrasp
        sys.setprofile(hook)
        fcgrasp.solve_many([fcgrasp.shapes.get("circle")] * 3, seed=1, generations=2, population=4)
        sys.setprofile(None)
        print("finished", fired)
        """
    )
    assert _run_child(script).startswith("finished []")


def test_ctrl_c_while_fcgrasp_is_imported_is_an_exception_not_a_panic():
    script = _NUMPY_VERSION_HOOK + textwrap.dedent(
        """
        sys.setprofile(hook)
        try:
            import fcgrasp
            print("imported", bool(fired))
        except BaseException as err:
            print(type(err).__name__, bool(fired))
        """
    )
    out = _run_child(script)
    assert "PanicException" not in out and "panicked" not in out, out
    # The interrupt arrived (the hook fired) and surfaced as an ordinary exception.
    assert out.split()[:2] in (["KeyboardInterrupt", "True"], ["ImportError", "True"]), out


def _rss_bytes() -> int:
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


@pytest.mark.skipif(not os.path.exists("/proc/self/statm"), reason="needs /proc")
def test_memory_stays_flat_over_100k_solves():
    square = fcgrasp.Polygon(fcgrasp.shapes.get("square"))
    for i in range(10_000):
        fcgrasp.solve(square, population=4, generations=2, seed=i)
    before = _rss_bytes()
    for i in range(100_000):
        r = fcgrasp.solve(square, population=4, generations=2, seed=i)
        r.to_dict()
    # solve_many goes through the interruptible worker thread.
    for i in range(2_000):
        fcgrasp.solve_many([square] * 4, population=4, generations=2, seed=i)
    growth = _rss_bytes() - before
    # 100k results of ~1 kB each would be ~100 MB if they leaked.
    assert growth < 8 * 2**20, f"RSS grew by {growth / 2**20:.1f} MiB"


def test_batch_calls_from_many_threads_agree():
    v = fcgrasp.shapes.get("irregular")
    rng = np.random.default_rng(8)
    batch = np.stack([fcgrasp.contacts_at(v, rng.uniform(0, 1, 3)) for _ in range(2000)])
    expected = fcgrasp.epsilon(v, batch)
    results: list = [None] * 8

    def work(i: int) -> None:
        results[i] = fcgrasp.epsilon(v, batch)

    threads = [threading.Thread(target=work, args=(i,)) for i in range(8)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for r in results:
        np.testing.assert_array_equal(r, expected)
