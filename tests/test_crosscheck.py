"""Cross-checks of fcgrasp against an independent NumPy/SciPy reference.

Everything "expected" in this file is computed from docs/conventions.md with numpy
and scipy only, by the functions of tests/reference.py; fcgrasp is only ever the thing
under test.

Reference
---------
* Polygon frame: signed shoelace area and area centroid ``c`` (computed about
  ``v[0]`` to avoid cancellation), ``rho = max |v_i - c|``.
* Contact on edge ``i`` at parameter ``t``: ``p = v_i + t (v_{i+1} - v_i)``, unit edge
  direction ``tau``, unit inward normal ``n`` (left normal for CCW input, right normal
  for CW input). Primitive wrenches ``(f_x, f_y, cross(p - c, f) / rho)`` of
  ``f = n + mu tau`` and ``f = n - mu tau`` (just ``n`` when ``mu = 0``).
* Equilibrium (origin in conv(W)): feasibility of ``lambda >= 0, sum lambda = 1,
  W lambda = 0`` with ``scipy.optimize.linprog(method="highs")``.
* Force closure (origin interior): ``rank W = 3`` and ``max t`` s.t. ``W lambda = 0,
  sum lambda = 1, lambda_i >= t`` has ``t* > 0``.
* A separating-plane LP (``max t`` s.t. ``a . w_j >= t``) certifies "no equilibrium"
  with a margin we verify ourselves from the returned plane.
* The LPs run on W with unit-length columns. Scaling a column by a positive factor
  leaves the cone spanned by W, hence both answers, unchanged, and makes the LP
  margins comparable across grasps.
* A grasp is *definite* when its LP margin exceeds ``MARGIN = 1e-7`` and a check
  that does not rely on HiGHS' tolerances agrees: for "no equilibrium", the plane
  the separating LP returns, re-evaluated in numpy, separates by more than MARGIN;
  for force closure, the origin is strictly inside every facet of the qhull hull.
  Otherwise the grasp is recorded as ambiguous and not compared (the tests assert
  there are very few; with this seed there are none).
* Epsilon: ``scipy.spatial.ConvexHull(W.T)``; with unit facet normals the distance
  from the origin to facet ``f`` is ``-offset_f``; epsilon is the least of them.
* Signed epsilon when the origin is outside conv(W): the exact distance from the
  origin to conv(W), by brute force over all vertices, edges and triangles of W
  (the nearest point of conv(W) lies on one of them).
* Two fingers: closed-form required friction (the forces must lie along the line
  through the two contacts), used to validate the LP reference itself as well as
  fcgrasp's required_friction, to fcgrasp's own resolution (its equilibrium
  tolerance of 1e-12 relative to the largest wrench norm).
* required_friction mu*: equilibrium by LP at mu*(1 + 1e-6), none at mu*(1 - 1e-6).

Random grasps: convex polygons (hull of random points) and star-shaped non-convex
polygons (sorted random angles, random radii), 3-12 vertices, half of them reversed
to CW, under a random similarity transform; 1-6 fingers at random ``(edge, t)`` with
``t`` uniform in (0.02, 0.98); ``mu`` in {0, 0.1, 0.3, 1.0}. Contacts closer than
``1e-5 rho`` to another edge are redrawn so that the point -> edge assignment is
unambiguous under the ``1e-6 rho`` boundary tolerance (docs/conventions.md §2).
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, field

import numpy as np
import pytest

import fcgrasp
from reference import (
    SQUARE,
    centroid,
    contact_frames,
    distance_outside,
    hull_epsilon,
    is_convex,
    lp_equilibrium,
    lp_interior_margin,
    perimeter,
    primitive_wrenches,
    random_contacts,
    random_convex,
    random_similarity,
    random_star,
    relative_rank3_gap,
    rho,
    rotation,
    separation_margin,
    signed_area,
    two_finger_required_friction,
    unit_columns,
)

SEED = 0x5EED_F00D
MUS = (0.0, 0.1, 0.3, 1.0)
KS = (1, 2, 3, 4, 5, 6)
N_POLYGONS = 300
BATCH = 10  # grasps per (polygon, k, mu) batch -> 300 polygons * 4 mus * 10 = 12,000
MARGIN = 1e-7  # LP margin below which a grasp is ambiguous (not compared)
MAX_AMBIGUOUS_FRACTION = 0.01
RF_DELTA = 1e-6  # relative step around required_friction
RF_PER_BATCH = 2  # grasps per batch in the required-friction check
EQ_TOL = 1e-12  # fcgrasp's equilibrium tolerance: distance / largest wrench norm
MAX_REQUIRED_FRICTION = 1e6  # documented: required_friction is inf beyond this


# --------------------------------------------------------------------------------------
# The reference answer of one grasp
# --------------------------------------------------------------------------------------


@dataclass
class Ref:
    """Reference answer for one grasp; ``definite`` False means ambiguous."""

    definite: bool
    equilibrium: bool | None = None
    force_closure: bool | None = None
    epsilon: float | None = None  # hull epsilon when force closure
    distance: float | None = None  # distance to conv(W) when no equilibrium
    note: str = ""


def lp_equilibrium_unit(w, tight=False):
    """lp_equilibrium on the unit-column W (the same answer, comparable margins)."""
    return lp_equilibrium(unit_columns(w), tight=tight)


def lp_fc_margin_unit(w, tight=False):
    """lp_interior_margin on the unit-column W."""
    return lp_interior_margin(unit_columns(w), tight=tight)


def classify(w):
    """Reference equilibrium / force closure / epsilon of a wrench matrix."""
    eq = lp_equilibrium_unit(w)
    if eq:
        t = lp_fc_margin_unit(w)
        if t is not None and t > MARGIN:
            gap = relative_rank3_gap(w)
            if gap > MARGIN:
                eps = hull_epsilon(w)
                if eps > 0:
                    return Ref(True, True, True, epsilon=eps, note=f"t*={t:.3g}")
                return Ref(False, note=f"t*={t:.3g} but hull epsilon {eps:.3g}")
            if gap < 1e-12:
                return Ref(True, True, False, note=f"rank<3, t*={t:.3g}")
            return Ref(False, note=f"rank gap {gap:.3g}")
    sep = separation_margin(w)
    if sep > MARGIN:
        dist = distance_outside(w)
        return Ref(True, False, False, distance=dist, note=f"sep={sep:.3g}")
    return Ref(False, note=f"eq_lp={eq}, sep={sep:.3g}")


# --------------------------------------------------------------------------------------
# Random grasps
# --------------------------------------------------------------------------------------


@dataclass
class Batch:
    vertices: np.ndarray
    star: bool
    mu: float
    edges: np.ndarray  # (B, k)
    t: np.ndarray  # (B, k)
    points: np.ndarray  # (B, k, 2)
    w: list = field(default_factory=list)
    ref: list = field(default_factory=list)

    @property
    def k(self):
        return self.edges.shape[1]

    def reproducer(self, b, extra=""):
        return (
            f"vertices={self.vertices.tolist()!r}, "
            f"contacts={self.points[b].tolist()!r}, mu={self.mu!r}{extra}"
        )


def make_batches():
    """The random grasps with their reference answers (deterministic)."""
    rng = np.random.default_rng(SEED)
    out = []
    for ip in range(N_POLYGONS):
        star = ip % 2 == 1
        v = random_star(rng) if star else random_convex(rng)
        v = random_similarity(rng, v)
        if rng.random() < 0.5:
            v = v[::-1].copy()
        for mu in MUS:  # every polygon with every mu, each with its own k
            k = int(rng.choice(KS))
            e_t = [random_contacts(rng, v, k) for _ in range(BATCH)]
            edges = np.array([e for e, _ in e_t])
            ts = np.array([t for _, t in e_t])
            points = contact_frames(v, edges, ts)[0]
            batch = Batch(v, star, mu, edges, ts, points)
            for b in range(BATCH):
                w = primitive_wrenches(v, edges[b], ts[b], mu)
                batch.w.append(w)
                batch.ref.append(classify(w))
            out.append(batch)
    return out


@pytest.fixture(scope="module")
def batches():
    return make_batches()


def _fail(problems, what):
    if problems:
        shown = "\n".join(problems[:10])
        pytest.fail(f"{len(problems)} {what}; first ones:\n{shown}")


# --------------------------------------------------------------------------------------
# The reference itself
# --------------------------------------------------------------------------------------


def test_random_grasps_cover_the_intended_cases(batches):
    refs = [r for bt in batches for r in bt.ref]
    assert len(refs) >= 10_000
    ambiguous = sum(not r.definite for r in refs)
    assert ambiguous <= MAX_AMBIGUOUS_FRACTION * len(refs), f"{ambiguous} ambiguous"
    fc = sum(bool(r.definite and r.force_closure) for r in refs)
    eq_only = sum(
        bool(r.definite and r.equilibrium and not r.force_closure) for r in refs
    )
    neq = sum(bool(r.definite and not r.equilibrium) for r in refs)
    assert fc > 1000 and neq > 1000, (fc, eq_only, neq)
    polygons = [bt.vertices for bt in batches[:: len(MUS)]]
    assert sum(is_convex(v) is False for v in polygons) > N_POLYGONS // 4
    cw = sum(signed_area(v) < 0 for v in polygons)
    assert N_POLYGONS // 4 < cw < 3 * N_POLYGONS // 4
    per_case = {}
    for bt in batches:
        key = (bt.star, bt.k, bt.mu)
        per_case[key] = per_case.get(key, 0) + 1
    for key in itertools.product((False, True), KS, MUS):
        assert per_case.get(key, 0) >= 5, (key, per_case.get(key, 0))


def test_reference_matches_planar_facts(batches):
    """Frictionless grasps with < 4 fingers are never force closure; two frictional
    fingers are force closure iff mu exceeds the closed-form required friction."""
    problems = []
    for bt in batches:
        for b, r in enumerate(bt.ref):
            if not r.definite:
                continue
            if bt.mu == 0 and bt.k < 4 and r.force_closure:
                problems.append(bt.reproducer(b, " (mu = 0, < 4 fingers, ref FC)"))
            if bt.k == 2 and bt.mu > 0:
                p, tau, n = contact_frames(bt.vertices, bt.edges[b], bt.t[b])
                mu_star = two_finger_required_friction(p, tau, n)
                if abs(bt.mu - mu_star) < 1e-6:
                    continue
                if r.force_closure != (bt.mu > mu_star) or r.equilibrium != (
                    bt.mu > mu_star
                ):
                    problems.append(bt.reproducer(b, f" mu*={mu_star} ref={r}"))
    _fail(problems, "reference disagreements with planar facts")


# --------------------------------------------------------------------------------------
# fcgrasp against the reference
# --------------------------------------------------------------------------------------


def test_polygon_attributes_match_reference(batches):
    for bt in batches[:: len(MUS)]:
        v = bt.vertices
        area, length = signed_area(v), perimeter(v)
        c, r_max = centroid(v), rho(v)
        for given in (v, v.tolist(), tuple(map(tuple, v)), np.vstack([v, v[:1]])):
            poly = fcgrasp.Polygon(given)
            np.testing.assert_array_equal(poly.vertices, v)
            assert poly.n_edges == len(v)
            np.testing.assert_allclose(poly.area, abs(area), rtol=1e-12)
            np.testing.assert_allclose(poly.perimeter, length, rtol=1e-12)
            np.testing.assert_allclose(poly.rho, r_max, rtol=1e-12)
            np.testing.assert_allclose(poly.centroid, c, rtol=0, atol=1e-12 * r_max)
            assert poly.is_ccw == (area > 0)
            convex = is_convex(v)
            if convex is not None:
                assert poly.is_convex == convex


def test_force_closure_and_equilibrium_match_linprog(batches):
    problems = []
    compared = 0
    for bt in batches:
        fc = fcgrasp.is_force_closure(bt.vertices, bt.points, mu=bt.mu)
        eq = fcgrasp.is_equilibrium(bt.vertices, bt.points, mu=bt.mu)
        assert fc.shape == eq.shape == (BATCH,)
        assert fc.dtype == eq.dtype == np.bool_
        for b, r in enumerate(bt.ref):
            if not r.definite:
                continue
            compared += 1
            if bool(fc[b]) != r.force_closure or bool(eq[b]) != r.equilibrium:
                problems.append(
                    bt.reproducer(
                        b,
                        f"\n  fcgrasp fc={bool(fc[b])} eq={bool(eq[b])}; "
                        f"reference fc={r.force_closure} eq={r.equilibrium} ({r.note})",
                    )
                )
    assert compared >= 10_000
    _fail(problems, f"of {compared} grasps disagree with linprog")


def test_epsilon_matches_convex_hull(batches):
    problems = []
    n_fc = 0
    for bt in batches:
        eps = fcgrasp.epsilon(bt.vertices, bt.points, mu=bt.mu)
        seps = fcgrasp.epsilon(bt.vertices, bt.points, mu=bt.mu, signed=True)
        assert eps.shape == seps.shape == (BATCH,)
        assert eps.dtype == seps.dtype == np.float64
        for b, r in enumerate(bt.ref):
            if not r.definite:
                continue
            if r.force_closure:
                n_fc += 1
                ok = math.isclose(eps[b], r.epsilon, rel_tol=1e-9) and math.isclose(
                    seps[b], r.epsilon, rel_tol=1e-9
                )
                want = r.epsilon
            else:
                ok = eps[b] == 0.0
                want = 0.0
            if not ok:
                extra = f"\n  epsilon={eps[b]!r} signed={seps[b]!r}, expected {want!r}"
                problems.append(bt.reproducer(b, extra))
    assert n_fc > 1000
    _fail(problems, "epsilon mismatches")


def test_signed_epsilon_is_minus_the_distance_to_the_hull(batches):
    problems = []
    for bt in batches:
        seps = fcgrasp.epsilon(bt.vertices, bt.points, mu=bt.mu, signed=True)
        for b, r in enumerate(bt.ref):
            if not r.definite:
                continue
            if r.equilibrium and not r.force_closure:
                ok, want = seps[b] == 0.0, 0.0
            elif not r.equilibrium:
                want = -r.distance
                ok = math.isclose(seps[b], want, rel_tol=1e-9)
            else:
                continue
            if not ok:
                extra = f"\n  signed={seps[b]!r}, expected {want!r}"
                problems.append(bt.reproducer(b, extra))
    _fail(problems, "signed epsilon mismatches")


def _outside_beyond_tolerance(w, distance):
    """Whether a distance from the origin to conv(W) exceeds fcgrasp's equilibrium
    tolerance (EQ_TOL relative to the largest wrench norm), with a factor 2 for the
    rounding in our own distance."""
    return distance > 2 * EQ_TOL * np.max(np.linalg.norm(w, axis=0))


def test_two_finger_required_friction_closed_form(batches):
    """fcgrasp's mu* against the closed form, to fcgrasp's own resolution: a value
    below the exact mu* is right when the origin is within the equilibrium tolerance
    of conv(W) there; a value above it only by the bisection's precision. Beyond
    MAX_REQUIRED_FRICTION it is documented to be inf."""
    problems = []
    n = 0
    for bt in batches:
        if bt.k != 2:
            continue
        got = fcgrasp.required_friction(bt.vertices, bt.points)
        assert got.shape == (BATCH,)
        for b, mu_star in enumerate(got):
            p, tau, nrm = contact_frames(bt.vertices, bt.edges[b], bt.t[b])
            want = two_finger_required_friction(p, tau, nrm)
            n += 1
            if want > MAX_REQUIRED_FRICTION:
                ok = mu_star == math.inf
            elif mu_star >= want:
                ok = mu_star <= want * (1 + 1e-10)
            else:
                w = primitive_wrenches(bt.vertices, bt.edges[b], bt.t[b], mu_star)
                ok = not _outside_beyond_tolerance(w, distance_outside(w))
            if not ok:
                problems.append(
                    bt.reproducer(
                        b,
                        f"\n  required_friction={mu_star!r}, closed form {want!r} "
                        f"(same edge: {bt.edges[b][0] == bt.edges[b][1]})",
                    )
                )
    assert n >= 1000
    _fail(problems, f"of {n} two-finger required frictions are wrong")


def test_required_friction_is_the_equilibrium_threshold(batches):
    """Equilibrium by LP at mu*(1 + 1e-6), none at mu*(1 - 1e-6); none at mu = 1e3
    when mu* is inf. A disagreement with the LP is a failure only when our verified
    margins show it is beyond fcgrasp's tolerance, else it is counted as ambiguous."""
    problems = []
    ambiguous = []
    checked = 0

    def no_equilibrium_expected(w, b, bt, what):
        if lp_equilibrium_unit(w, tight=True) is False:
            return
        if separation_margin(w, tight=True) > 0:
            return  # proven outside: HiGHS' tolerance accepted a near miss
        t = lp_fc_margin_unit(w, tight=True)
        if t is not None and t > MARGIN:
            extra = f"\n  {what}: equilibrium (interior margin {t:.3g})"
            problems.append(bt.reproducer(b, extra))
        else:
            ambiguous.append(bt.reproducer(b, f" ({what}, t*={t})"))

    def equilibrium_expected(w, b, bt, what):
        if lp_equilibrium_unit(w, tight=True):
            return
        sep = separation_margin(w, tight=True)
        # sep * min |w_j| is a lower bound on the distance, min |w_j| >= 1.
        if _outside_beyond_tolerance(w, sep):
            extra = f"\n  {what}: no equilibrium (separated by {sep:.3g})"
            problems.append(bt.reproducer(b, extra))
        else:
            ambiguous.append(bt.reproducer(b, f" ({what}, sep={sep:.3g})"))

    for bt in batches:
        sub = bt.points[:RF_PER_BATCH]
        got = fcgrasp.required_friction(bt.vertices, sub)
        for b, mu_star in enumerate(got):
            e, t = bt.edges[b], bt.t[b]
            if not mu_star >= 0:
                problems.append(bt.reproducer(b, f"\n  required_friction={mu_star!r}"))
                continue
            if mu_star == 0.0:
                continue
            checked += 1
            if math.isinf(mu_star):
                w = primitive_wrenches(bt.vertices, e, t, 1e3)
                no_equilibrium_expected(w, b, bt, "mu*=inf, mu=1e3")
                continue
            w_hi = primitive_wrenches(bt.vertices, e, t, mu_star * (1 + RF_DELTA))
            equilibrium_expected(w_hi, b, bt, f"mu*={mu_star!r}, at mu*(1+delta)")
            w_lo = primitive_wrenches(bt.vertices, e, t, mu_star * (1 - RF_DELTA))
            no_equilibrium_expected(w_lo, b, bt, f"mu*={mu_star!r}, at mu*(1-delta)")
    assert checked >= 1000
    shown = "\n".join(ambiguous[:10])
    assert len(ambiguous) <= MAX_AMBIGUOUS_FRACTION * checked, shown
    _fail(problems, f"of {checked} required-friction checks failed")


