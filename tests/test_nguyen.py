"""Nguyen's frictionless construction: hand-derived cases, named failures, an LP for
step 4, the exact test on every returned grasp, and the frictionless GA against it."""

from __future__ import annotations

import itertools
import json
import math

import fcgrasp
import numpy as np
import pytest
from reference import SQUARE, lp_force_closure, lp_nguyen_step4_margin, random_convex, rotation, wrenches_at

GALLERY = fcgrasp.shapes.gallery()


# --- hand-derived constructions ---------------------------------------------------------


@pytest.mark.parametrize("w,h", [(1.0, 1.0), (2.0, 1.0), (1.0, 2.0), (3.0, 2.0)])
def test_rectangle_construction_is_the_pinwheel_derived_by_hand(w, h):
    # Bottom (0) and right (1) against top (2) and left (3). Inward normals (0, 1),
    # (-1, 0), (0, -1), (1, 0): C12 = [90°, 180°], -C34 = C12, so C = [90°, 180°].
    # Π12 = Π34 = the rectangle (bottom's band x in [0, w], right's band y in [0, h]).
    # At depth a the difference Π34(a) - Π12(a) is the box |x| <= (1 - a) w,
    # |y| <= (1 - a) h; its farthest point is the corner (-(1 - a) w, (1 - a) h), which
    # lies in C(a) while its angular margin min(atan(h/w), atan(w/h)) / 45° >= a
    # (true at a = 1/2 for 1/2.414 <= h/w <= 2.414). The separation margin is 1 - a
    # and the corner puts every contact at margin a: depth 1/2 with
    # P12 = (3w/4, h/4), P34 = (w/4, 3h/4).
    rect = [[0, 0], [w, 0], [w, h], [0, h]]
    g = fcgrasp.nguyen_grasp(rect, [0, 1, 2, 3], pairing="given")
    assert g.ok and g.failed_step is None and g.reason is None
    assert g.pairing == ((0, 1), (2, 3))
    np.testing.assert_allclose(g.sector, [np.pi / 2, np.pi], atol=1e-12)
    np.testing.assert_allclose(g.sector12, [np.pi / 2, np.pi], atol=1e-12)
    np.testing.assert_allclose(g.sector34, [-np.pi / 2, 0], atol=1e-12)
    corners = sorted(map(tuple, np.round(g.parallelogram12, 12)))
    assert corners == sorted([(0.0, 0.0), (w, 0.0), (w, h), (0.0, h)])
    assert g.depth == pytest.approx(0.5, abs=1e-5)
    np.testing.assert_allclose(g.p12, [0.75 * w, 0.25 * h], atol=1e-5)
    np.testing.assert_allclose(g.p34, [0.25 * w, 0.75 * h], atol=1e-5)
    expected = [[0.75 * w, 0], [w, 0.25 * h], [0.25 * w, h], [0, 0.75 * h]]
    np.testing.assert_allclose(g.contacts, expected, atol=1e-5)
    np.testing.assert_allclose(g.t, [0.75, 0.25, 0.75, 0.25], atol=1e-5)
    # Balance: bottom = top and right = left (forces), and the torques about the
    # centre, f_b (w/4) - f_r (h/4) + f_t (w/4) - f_l (h/4) = 0, give f_b w = f_r h.
    f = g.magnitudes
    assert f[0] == pytest.approx(f[2], abs=1e-6) and f[1] == pytest.approx(f[3], abs=1e-6)
    assert f[0] * w == pytest.approx(f[1] * h, abs=1e-6)
    assert f.sum() == pytest.approx(1.0)
    assert g.force_closure and lp_force_closure(wrenches_at(rect, g.contacts, mu=0))


def test_best_pairing_of_a_square_is_one_of_the_two_pinwheels():
    g = fcgrasp.nguyen_grasp(SQUARE, [2, 0, 3, 1])
    assert g.ok and g.depth == pytest.approx(0.5, abs=1e-5)
    pinwheels = [
        {(0.75, 0.0), (1.0, 0.25), (0.25, 1.0), (0.0, 0.75)},
        {(0.25, 0.0), (1.0, 0.75), (0.75, 1.0), (0.0, 0.25)},
    ]
    assert set(map(tuple, np.round(g.contacts, 5) + 0.0)) in pinwheels


# --- failures name their step -----------------------------------------------------------


def test_parallel_normals_fail_at_step_one():
    rect = [[0, 0], [2, 0], [2, 1], [0, 1]]
    g = fcgrasp.nguyen_grasp(rect, [0, 2, 1, 3], pairing="given")
    assert not g and not g.ok and g.failed_step == 1
    assert g.reason.startswith("step 1:") and "edges 0 and 2" in g.reason and "C12" in g.reason
    assert g.contacts is None and g.sector12 is None and g.parallelogram12 is None
    assert math.isnan(g.depth)
    g = fcgrasp.nguyen_grasp(rect, [0, 1, 3, 2], pairing="given")
    assert g.ok  # (bottom, right | left, top) is fine


