"""robust_quality against a NumPy Monte Carlo of the same model (SciPy LP and ConvexHull per sample) and closed forms."""

from __future__ import annotations

import json
import math
import pickle

import numpy as np
import pytest

import fcgrasp
from fcgrasp.errors import InvalidArgumentError
from fcgrasp.record import fields_of

from reference import (
    SQUARE,
    TRIANGLE,
    TRIANGLE_MIDS,
    lp_epsilon,
    nearest_edges,
    primitive_wrenches,
    slide_along_boundary,
    stub_properties,
)


def _numpy_monte_carlo(v, points, mu, position_sigma, mu_sigma, samples, seed):
    """The model by hand: Gaussian slides along the boundary, one truncated Gaussian mu."""
    rng = np.random.default_rng(seed)
    v = np.asarray(v, float)
    points = np.asarray(points, float)
    edges = nearest_edges(v, points)
    a = v[edges]
    d = np.roll(v, -1, axis=0)[edges] - a
    t = ((points - a) * d).sum(1) / (d * d).sum(1)
    eps = np.empty(samples)
    for j in range(samples):
        friction = mu
        if mu_sigma > 0:
            friction = -1.0
            while friction < 0:
                friction = mu + mu_sigma * rng.standard_normal()
        e, tt = slide_along_boundary(v, edges, t, position_sigma * rng.standard_normal(len(points)))
        eps[j] = lp_epsilon(primitive_wrenches(v, e, tt, friction))
    return eps


@pytest.mark.parametrize(
    "v, points, mu, sigma, mu_sigma",
    [
        (TRIANGLE, TRIANGLE_MIDS, 0.3, 0.08, 0.1),
        (SQUARE, [[0.4, 0], [0.55, 1], [1, 0.3]], 0.4, 0.1, 0.0),
    ],
)
def test_agrees_with_a_numpy_monte_carlo_within_four_standard_errors(v, points, mu, sigma, mu_sigma):
    q = fcgrasp.robust_quality(v, points, mu, position_sigma=sigma, mu_sigma=mu_sigma, samples=20000, seed=3)
    ref = _numpy_monte_carlo(v, points, mu, sigma, mu_sigma, 400, seed=4)
    p_ref = float(np.mean(ref > 0))
    se = math.sqrt(q.standard_error**2 + p_ref * (1 - p_ref) / len(ref))
    assert 0.05 < q.p_force_closure < 0.999
    assert abs(q.p_force_closure - p_ref) < 4 * se, (q.p_force_closure, p_ref)
    se_eps = math.sqrt(np.var(ref) / len(ref))
    assert abs(q.epsilon_mean - ref.mean()) < 4 * se_eps + 1e-3, (q.epsilon_mean, ref.mean())
    assert q.epsilon_quantiles[0] <= q.epsilon_quantiles[1] <= q.epsilon_quantiles[2]


def test_two_fingers_on_a_square_follow_the_normal_law():
    # Bottom at 0.5 + d_a, top at 0.5 - d_b: force closure iff |d_a + d_b| < mu, and
    # d_a + d_b ~ N(0, 2 sigma^2): p = erf(mu / (2 sigma)).
    mu, sigma = 0.3, 0.1
    q = fcgrasp.robust_quality(SQUARE, [[0.5, 0], [0.5, 1]], mu, position_sigma=sigma, samples=40000, seed=9)
    expected = math.erf(mu / (2 * sigma))
    assert abs(q.p_force_closure - expected) < 4 * q.standard_error
    assert abs(q.standard_error - math.sqrt(expected * (1 - expected) / 40000)) < 1e-4


def test_p_is_one_far_inside_the_regions_and_small_on_the_boundary_of_closure():
    r = fcgrasp.contact_regions(TRIANGLE, TRIANGLE_MIDS, mu=0.3)
    inside = fcgrasp.robust_quality(TRIANGLE, TRIANGLE_MIDS, 0.3, position_sigma=r.radius / 10, seed=1)
    assert inside.p_force_closure == 1.0 and inside.standard_error == 0.0
    # Frictionless midpoints of the triangle are on the boundary of closure; with
    # friction 1e-3 the regions are tiny and a finger's slide of 1% of an edge breaks it.
    tiny = fcgrasp.robust_quality(TRIANGLE, TRIANGLE_MIDS, 1e-3, position_sigma=0.01, seed=1)
    assert tiny.p_force_closure < 0.1
    # A frictionless 3-finger grasp is never force closure.
    none = fcgrasp.robust_quality(TRIANGLE, TRIANGLE_MIDS, 0.0, position_sigma=0.01, seed=1)
    assert none.p_force_closure == 0.0 and none.epsilon_mean == 0.0


def test_the_same_seed_repeats_and_the_record_round_trips():
    kw = dict(position_sigma=0.05, mu_sigma=0.1, samples=3000)
    a = fcgrasp.robust_quality(TRIANGLE, TRIANGLE_MIDS, seed=5, **kw)
    b = fcgrasp.robust_quality(TRIANGLE, TRIANGLE_MIDS, seed=5, **kw)
    assert a.to_dict() == b.to_dict() and a.seed == 5
    c = fcgrasp.robust_quality(TRIANGLE, TRIANGLE_MIDS, **kw)
    assert 0 <= c.seed < 2**64
    assert list(a.to_dict()) == [f.name for f in fields_of("RobustQuality")]
    json.dumps(a.to_dict(), allow_nan=False)
    assert pickle.loads(pickle.dumps(a)).to_dict() == a.to_dict()
    assert "RobustQuality(n_fingers=3" in repr(a)


@pytest.mark.parametrize(
    "kwargs, name",
    [
        (dict(position_sigma=-0.1), "position_sigma"),
        (dict(position_sigma=float("nan")), "position_sigma"),
        (dict(position_sigma=float("inf")), "position_sigma"),
        (dict(position_sigma=0.1, mu_sigma=-1), "mu_sigma"),
        (dict(position_sigma=0.1, samples=0), "samples"),
        (dict(position_sigma=0.1, samples=10**12), "samples"),
        (dict(position_sigma=0.1, samples=10**30), "samples"),
    ],
)
def test_bad_arguments_are_named(kwargs, name):
    with pytest.raises(InvalidArgumentError, match=name):
        fcgrasp.robust_quality(SQUARE, [[0.5, 0], [0.5, 1]], **kwargs)


def test_the_stubs_list_the_cores_columns_in_order():
    assert stub_properties("RobustQuality") == [f.name for f in fields_of("RobustQuality")]
    assert [p for p in stub_properties("ContactRegions") if p != "ends"] == [f.name for f in fields_of("ContactRegions")]
