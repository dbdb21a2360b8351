#!/usr/bin/env python3
"""Timing of fcgrasp's GA (``solve`` / ``solve_many``) against a NumPy + SciPy GA.

Measures, with the paper's objective (3 fingers, mu = 0.3, population 100,
100 generations unless varied):

1. ``fcgrasp.solve`` on regular 4-, 10-, 100- and 1000-gons: median wall time of one
   Python call over many seeds (target: <= 2 ms on the 10-gon).
2. The same GA and fitness written with NumPy (operators vectorised over the
   population), with three fitness evaluations: SciPy per individual (``ConvexHull``
   for force closure, ``linprog`` for equilibrium), a pair-normal sign test per
   individual, and the same sign test vectorised over the population; on the 10-gon
   and the 4-gon, and the ratios (target: fcgrasp >= 100x faster than the SciPy
   one). All do the same work: 100 + 100 * 98 fitness evaluations (the 2 elites are
   not re-evaluated), same fitness. The sign test is checked against SciPy first.
3. ``fcgrasp.solve_many`` on 1,000 random convex polygons with 1 and 2 threads
   (target: >= 1.8x on 2 threads).
4. Growth of the solve time with fingers (2 to 16), population, generations and
   edges (4 to 10,000).
5. The two decagons (regular, and squashed to aspect 0.7) on one thread
   (``threads=1``): ``solve`` against the three NumPy GAs on the same polygon
   (targets: <= 1.2 ms median, >= 200x the one vectorised in its fitness), and
   ``nguyen_grasps`` on the regular 32-gon (target: <= 0.5 s).

Output is markdown. The machine may be shared: the load average is printed before
and after.

Usage::

    python3 benches/compare_ga.py            # full run (~80 s on an idle 2-core machine)
    python3 benches/compare_ga.py --quick    # smoke run (~20 s)
"""

from __future__ import annotations

import argparse
import math
import os
import platform
import statistics
import subprocess
import sys
import time

import numpy as np
import scipy
from scipy.optimize import linprog
from scipy.spatial import ConvexHull, QhullError

import fcgrasp

MU = 0.3
FINGERS = 3
POPULATION = 100
GENERATIONS = 100
EDGES = (4, 10, 100, 1000, 10000)
#: The decagons of the one-thread targets: the regular one and one squashed to aspect 0.7.
DECAGONS = {"decagon": 1.0, "decagon_0.7": 0.7}

# The NumPy GA's settings: those of fcgrasp's defaults for objective="paper".
STATIC_PENALTY = 1.0  # U_s
DYNAMIC_PENALTY = 0.5  # U_d
ELITE = 2
IMMIGRANT_RATE = 0.1
TOURNAMENT = 3
CROSSOVER_RATE = 0.9
MUTATION_RATE = 0.3
MUTATION_SCALE = 0.1
STEP_LEVELS = 11  # sigma = scale * 0.5**k, k in 0..10; one level more (1/12) is a jump
VERTEX_MARGIN = 1e-6  # t is clamped to [1e-6, 1 - 1e-6]
#: Force closure by SciPy: every hull offset < -1e-12. The sign test uses the same
#: size, relative to the largest wrench norm, for its pair planes (see sign_test).
PLANE_TOLERANCE = 1e-12


def parse_args() -> argparse.Namespace:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--quick", action="store_true", help="small repeats and batch for a smoke run")
    p.add_argument("--repeat", type=int, default=None, help="runs (seeds) per fcgrasp.solve timing (default 31; quick 5)")
    p.add_argument("--numpy-runs", type=int, default=None, help="runs of the NumPy GA per polygon (default 3; quick 1)")
    p.add_argument(
        "--numpy-edges",
        type=int,
        nargs="+",
        default=None,
        help="polygons (edge counts) for the NumPy GA (default 10 4; quick 10)",
    )
    p.add_argument("--shapes", type=int, default=None, help="shapes in the solve_many batch (default 1000; quick 200)")
    p.add_argument("--many-repeat", type=int, default=None, help="runs per solve_many timing (default 3; quick 1)")
    p.add_argument("--no-growth", action="store_true", help="skip the growth table")
    p.add_argument("--no-decagons", action="store_true", help="skip the one-thread decagon and Nguyen targets")
    p.add_argument("--seed", type=int, default=20240601, help="base seed (default 20240601)")
    args = p.parse_args()
    quick = args.quick
    for name, full, small in (
        ("repeat", 31, 5),
        ("numpy_runs", 3, 1),
        ("numpy_edges", [10, 4], [10]),
        ("shapes", 1000, 200),
        ("many_repeat", 3, 1),
    ):
        if getattr(args, name) is None:
            setattr(args, name, small if quick else full)
    if min(args.repeat, args.numpy_runs, args.shapes, args.many_repeat) < 1:
        p.error("--repeat, --numpy-runs, --shapes and --many-repeat must be >= 1")
    if any(n < 3 for n in args.numpy_edges):
        p.error("--numpy-edges: a polygon needs >= 3 edges")
    return args


