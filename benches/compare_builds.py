#!/usr/bin/env python3
"""Before/after timings of two builds of fcgrasp in one run, interleaved.

Two worker processes import fcgrasp, one from ``--before DIR`` (a directory holding
the other build's ``fcgrasp`` package, e.g. ``pip install --target DIR`` of its
wheel, or a copy of ``python/fcgrasp`` with its built extension), one from the
current environment. Each measurement alternates between them, so a change in the
machine's load hits both alike; the medians and the ratio are printed as markdown.

Measured: ``solve`` with the default settings on one thread (``threads=1``) on the
regular decagon and on the decagon squashed to aspect 0.7, and with 8 fingers;
``nguyen_grasps`` on the regular 32-gon; ``solve_many`` of 200 random convex
polygons with 1 and 2 threads; the batched ``is_force_closure`` of 100,000 random
3-finger grasps of the decagon given as perimeter coordinates ``s=`` (on every core). Each worker also checks that its results are those of
the other (same fitness and contacts for the same seeds).

With ``--cpu N`` both workers run on CPU ``N`` only and the tasks that use more
than one core are left out. On a VM whose virtual CPUs run at different speeds from
minute to minute, a worker on each CPU can make one build look up to 1.6x slower
than the other; pinned to one CPU, the same builds' ratios agree within about a point
from run to run.

Usage::

    python3 benches/compare_builds.py --before /tmp/fcgrasp-before [--repeat 21] [--cpu 0]
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys

WORKER = r"""
import hashlib, json, sys, time
import numpy as np
import fcgrasp

def decagon(aspect):
    return fcgrasp.Polygon(np.asarray(fcgrasp.shapes.regular_polygon(10)) * [1.0, aspect])

def shapes(count):
    rng = np.random.default_rng(20240601)
    out = []
    for _ in range(count):
        n = int(rng.integers(5, 13))
        angles = 2 * np.pi * (np.arange(n) + rng.uniform(0.15, 0.85, n)) / n
        ax, ay = rng.uniform(0.5, 2.0, 2)
        out.append(np.column_stack([ax * np.cos(angles), ay * np.sin(angles)]))
    return out

polygons = {"decagon": decagon(1.0), "decagon_0.7": decagon(0.7)}
thirty_two = fcgrasp.Polygon(fcgrasp.shapes.regular_polygon(32))
batch = shapes(200)
grasps_s = np.random.default_rng(0).uniform(0, 1, size=(100_000, 3))
for p in polygons.values():
    fcgrasp.solve(p, seed=0, threads=1)
try:
    fcgrasp.is_force_closure(polygons["decagon"], s=grasps_s, mu=0.3)  # starts the thread pool
    has_s = True
except TypeError:  # a build from before batches by s=
    has_s = False
print(json.dumps({"file": fcgrasp.__file__, "has_s": has_s}), flush=True)
for line in sys.stdin:
    task, seed = json.loads(line)
    t0, t1 = time.perf_counter(), None
    if task in polygons:
        r = fcgrasp.solve(polygons[task], seed=seed, threads=1)
        check = [r.fitness, r.contacts.tolist()]
    elif task == "fingers_8":
        r = fcgrasp.solve(polygons["decagon"], fingers=8, seed=seed, threads=1)
        check = [r.fitness, r.contacts.tolist()]
    elif task == "batch_s":
        verdicts = np.asarray(fcgrasp.is_force_closure(polygons["decagon"], s=grasps_s, mu=0.3))
        t1 = time.perf_counter()  # the check below is not timed
        check = [int(verdicts.sum()), hashlib.sha256(verdicts.tobytes()).hexdigest()]
    elif task == "nguyen_32":
        g = fcgrasp.nguyen_grasps(thirty_two)
        check = [len(g), sum(x.depth for x in g)]
    else:
        threads = int(task.split("_")[-1])
        rs = fcgrasp.solve_many(batch, seed=seed, threads=threads)
        check = [sum(r.fitness for r in rs)]
    print(json.dumps([(t1 or time.perf_counter()) - t0, check]), flush=True)