def test_wrenches_match_reference(batches):
    problems = []
    for bt in batches[::7]:
        for b in range(0, BATCH, 3):
            got = fcgrasp.wrenches(bt.vertices, bt.points[b], mu=bt.mu)
            want = bt.w[b]
            assert got.shape == want.shape == (3, bt.k * (2 if bt.mu > 0 else 1))
            assert got.dtype == np.float64
            if not np.allclose(got, want, rtol=0, atol=1e-12):
                err = np.max(np.abs(got - want))
                problems.append(bt.reproducer(b, f"\n  max |diff| = {err:.3g}"))
    _fail(problems, "wrench matrices differ from the reference")


def test_analyze_resolves_contacts_like_the_reference(batches):
    problems = []
    for bt in batches[::11]:
        total = perimeter(bt.vertices)
        lengths = np.hypot(*(np.roll(bt.vertices, -1, axis=0) - bt.vertices).T)
        cum = np.r_[0.0, np.cumsum(lengths)]
        for b in range(0, BATCH, 4):
            a = fcgrasp.analyze(bt.vertices, bt.points[b], mu=bt.mu)
            p, _, n = contact_frames(bt.vertices, bt.edges[b], bt.t[b])
            s = (cum[bt.edges[b]] + bt.t[b] * lengths[bt.edges[b]]) / total
            checks = {
                "edges": np.array_equal(np.asarray(a.edges), bt.edges[b]),
                "t": np.allclose(a.t, bt.t[b], rtol=0, atol=1e-12),
                "s": np.allclose(a.s, s, rtol=0, atol=1e-12),
                "contacts": np.allclose(a.contacts, p, rtol=0, atol=1e-12 * total),
                "normals": np.allclose(a.normals, n, rtol=0, atol=1e-12),
            }
            r = bt.ref[b]
            if r.definite:
                checks["force_closure"] = bool(a.force_closure) == r.force_closure
                checks["equilibrium"] = bool(a.equilibrium) == r.equilibrium
            v, one, mu = bt.vertices, bt.points[b], bt.mu
            single = {
                "epsilon": fcgrasp.epsilon(v, one, mu=mu),
                "signed_epsilon": fcgrasp.epsilon(v, one, mu=mu, signed=True),
                "required_friction": fcgrasp.required_friction(v, one),
            }
            for name, value in single.items():
                checks[name] = getattr(a, name) == value
            bad = [name for name, ok in checks.items() if not ok]
            if bad:
                problems.append(bt.reproducer(b, f"\n  analyze differs in {bad}"))
    _fail(problems, "analyze results differ")


