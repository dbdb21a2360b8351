#!/usr/bin/env python3
"""Batched fcgrasp against a per-grasp numpy + SciPy (Qhull) loop.

Times force closure and the Ferrari-Canny epsilon of random 3-finger grasps
(mu = 0.3) on one random convex 8-gon:

* fcgrasp: one call ``fcgrasp.is_force_closure(vertices, contacts, mu)`` /
  ``fcgrasp.epsilon(vertices, contacts, mu)`` on the whole (B, 3, 2) batch
  (Rust, rayon, GIL released);
* fcgrasp without projection: the same grasps given as their perimeter
  coordinates ``s`` (B, 3) or as edges and parameters ``edges=``, ``t=`` (B, 3), on a
  prebuilt ``fcgrasp.Polygon`` (no validation in the call);
* SciPy: a Python loop that, per grasp, finds each contact's edge, builds the 3 x 6
  primitive wrench matrix in numpy (docs/conventions.md §3) and calls
  ``scipy.spatial.ConvexHull``. It is timed on a subsample and its per-grasp time
  extrapolated.

Both start from the same input (vertices and contact points); polygon-level
quantities (centroid, rho, edge frames) are computed once per call in both.

Usage::

    python3 benches/compare_scipy.py                 # 100,000 grasps, 2,000 in SciPy
    python3 benches/compare_scipy.py --threads 1     # single-threaded Rust
"""

from __future__ import annotations

import argparse
import os
import platform
import statistics
import sys
import time


def parse_args() -> argparse.Namespace:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--grasps", type=int, default=100_000, help="grasps in the fcgrasp batch (default 100000)")
    p.add_argument(
        "--scipy-grasps", type=int, default=2_000, help="subsample timed with the SciPy loop (default 2000)"
    )
    p.add_argument(
        "--repeat",
        type=int,
        default=7,
        help="timings of each SciPy loop (3x as many of each fcgrasp call); medians are reported (default 7)",
    )
    p.add_argument("--threads", type=int, default=None, help="set RAYON_NUM_THREADS before importing fcgrasp")
    p.add_argument("--seed", type=int, default=20240601, help="random seed (default 20240601)")
    p.add_argument("--mu", type=float, default=0.3, help="friction coefficient (default 0.3)")
    args = p.parse_args()
    if args.grasps < 1 or args.scipy_grasps < 1 or args.repeat < 1:
        p.error("--grasps, --scipy-grasps and --repeat must be >= 1")
    if args.threads is not None and args.threads < 1:
        p.error("--threads must be >= 1")
    args.scipy_grasps = min(args.scipy_grasps, args.grasps)
    return args


ARGS = parse_args()
if ARGS.threads is not None:
    # rayon reads this when its global pool starts, i.e. at the first batched call;
    # set it before the import so nothing can start the pool earlier.
    os.environ["RAYON_NUM_THREADS"] = str(ARGS.threads)

import numpy as np  # noqa: E402
import scipy  # noqa: E402
from scipy.spatial import ConvexHull  # noqa: E402
from scipy.spatial import QhullError  # noqa: E402

import fcgrasp  # noqa: E402

FINGERS = 3
# Same relative tolerance as fcgrasp's closure::PLANE_TOLERANCE.
PLANE_TOLERANCE = 1e-12
# A perimeter coordinate closer than this (fraction of the edge) to a vertex is redrawn.
VERTEX_MARGIN = 1e-6


# --------------------------------------------------------------------------- input


def random_convex_polygon(rng: np.random.Generator, n: int = 8) -> np.ndarray:
    """n vertices on an ellipse at jittered, sorted angles: convex by construction."""
    angles = 2 * np.pi * (np.arange(n) + rng.uniform(0.15, 0.85, n)) / n
    return np.column_stack([1.3 * np.cos(angles), 0.8 * np.sin(angles)]) + [0.4, -0.2]


