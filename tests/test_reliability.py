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


def test_ctrl_c_during_the_first_array_call_is_a_keyboard_interrupt_not_a_panic():
    # The numpy crate reads numpy's version (Python code) the first time it touches an
    # array; fcgrasp does that when it is imported, so a Ctrl-C in the first call of a
    # process meets no lazy initialisation (it used to become a PanicException).
    script = textwrap.dedent(
        """
        import os, signal, sys
        signal.signal(signal.SIGINT, signal.default_int_handler)
        import fcgrasp
        def hook(frame, event, arg):
            if event == "call" and frame.f_code.co_filename.endswith(os.path.join("numpy", "lib", "_version.py")):
                sys.setprofile(None)
                signal.raise_signal(signal.SIGINT)
        sys.setprofile(hook)
        try:
            fcgrasp.solve_many([fcgrasp.shapes.get("circle")] * 3, seed=1, generations=2, population=4)
            sys.setprofile(None)
            print("finished")
        except KeyboardInterrupt:
            print("interrupted")
        except BaseException as err:
            print("other", type(err).__name__)
        """
    )
    out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=60)
    assert out.stdout.strip() in ("finished", "interrupted"), out.stdout + out.stderr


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