def test_batch_form_equals_single_form(batches):
    for bt in batches[::50]:
        fc = fcgrasp.is_force_closure(bt.vertices, bt.points, mu=bt.mu)
        eq = fcgrasp.is_equilibrium(bt.vertices, bt.points, mu=bt.mu)
        eps = fcgrasp.epsilon(bt.vertices, bt.points, mu=bt.mu)
        seps = fcgrasp.epsilon(bt.vertices, bt.points, mu=bt.mu, signed=True)
        rf = fcgrasp.required_friction(bt.vertices, bt.points)
        for b in range(BATCH):
            one = bt.points[b]
            single_fc = fcgrasp.is_force_closure(bt.vertices, one, mu=bt.mu)
            single_eq = fcgrasp.is_equilibrium(bt.vertices, one, mu=bt.mu)
            assert isinstance(single_fc, bool) and isinstance(single_eq, bool)
            assert single_fc == fc[b]
            assert single_eq == eq[b]
            single_eps = fcgrasp.epsilon(bt.vertices, one, mu=bt.mu)
            assert isinstance(single_eps, float)
            assert single_eps == eps[b]
            assert fcgrasp.epsilon(bt.vertices, one, mu=bt.mu, signed=True) == seps[b]
            assert fcgrasp.required_friction(bt.vertices, one) == rf[b]


@pytest.mark.parametrize("theta", [0.0, 0.5, 1.0, 2.0, 3.0])
@pytest.mark.parametrize("along", [(0.3, 0.6), (0.1, 0.9), (0.45, 0.55)])
def test_two_fingers_on_one_edge_never_balance(theta, along):
    """Two fingers on one edge share the normal n, so their normal components cannot
    cancel: no equilibrium for any mu, mu* = inf (the closed form gives inf too)."""
    rot = rotation(theta)
    square = np.array(SQUARE) @ rot.T
    points = np.array([[along[0], 0.0], [along[1], 0.0]]) @ rot.T
    p, tau, n = contact_frames(square, np.array([0, 0]), np.array(along))
    assert two_finger_required_friction(p, tau, n) == math.inf
    assert fcgrasp.required_friction(square, points) == math.inf
    for mu in [1.0, 1e3, 2.0**17, 2.0**18, 524288.0, 1e6]:
        assert not lp_equilibrium_unit(primitive_wrenches(square, [0, 0], along, mu))
        assert not fcgrasp.is_force_closure(square, points, mu=mu), mu
        assert not fcgrasp.is_equilibrium(square, points, mu=mu), mu
        assert fcgrasp.epsilon(square, points, mu=mu) == 0.0, mu
