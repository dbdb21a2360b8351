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


@pytest.mark.skipif(os.name != "posix", reason="SIGINT delivery to a child is POSIX")
def test_sigint_stops_a_long_solve_many_within_a_second():
    script = textwrap.dedent(
        """
        import sys, time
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
    child = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True)
    assert child.stdout.readline().strip() == "ready"
    time.sleep(1.0)  # well into the work (5000 shapes take minutes)
    sent = time.monotonic()
    child.send_signal(signal.SIGINT)
    out, _ = child.communicate(timeout=30)
    assert child.returncode == 0, out
    word, stamp = out.split()
    assert word == "interrupted"
    assert float(stamp) - sent < 1.0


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