def test_sectors_that_do_not_counter_overlap_fail_at_step_two():
    # Regular hexagon, vertex i at angle 60 i degrees: edge i's inward normal points
    # at angle 210 + 60 i degrees. C12 (edges 0, 1) = [210°, 270°]; C34 (edges 2, 3) =
    # [330°, 390°], so -C34 = [150°, 210°] touches C12 only along the ray at 210°.
    hexagon = fcgrasp.shapes.regular_polygon(6)
    g = fcgrasp.nguyen_grasp(hexagon, [0, 1, 2, 3], pairing="given")
    assert g.failed_step == 2 and g.reason.startswith("step 2:"), g.reason
    assert g.sector12 is not None and g.sector is None
    # Edges 0, 1 against 3, 4: -C34 = [210°, 270°] = C12.
    assert fcgrasp.nguyen_grasp(hexagon, [0, 1, 3, 4], pairing="given").ok


def test_far_apart_parallelograms_fail_at_step_four():
    # Pairings whose sectors counter-overlap but whose parallelograms admit no line
    # along C: an independent LP of step 4 must agree that none exists.
    rng = np.random.default_rng(4)
    seen = 0
    for _ in range(60):
        v = random_convex(rng, int(rng.integers(4, 8)))
        for quad in itertools.combinations(range(len(v)), 4):
            g = fcgrasp.nguyen_grasp(v, list(quad), pairing="given")
            if g.failed_step == 4:
                seen += 1
                assert g.reason.startswith("step 4:") and "Π12" in g.reason
                assert g.sector is not None and g.parallelogram12 is not None and g.p12 is None
                assert lp_nguyen_step4_margin(v, quad) <= 1e-7
    assert seen > 0


def test_all_pairings_failing_reports_each():
    # Hexagon edges 0..3 (inward normals at 210, 270, 330, 30 degrees):
    # (0, 1 | 2, 3) and (0, 2 | 1, 3) touch only along a ray (step 2); edges 0 and 3
    # are opposite (step 1). The furthest attempt (step 2) is reported.
    g = fcgrasp.nguyen_grasp(fcgrasp.shapes.regular_polygon(6), [0, 1, 2, 3])
    assert not g.ok and g.failed_step == 2
    assert g.reason.startswith("no pairing of edges [0, 1, 2, 3]")
    assert g.reason.count("step 2:") == 2 and g.reason.count("step 1:") == 1, g.reason
    assert g.pairing == ((0, 1), (2, 3))


@pytest.mark.parametrize("seed", range(8))
def test_steps_one_to_four_agree_with_an_lp(seed):
    rng = np.random.default_rng(100 + seed)
    v = random_convex(rng, int(rng.integers(4, 9)))
    for quad in itertools.combinations(range(len(v)), 4):
        for order in (quad, (quad[0], quad[2], quad[1], quad[3]), (quad[0], quad[3], quad[1], quad[2])):
            g = fcgrasp.nguyen_grasp(v, list(order), pairing="given")
            margin = lp_nguyen_step4_margin(v, order)
            if g.ok:
                assert margin > 1e-9, (order, margin)
                assert g.depth > 0
            elif g.failed_step in (1, 2, 4):
                assert margin < 1e-7, (order, margin, g.reason)


# --- every returned grasp is force closure ---------------------------------------------


@pytest.mark.parametrize(
    "vertices",
    [
        SQUARE,
        [[0, 0], [2, 0], [2, 1], [0, 1]],
        [[0, 0], [4, 0], [4, 1], [0, 1]],
        [[0, 0], [0, 3], [1, 3], [1, 0]],  # clockwise
    ],
)
def test_square_and_rectangles_every_grasp_is_force_closure(vertices):
    grasps = fcgrasp.nguyen_grasps(vertices)
    assert [g.pairing for g in grasps] == [((0, 1), (2, 3)), ((0, 3), (1, 2))]
    for g in grasps:
        assert g.ok and g.force_closure and g.epsilon > 0
        assert lp_force_closure(wrenches_at(vertices, g.contacts, mu=0))
        assert fcgrasp.is_force_closure(vertices, g.contacts, mu=0)
        assert np.all(g.magnitudes > 0)


@pytest.mark.parametrize("seed", range(10))
def test_random_convex_polygons_every_grasp_is_force_closure(seed):
    rng = np.random.default_rng(seed)
    v = random_convex(rng, int(rng.integers(4, 10)))
    grasps = fcgrasp.nguyen_grasps(v)
    for g in grasps:
        assert g.ok
        w = wrenches_at(v, g.contacts, mu=0)
        assert lp_force_closure(w)
        # The magnitudes balance the wrenches.
        np.testing.assert_allclose(w @ g.magnitudes, 0, atol=1e-9)
        assert 0 < g.depth < 1
        assert np.all((g.t > 0) & (g.t < 1))
    limited = fcgrasp.nguyen_grasps(v, limit=3)
    assert [x.pairing for x in limited] == [x.pairing for x in grasps[:3]]