def random_perimeter_coordinates(rng: np.random.Generator, vertices: np.ndarray, count: int) -> np.ndarray:
    """``count`` uniform perimeter coordinates, none within VERTEX_MARGIN of a vertex."""
    lengths = np.linalg.norm(np.roll(vertices, -1, axis=0) - vertices, axis=1)
    cumulative = np.concatenate([[0.0], np.cumsum(lengths)])
    s = rng.random(count)
    while True:
        arc = s * cumulative[-1]
        edge = np.minimum(np.searchsorted(cumulative, arc, side="right") - 1, len(lengths) - 1)
        t = (arc - cumulative[edge]) / lengths[edge]
        bad = np.minimum(t, 1 - t) < VERTEX_MARGIN
        if not bad.any():
            return s
        s[bad] = rng.random(int(bad.sum()))


# ------------------------------------------------------------------ SciPy reference


class Frame:
    """Polygon quantities of docs/conventions.md §2, computed once (like fcgrasp's Polygon)."""

    def __init__(self, vertices: np.ndarray) -> None:
        v = np.asarray(vertices, dtype=float)
        nxt = np.roll(v, -1, axis=0)
        cross = v[:, 0] * nxt[:, 1] - nxt[:, 0] * v[:, 1]
        twice_area = cross.sum()
        self.centroid = ((v + nxt) * cross[:, None]).sum(axis=0) / (3.0 * twice_area)
        self.rho = np.linalg.norm(v - self.centroid, axis=1).max()
        self.start = v
        self.edge = nxt - v
        self.edge_len2 = (self.edge**2).sum(axis=1)
        self.tangent = self.edge / np.sqrt(self.edge_len2)[:, None]
        # Inward normal: tangent turned left for a CCW polygon, right for CW.
        left = np.column_stack([-self.tangent[:, 1], self.tangent[:, 0]])
        self.normal = left if twice_area > 0 else -left

    def wrench_matrix(self, points: np.ndarray, mu: float) -> np.ndarray:
        """The 3 x 2k primitive wrench matrix (columns n + mu tau, n - mu tau per contact)."""
        # Edge of each contact: the nearest edge (points lie on the boundary).
        d = points[:, None, :] - self.start[None, :, :]
        t = np.clip((d * self.edge).sum(axis=2) / self.edge_len2, 0.0, 1.0)
        gap = d - t[:, :, None] * self.edge
        edge = np.argmin((gap**2).sum(axis=2), axis=1)
        n, tau = self.normal[edge], self.tangent[edge]
        forces = np.stack([n + mu * tau, n - mu * tau], axis=1).reshape(-1, 2)
        r = np.repeat(points, 2, axis=0) - self.centroid
        torque = (r[:, 0] * forces[:, 1] - r[:, 1] * forces[:, 0]) / self.rho
        return np.vstack([forces.T, torque])


def hull_offsets(w: np.ndarray):
    """Qhull facet offsets ``d`` (facet: ``u . x + d <= 0`` inside, |u| = 1), or None
    when the wrenches are degenerate (rank < 3: the origin cannot be interior)."""
    try:
        return ConvexHull(w.T).equations[:, -1]
    except QhullError:
        return None


def scipy_force_closure(frame: Frame, grasps: np.ndarray, mu: float) -> np.ndarray:
    out = np.empty(len(grasps), dtype=bool)
    for i, points in enumerate(grasps):
        w = frame.wrench_matrix(points, mu)
        d = hull_offsets(w)
        tol = PLANE_TOLERANCE * np.sqrt((w**2).sum(axis=0).max())
        out[i] = d is not None and bool((d < -tol).all())
    return out


def scipy_epsilon(frame: Frame, grasps: np.ndarray, mu: float) -> np.ndarray:
    out = np.empty(len(grasps))
    for i, points in enumerate(grasps):
        w = frame.wrench_matrix(points, mu)
        d = hull_offsets(w)
        tol = PLANE_TOLERANCE * np.sqrt((w**2).sum(axis=0).max())
        out[i] = float(-d.max()) if d is not None and (d < -tol).all() else 0.0
    return out


# -------------------------------------------------------------------------- timing


def median_time(fn, repeat: int) -> tuple[float, object]:
    """Median wall time of `repeat` back-to-back calls of `fn`, and its result."""
    times, result = [], None
    for _ in range(repeat):
        t0 = time.perf_counter()
        result = fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times), result


def fmt_time(seconds: float) -> str:
    """Three significant digits in the largest unit that keeps the value >= 1."""
    for unit, scale in (("s", 1.0), ("ms", 1e-3), ("µs", 1e-6), ("ns", 1e-9)):
        text = f"{seconds / scale:.3g}"
        if float(text) >= 1 or unit == "ns":
            return f"{text} {unit}"
    raise AssertionError


