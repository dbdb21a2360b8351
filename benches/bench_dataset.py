#!/usr/bin/env python3
"""Dataset throughput: shapes per second of ``fcgrasp.batch.solve_dataset``.

One run times the same dataset (10,000 random convex polygons by default, the paper's
GA: 3 fingers, mu = 0.3, population 100, 100 generations) three ways, interleaved
round-robin so that a change of load hits them alike:

1. locally, ``threads=1``;
2. locally, ``threads=2``;
3. on a Dask cluster: a ``LocalCluster`` of ``--workers`` worker processes with one
   thread each (default 2), or with ``--scheduler ADDRESS`` a running cluster.

Each timing consumes the whole stream of records (chunking, transfer and the records'
dicts included); the cluster's start-up is timed separately. The cluster's records
are checked against the local ones (every field but ``elapsed_s``). Output is
markdown, with the medians over ``--repeat`` runs and the load average before and
after.

Usage::

    python3 benches/bench_dataset.py                     # ~3-4 min on an idle 2-core machine
    python3 benches/bench_dataset.py --quick             # smoke run: 1,000 shapes, 1 repeat
    python3 benches/bench_dataset.py --scheduler tcp://HOST:8786 --no-local
"""

from __future__ import annotations

import argparse
import os
import platform
import statistics
import sys
import time

import numpy as np

import fcgrasp
from fcgrasp.batch import DEFAULT_CHUNK_SIZE, solve_dataset

# The same random convex polygons as the GA benchmark (this script's folder is on
# sys.path when it runs).
from compare_ga import random_convex_polygons


def parse_args() -> argparse.Namespace:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--shapes", type=int, default=10_000, help="shapes in the dataset (default 10,000)")
    p.add_argument("--repeat", type=int, default=3, help="timings per configuration (default 3; medians reported)")
    p.add_argument("--chunk-size", type=int, default=DEFAULT_CHUNK_SIZE, help=f"default {DEFAULT_CHUNK_SIZE}")
    p.add_argument("--population", type=int, default=100)
    p.add_argument("--generations", type=int, default=100)
    p.add_argument("--seed", type=int, default=20240601)
    where = p.add_mutually_exclusive_group()
    where.add_argument("--scheduler", metavar="ADDRESS", help="time a running Dask cluster instead of a LocalCluster")
    where.add_argument("--workers", type=int, default=2, help="LocalCluster worker processes, 1 thread each (default 2)")
    p.add_argument("--no-local", action="store_true", help="skip the local timings (e.g. against a large cluster)")
    p.add_argument("--quick", action="store_true", help="smoke run: 1,000 shapes, 1 repeat")
    args = p.parse_args()
    if args.quick:
        args.shapes, args.repeat = 1_000, 1
    return args


def load() -> str:
    return " / ".join(f"{x:.2f}" for x in os.getloadavg())


def strip(record: dict) -> dict:
    return {k: v for k, v in record.items() if k != "elapsed_s"}


def main() -> int:
    args = parse_args()
    import distributed

    load_before = load()
    shapes = random_convex_polygons(np.random.default_rng(args.seed), args.shapes)
    ga = dict(population=args.population, generations=args.generations, seed=args.seed, chunk_size=args.chunk_size)

    started = time.perf_counter()
    if args.scheduler:
        cluster = None
        client = distributed.Client(args.scheduler)
        where = f"cluster at {args.scheduler}"
    else:
        cluster = distributed.LocalCluster(
            n_workers=args.workers, threads_per_worker=1, processes=True, dashboard_address=None
        )
        client = distributed.Client(cluster)
        where = f"LocalCluster, {args.workers} processes x 1 thread"
    startup = time.perf_counter() - started
    nthreads = sum(client.nthreads().values())

    configs: list[tuple[str, dict]] = []
    if not args.no_local:
        configs += [("local, threads=1", dict(threads=1)), ("local, threads=2", dict(threads=2))]
    configs.append((f"Dask: {where} ({nthreads} threads)", dict(client=client)))

    # warm-up: imports and the extension on every worker
    list(solve_dataset(shapes[:50], population=10, generations=2, seed=1, client=client))
    list(solve_dataset(shapes[:50], population=10, generations=2, seed=1))

    times: dict[str, list[float]] = {name: [] for name, _ in configs}
    cpu: dict[str, list[float]] = {name: [] for name, _ in configs}
    records: dict[str, list[dict]] = {}
    try:
        for _ in range(args.repeat):
            for name, extra in configs:
                c0, t0 = time.process_time(), time.perf_counter()
                records[name] = list(solve_dataset(shapes, **ga, **extra))
                elapsed = time.perf_counter() - t0
                times[name].append(elapsed)
                cpu[name].append((time.process_time() - c0) / elapsed)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    load_after = load()

    reference = next(iter(records.values()))
    same = all([strip(r) for r in recs] == [strip(r) for r in reference] for recs in records.values())
    closures = sum(bool(r["force_closure"]) for r in reference)
    errors = sum(r["error"] is not None for r in reference)

    base = statistics.median(times[configs[0][0]])
    print(f"## Dataset throughput: {args.shapes:,} shapes, population {args.population}, "
          f"{args.generations} generations, chunks of {args.chunk_size}\n")
    print("| run | median s | runs s | shapes / s | speed-up | driver CPU / wall |")
    print("|---|---:|---|---:|---:|---:|")
    for name, _ in configs:
        median = statistics.median(times[name])
        runs = ", ".join(f"{t:.2f}" for t in times[name])
        print(f"| {name} | {median:.2f} | {runs} | {args.shapes / median:,.0f} | {base / median:.2f}x "
              f"| {statistics.median(cpu[name]):.2f} |")
    print()
    print(f"* records identical on every path (all fields but elapsed_s): {same}")
    print(f"* force closure on {closures:,} of {args.shapes:,} shapes, {errors} error records")
    print(f"* cluster start-up: {startup:.2f} s (not in the timings)")
    print(f"* load average (1 / 5 / 15 min) before: {load_before}, after: {load_after}")
    print(f"* machine: {os.cpu_count()} cores, {platform.processor() or platform.machine()}, "
          f"{platform.system()} {platform.release()}, Python {platform.python_version()}, "
          f"numpy {np.__version__}, dask.distributed {distributed.__version__}, fcgrasp {fcgrasp.__version__}")
    return 0 if same else 1


if __name__ == "__main__":
    sys.exit(main())
