"""Independent contact regions against an independent SciPy LP: every corner and random points of the box are force closure, 1% more is not."""

from __future__ import annotations

import itertools
import json
import pickle

import numpy as np
import pytest

import fcgrasp
from fcgrasp.errors import InvalidArgumentError, InvalidContactError
from fcgrasp.record import fields_of

from reference import (
    SQUARE,
    TRIANGLE,
    TRIANGLE_MIDS,
    contact_frames,
    edge_frames,
    lp_force_closure,
    primitive_wrenches,
    random_contacts,
    random_convex,
    random_similarity,
    random_star,
)


def _fc(v, edges, t, mu):
    return lp_force_closure(primitive_wrenches(v, np.asarray(edges), np.asarray(t), mu))


def _random_fc_grasp(rng, v, k, mu, tries=400):
    """A force-closure grasp (edges, t, points) by the LP, or None."""
    for _ in range(tries):
        edges, t = random_contacts(rng, v, k)
        if _fc(v, edges, t, mu):
            p, _, _ = contact_frames(v, edges, t)
            return edges, t, p
    return None


def _corners(low, high):
    for pick in itertools.product((0, 1), repeat=len(low)):
        yield np.where(np.array(pick) == 1, high, low)


def test_two_opposite_fingers_on_a_square_by_hand():
    # Bottom finger at x = a, top at x = b: force closure iff |b - a| < mu (the segment
    # inside both cones). Arc length runs +x on the bottom edge and -x on the top one
    # (CCW), so sliding both by r "the same way round" moves them to a - r and b + r:
    # the worst choice, and the radius is (mu - |b - a|) / 2.
    for a, b, mu in [(0.5, 0.5, 0.3), (0.4, 0.5, 0.3), (0.55, 0.5, 0.8)]:
        r = fcgrasp.contact_regions(SQUARE, [[a, 0], [b, 1]], mu=mu)
        expected = (mu - abs(b - a)) / 2
        assert r.force_closure and not r.saturated
        assert abs(r.radius - expected) < 1e-5 * expected
        np.testing.assert_allclose(r.lengths, 2 * expected, rtol=1e-5)
        np.testing.assert_allclose(r.low_points[0], [a - r.radius, 0], atol=1e-12)
        np.testing.assert_allclose(r.ends[1], [[b + r.radius, 1], [b - r.radius, 1]], atol=1e-12)


def test_whole_edges_saturate_with_the_least_filling_radius():
    r = fcgrasp.contact_regions(TRIANGLE, TRIANGLE_MIDS, mu=5.0)
    assert r.force_closure and r.saturated
    # Midpoints of unit edges: the least radius that fills every edge is half an edge.
    assert abs(r.radius - 0.5) < 1e-8
    np.testing.assert_allclose(r.t_low, 0.0, atol=1e-8)
    np.testing.assert_allclose(r.t_high, 1.0, atol=1e-8)
    assert np.all(r.t_low > 0) and np.all(r.t_high < 1)


def test_a_grasp_that_is_not_force_closure_has_empty_regions():
    r = fcgrasp.contact_regions(SQUARE, [[0.1, 0], [0.9, 1]], mu=0.3, mode="maximal")
    assert not r.force_closure and r.radius == 0 and not r.saturated
    assert np.all(np.isnan(r.t_low)) and np.all(r.lengths == 0)
    assert r.worst_epsilon == 0


def _check_box(v, edges, low_t, high_t, mu, rng, points):
    for t in _corners(low_t, high_t):
        assert _fc(v, edges, t, mu), f"corner {t} of {low_t}..{high_t}"
    for _ in range(points):
        t = low_t + (high_t - low_t) * rng.uniform(size=len(low_t))
        assert _fc(v, edges, t, mu), f"point {t}"


def _some_corner_fails(v, edges, low_t, high_t, mu):
    return any(not _fc(v, edges, t, mu) for t in _corners(low_t, high_t))