def cpu_model() -> str:
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def main() -> int:
    args = ARGS
    rng = np.random.default_rng(args.seed)
    vertices = random_convex_polygon(rng)
    polygon = fcgrasp.Polygon(vertices)
    assert polygon.is_convex and polygon.n_edges == 8
    s = random_perimeter_coordinates(rng, vertices, args.grasps * FINGERS)
    contacts = fcgrasp.contacts_at(vertices, s).reshape(args.grasps, FINGERS, 2)
    sub = np.ascontiguousarray(contacts[: args.scipy_grasps])
    frame = Frame(vertices)
    mu = args.mu

    # Warm-up: starts rayon's pool and faults in the code.
    fcgrasp.is_force_closure(vertices, contacts[:1000], mu)
    fcgrasp.epsilon(vertices, contacts[:1000], mu)
    scipy_epsilon(frame, sub[:20], mu)

    # Timed calls take the raw vertex array, as a user would (the polygon is
    # validated inside each call; that cost is included).
    # Back to back, not interleaved: after a second of the one-threaded SciPy loop the
    # VM takes a while to give the idle second core back, which would be timed as
    # fcgrasp's. fcgrasp's calls are short, so they get 3x the repeats: a burst of
    # other load then spoils fewer of them.
    t_fc, fc = median_time(lambda: fcgrasp.is_force_closure(vertices, contacts, mu), 3 * args.repeat)
    t_eps, eps = median_time(lambda: fcgrasp.epsilon(vertices, contacts, mu), 3 * args.repeat)
    # The same grasps without projection, on a prebuilt polygon.
    s_batch = s.reshape(args.grasps, FINGERS)
    on_edges = polygon.project(contacts.reshape(-1, 2))
    edges_batch = on_edges.edges.reshape(args.grasps, FINGERS)
    t_batch = on_edges.t.reshape(args.grasps, FINGERS)
    fcgrasp.is_force_closure(polygon, s=s_batch[:1000], mu=mu)
    t_fc_s, fc_s = median_time(lambda: fcgrasp.is_force_closure(polygon, s=s_batch, mu=mu), 3 * args.repeat)
    t_fc_e, fc_e = median_time(
        lambda: fcgrasp.is_force_closure(polygon, edges=edges_batch, t=t_batch, mu=mu), 3 * args.repeat
    )
    t_eps_s, eps_s = median_time(lambda: fcgrasp.epsilon(polygon, s=s_batch, mu=mu), 3 * args.repeat)
    t_sfc, sfc = median_time(lambda: scipy_force_closure(frame, sub, mu), args.repeat)
    t_seps, seps = median_time(lambda: scipy_epsilon(frame, sub, mu), args.repeat)

    fc, eps = np.asarray(fc), np.asarray(eps)
    assert fc.shape == (args.grasps,) and eps.shape == (args.grasps,)

    # Agreement on the subsample.
    n_sub = args.scipy_grasps
    fc_diff = int((fc[:n_sub] != sfc).sum())
    scale = np.maximum(np.abs(eps[:n_sub]), np.abs(seps))
    eps_bad = np.abs(eps[:n_sub] - seps) > 1e-9 * np.where(scale > 0, scale, 1.0)
    eps_diff = int(eps_bad.sum())
    max_rel = float(np.max(np.abs(eps[:n_sub] - seps) / np.where(scale > 0, scale, 1.0)))
    # fcgrasp's own consistency: epsilon > 0 exactly when force closure.
    self_diff = int(((eps > 0) != fc).sum())

    # The s and (edges, t) batches against SciPy on the subsample, and against the
    # points (the same grasps) on the whole batch.
    fc_s_diff = int((np.asarray(fc_s)[:n_sub] != sfc).sum()) + int((np.asarray(fc_e)[:n_sub] != sfc).sum())
    eps_s_bad = np.abs(np.asarray(eps_s)[:n_sub] - seps) > 1e-9 * np.where(scale > 0, scale, 1.0)
    eps_s_diff = int(eps_s_bad.sum())
    s_vs_points = int((np.asarray(fc_s) != fc).sum()) + int((np.asarray(fc_e) != fc).sum())

    per = {
        "fc_s": t_fc_s / args.grasps,
        "fc_edges": t_fc_e / args.grasps,
        "eps_s": t_eps_s / args.grasps,
        "fc_rust": t_fc / args.grasps,
        "eps_rust": t_eps / args.grasps,
        "fc_scipy": t_sfc / n_sub,
        "eps_scipy": t_seps / n_sub,
    }
    threads = os.environ.get("RAYON_NUM_THREADS", f"default ({os.cpu_count()})")
    try:
        affinity = len(os.sched_getaffinity(0))
    except AttributeError:
        affinity = os.cpu_count()

    print(f"## fcgrasp vs SciPy: {FINGERS}-finger grasps, mu = {mu}, random convex 8-gon (seed {args.seed})")
    print()
    print(
        f"fcgrasp: one batched call on {args.grasps:,} grasps; SciPy: Python loop on the first "
        f"{n_sub:,} of them, per-grasp time extrapolated. Medians of {3 * args.repeat} "
        f"fcgrasp calls and {args.repeat} SciPy loops."
    )
    print()
    print("| measure | fcgrasp batched, per grasp | SciPy loop, per grasp (extrapolated) | SciPy / fcgrasp | target >= 500x |")
    print("|---|---|---|---|---|")
    for name, rust, sp in (("force closure", "fc_rust", "fc_scipy"), ("epsilon", "eps_rust", "eps_scipy")):
        ratio = per[sp] / per[rust]
        print(
            f"| {name} | {fmt_time(per[rust])} | {fmt_time(per[sp])} | {ratio:,.0f}x | "
            f"{'met' if ratio >= 500 else 'NOT met'} |"
        )
    print()
    print("Without projection (prebuilt polygon; contacts as perimeter coordinates or edges and t):")
    print()
    print("| measure | fcgrasp batched, per grasp | SciPy loop, per grasp (extrapolated) | SciPy / fcgrasp | target >= 1,000x |")
    print("|---|---|---|---|---|")
    for name, rust, sp in (
        ("force closure, s=", "fc_s", "fc_scipy"),
        ("force closure, edges=, t=", "fc_edges", "fc_scipy"),
        ("epsilon, s=", "eps_s", "eps_scipy"),
    ):
        ratio = per[sp] / per[rust]
        print(
            f"| {name} | {fmt_time(per[rust])} | {fmt_time(per[sp])} | {ratio:,.0f}x | "
            f"{'met' if ratio >= 1000 else 'NOT met'} |"
        )
    print()
    print(
        f"Whole calls (median): fcgrasp is_force_closure {fmt_time(t_fc)}, epsilon {fmt_time(t_eps)} "
        f"for {args.grasps:,} grasps; SciPy loops {fmt_time(t_sfc)} / {fmt_time(t_seps)} for {n_sub:,}."
    )
    print(f"Force-closure fraction: {fc.mean():.1%} of {args.grasps:,} grasps ({sfc.mean():.1%} of the subsample by SciPy).")
    print()
    print(f"Agreement on the {n_sub:,}-grasp subsample:")
    print(f"* force closure: {fc_diff} disagreement(s)")
    print(f"* epsilon (relative 1e-9): {eps_diff} disagreement(s); max relative difference {max_rel:.2e}")
    print(f"* fcgrasp epsilon > 0 iff force closure, all {args.grasps:,} grasps: {self_diff} exception(s)")
    print(f"* s= and edges=/t= force closure vs SciPy: {fc_s_diff} disagreement(s); s= epsilon: {eps_s_diff}")
    print(f"* s= and edges=/t= vs the same grasps as points, all {args.grasps:,} grasps: {s_vs_points} difference(s)")
    print()
    print("Machine:")
    print(f"* nproc: {os.cpu_count()} (usable by this process: {affinity}); RAYON_NUM_THREADS: {threads}")
    print(f"* CPU: {cpu_model()}")
    print(f"* Python {platform.python_version()}, numpy {np.__version__}, scipy {scipy.__version__}, fcgrasp {fcgrasp.__version__}")
    print(f"* {platform.system()} {platform.release()} {platform.machine()}")
    ok = fc_diff == 0 and eps_diff == 0 and self_diff == 0 and fc_s_diff == 0 and eps_s_diff == 0
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