def test_nguyen_grasps_of_a_triangle_is_empty_and_order_is_lexicographic():
    assert fcgrasp.nguyen_grasps(GALLERY["equilateral_triangle"]) == []
    grasps = fcgrasp.nguyen_grasps(GALLERY["hexagon"])
    keys = [tuple(sorted(g.edges.tolist())) for g in grasps]
    assert keys == sorted(keys)
    assert fcgrasp.nguyen_grasps(GALLERY["hexagon"], limit=0) == []


# --- frictionless synthesis against Nguyen ---------------------------------------------

CONVEX = [name for name in sorted(GALLERY) if fcgrasp.Polygon(GALLERY[name]).is_convex]


@pytest.mark.parametrize("name", CONVEX)
def test_frictionless_ga_finds_force_closure_whenever_nguyen_does(name):
    v = GALLERY[name]
    if not fcgrasp.nguyen_grasps(v, limit=1):
        assert len(v) < 4  # only the triangles: the construction needs 4 edges
        return
    for seed in range(20):
        r = fcgrasp.solve(v, fingers=4, mu=0, seed=seed)
        assert r.force_closure, (name, seed)
        assert lp_force_closure(wrenches_at(v, r.contacts, mu=0)), (name, seed)


def test_frictionless_synthesis_needs_four_fingers():
    with pytest.raises(fcgrasp.InvalidArgumentError, match="needs at least 4 fingers"):
        fcgrasp.solve(GALLERY["square"], fingers=3, mu=0)
    with pytest.raises(ValueError, match="frictionless"):
        fcgrasp.solve(GALLERY["square"], fingers=2, mu=0.0)


# --- API: errors, immutability, JSON ------------------------------------------------------


def test_bad_edges_name_the_argument():
    with pytest.raises(fcgrasp.InvalidArgumentError, match=r"`edges`.*entries 1 and 2 are both edge 1"):
        fcgrasp.nguyen_grasp(SQUARE, [0, 1, 1, 2])
    with pytest.raises(fcgrasp.InvalidArgumentError, match=r"edge index 7 \(entry 3\)"):
        fcgrasp.nguyen_grasp(SQUARE, [0, 1, 2, 7])
    with pytest.raises(fcgrasp.InvalidArgumentError, match=r"edge index -1 \(entry 0\) is negative"):
        fcgrasp.nguyen_grasp(SQUARE, [-1, 1, 2, 3])
    with pytest.raises(fcgrasp.InvalidArgumentError, match="4 distinct edge indices, got 3"):
        fcgrasp.nguyen_grasp(SQUARE, [0, 1, 2])
    with pytest.raises(fcgrasp.InvalidArgumentError, match="`edges`"):
        fcgrasp.nguyen_grasp(SQUARE, 3)
    with pytest.raises(TypeError, match="entry 1"):
        fcgrasp.nguyen_grasp(SQUARE, [0, 1.5, 2, 3])
    with pytest.raises(fcgrasp.InvalidArgumentError, match="pairing"):
        fcgrasp.nguyen_grasp(SQUARE, [0, 1, 2, 3], pairing="all")
    with pytest.raises(fcgrasp.InvalidArgumentError, match="limit"):
        fcgrasp.nguyen_grasps(SQUARE, limit=-1)
    assert fcgrasp.nguyen_grasp(SQUARE, np.array([0, 1, 2, 3], dtype=np.int32)).ok


def test_nguyen_result_is_immutable_and_json_serialisable():
    for g in (fcgrasp.nguyen_grasp(SQUARE, [0, 1, 2, 3]), fcgrasp.nguyen_grasp(SQUARE, [0, 2, 1, 3], pairing="given")):
        d = json.loads(json.dumps(g.to_dict(), allow_nan=False))
        assert d["ok"] == g.ok and d["failed_step"] == g.failed_step
        assert "NguyenGrasp(ok=" in repr(g)
        with pytest.raises(AttributeError):
            g.depth = 1.0
    d = fcgrasp.nguyen_grasp(SQUARE, [0, 1, 2, 3]).to_dict()
    assert len(d["parallelogram12"]) == 4 and len(d["contacts"]) == 4 and d["pairing"] == [[0, 1], [2, 3]]


@pytest.mark.parametrize("seed", range(4))
def test_construction_is_invariant_under_similarity(seed):
    rng = np.random.default_rng(50 + seed)
    v = random_convex(rng, 6)
    angle, scale, shift = rng.uniform(0, 2 * np.pi), 10 ** rng.uniform(-3, 3), rng.uniform(-100, 100, 2)
    rot = rotation(angle)
    moved = scale * v @ rot.T + shift
    a, b = fcgrasp.nguyen_grasps(v), fcgrasp.nguyen_grasps(moved)
    assert [g.pairing for g in a] == [g.pairing for g in b]
    for ga, gb in zip(a, b):
        assert ga.depth == pytest.approx(gb.depth, abs=1e-6)
        np.testing.assert_allclose(scale * ga.contacts @ rot.T + shift, gb.contacts, atol=1e-5 * scale)