# ------------------------------------------------------------------ NumPy + SciPy GA


class Boundary:
    """Polygon quantities of docs/conventions.md §2 and the gene -> contact map, vectorised."""

    def __init__(self, vertices: np.ndarray) -> None:
        v = np.asarray(vertices, dtype=float)
        nxt = np.roll(v, -1, axis=0)
        cross = v[:, 0] * nxt[:, 1] - nxt[:, 0] * v[:, 1]
        twice_area = cross.sum()
        self.centroid = ((v + nxt) * cross[:, None]).sum(axis=0) / (3.0 * twice_area)
        self.rho = np.linalg.norm(v - self.centroid, axis=1).max()
        self.start = v
        self.edge = nxt - v
        lengths = np.linalg.norm(self.edge, axis=1)
        self.tangent = self.edge / lengths[:, None]
        # Inward normal: the tangent turned left for a CCW polygon, right for CW.
        left = np.column_stack([-self.tangent[:, 1], self.tangent[:, 0]])
        self.normal = left if twice_area > 0 else -left
        cumulative = np.concatenate([[0.0], np.cumsum(lengths)])
        self.knots = cumulative / cumulative[-1]  # perimeter coordinate of each vertex, then 1
        self.n_edges = len(v)

    def locate(self, s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Edge and clamped edge parameter t of perimeter coordinates ``s`` (any shape)."""
        edge = np.minimum(np.searchsorted(self.knots, s, side="right") - 1, self.n_edges - 1)
        t = (s - self.knots[edge]) / (self.knots[edge + 1] - self.knots[edge])
        return edge, np.clip(t, VERTEX_MARGIN, 1.0 - VERTEX_MARGIN)

    def wrench_matrices(self, genes: np.ndarray, mu: float) -> tuple[np.ndarray, np.ndarray]:
        """(P, 3, 2k) primitive wrench matrices and (P, k) edge parameters of P individuals."""
        edge, t = self.locate(genes)
        points = self.start[edge] + t[..., None] * self.edge[edge]  # (P, k, 2)
        n, tau = self.normal[edge], self.tangent[edge]
        forces = np.stack([n + mu * tau, n - mu * tau], axis=2)  # (P, k, 2 cone edges, 2)
        r = points[:, :, None, :] - self.centroid
        torque = (r[..., 0] * forces[..., 1] - r[..., 1] * forces[..., 0]) / self.rho
        w = np.concatenate([forces, torque[..., None]], axis=3)  # (P, k, 2, 3)
        p = genes.shape[0]
        return w.reshape(p, -1, 3).transpose(0, 2, 1), t


def scipy_force_closure(w: np.ndarray) -> bool:
    """Origin strictly inside conv(W) (W is 3 x m); degenerate W is not force closure."""
    try:
        offsets = ConvexHull(w.T).equations[:, -1]
    except QhullError:
        return False
    return bool((offsets < -PLANE_TOLERANCE).all())


def scipy_equilibrium(w: np.ndarray) -> bool:
    """Some lambda >= 0 with sum 1 and W lambda = 0 (an LP feasibility problem)."""
    m = w.shape[1]
    a_eq = np.vstack([w, np.ones((1, m))])
    b_eq = np.array([0.0, 0.0, 0.0, 1.0])
    res = linprog(np.zeros(m), A_eq=a_eq, b_eq=b_eq, bounds=(0, None), method="highs")
    return res.status == 0


def sign_test(w: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Force closure and equilibrium of P grasps at once, from their (P, 3, m) wrench matrices.

    Written from the definitions (docs/conventions.md §3), not from fcgrasp's code. A
    grasp is not force closure iff some non-zero ``c`` has ``c . w >= 0`` for every
    wrench (a closed half-space through the origin holds them all). When the wrenches
    span R^3 that cone of ``c`` is pointed, so it has an extreme ray, and an extreme
    ray is orthogonal to two independent wrenches: it is ``± w_i x w_j`` for a pair.
    So the test tries the m (m - 1) / 2 pair normals. Equilibrium (Gordan): the origin
    is in conv(W) iff no ``c`` has ``c . w > 0`` for every wrench; when the wrenches
    span R^3, the sum of the pair normals that hold every wrench is such a ``c``
    whenever one exists (it is inside the cone when the cone has an interior).
    Tolerances: ``1e-12`` of the largest wrench norm, the size of the conventions'
    tolerances, but on the distances of wrenches from the pair planes (and a pair
    whose cross product is below ``1e-12`` of the largest norm squared is skipped),
    not on the origin's distance from the hull: grasps within about that much of
    the boundary may be decided the other way.

    Returns ``(force_closure, equilibrium, planar)``: ``planar`` marks grasps whose
    wrenches lie within the tolerance of one plane through the origin, where the
    equilibrium above is not decided (the caller asks an LP).
    """
    wt = w.transpose(0, 2, 1)  # (P, m, 3)
    m = wt.shape[1]
    first, second = np.triu_indices(m, 1)
    normals = np.cross(wt[:, first], wt[:, second])  # (P, pairs, 3)
    largest = np.linalg.norm(wt, axis=2).max(axis=1)  # (P,)
    lengths = np.linalg.norm(normals, axis=2)  # (P, pairs)
    spanning = lengths > PLANE_TOLERANCE * largest[:, None] ** 2
    unit = normals / np.where(spanning, lengths, 1.0)[..., None]
    side = np.einsum("pqc,pmc->pqm", unit, wt)  # signed distance of each wrench from each pair's plane
    tolerance = PLANE_TOLERANCE * largest[:, None, None]
    above = (side >= -tolerance).all(axis=2) & spanning  # the plane's + side holds every wrench
    below = (side <= tolerance).all(axis=2) & spanning
    force_closure = ~(above | below).any(axis=1) & spanning.any(axis=1)
    direction = (unit * above[..., None]).sum(axis=1) - (unit * below[..., None]).sum(axis=1)  # (P, 3)
    clearance = np.einsum("pc,pmc->pm", direction, wt).min(axis=1)
    separated = clearance > PLANE_TOLERANCE * largest * np.linalg.norm(direction, axis=1)
    planar = (above & below).any(axis=1) | ~spanning.any(axis=1)
    return force_closure, force_closure | ~separated, planar


#: The NumPy GA's fitness evaluations: SciPy per individual (``scipy``), the sign
#: test per individual (``sign_each``), the sign test over the population
#: (``sign_vectorised``).
FITNESS_KINDS = ("scipy", "sign_each", "sign_vectorised")


class PaperFitness:
    """The paper's fitness (docs/conventions.md §4) of a population, its tests made the
    ``kind`` way (one of :data:`FITNESS_KINDS`); counts its LPs and the time in SciPy.

    ``scipy``: a ``ConvexHull`` per individual, and a ``linprog`` when not force
    closure. ``sign_each`` / ``sign_vectorised``: :func:`sign_test` per individual /
    once per generation, with the LP only for grasps whose wrenches are planar.
    """

    def __init__(self, boundary: Boundary, mu: float, kind: str) -> None:
        if kind not in FITNESS_KINDS:
            raise ValueError(f"fitness kind {kind!r}: expected one of {FITNESS_KINDS}")
        self.boundary = boundary
        self.mu = mu
        self.kind = kind
        self.evaluated = 0  # individuals evaluated
        self.lps = 0
        self.scipy_s = 0.0  # time in the SciPy calls

    def _equilibrium_by_lp(self, w: np.ndarray) -> bool:
        t0 = time.perf_counter()
        eq = scipy_equilibrium(w)
        self.scipy_s += time.perf_counter() - t0
        self.lps += 1
        return eq

    def _tests(self, w: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Force closure and equilibrium flags of the (P, 3, m) wrench matrices ``w``."""
        if self.kind == "scipy":
            t0 = time.perf_counter()
            fc = np.array([scipy_force_closure(x) for x in w], dtype=bool)
            self.scipy_s += time.perf_counter() - t0
            eq = fc.copy()
            for i in np.flatnonzero(~fc):
                eq[i] = self._equilibrium_by_lp(w[i])
            return fc, eq
        if self.kind == "sign_vectorised":
            fc, eq, planar = sign_test(w)
        else:
            flags = [sign_test(w[i : i + 1]) for i in range(len(w))]
            fc, eq, planar = (np.concatenate(column) for column in zip(*flags))
        for i in np.flatnonzero(planar & ~fc):
            eq[i] = self._equilibrium_by_lp(w[i])
        return fc, eq

    def __call__(self, genes: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Fitness (P,) and force-closure flags (P,) of genes (P, k)."""
        w, t = self.boundary.wrench_matrices(genes, self.mu)
        margin = np.abs(2.0 * t - 1.0).mean(axis=1)
        fc, eq = self._tests(w)
        self.evaluated += len(genes)
        fitness = STATIC_PENALTY * ~eq + STATIC_PENALTY * ~fc + DYNAMIC_PENALTY * margin
        return fitness, fc


def wrap(s: np.ndarray) -> np.ndarray:
    s = np.mod(s, 1.0)
    s[s >= 1.0] = 0.0  # np.mod(-1e-18, 1.0) == 1.0
    return s


def numpy_ga(
    vertices: np.ndarray,
    seed: int,
    fingers: int = FINGERS,
    mu: float = MU,
    population: int = POPULATION,
    generations: int = GENERATIONS,
    fitness: str = "scipy",
) -> dict:
    """The GA of fcgrasp (objective "paper") in NumPy; returns the best grasp and history.

    ``fitness`` is one of :data:`FITNESS_KINDS`.
    """
    rng = np.random.default_rng(seed)
    fitness_of = PaperFitness(Boundary(vertices), mu, fitness)
    k = fingers
    pop = np.sort(rng.random((population, k)), axis=1)
    scores, fc = fitness_of(pop)
    evaluations = population
    history = [(scores.min(), scores[np.isfinite(scores)].mean())]
    immigrants = round((population - ELITE) * IMMIGRANT_RATE)
    bred = population - ELITE - immigrants
    pairs = (bred + 1) // 2
    for _ in range(generations):
        elite = np.argsort(scores, kind="stable")[:ELITE]
        new_immigrants = rng.random((immigrants, k))
        # Two tournaments of size TOURNAMENT (with replacement) per pair; the first
        # drawn wins ties, as in fcgrasp.
        draws = rng.integers(0, population, size=(pairs, 2, TOURNAMENT))
        winners = np.take_along_axis(draws, scores[draws].argmin(axis=2)[..., None], axis=2)[..., 0]
        a, b = pop[winners[:, 0]], pop[winners[:, 1]]
        # Blend crossover on the circle (BLX-0.25 along the shorter arc).
        d = np.mod(b - a + 0.5, 1.0) - 0.5
        alpha = rng.uniform(-0.25, 1.25, size=(pairs, k))
        beta = rng.uniform(-0.25, 1.25, size=(pairs, k))
        cross = (rng.random(pairs) < CROSSOVER_RATE)[:, None]
        child1 = np.where(cross, wrap(a + alpha * d), a)
        child2 = np.where(cross, wrap(a + beta * d), b)
        children = np.stack([child1, child2], axis=1).reshape(-1, k)[:bred]
        # Mutation: per gene with MUTATION_RATE; 1/12 uniform jumps, else a triangular
        # step of unit variance times scale * 0.5**level, level uniform in 0..10.
        mutate = rng.random(children.shape) < MUTATION_RATE
        level = rng.integers(0, STEP_LEVELS + 1, size=children.shape)
        sigma = MUTATION_SCALE * 0.5 ** np.minimum(level, STEP_LEVELS - 1)
        step = sigma * (rng.random(children.shape) - rng.random(children.shape)) * math.sqrt(6.0)
        moved = np.where(level == STEP_LEVELS, rng.random(children.shape), wrap(children + step))
        children = np.where(mutate, moved, children)
        offspring = np.sort(np.concatenate([new_immigrants, children]), axis=1)
        new_scores, new_fc = fitness_of(offspring)
        evaluations += len(offspring)
        pop = np.concatenate([pop[elite], offspring])
        scores = np.concatenate([scores[elite], new_scores])
        fc = np.concatenate([fc[elite], new_fc])
        history.append((scores.min(), scores[np.isfinite(scores)].mean()))
    best = int(np.argmin(scores))
    return dict(
        genes=pop[best],
        fitness=float(scores[best]),
        force_closure=bool(fc[best]),
        history=np.array(history),
        evaluations=evaluations,
        evaluated=fitness_of.evaluated,
        lps=fitness_of.lps,
        scipy_s=fitness_of.scipy_s,
    )


def check_sign_test(seed: int, per_case: int) -> tuple[int, int, int]:
    """Disagreements of :func:`sign_test` with ``ConvexHull`` + ``linprog``, grasps compared, and planar ones.

    Random sorted genes of 2 to 4 fingers at mu 0, 0.3 and 1 on the two decagons and
    the square; a grasp agrees when both force closure and equilibrium do. For the
    planar ones (counted) the sign test leaves equilibrium to the LP, so only their
    force closure is compared. Random grasps seldom come within the tolerances of
    the boundary, where the two may differ (see :func:`sign_test`).
    """
    rng = np.random.default_rng(seed)
    disagree = compared = planar_count = 0
    for vertices in (shape("decagon"), shape("decagon_0.7"), shape(4)):
        boundary = Boundary(vertices)
        for mu in (0.0, 0.3, 1.0):
            for k in (2, 3, 4):
                w, _ = boundary.wrench_matrices(np.sort(rng.random((per_case, k)), axis=1), mu)
                fc, eq, planar = sign_test(w)
                for i in range(per_case):
                    hull_fc = scipy_force_closure(w[i])
                    lp_eq = hull_fc or scipy_equilibrium(w[i])
                    ours_eq = lp_eq if planar[i] and not fc[i] else eq[i]
                    disagree += hull_fc != fc[i] or lp_eq != ours_eq
                    compared += 1
                    planar_count += bool(planar[i] and not fc[i])
    return disagree, compared, planar_count


# ------------------------------------------------------------------------- inputs


def random_convex_polygons(rng: np.random.Generator, count: int) -> list[np.ndarray]:
    """Convex polygons with 5 to 12 vertices: jittered sorted angles on random ellipses."""
    shapes = []
    for _ in range(count):
        n = int(rng.integers(5, 13))
        angles = 2 * np.pi * (np.arange(n) + rng.uniform(0.15, 0.85, n)) / n
        ax, ay = rng.uniform(0.5, 2.0, 2)
        rot = rng.uniform(0, 2 * np.pi)
        x, y = ax * np.cos(angles), ay * np.sin(angles)
        c, s = np.cos(rot), np.sin(rot)
        shapes.append(np.column_stack([c * x - s * y, s * x + c * y]) + rng.uniform(-3, 3, 2))
    return shapes


# -------------------------------------------------------------------------- timing


Config = tuple[int, int, int, int, "int | None"]  # (edges, fingers, population, generations, threads)
DEFAULT: Config = (10, FINGERS, POPULATION, GENERATIONS, None)
#: The default run on one thread (``threads=1``): no partner thread.
ONE_THREAD: Config = (10, FINGERS, POPULATION, GENERATIONS, 1)


def growth_configs() -> list[Config]:
    """Every setting the tables need: edges at the defaults, then one setting varied on the 10-gon."""
    configs: list[Config] = [(n, FINGERS, POPULATION, GENERATIONS, None) for n in EDGES] + [ONE_THREAD]
    configs += [(10, f, POPULATION, GENERATIONS, None) for f in (2, 3, 4, 6, 8, 12, 16)]
    configs += [(10, FINGERS, p, GENERATIONS, None) for p in (50, 100, 200)]
    configs += [(10, FINGERS, POPULATION, g, None) for g in (50, 100, 200)]
    return list(dict.fromkeys(configs))


def shape(key: "int | str") -> np.ndarray:
    """The regular ``key``-gon, or the decagon named ``key`` in :data:`DECAGONS`."""
    if isinstance(key, str):
        return np.asarray(fcgrasp.shapes.regular_polygon(10)) * [1.0, DECAGONS[key]]
    return np.asarray(fcgrasp.shapes.regular_polygon(key))


def time_solves(configs: list[Config], repeat: int, seed0: int) -> dict[Config, dict]:
    """``fcgrasp.solve`` timings of each configuration on seeds seed0 .. seed0 + repeat - 1.

    Round-robin (seed 0 of every configuration, then seed 1, ...), so that a change
    in the machine's load hits every configuration alike. Records the wall time of
    the Python call, the process CPU time (which a busy machine inflates much less,
    as time spent descheduled is not counted) and ``result.elapsed_s``.
    """
    polygons = {n: shape(n) for n in {c[0] for c in configs}}
    raw: dict[Config, dict[str, list]] = {c: dict(wall=[], cpu=[], inner=[], results=[]) for c in configs}
    for i in range(repeat):
        for c in configs:
            edges, fingers, population, generations, threads = c
            rec = raw[c]
            c0, t0 = time.process_time(), time.perf_counter()
            r = fcgrasp.solve(
                polygons[edges], fingers=fingers, mu=MU, objective="paper", population=population,
                generations=generations, seed=seed0 + i, threads=threads,
            )
            rec["wall"].append(time.perf_counter() - t0)
            rec["cpu"].append(time.process_time() - c0)
            rec["inner"].append(r.elapsed_s)
            rec["results"].append(r)
    out = {}
    for c, rec in raw.items():
        results = rec["results"]
        out[c] = dict(
            median=statistics.median(rec["wall"]),
            min=min(rec["wall"]),
            max=max(rec["wall"]),
            cpu=statistics.median(rec["cpu"]),
            inner=statistics.median(rec["inner"]),
            evaluations=results[0].evaluations,
            fc=sum(r.force_closure for r in results) / repeat,
            fitness=statistics.median(r.fitness for r in results),
        )
    return out


def ms(seconds: float) -> str:
    v = seconds * 1e3
    return f"{v:.3g}" if v < 1000 else f"{v:,.0f}"


def cpu_model() -> str:
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def build_info() -> str:
    """Which build of the extension was timed: its file time and the checkout's commit."""
    core = fcgrasp._core.__file__
    stamp = time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime(os.path.getmtime(core)))
    here = os.path.dirname(os.path.abspath(__file__))
    try:
        head = subprocess.run(
            ["git", "-C", here, "rev-parse", "--short", "HEAD"], capture_output=True, text=True, timeout=10
        ).stdout.strip()
        dirty = subprocess.run(
            ["git", "-C", here, "status", "--porcelain", "--untracked-files=no", "--", "crates"],
            capture_output=True, text=True, timeout=10,
        ).stdout.strip()
        commit = f"checkout {head}" + (" with uncommitted changes under crates/" if dirty else "")
    except (OSError, subprocess.SubprocessError):
        commit = "checkout unknown"
    return f"extension `{os.path.basename(core)}` built {stamp}; {commit}"


def load() -> str:
    return " / ".join(f"{x:.2f}" for x in os.getloadavg())


def met(ok: bool) -> str:
    return "**met**" if ok else "**NOT met**"


# ---------------------------------------------------------------------------- main


def main() -> int:
    args = parse_args()
    load_before = load()
    started = time.perf_counter()
    try:
        affinity: int | None = len(os.sched_getaffinity(0))
    except AttributeError:
        affinity = os.cpu_count()

    print("## solve (GA): fcgrasp vs a NumPy + SciPy GA")
    print()
    print(
        f"Objective \"paper\", {FINGERS} fingers, mu = {MU}, population {POPULATION}, {GENERATIONS} generations "
        f"unless varied; regular polygons `fcgrasp.shapes.regular_polygon(n)`. Times are wall-clock medians of "
        f"one Python call (input coercion included); \"in Rust\" is the median `result.elapsed_s`."
    )
    print()

    polygons = {n: shape(n) for n in EDGES}
    # Warm-up: faults in the extension's code and numpy/scipy paths.
    for n in EDGES:
        fcgrasp.solve(polygons[n], seed=0, generations=5)
    numpy_ga(polygons[10], seed=0, generations=2)

    # 1. fcgrasp.solve vs edges --------------------------------------------------
    configs = (
        growth_configs()
        if not args.no_growth
        else [(n, FINGERS, POPULATION, GENERATIONS, None) for n in EDGES] + [ONE_THREAD]
    )
    timed = time_solves(configs, args.repeat, args.seed)
    by_edges: dict = {n: timed[(n, FINGERS, POPULATION, GENERATIONS, None)] for n in EDGES}
    by_edges["10, threads=1"] = timed[ONE_THREAD]
    print(f"### fcgrasp.solve vs edges ({args.repeat} seeds each)")
    print()
    print(
        "| edges | median ms | min ms | max ms | CPU ms | in Rust, ms | µs / evaluation | force closure | "
        "median fitness |"
    )
    print("|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for n, r in by_edges.items():
        print(
            f"| {n} | {ms(r['median'])} | {ms(r['min'])} | {ms(r['max'])} | {ms(r['cpu'])} | {ms(r['inner'])} | "
            f"{r['median'] / r['evaluations'] * 1e6:.3g} | {r['fc']:.0%} | {r['fitness']:.3g} |"
        )
    t10 = by_edges[10]["median"]
    print()
    print(
        "Wall ms: one `fcgrasp.solve` call from Python; CPU ms: the process's CPU time for it (median); "
        "\"in Rust\": median `result.elapsed_s`. By default a partner thread evaluates half of each generation "
        "once a generation is long enough (here: 6 and 8 fingers; CPU above wall); the `threads=1` row keeps "
        "one thread. All configurations of this table and of the "
        "growth table are timed round-robin over the seeds."
    )
    print()
    print(
        f"Target <= 2 ms median on the 10-gon: {ms(t10)} ms wall (CPU {ms(by_edges[10]['cpu'])} ms), "
        f"{met(t10 <= 2e-3)}."
    )
    print()

    # 2. NumPy GAs ---------------------------------------------------------------------
    disagree, compared, planar = check_sign_test(args.seed, 20 if args.quick else 100)
    print(f"### The same GA and fitness in NumPy ({args.numpy_runs} run(s) each)")
    print()
    print(
        "Three fitness evaluations, the GA's operators vectorised over the population in all three: "
        "**scipy** runs a `ConvexHull` per individual, and a `linprog` (HiGHS) when not force closure; "
        "**sign_each** runs the pair-normal sign test (`sign_test`, written from docs/conventions.md §3) per "
        "individual; **sign_vectorised** runs it once over the whole population. "
        f"The sign test against `ConvexHull` + `linprog` on {compared:,} random grasps (2-4 fingers, "
        f"mu 0 / 0.3 / 1, both decagons and the square): {disagree} disagreements; {planar:,} of them had "
        "planar wrenches (no force closure, equilibrium by the LP on both sides)."
    )
    print()
    print(
        "| edges | fitness | NumPy median s | of which SciPy | LPs / run | fcgrasp median ms | ratio (wall) | "
        "ratio (CPU) | best fitness NumPy (FC) | best fitness fcgrasp (FC) |"
    )
    print("|---:|---|---:|---:|---:|---:|---:|---:|---|---|")
    ratios: dict[tuple[int, str], float] = {}
    for n in args.numpy_edges:
        vertices = polygons.get(n)
        if vertices is None:
            vertices = fcgrasp.shapes.regular_polygon(n)
        ours = by_edges.get(n) or time_solves([(n, FINGERS, POPULATION, GENERATIONS, None)], args.repeat, args.seed)[
            (n, FINGERS, POPULATION, GENERATIONS, None)
        ]
        # fcgrasp on the same seeds as the NumPy runs, for the quality column.
        same = [fcgrasp.solve(vertices, fingers=FINGERS, mu=MU, seed=args.seed + i) for i in range(args.numpy_runs)]
        q_fc = ", ".join(f"{s.fitness:.2g} ({'yes' if s.force_closure else 'no'})" for s in same)
        for kind in FITNESS_KINDS:
            runs, wall, cpu_s = [], [], []
            for i in range(args.numpy_runs):
                c0, t0 = time.process_time(), time.perf_counter()
                runs.append(numpy_ga(vertices, seed=args.seed + i, fitness=kind))
                wall.append(time.perf_counter() - t0)
                cpu_s.append(time.process_time() - c0)
            assert all(r["evaluations"] == s.evaluations for r, s in zip(runs, same)), "different amount of work"
            t_np = statistics.median(wall)
            ratios[n, kind] = t_np / ours["median"]
            cpu_ratio = statistics.median(cpu_s) / ours["cpu"]
            q_np = ", ".join(f"{r['fitness']:.2g} ({'yes' if r['force_closure'] else 'no'})" for r in runs)
            print(
                f"| {n} | {kind} | {t_np:.3g} | {statistics.median(r['scipy_s'] for r in runs) / t_np:.0%} | "
                f"{statistics.median(r['lps'] for r in runs):,.0f} | {ms(ours['median'])} | {ratios[n, kind]:,.0f}x | "
                f"{cpu_ratio:,.0f}x | {q_np} | {q_fc} |"
            )
    print()
    print(
        f"All: {POPULATION} + {GENERATIONS} x {POPULATION - ELITE} = "
        f"{POPULATION + GENERATIONS * (POPULATION - ELITE):,} fitness evaluations per run (elites are not "
        f"re-evaluated). The sign-test fitnesses ask the LP only for grasps whose wrenches lie in one plane. "
        f"Quality columns: best fitness of each run (seeds {args.seed}..), and whether it is force closure."
    )
    if (10, "scipy") in ratios:
        print()
        print(
            f"Target fcgrasp >= 100x faster than the SciPy GA on the 10-gon: {ratios[10, 'scipy']:,.0f}x, "
            f"{met(ratios[10, 'scipy'] >= 100)}."
        )
    print()

    # 3. solve_many threads ---------------------------------------------------------
    rng = np.random.default_rng(args.seed)
    shapes = random_convex_polygons(rng, args.shapes)
    fcgrasp.solve_many(shapes[:20], seed=args.seed, threads=2, generations=5)  # warm-up
    times: dict[int, list[float]] = {1: [], 2: []}
    cpu: dict[int, list[float]] = {1: [], 2: []}  # process CPU time (all threads) / wall time
    results: dict[int, list] = {}
    for _ in range(args.many_repeat):  # interleaved, so load changes hit both alike
        for threads in (1, 2):
            c0, t0 = time.process_time(), time.perf_counter()
            results[threads] = fcgrasp.solve_many(shapes, seed=args.seed, threads=threads)
            elapsed = time.perf_counter() - t0
            times[threads].append(elapsed)
            cpu[threads].append((time.process_time() - c0) / elapsed)
    identical = all(
        a.fitness == b.fitness and a.contacts.tolist() == b.contacts.tolist() for a, b in zip(results[1], results[2])
    )
    fc_share = sum(r.force_closure for r in results[1]) / len(shapes)
    med = {t: statistics.median(v) for t, v in times.items()}
    speedup = med[1] / med[2]
    print(
        f"### fcgrasp.solve_many on {len(shapes):,} random convex polygons (5-12 vertices, numpy seed {args.seed}; "
        f"median of {args.many_repeat} run(s))"
    )
    print()
    print("| threads | median s | runs s | shapes / s | ms / shape | speed-up | CPU / wall |")
    print("|---:|---:|---|---:|---:|---:|---:|")
    for t in (1, 2):
        print(
            f"| {t} | {med[t]:.3g} | {', '.join(f'{x:.3g}' for x in times[t])} | {len(shapes) / med[t]:,.0f} | "
            f"{med[t] / len(shapes) * 1e3:.3g} | {med[1] / med[t]:.2f}x | {statistics.median(cpu[t]):.2f} |"
        )
    print()
    print(
        f"Force closure found on {fc_share:.1%} of the shapes; 1- and 2-thread results identical: "
        f"{'yes' if identical else 'NO'}. Target >= 1.8x on 2 threads: {speedup:.2f}x, {met(speedup >= 1.8)}. "
        f"CPU / wall is the process's CPU time over wall time: near 2 with 2 threads means both cores were "
        f"ours; well below 2 means other work held a core (see the load average)."
    )
    print()

    # 4. growth ------------------------------------------------------------------------
    if not args.no_growth:
        base = timed[DEFAULT]
        rows = []
        for name, axis in (("fingers", 1), ("population", 2), ("generations", 3), ("edges", 0)):
            varied = [c for c in configs if all(c[j] == DEFAULT[j] for j in range(5) if j != axis)]
            rows += [(name, c[axis], timed[c]) for c in sorted(varied, key=lambda c: c[axis])]
        print(f"### Growth: fcgrasp.solve, one setting varied from the default (10-gon, {args.repeat} seeds each)")
        print()
        print(
            "| varied | value | median ms | x default | CPU ms | x default (CPU) | evaluations | CPU µs / evaluation "
            "| force closure | median fitness |"
        )
        print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
        for name, value, r in rows:
            print(
                f"| {name} | {value} | {ms(r['median'])} | {r['median'] / base['median']:.2f} | {ms(r['cpu'])} | "
                f"{r['cpu'] / base['cpu']:.2f} | {r['evaluations']:,} | {r['cpu'] / r['evaluations'] * 1e6:.3g} | "
                f"{r['fc']:.0%} | {r['fitness']:.3g} |"
            )
        print()
        print("(The edges rows are the measurements of the first table.)")
        print()

    # 5. the decagons on one thread, and Nguyen -------------------------------------------
    if not args.no_decagons:
        names = list(DECAGONS)
        one = time_solves([(name, FINGERS, POPULATION, GENERATIONS, 1) for name in names], args.repeat, args.seed)
        print(f"### The two decagons on one thread (`threads=1`, {args.repeat} seeds each; NumPy GAs {args.numpy_runs} run(s))")
        print()
        print(
            "| polygon | fcgrasp median ms | min ms | CPU ms | in Rust, ms | "
            + " | ".join(f"NumPy GA ({kind}) median s | ratio" for kind in FITNESS_KINDS)
            + " | median fitness |"
        )
        print("|---|---:|---:|---:|---:|" + "---:|---:|" * len(FITNESS_KINDS) + "---:|")
        worst_ms = 0.0
        worst_ratio = dict.fromkeys(FITNESS_KINDS, math.inf)
        for name in names:
            r = one[(name, FINGERS, POPULATION, GENERATIONS, 1)]
            worst_ms = max(worst_ms, r["median"])
            cells = []
            for kind in FITNESS_KINDS:
                wall = []
                for i in range(args.numpy_runs):
                    t0 = time.perf_counter()
                    numpy_ga(shape(name), seed=args.seed + i, fitness=kind)
                    wall.append(time.perf_counter() - t0)
                t_np = statistics.median(wall)
                ratio = t_np / r["median"]
                worst_ratio[kind] = min(worst_ratio[kind], ratio)
                cells.append(f"{t_np:.3g} | {ratio:,.0f}x")
            print(
                f"| {name} | {ms(r['median'])} | {ms(r['min'])} | {ms(r['cpu'])} | {ms(r['inner'])} | "
                + " | ".join(cells)
                + f" | {r['fitness']:.3g} |"
            )
        print()
        print(
            f"Targets <= 1.2 ms median on both: {ms(worst_ms)} ms, {met(worst_ms <= 1.2e-3)}; "
            f">= 200x the NumPy GA vectorised in its fitness: {worst_ratio['sign_vectorised']:,.0f}x, "
            f"{met(worst_ratio['sign_vectorised'] >= 200)} (sign test per individual: "
            f"{worst_ratio['sign_each']:,.0f}x, SciPy per individual: {worst_ratio['scipy']:,.0f}x)."
        )
        print()
        thirty_two = fcgrasp.Polygon(shape(32))
        fcgrasp.nguyen_grasps(thirty_two)  # warm-up
        nguyen = []
        for _ in range(max(3, args.many_repeat)):
            t0 = time.perf_counter()
            found = fcgrasp.nguyen_grasps(thirty_two)
            nguyen.append(time.perf_counter() - t0)
        t_ng = statistics.median(nguyen)
        print(
            f"`nguyen_grasps` on the regular 32-gon ({len(found):,} grasps; median of {len(nguyen)}): "
            f"{t_ng:.3g} s ({', '.join(f'{x:.3g}' for x in nguyen)}); target <= 0.5 s, {met(t_ng <= 0.5)}."
        )
        print()

    # machine -------------------------------------------------------------------------
    print("### Machine")
    print()
    print(f"* nproc: {os.cpu_count()} (usable by this process: {affinity}); CPU: {cpu_model()}")
    print(
        f"* Python {platform.python_version()}, numpy {np.__version__}, scipy {scipy.__version__}, "
        f"fcgrasp {fcgrasp.__version__}; {platform.system()} {platform.release()} {platform.machine()}"
    )
    print(f"* {build_info()}")
    print(f"* load average (1 / 5 / 15 min): before {load_before}, after {load()}; run took {time.perf_counter() - started:.0f} s")
    command = " ".join(["python3 benches/compare_ga.py", *sys.argv[1:]])
    print(f"* command: `{command}`")
    return 0


if __name__ == "__main__":
    sys.exit(main())
