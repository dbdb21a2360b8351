"""Snapping measured contacts onto the boundary and Polygon.project, against shapely's nearest points."""

from __future__ import annotations

import numpy as np
import pytest
from shapely.ops import nearest_points
from shapely.geometry import Point, Polygon as ShapelyPolygon

import fcgrasp
from reference import SQUARE, random_star

L_SHAPE = [[0, 0], [50, 0], [50, 20], [30, 20], [30, 60], [0, 60]]


def _shapely_nearest(v, points):
    ring = ShapelyPolygon(v).exterior
    near = [nearest_points(ring, Point(p))[0] for p in points]
    return np.array([[q.x, q.y] for q in near]), np.array([ring.distance(Point(p)) for p in points])


def test_project_matches_shapely_nearest_points():
    rng = np.random.default_rng(3)
    for _ in range(40):
        v = random_star(rng) * 10 + rng.uniform(-5, 5, 2)
        pts = rng.uniform(-12, 12, (25, 2))
        proj = fcgrasp.Polygon(v).project(pts)
        want_points, want_dist = _shapely_nearest(v, pts)
        np.testing.assert_allclose(proj.distances, want_dist, rtol=1e-9, atol=1e-9)
        # Equally near boundary points may differ; the distances may not.
        np.testing.assert_allclose(np.linalg.norm(proj.points - pts, axis=1), want_dist, atol=1e-9)
        n = len(v)
        on_edge = v[proj.edges] + proj.t[:, None] * (v[(proj.edges + 1) % n] - v[proj.edges])
        np.testing.assert_allclose(on_edge, proj.points, atol=1e-9)
        unique = np.linalg.norm(proj.points - want_points, axis=1) < 1e-9
        assert unique.mean() > 0.9


def test_measured_contacts_on_the_bracket_are_snapped():
    measured = [[0, 40], [30.01, 45], [50, 0.3]]
    with pytest.raises(fcgrasp.InvalidContactError, match="snap="):
        fcgrasp.analyze(L_SHAPE, measured)
    a = fcgrasp.analyze(L_SHAPE, measured, mu=0.4, snap=0.5)
    want, dist = _shapely_nearest(L_SHAPE, measured)
    np.testing.assert_allclose(a.contacts, want, atol=1e-12)
    s = fcgrasp.snap_contacts(L_SHAPE, measured, snap=0.5)
    np.testing.assert_allclose(s.points, want, atol=1e-12)
    np.testing.assert_allclose(s.distances, dist, atol=1e-12)
    assert s.edges.tolist() == a.edges.tolist() == [5, 3, 1]
    # The analysis says how far each measured point moved.
    np.testing.assert_allclose(a.snap_distances, dist, atol=1e-12)
    assert fcgrasp.analyze(L_SHAPE, want).snap_distances.max() < 1e-12
    assert a.to_dict()["snap_distances"] == a.snap_distances.tolist()
    # True: 1 % of rho.
    rho = fcgrasp.Polygon(L_SHAPE).rho
    assert fcgrasp.analyze(L_SHAPE, measured, snap=True).n_fingers == 3
    with pytest.raises(fcgrasp.InvalidContactError, match="farther than the snap distance"):
        fcgrasp.analyze(L_SHAPE, [[0, 40], [30 + 0.011 * rho, 45]], snap=True)


def test_every_contact_function_takes_snap():
    measured = [[0.5, -0.003], [0.5, 1.002]]
    exact = [[0.5, 0.0], [0.5, 1.0]]
    assert fcgrasp.is_force_closure(SQUARE, measured, mu=0.3, snap=0.01)
    assert fcgrasp.is_equilibrium(SQUARE, measured, mu=0.3, snap=0.01)
    assert fcgrasp.epsilon(SQUARE, measured, snap=0.01) == fcgrasp.epsilon(SQUARE, exact)
    assert fcgrasp.required_friction(SQUARE, measured, snap=True) == 0.0
    np.testing.assert_array_equal(fcgrasp.wrenches(SQUARE, measured, snap=0.01), fcgrasp.wrenches(SQUARE, exact))
    assert fcgrasp.approachable(SQUARE, measured, snap=0.01).tolist() == [True, True]
    batch = np.array([measured, measured])
    assert fcgrasp.is_force_closure(SQUARE, batch, snap=0.01).tolist() == [True, True]
    tri = fcgrasp.three_force_equilibrium(SQUARE, measured + [[1.001, 0.5]], [[0, 1], [0, -1], [-1, 0]], snap=0.01)
    assert tri.contacts.tolist() == exact + [[1.0, 0.5]]
    with pytest.raises(TypeError, match="snap"):
        fcgrasp.analyze(SQUARE, measured, snap="yes")
    with pytest.raises(fcgrasp.InvalidArgumentError, match="snap"):
        fcgrasp.analyze(SQUARE, measured, snap=-1.0)


def test_a_contact_at_a_convex_corner_is_moved_off_it_by_the_documented_amount():
    with pytest.raises(fcgrasp.InvalidContactError, match="vertex"):
        fcgrasp.analyze(SQUARE, [[1, 0], [0, 1]])
    s = fcgrasp.snap_contacts(SQUARE, [[1.0, 0.0], [-0.001, 1.001]], snap=0.01)
    offset = fcgrasp._core.CORNER_OFFSET
    assert offset == 1e-6
    # (1, 0) is the end of edge 0; (-0.001, 1.001) projects on (0, 1), the end of edge 2.
    assert s.edges.tolist() == [0, 2]
    np.testing.assert_allclose(s.t, [1 - offset, 1 - offset], atol=1e-15)
    np.testing.assert_allclose(s.points, [[1 - offset, 0], [offset, 1]], atol=1e-15)
    assert fcgrasp.analyze(SQUARE, [[1.0, 0.0], [0, 1]], snap=0.01).force_closure in (True, False)
