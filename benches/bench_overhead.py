#!/usr/bin/env python3
"""What a Python user pays per call: one grasp, polygon construction, and batches of contact points, perimeter coordinates or (edges, t).

Prints one Markdown table per part (medians of ``--repeat`` timings, each of a loop
sized to about 20 ms):

* one grasp: ``is_force_closure`` / ``epsilon`` / ``is_equilibrium`` of 3 contacts on
  the unit square, with a prebuilt ``fcgrasp.Polygon`` and a (3, 2) float64 array,
  and with the square and the contacts as lists;
* ``fcgrasp.Polygon(v)`` of regular polygons of 4 to 10,000 vertices, and of combs
  and spirals of 1,000 and 10,000 (per vertex);
* force closure of 100,000 random 3-finger grasps of a regular decagon (mu = 0.3,
  prebuilt polygon), given as points (projected onto the boundary), as perimeter
  coordinates ``s=`` and as ``edges=``, ``t=`` (per grasp).

An fcgrasp without ``s=`` or ``Polygon.project`` (an older build) gets a dash in
those rows, so that the same script times a before and an after::

    python3 benches/bench_overhead.py
    PYTHONPATH=/path/to/old/python python3 benches/bench_overhead.py
"""

from __future__ import annotations

import argparse
import math
import statistics
import time

import numpy as np

import fcgrasp


def parse_args() -> argparse.Namespace:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--repeat", type=int, default=9, help="timings per figure; the median is reported (default 9)")
    p.add_argument("--grasps", type=int, default=100_000, help="grasps in the batches (default 100000)")
    args = p.parse_args()
    if args.repeat < 1 or args.grasps < 1:
        p.error("--repeat and --grasps must be >= 1")
    return args


def per_call(fn, repeat: int, budget: float = 0.02) -> float:
    """Median seconds per call of `fn`, each timing a loop of about `budget` seconds."""
    t0 = time.perf_counter()
    fn()
    once = max(time.perf_counter() - t0, 1e-7)
    loops = max(1, int(budget / once))
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        for _ in range(loops):
            fn()
        times.append((time.perf_counter() - t0) / loops)
    return statistics.median(times)


def fmt(seconds: float) -> str:
    for unit, scale in (("s", 1.0), ("ms", 1e-3), ("µs", 1e-6), ("ns", 1e-9)):
        if seconds >= scale or unit == "ns":
            return f"{seconds / scale:.3g} {unit}"
    raise AssertionError


def regular(n: int) -> np.ndarray:
    a = 2 * np.pi * np.arange(n) / n
    return np.c_[np.cos(a), np.sin(a)]


def comb(n: int) -> np.ndarray:
    """A comb of n vertices whose long teeth all cross one vertical line."""
    v = [(0.0, 0.0)]
    for k in range((n - 2) // 4):
        y = 2.0 * k
        v += [(100.0, y), (100.0, y + 1.0), (1.0, y + 1.0), (1.0, y + 2.0)]
    v.append((0.0, 2.0 * ((n - 2) // 4)))
    return np.array(v)


def spiral(n: int, turns: float = 10.0) -> np.ndarray:
    """A two-armed spiral strip of n vertices: the outer arm in, the inner arm back out."""
    half = n // 2
    a = 2 * np.pi * turns * np.arange(half) / half
    r = 1.0 + a
    outer = np.c_[r * np.cos(a), r * np.sin(a)]
    inner = np.c_[(r + 2) * np.cos(a), (r + 2) * np.sin(a)][::-1]
    return np.r_[outer, inner]


def main() -> None:
    args = parse_args()
    print(f"fcgrasp {fcgrasp.__version__} from {fcgrasp.__file__}")
    print()
    square_list = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]
    square = fcgrasp.Polygon(square_list)
    contacts = np.array([[0.5, 0.0], [1.0, 0.5], [0.5, 1.0]])
    contacts_list = contacts.tolist()
    print("| one grasp (3 contacts, mu = 0.3) | prebuilt Polygon, (3, 2) float64 | lists |")
    print("|---|---|---|")
    for name in ("is_force_closure", "epsilon", "is_equilibrium"):
        fn = getattr(fcgrasp, name)
        built = per_call(lambda fn=fn: fn(square, contacts, 0.3), args.repeat)
        lists = per_call(lambda fn=fn: fn(square_list, contacts_list, 0.3), args.repeat)
        print(f"| `{name}` | {fmt(built)} | {fmt(lists)} |")
    print()

    print("| `fcgrasp.Polygon(v)` | vertices | per call | per vertex |")
    print("|---|---|---|---|")
    shapes = [("regular", regular(n)) for n in (4, 10, 100, 1_000, 10_000)]
    shapes += [(name, make(n)) for n in (1_000, 10_000) for name, make in (("comb", comb), ("spiral", spiral))]
    for name, v in shapes:
        t = per_call(lambda v=v: fcgrasp.Polygon(v), args.repeat)
        print(f"| {name} | {len(v):,} | {fmt(t)} | {fmt(t / len(v))} |")
    print()

    rng = np.random.default_rng(20240601)
    decagon = fcgrasp.Polygon(regular(10))
    s = rng.random((args.grasps, 3))
    points = fcgrasp.contacts_at(decagon, s.ravel()).reshape(args.grasps, 3, 2)
    batches = [("points (B, 3, 2)", lambda: fcgrasp.is_force_closure(decagon, points, 0.3))]
    try:
        fcgrasp.is_force_closure(decagon, s=s[:10], mu=0.3)
        projected = decagon.project(points.reshape(-1, 2))
        edges = projected.edges.reshape(args.grasps, 3)
        t = projected.t.reshape(args.grasps, 3)
        batches += [
            ("s= (B, 3)", lambda: fcgrasp.is_force_closure(decagon, s=s, mu=0.3)),
            ("edges=, t= (B, 3)", lambda: fcgrasp.is_force_closure(decagon, edges=edges, t=t, mu=0.3)),
        ]
        same = np.array_equal(fcgrasp.is_force_closure(decagon, s=s, mu=0.3), batches[0][1]())
    except (TypeError, AttributeError):  # no s= (nor Polygon.project) in this build
        same = None
    print(f"| force closure, {args.grasps:,} 3-finger grasps of a decagon | per call | per grasp |")
    print("|---|---|---|")
    for name, fn in batches:
        fn()
        t_call = per_call(fn, args.repeat, budget=0.0)
        print(f"| {name} | {fmt(t_call)} | {fmt(t_call / args.grasps)} |")
    if len(batches) == 1:
        print("| s= (B, 3) | - | - |")
        print("| edges=, t= (B, 3) | - | - |")
    else:
        print()
        print(f"Same verdicts from s= as from the points: {same}")
    print()
    print(f"(median of {args.repeat}; {math.ceil(args.repeat / 2)} of them are at or below it)")


if __name__ == "__main__":
    main()