@pytest.mark.parametrize("seed", range(8))
def test_random_grasps_hold_over_the_box_and_fail_one_percent_beyond(seed):
    rng = np.random.default_rng(100 + seed)
    v = random_convex(rng) if seed % 2 == 0 else random_star(rng)
    k = 2 + seed % 5  # 2 to 6 fingers
    mu = float(rng.uniform(0.3, 1.0))
    found = _random_fc_grasp(rng, v, k, mu)
    if found is None:
        pytest.skip("no force-closure grasp drawn")
    edges, t, points = found
    _, _, length, _ = edge_frames(v)
    r = fcgrasp.contact_regions(v, points, mu=mu)
    assert r.force_closure and r.radius > 0
    np.testing.assert_array_equal(r.edges, edges)
    _check_box(v, edges, r.t_low, r.t_high, mu, rng, 1000 if seed == 0 else 60)
    # The radius is the largest: 1% more breaks some corner (when the edges allow it).
    if not r.saturated:
        grown = 1.01 * r.radius / length[edges]
        low = np.maximum(t - grown, 2e-9)
        high = np.minimum(t + grown, 1 - 2e-9)
        assert _some_corner_fails(v, edges, low, high, mu)
    # Maximal regions contain the uniform ones, hold, and no end can move out by 1%.
    m = fcgrasp.contact_regions(v, points, mu=mu, mode="maximal")
    assert np.all(m.t_low <= r.t_low + 1e-15) and np.all(m.t_high >= r.t_high - 1e-15)
    _check_box(v, edges, m.t_low, m.t_high, mu, rng, 20)
    for i in range(k):
        for upper in (False, True):
            low, high = m.t_low.copy(), m.t_high.copy()
            if upper:
                high[i] = t[i] + 1.01 * (high[i] - t[i])
                if high[i] >= 1 - 2e-9:
                    continue
            else:
                low[i] = t[i] - 1.01 * (t[i] - low[i])
                if low[i] <= 2e-9:
                    continue
            assert _some_corner_fails(v, edges, low, high, mu), (i, upper)


def test_regions_follow_the_polygon_under_similarity_and_reversal():
    rng = np.random.default_rng(7)
    v = random_convex(rng, 6)
    found = _random_fc_grasp(rng, v, 3, 0.5)
    assert found is not None
    _, _, points = found
    r = fcgrasp.contact_regions(v, points, mu=0.5)
    w = random_similarity(np.random.default_rng(8), v)
    # The same similarity applied to the contacts: fit it from v to w.
    a = np.c_[v, np.ones(len(v))]
    transform, *_ = np.linalg.lstsq(a, w, rcond=None)
    moved = np.c_[points, np.ones(len(points))] @ transform
    scale = np.sqrt(abs(np.linalg.det(transform[:2])))
    s = fcgrasp.contact_regions(w, moved, mu=0.5)
    assert abs(s.radius - scale * r.radius) < 1e-6 * scale * r.radius
    reversed_ = fcgrasp.contact_regions(v[::-1], points, mu=0.5)
    assert abs(reversed_.radius - r.radius) < 1e-6 * r.radius


def test_frictionless_four_fingers_have_regions():
    square = [[0, 0], [2, 0], [2, 2], [0, 2]]
    four = [[0.5, 0], [1.5, 2], [2, 1.5], [0, 0.5]]
    r = fcgrasp.contact_regions(square, four, mu=0.0)
    assert r.force_closure and 0 < r.radius < 0.5
    _check_box(np.array(square, float), r.edges, r.t_low, r.t_high, 0.0, np.random.default_rng(1), 100)


def test_a_batch_equals_one_grasp_at_a_time():
    grasps = np.array([[[0.5, 0], [0.5, 1]], [[0.4, 0], [0.5, 1]], [[0.1, 0], [0.9, 1]]])
    batch = fcgrasp.contact_regions(SQUARE, grasps, mu=0.3, mode="maximal")
    assert len(batch) == 3
    for one, grasp in zip(batch, grasps):
        alone = fcgrasp.contact_regions(SQUARE, grasp, mu=0.3, mode="maximal")
        assert json.dumps(one.to_dict()) == json.dumps(alone.to_dict())


