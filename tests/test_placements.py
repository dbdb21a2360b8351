"""Contacts given as perimeter coordinates ``s`` or as ``edges`` and ``t`` (no projection), and the direct path of one grasp, against SciPy and the point path."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial import QhullError
from reference import (
    FC_TOL,
    SQUARE,
    TRIANGLE,
    hull_epsilon,
    lp_force_closure,
    point_at_arc_length,
    primitive_wrenches,
)

import fcgrasp
from fcgrasp.errors import InvalidArgumentError, InvalidContactError

MU = 0.3
#: A convex and a non-convex polygon, one clockwise.
HEPTAGON = [[np.cos(a) * 1.5, np.sin(a)] for a in np.linspace(0, 2 * np.pi, 7, endpoint=False)]
L_SHAPE_CW = [[0, 0], [0, 2], [1, 2], [1, 1], [3, 1], [3, 0]]


def _random_places(v, rng, grasps, fingers):
    """Random (edges, t) away from the vertices, and the same contacts as s."""
    v = np.asarray(v, dtype=float)
    n = len(v)
    edges = rng.integers(0, n, size=(grasps, fingers))
    t = rng.uniform(0.01, 0.99, size=(grasps, fingers))
    lengths = np.hypot(*(np.roll(v, -1, axis=0) - v).T)
    cum = np.r_[0.0, np.cumsum(lengths)]
    s = (cum[edges] + t * lengths[edges]) / cum[-1]
    return edges, t, s


@pytest.mark.parametrize("vertices", [HEPTAGON, L_SHAPE_CW])
def test_edges_and_t_agree_with_scipy(vertices):
    rng = np.random.default_rng(5)
    edges, t, _ = _random_places(vertices, rng, 60, 3)
    fc = fcgrasp.is_force_closure(vertices, edges=edges, t=t, mu=MU)
    eps = fcgrasp.epsilon(vertices, edges=edges, t=t, mu=MU)
    assert fc.shape == (60,) and eps.shape == (60,)
    for i in range(60):
        w = primitive_wrenches(vertices, edges[i], t[i], MU)
        assert fc[i] == lp_force_closure(w), i
        try:
            expected = max(hull_epsilon(w), 0.0)
        except QhullError:  # a flat hull (every contact on one edge): no interior
            expected = 0.0
        assert eps[i] == pytest.approx(expected, abs=FC_TOL), i
    assert 5 < fc.sum() < 55, "too one-sided a sample to mean anything"


@pytest.mark.parametrize("vertices", [HEPTAGON, L_SHAPE_CW])
def test_s_agrees_with_the_points_it_names(vertices):
    rng = np.random.default_rng(9)
    _, _, s = _random_places(vertices, rng, 200, 3)
    points = point_at_arc_length(vertices, s.ravel()).reshape(200, 3, 2)
    polygon = fcgrasp.Polygon(vertices)
    for measure in (fcgrasp.is_force_closure, fcgrasp.is_equilibrium):
        np.testing.assert_array_equal(measure(polygon, s=s, mu=MU), measure(polygon, points, mu=MU))
    np.testing.assert_allclose(
        fcgrasp.epsilon(polygon, s=s, mu=MU, signed=True),
        fcgrasp.epsilon(polygon, points, mu=MU, signed=True),
        rtol=1e-9,
        atol=1e-12,
    )
    # s wraps around: s + 3 and s - 1 are the same contacts.
    np.testing.assert_array_equal(
        fcgrasp.is_force_closure(polygon, s=s + 3.0, mu=MU),
        fcgrasp.is_force_closure(polygon, s=s - 1.0, mu=MU),
    )


def test_one_grasp_gives_a_scalar():
    # Triangle edge midpoints: s = 1/6, 1/2, 5/6.
    assert fcgrasp.is_force_closure(TRIANGLE, s=[1 / 6, 1 / 2, 5 / 6], mu=MU) is True
    assert fcgrasp.is_force_closure(TRIANGLE, s=[1 / 6, 1 / 2, 5 / 6], mu=0.0) is False
    # Opposite mid-edges of the unit square, mu = 1: epsilon 0.5 by hand (conventions §3).
    eps = fcgrasp.epsilon(SQUARE, edges=[0, 2], t=[0.5, 0.5], mu=1.0)
    assert isinstance(eps, float) and eps == pytest.approx(0.5, abs=1e-12)
    assert (
        fcgrasp.is_equilibrium(SQUARE, edges=np.array([0, 2], dtype=np.uint8), t=[0.5, 0.5], mu=0.0) is True
    )


@pytest.mark.parametrize(
    ("keywords", "error", "words"),
    [
        ({"s": [0.1, 0.25]}, InvalidContactError, "grasp 0: contact 1 (s = 0.25)"),
        ({"s": [[0.1, 0.6], [0.2, np.nan]]}, InvalidContactError, "grasp 1: contact 1 (s = NaN)"),
        (
            {"edges": [[0, 2], [1, 4]], "t": [[0.5] * 2] * 2},
            InvalidContactError,
            "grasp 1: contact 1 (edges = 4",
        ),
        ({"edges": [0, -1], "t": [0.5, 0.5]}, InvalidContactError, "edge -1 does not exist"),
        ({"edges": [0, 2], "t": [0.5, 1.5]}, InvalidContactError, "t = 1.5 on edge 2 is outside [0, 1]"),
        ({"edges": [0, 2], "t": [0.5, 0.0]}, InvalidContactError, "at vertex 2"),
        ({"edges": [[0, 2]], "t": [0.5, 0.5]}, InvalidContactError, "same shape, got (1, 2) and (2,)"),
        ({"edges": [0.0, 2.0], "t": [0.5, 0.5]}, TypeError, "edges must contain integers"),
        ({"edges": [0, 2]}, InvalidArgumentError, "t is missing"),
        ({"s": [[[0.1]]]}, InvalidContactError, "s must be a (k,) array"),
        ({"s": []}, InvalidContactError, "s is empty"),
        ({"s": ["a"]}, TypeError, "s must contain real numbers"),
        ({"s": [0.1, 0.6], "edges": [0], "t": [0.5]}, InvalidArgumentError, "exactly one of"),
        ({}, InvalidArgumentError, "got none"),
        ({"s": [0.1, 0.6], "snap": True}, InvalidArgumentError, "on the boundary already"),
    ],
)
def test_bad_placements_name_the_argument_and_row(keywords, error, words):
    for measure in (fcgrasp.is_force_closure, fcgrasp.is_equilibrium, fcgrasp.epsilon):
        with pytest.raises(error) as info:
            measure(SQUARE, mu=MU, **keywords)
        assert words in str(info.value), str(info.value)


def test_direct_path_matches_the_general_path():
    """One grasp in the common forms (lists, a (k, 2) float array, a built Polygon)
    gives what the general path gives for the same grasp as a batch of one."""
    rng = np.random.default_rng(3)
    _, _, s = _random_places(HEPTAGON, rng, 40, 3)
    polygon = fcgrasp.Polygon(HEPTAGON)
    for row in s:
        points = point_at_arc_length(HEPTAGON, row)
        batch = points[np.newaxis]
        for vertices in (polygon, polygon._core, HEPTAGON, np.array(HEPTAGON)):
            for contacts in (points, points.tolist(), [tuple(p) for p in points]):
                assert (
                    fcgrasp.is_force_closure(vertices, contacts, MU)
                    == fcgrasp.is_force_closure(polygon, batch, MU)[0]
                )
                assert (
                    fcgrasp.is_equilibrium(vertices, contacts, MU)
                    == fcgrasp.is_equilibrium(polygon, batch, MU)[0]
                )
                assert fcgrasp.epsilon(vertices, contacts, MU) == fcgrasp.epsilon(polygon, batch, MU)[0]
    # Ints are numbers, bools are not (the general path's TypeError).
    assert fcgrasp.is_force_closure([[0, 0], [2, 0], [2, 2], [0, 2]], [[1, 0], [1, 2]], 1) is True
    with pytest.raises(TypeError, match="mu must be a real number"):
        fcgrasp.is_force_closure(SQUARE, [[0.5, 0], [0.5, 1]], True)
    with pytest.raises(TypeError, match="contacts must contain real numbers"):
        fcgrasp.is_force_closure(SQUARE, [[True, False], [False, True]], 0.3)


def test_direct_path_errors_are_the_general_paths():
    cases = [
        (
            SQUARE,
            [[0.5, 0.5], [0.5, 1.0]],
            InvalidContactError,
            "contact 0 at (0.5, 0.5) is 0.5 from the boundary",
        ),
        (
            [[0, 0], [1, 1], [1, 0], [0, 1]],
            [[0.5, 0.0]],
            fcgrasp.InvalidPolygonError,
            "edges 0 and 2 intersect",
        ),
        (SQUARE, [[0.5, 0.0]], InvalidArgumentError, "mu"),
    ]
    for vertices, contacts, error, words in cases:
        mu = -1.0 if error is InvalidArgumentError else MU
        for given in (contacts, np.array(contacts, dtype=float)):
            with pytest.raises(error) as direct:
                fcgrasp.is_force_closure(vertices, given, mu)
            with pytest.raises(error) as general:
                fcgrasp.is_force_closure(vertices, np.array(given, dtype=np.float32), mu)
            assert words in str(direct.value)
            assert str(direct.value) == str(general.value)


@pytest.mark.parametrize("form", ["points", "s", "edges"])
def test_a_large_batch_names_its_lowest_bad_grasp_whatever_thread_finds_one(form):
    # 20,000 grasps run on the thread pool; the bad ones (a vertex) are far apart, so
    # different threads meet them, and the error must name the lowest every time.
    rng = np.random.default_rng(5)
    edges, t, s = _random_places(SQUARE, rng, 20_000, 3)
    bad = [19_000, 7_321, 12_000]
    t[bad, 1] = 0.0
    s = (edges + t) / 4.0  # the unit square: every edge has length 1/4 of the perimeter
    points = np.asarray(SQUARE, dtype=float)[edges] + t[..., None] * (
        np.roll(np.asarray(SQUARE, dtype=float), -1, axis=0)[edges] - np.asarray(SQUARE, dtype=float)[edges]
    )
    keywords = {"points": {"contacts": points}, "s": {"s": s}, "edges": {"edges": edges, "t": t}}[form]
    for _ in range(5):
        with pytest.raises(InvalidContactError) as info:
            fcgrasp.is_force_closure(SQUARE, mu=MU, **keywords)
        assert "grasp 7321: contact 1" in str(info.value), str(info.value)
    # And without the bad grasps the batch is the per-grasp answer, grasp by grasp.
    good = np.setdiff1d(np.arange(20_000), bad)[:300]
    batch = fcgrasp.is_force_closure(SQUARE, mu=MU, edges=edges[good], t=t[good])
    one_by_one = [fcgrasp.is_force_closure(SQUARE, edges=edges[g], t=t[g], mu=MU) for g in good]
    assert batch.tolist() == one_by_one