"""

TASKS = {
    "decagon": "`solve`, regular decagon, `threads=1`",
    "decagon_0.7": "`solve`, decagon squashed to aspect 0.7, `threads=1`",
    "fingers_8": "`solve`, 8 fingers, regular decagon, `threads=1`",
    "nguyen_32": "`nguyen_grasps`, regular 32-gon",
    "solve_many_1": "`solve_many`, 200 random convex polygons, 1 thread",
    "solve_many_2": "`solve_many`, the same, 2 threads",
    "batch_s": "batched `is_force_closure(s=...)`, 100,000 grasps of the decagon, every core",
}


#: The tasks that use more than one core (left out under ``--cpu``).
MULTI_CORE = {"nguyen_32", "solve_many_2", "batch_s"}


def start(path: str | None, cpu: int | None) -> tuple[subprocess.Popen, bool]:
    """A worker on the build at ``path`` (None: this environment's), and whether it has batches by ``s=``."""
    env = dict(os.environ)
    if path is not None:
        env["PYTHONPATH"] = path + os.pathsep + env.get("PYTHONPATH", "")
    pin = None if cpu is None else (lambda: os.sched_setaffinity(0, {cpu}))
    worker = subprocess.Popen(
        [sys.executable, "-c", WORKER],
        stdin=subprocess.PIPE,
        stdout=subprocess.PIPE,
        text=True,
        env=env,
        preexec_fn=pin,
    )
    assert worker.stdout is not None
    hello = json.loads(worker.stdout.readline())
    print(f"* {'before' if path else 'after'}: `{hello['file']}`")
    return worker, hello["has_s"]


def ask(worker: subprocess.Popen, task: str, seed: int) -> tuple[float, list]:
    assert worker.stdin is not None and worker.stdout is not None
    worker.stdin.write(json.dumps([task, seed]) + "\n")
    worker.stdin.flush()
    elapsed, check = json.loads(worker.stdout.readline())
    return elapsed, check


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--before", required=True, help="directory holding the other build's fcgrasp package")
    p.add_argument("--repeat", type=int, default=21, help="seeds per solve timing (default 21; 5 for the slow tasks)")
    p.add_argument("--cpu", type=int, help="run both workers on this CPU only (the one-core tasks alone)")
    args = p.parse_args()
    if args.cpu is not None and args.cpu not in os.sched_getaffinity(0):
        p.error(f"--cpu: CPU {args.cpu} is not one this process may use ({sorted(os.sched_getaffinity(0))})")
    started = {"before": start(args.before, args.cpu), "after": start(None, args.cpu)}
    workers = {name: worker for name, (worker, _) in started.items()}
    left_out = set(MULTI_CORE) if args.cpu is not None else set()
    if args.cpu is not None:
        print(f"* both workers on CPU {args.cpu}; left out: {', '.join(sorted(MULTI_CORE))}")
    if not all(has_s for _, has_s in started.values()) and "batch_s" not in left_out:
        left_out.add("batch_s")
        print("* one build has no batches by `s=`: left out: batch_s")
    print()
    print("| measure | before, median | after, median | after / before | same results |")
    print("|---|---:|---:|---:|---|")
    for task, label in TASKS.items():
        if task in left_out:
            continue
        quick = ("decagon", "decagon_0.7", "batch_s")
        repeat = args.repeat if task in quick else max(3, args.repeat // 4)
        times: dict[str, list[float]] = {"before": [], "after": []}
        same = True
        for i in range(repeat):
            order = ("before", "after") if i % 2 == 0 else ("after", "before")
            checks = {}
            for name in order:
                elapsed, checks[name] = ask(workers[name], task, i)
                times[name].append(elapsed)
            same &= checks["before"] == checks["after"]
        before, after = (statistics.median(times[k]) for k in ("before", "after"))
        unit, scale = ("ms", 1e3) if before < 1 else ("s", 1.0)
        print(
            f"| {label} ({repeat} runs) | {before * scale:.3g} {unit} | {after * scale:.3g} {unit} | "
            f"{after / before:.2f} | {'yes' if same else 'NO'} |"
        )
    for worker in workers.values():
        assert worker.stdin is not None
        worker.stdin.close()
        worker.wait()
    print()
    print(f"* load average (1 / 5 / 15 min) at the end: {' / '.join(f'{x:.2f}' for x in os.getloadavg())}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