def test_the_record_is_immutable_pickles_and_lists_the_cores_columns():
    r = fcgrasp.contact_regions(SQUARE, [[0.5, 0], [0.5, 1]], mu=0.3)
    names = [f.name for f in fields_of("ContactRegions")]
    assert list(r.to_dict()) == names
    assert {"radius", "saturated", "edges", "t_low", "t_high", "lengths", "force_closure"} <= set(names)
    json.dumps(r.to_dict(), allow_nan=False)
    copy = pickle.loads(pickle.dumps(r))
    assert copy.to_dict() == r.to_dict()
    assert r.ends.shape == (2, 2, 2)
    assert "ContactRegions(n_fingers=2" in repr(r)
    with pytest.raises(AttributeError):
        r.radius = 1.0  # type: ignore[misc]


def test_bad_input_names_the_argument():
    with pytest.raises(InvalidArgumentError, match="mode"):
        fcgrasp.contact_regions(SQUARE, [[0.5, 0], [0.5, 1]], mode="largest")
    with pytest.raises(InvalidArgumentError, match="mu"):
        fcgrasp.contact_regions(SQUARE, [[0.5, 0], [0.5, 1]], mu=-1)
    with pytest.raises(InvalidContactError, match="vertex"):
        fcgrasp.contact_regions(SQUARE, [[0, 0], [0.5, 1]])
    with pytest.raises(InvalidContactError, match="from the boundary"):
        fcgrasp.contact_regions(SQUARE, [[0.5, 0.5], [0.5, 1]])
    with pytest.raises(InvalidArgumentError, match="contacts"):
        fcgrasp.contact_regions(SQUARE, [[0.5, 0]] * 17)


def test_the_robust_objective_maximises_the_region_radius():
    v = fcgrasp.shapes.get("rectangle")
    perimeter = fcgrasp.Polygon(v).perimeter
    robust = fcgrasp.solve(v, objective="robust", seed=1, generations=40)
    assert robust.objective == "robust" and robust.force_closure
    regions = fcgrasp.contact_regions(v, robust.contacts, mu=robust.mu)
    # fitness = -(min(radius, room on the edges) / perimeter) - 1e-6 epsilon.
    lengths = np.hypot(*(np.roll(v, -1, axis=0) - v).T)[robust.edges]
    room = np.min(np.minimum(robust.t, 1 - robust.t) * lengths)
    tolerance = min(regions.radius, room)
    assert abs(robust.fitness + tolerance / perimeter + 1e-6 * robust.epsilon) < 1e-6 * tolerance
    by_epsilon = fcgrasp.solve(v, objective="epsilon", seed=1, generations=40)
    other = fcgrasp.contact_regions(v, by_epsilon.contacts, mu=by_epsilon.mu)
    other_room = np.min(np.minimum(by_epsilon.t, 1 - by_epsilon.t) * np.hypot(*(np.roll(v, -1, axis=0) - v).T)[by_epsilon.edges])
    assert tolerance >= min(other.radius, other_room)


def test_the_cli_prints_regions_and_p_force_closure():
    import subprocess
    import sys

    out = subprocess.run(
        [sys.executable, "-m", "fcgrasp", "solve", "square", "--seed", "1", "--generations", "10",
         "--regions", "--robust", "0.01"],
        capture_output=True, text=True, check=True,
    ).stdout
    assert "contact regions: radius = " in out and "finger 2: edge" in out
    assert "p_force_closure = " in out


def test_the_plot_draws_the_regions():
    import matplotlib

    matplotlib.use("Agg")
    import fcgrasp.plot

    r = fcgrasp.solve(fcgrasp.shapes.get("square"), seed=1, generations=10)
    ax = fcgrasp.plot.grasp(r, regions=True)
    assert "contact regions" in ax.get_legend_handles_labels()[1]
    regions = fcgrasp.contact_regions(r.vertices, r.contacts, mu=r.mu)
    lines = [line for line in ax.lines if line.get_label() == "contact regions"]
    np.testing.assert_allclose(np.c_[lines[0].get_xdata(), lines[0].get_ydata()], regions.ends[0])
