"""Hypothesis property tests of fcgrasp.

* Every grasp result (is_force_closure, is_equilibrium, epsilon, signed epsilon,
  required_friction) is invariant under translation, rotation, uniform scaling
  (factors 1e-3..1e3) and reversal of the vertex order, the contacts being the same
  points. The wrench frame (centroid, rho) removes these transformations exactly,
  so only rounding can differ: booleans must agree exactly unless the grasp is
  marginal (|signed epsilon| < 1e-9, rejected with ``assume``), floats to relative
  1e-7 (with an absolute floor of 1e-10, the rounding level of near-zero values).
* contacts_at returns points on the boundary (distance to the nearest edge
  < 1e-9 rho, computed in numpy by tests/reference.py), at the arc length that s
  asks for, and s and s + 1 give the same points.

Polygons are convex (hull of random points) or star-shaped, generally non-convex
(sorted random angles with random radii), 3-12 vertices, either orientation.
"""

from __future__ import annotations

import math
import warnings

import numpy as np
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from scipy.spatial import ConvexHull

import fcgrasp
from reference import edge_distances, perimeter, point_at_arc_length, rho, rotation

# Hypothesis turns failing examples into patches with libcst, imported lazily inside
# pytest's report hook; there, `filterwarnings = error` makes libcst's import-time
# DeprecationWarning (mypy_extensions.TypedDict) an INTERNALERROR that hides the
# actual failure. Importing it here, once, with that warning ignored avoids this.
with warnings.catch_warnings():
    warnings.simplefilter("ignore", DeprecationWarning)
    try:
        import libcst  # noqa: F401
    except ImportError:
        pass

SETTINGS = settings(max_examples=200, deadline=None)
MARGINAL = 1e-9
RTOL = 1e-7
ATOL = 1e-10
NEAR_FRICTION_LIMIT = 5e5  # a factor 2 below required_friction's limit of 1e6


# --------------------------------------------------------------------------------------
# Strategies
# --------------------------------------------------------------------------------------


@st.composite
def polygons(draw):
    n = draw(st.integers(3, 12))
    gaps = np.array(draw(st.lists(st.floats(0.4, 1.0), min_size=n, max_size=n)))
    gaps = gaps / gaps.sum() * 2 * np.pi
    assume(gaps.max() < 0.9 * np.pi)
    ang = draw(st.floats(0.0, 2 * np.pi)) + np.cumsum(gaps)
    r = np.array(draw(st.lists(st.floats(0.25, 1.0), min_size=n, max_size=n)))
    v = np.c_[r * np.cos(ang), r * np.sin(ang)]  # star-shaped about 0, CCW
    if draw(st.booleans()):
        v = v[ConvexHull(v).vertices]  # convex, CCW
    if draw(st.booleans()):
        v = v[::-1].copy()  # CW
    return v


@st.composite
def grasps(draw):
    """(vertices, contact points (k, 2), mu); every contact at least 1e-5 rho away
    from the other edges, so that it names one edge unambiguously."""
    v = draw(polygons())
    n = len(v)
    k = draw(st.integers(1, 6))
    edges = np.array(draw(st.lists(st.integers(0, n - 1), min_size=k, max_size=k)))
    t = np.array(draw(st.lists(st.floats(0.02, 0.98), min_size=k, max_size=k)))
    p = v[edges] + t[:, None] * (v[(edges + 1) % n] - v[edges])
    dist = edge_distances(v, p)
    dist[np.arange(k), edges] = np.inf
    assume(dist.min() > 1e-5 * rho(v))
    mu = draw(st.one_of(st.sampled_from([0.0, 0.1, 0.3, 1.0]), st.floats(0.01, 2.0)))
    return v, p, mu


@st.composite
def similarities(draw):
    """(theta, scale, shift in units of the scale, reverse), each possibly trivial."""
    theta = draw(st.one_of(st.just(0.0), st.floats(0.0, 2 * np.pi)))
    scale = 10.0 ** draw(st.one_of(st.just(0.0), st.floats(-3.0, 3.0)))
    shift = np.array(
        draw(
            st.one_of(
                st.just([0.0, 0.0]),
                st.lists(st.floats(-100.0, 100.0), min_size=2, max_size=2),
            )
        )
    )
    reverse = draw(st.booleans())
    return theta, scale, shift, reverse


def transform(points, theta, scale, shift):
    return scale * (points @ rotation(theta).T + shift)


def results(v, p, mu):
    return {
        "force_closure": fcgrasp.is_force_closure(v, p, mu=mu),
        "equilibrium": fcgrasp.is_equilibrium(v, p, mu=mu),
        "epsilon": fcgrasp.epsilon(v, p, mu=mu),
        "signed_epsilon": fcgrasp.epsilon(v, p, mu=mu, signed=True),
        "required_friction": fcgrasp.required_friction(v, p),
    }


# --------------------------------------------------------------------------------------
# Properties
# --------------------------------------------------------------------------------------


@SETTINGS
@given(grasps(), similarities())
def test_grasp_results_are_invariant_under_similarity_and_reversal(grasp, sim):
    v, p, mu = grasp
    theta, scale, shift, reverse = sim
    before = results(v, p, mu)
    assume(abs(before["signed_epsilon"]) >= MARGINAL)
    v2 = transform(v, theta, scale, shift)
    p2 = transform(p, theta, scale, shift)
    if reverse:
        v2 = v2[::-1].copy()
    after = results(v2, p2, mu)

    assert after["force_closure"] == before["force_closure"]
    assert after["equilibrium"] == before["equilibrium"]
    for name in ("epsilon", "signed_epsilon"):
        assert math.isclose(after[name], before[name], rel_tol=RTOL, abs_tol=ATOL), name

    mu0, mu1 = before["required_friction"], after["required_friction"]
    if not (math.isinf(mu0) and math.isinf(mu1)):
        # required_friction reports inf beyond 1e6 (documented); only a grasp needing
        # friction near that limit may flip between finite and inf by rounding.
        assume(math.isfinite(mu0 + mu1) or min(mu0, mu1) < NEAR_FRICTION_LIMIT)
        assert math.isclose(mu1, mu0, rel_tol=RTOL, abs_tol=ATOL)


@SETTINGS
@given(
    polygons(),
    st.lists(st.floats(-3.0, 3.0), min_size=1, max_size=20),
    st.booleans(),
)
def test_contacts_at_lies_on_the_boundary(v, s, closed):
    s = np.array(s)
    given_vertices = np.vstack([v, v[:1]]) if closed else v
    pts = fcgrasp.contacts_at(given_vertices, s)
    assert isinstance(pts, np.ndarray)
    assert pts.shape == (len(s), 2)
    assert pts.dtype == np.float64
    assert np.all(edge_distances(v, pts).min(axis=1) < 1e-9 * rho(v))
    ref = point_at_arc_length(v, s)
    # s within rounding of an integer may give either end of the last edge (both v[0]).
    assert np.all(np.hypot(*(pts - ref).T) < 1e-9 * perimeter(v))


@SETTINGS
@given(polygons(), st.lists(st.floats(-3.0, 3.0), min_size=1, max_size=20))
def test_contacts_at_wraps_with_period_one(v, s):
    s = np.array(s)
    a = fcgrasp.contacts_at(v, s)
    b = fcgrasp.contacts_at(v, s + 1.0)
    assert np.all(np.hypot(*(a - b).T) < 1e-9 * rho(v))
