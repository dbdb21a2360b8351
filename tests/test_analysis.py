"""The analysis API: hand-derived grasps, result fields, input forms and errors."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

import fcgrasp
from reference import BOWTIE, SQUARE, TRIANGLE, TRIANGLE_MIDS, hull_epsilon, wrenches_at
from reference import TRIANGLE_HEIGHT as H


def test_l_shape_area_perimeter_centroid_and_rho_by_hand():
    # L-shape of three unit squares: centroid is the mean of their centres.
    p = fcgrasp.Polygon([[0, 0], [2, 0], [2, 1], [1, 1], [1, 2], [0, 2]])
    assert p.area == 3.0
    assert p.perimeter == 8.0
    np.testing.assert_allclose(p.centroid, [2.5 / 3, 2.5 / 3], rtol=1e-15)
    assert not p.is_convex and p.is_ccw and p.n_edges == 6
    assert p.rho == pytest.approx(math.hypot(2 - 2.5 / 3, 2.5 / 3))


def test_polygon_accepts_every_input_form():
    shapely = pytest.importorskip("shapely.geometry")
    forms = [
        SQUARE,
        tuple(map(tuple, SQUARE)),
        np.array(SQUARE, dtype=np.int32),
        SQUARE + [SQUARE[0]],
        fcgrasp.Polygon(SQUARE),
        shapely.Polygon(SQUARE),
    ]
    for form in forms:
        assert fcgrasp.is_force_closure(form, [[0.5, 0], [0.5, 1]], mu=0.3)
        assert fcgrasp.Polygon(form).n_edges == 4


def test_polygon_is_immutable():
    p = fcgrasp.Polygon(SQUARE)
    with pytest.raises(AttributeError):
        p.area = 2.0  # type: ignore[misc]


def test_equilateral_triangle_midpoints_close_with_friction_and_balance_without():
    for mu in (0.01, 0.3, 1.0):
        assert fcgrasp.is_force_closure(TRIANGLE, TRIANGLE_MIDS, mu=mu)
    assert not fcgrasp.is_force_closure(TRIANGLE, TRIANGLE_MIDS, mu=0.0)
    assert fcgrasp.is_equilibrium(TRIANGLE, TRIANGLE_MIDS, mu=0.0)
    assert fcgrasp.required_friction(TRIANGLE, TRIANGLE_MIDS) == 0.0


def test_two_fingers_across_the_square_follow_the_cone_rule():
    # Bottom contact at x = a, top at x = b: the segment leans by |b - a| (tan).
    mu = 0.3
    a = np.linspace(0.05, 0.95, 13)
    b = a[::-1]
    batch = np.stack([np.stack([a, np.zeros_like(a)], 1), np.stack([b, np.ones_like(b)], 1)], axis=1)
    fc = fcgrasp.is_force_closure(SQUARE, batch, mu=mu)
    expected = np.abs(b - a) < mu
    np.testing.assert_array_equal(fc, expected)
    np.testing.assert_allclose(fcgrasp.required_friction(SQUARE, batch), np.abs(b - a), atol=1e-9)


def test_epsilon_of_opposite_square_midpoints_by_hand():
    # Derived in crates/fcgrasp/src/quality.rs: mu / sqrt(3 + mu^2) on a square.
    for mu in (0.1, 0.5, 1.0):
        eps = fcgrasp.epsilon(SQUARE, [[0.5, 0], [0.5, 1]], mu=mu)
        assert eps == pytest.approx(mu / math.sqrt(3 + mu * mu), rel=1e-12)


def test_signed_epsilon_of_one_finger_is_minus_its_distance():
    # One finger: the wrench hull is the segment between (+-mu, 1, +-k), k = mu * 0.5 / rho;
    # its nearest point to the origin is (0, 1, 0).
    eps = fcgrasp.epsilon(SQUARE, [[0.5, 0.0]], mu=0.3, signed=True)
    assert eps == pytest.approx(-1.0, rel=1e-12)
    assert fcgrasp.epsilon(SQUARE, [[0.5, 0.0]], mu=0.3) == 0.0


def test_analysis_fields_of_the_triangle_midpoint_grasp():
    a = fcgrasp.analyze(TRIANGLE, TRIANGLE_MIDS, mu=0.3)
    assert a.n_fingers == 3 and a.mu == 0.3
    np.testing.assert_allclose(a.contacts, TRIANGLE_MIDS, atol=1e-15)
    assert a.edges.tolist() == [0, 1, 2]
    np.testing.assert_allclose(a.t, 0.5)
    np.testing.assert_allclose(a.s, [1 / 6, 1 / 2, 5 / 6])
    # Inward normals of a CCW triangle.
    np.testing.assert_allclose(a.normals[0], [0, 1], atol=1e-15)
    assert a.force_closure and a.equilibrium and a.force_arrangement_fit and a.real_focus_fit
    assert a.paper_fitness == 0.0 and a.grasping_margin == 0.0 and a.q1 == 0.0
    # The equilibrium forces are the three normals, 1/3 each, meeting at the centroid.
    np.testing.assert_allclose(np.linalg.norm(a.forces, axis=1), 1 / 3, rtol=1e-9)
    np.testing.assert_allclose(a.focus, [0.5, H / 3], atol=1e-9)
    assert a.focus_offset < 1e-9 and abs(a.q2) < 1e-9 and a.q3 < 1e-8
    assert "force_closure=True" in repr(a)


def test_fitness_penalties_margins_and_q1_of_a_leaning_square_grasp():
    # Fingers at t = 0.25 on two opposite edges leaning too much for mu = 0.1.
    a = fcgrasp.analyze(SQUARE, [[0.25, 0.0], [0.75, 1.0]], mu=0.1, static_penalty=2.0, dynamic_penalty=0.5)
    assert not a.equilibrium and not a.force_closure
    # Edge 2 runs from (1, 1) to (0, 1): x = 0.75 is t = 0.25 there too.
    np.testing.assert_allclose(a.margins, [0.5, 0.5])
    assert a.paper_fitness == pytest.approx(2.0 + 2.0 + 0.5 * 0.5)
    # Q1 with lambda = 0.3 l: d = 0.25 l < lambda on both -> 2 * (0.3 / 0.25 - 1).
    b = fcgrasp.analyze(SQUARE, [[0.25, 0.0], [0.75, 1.0]], mu=0.1, margin_threshold=0.3)
    assert b.q1 == pytest.approx(2 * (0.3 / 0.25 - 1))


def test_one_finger_analysis_to_dict_is_strict_json():
    a = fcgrasp.analyze(SQUARE, [[0.5, 0.0]], mu=0.3)
    d = a.to_dict()
    text = json.dumps(d, allow_nan=False)
    back = json.loads(text)
    assert back["required_friction"] is None and back["focus"] is None and back["forces"] is None
    assert back["force_closure"] is False and back["edges"] == [0]


def test_batch_form_equals_single_grasp_calls():
    rng = np.random.default_rng(3)
    s = rng.uniform(0, 1, size=(50, 3))
    batch = np.stack([fcgrasp.contacts_at(TRIANGLE, row) for row in s])
    for fn in (fcgrasp.is_force_closure, fcgrasp.is_equilibrium, fcgrasp.epsilon, fcgrasp.required_friction):
        many = fn(TRIANGLE, batch)
        one = [fn(TRIANGLE, g) for g in batch]
        np.testing.assert_array_equal(many, one)


def test_sixteen_frictionless_fingers_close_only_with_alternating_offsets():
    # 16 frictionless fingers on a regular 16-gon, off the midpoints. With every
    # finger offset the same way all torques share one sign: no closure. Alternating
    # offsets give torques of both signs and close the grasp.
    angles = 2 * np.pi * np.arange(16) / 16
    poly = np.stack([np.cos(angles), np.sin(angles)], 1)
    same_way = fcgrasp.contacts_at(poly, (np.arange(16) + 0.3) / 16)
    assert not fcgrasp.is_force_closure(poly, same_way, mu=0.0)
    alternating = fcgrasp.contacts_at(poly, (np.arange(16) + np.where(np.arange(16) % 2, 0.7, 0.3)) / 16)
    assert fcgrasp.is_force_closure(poly, alternating, mu=0.0)
    assert fcgrasp.epsilon(poly, alternating, mu=0.0) > 0


@pytest.mark.parametrize(
    "vertices, fragment",
    [
        ([[0, 0], [1, 0]], "at least 3"),
        (BOWTIE, "edges 0 and 2 intersect"),
        ([[0, 0], [1, 1], [2, 2]], "zero area"),
        ([[0, 0], [1, 0], [1, 0], [0, 1]], "edge 1 has zero length"),
        ([[0, 0], [1, np.nan], [0, 1]], "vertex 1"),
        ([[0, 0, 0], [1, 0, 0], [0, 1, 0]], "(n, 2)"),
        ([[0, 0], [1, 0], [0]], "rectangular"),
    ],
)
def test_invalid_polygons_raise_naming_the_problem(vertices, fragment):
    with pytest.raises(fcgrasp.InvalidPolygonError, match=None) as info:
        fcgrasp.Polygon(vertices)
    assert fragment in str(info.value)
    assert isinstance(info.value, ValueError) and isinstance(info.value, fcgrasp.FcgraspError)


def test_invalid_contacts_and_arguments_raise_named_errors():
    with pytest.raises(fcgrasp.InvalidContactError, match="contact 1 at \\(0.5, 0.5\\) is 0.5 from the boundary"):
        fcgrasp.is_force_closure(SQUARE, [[0.5, 0], [0.5, 0.5]])
    with pytest.raises(fcgrasp.InvalidContactError, match="vertex 1"):
        fcgrasp.analyze(SQUARE, [[1.0, 0.0], [0.5, 1.0]])
    with pytest.raises(fcgrasp.InvalidContactError, match="grasp 1"):
        fcgrasp.epsilon(SQUARE, [[[0.5, 0], [0.5, 1]], [[0.5, 0], [0.5, 0.5]]])
    with pytest.raises(fcgrasp.InvalidArgumentError, match="mu"):
        fcgrasp.is_force_closure(SQUARE, [[0.5, 0], [0.5, 1]], mu=-0.1)
    with pytest.raises(fcgrasp.InvalidArgumentError, match="mu"):
        fcgrasp.analyze(SQUARE, [[0.5, 0], [0.5, 1]], mu=float("nan"))
    with pytest.raises(fcgrasp.InvalidArgumentError, match="1 to 16 contacts, got 17"):
        fcgrasp.analyze(SQUARE, fcgrasp.contacts_at(SQUARE, (np.arange(17) + 0.5) / 17))
    with pytest.raises(TypeError):
        fcgrasp.Polygon("not_a_gallery_shape")  # "square" is the gallery shape
    with pytest.raises(TypeError):
        fcgrasp.Polygon([["a", "b"], ["c", "d"], ["e", "f"]])
    with pytest.raises(TypeError):
        fcgrasp.is_force_closure(SQUARE, [[0.5, 0], [0.5, 1]], mu="0.3")
    with pytest.raises(TypeError):
        fcgrasp.Polygon(np.array(SQUARE, dtype=complex))


def test_q2_q3_and_focus_on_an_acute_triangle_by_hand():
    # Isosceles triangle with base angles 70 degrees and apex 40 degrees. At its edge
    # midpoints the inward normals are the perpendicular bisectors: they meet at the
    # circumcentre, so without friction they balance (required friction 0) and the
    # focus is the circumcentre. Consecutive normals turn by pi - (interior angle), so
    # Q2 = (pi^3 / 27) / (A B C) - 1.
    a, b, c = np.radians([70.0, 70.0, 40.0])
    h = 0.5 * math.tan(a)
    v = np.array([[0.0, 0.0], [1.0, 0.0], [0.5, h]])
    mids = (v + np.roll(v, -1, axis=0)) / 2
    mu, eta = 0.4, 2.5
    r = fcgrasp.analyze(v, mids, mu=mu, finger_extension=eta)
    assert r.required_friction == 0.0
    assert r.q2 == pytest.approx(math.pi**3 / 27 / (a * b * c) - 1, rel=1e-9)
    # Circumcentre on the axis x = 0.5 at equal distance from (0, 0) and the apex.
    y = (h * h - 0.25) / (2 * h)
    np.testing.assert_allclose(r.focus, [0.5, y], atol=1e-9)
    centroid = v.mean(axis=0)  # a triangle's area centroid is its vertex mean
    rho = np.linalg.norm(v - centroid, axis=1).max()
    offset = np.linalg.norm(np.array([0.5, y]) - centroid)
    assert r.focus_offset == pytest.approx(offset / rho, rel=1e-9)
    assert r.q3 == pytest.approx(offset / (eta * mu / 2), rel=1e-9)
    # With the default finger extension (rho).
    assert fcgrasp.analyze(v, mids, mu=mu).q3 == pytest.approx(offset / (rho * mu / 2), rel=1e-9)
    # Q2 is for three fingers only.
    four = fcgrasp.contacts_at(v, [0.1, 0.3, 0.55, 0.8])
    assert math.isnan(fcgrasp.analyze(v, four, mu=mu).q2)


def test_epsilon_with_many_fingers_matches_scipy_hull():
    # Above 12 wrenches epsilon comes from parry's 3D hull: check it against SciPy's.
    rng = np.random.default_rng(21)
    v = fcgrasp.shapes.regular_polygon(9)
    checked = 0
    for k in (7, 8, 12, 16):
        for _ in range(25):
            contacts = fcgrasp.contacts_at(v, rng.uniform(0, 1, k))
            w = wrenches_at(v, contacts, mu=0.3)  # the reference's W, not fcgrasp's
            eps = hull_epsilon(w)  # the least distance to a facet plane, > 0 when inside
            if eps > 1e-9:
                checked += 1
                assert fcgrasp.epsilon(v, contacts, mu=0.3) == pytest.approx(eps, rel=1e-9)
    assert checked > 50
