"""fcgrasp.antipodal_grasps: exact, complete and sound parallel-jaw grasp regions."""

from __future__ import annotations

import json
import math
import pickle

import numpy as np
import pytest
from shapely.geometry import LineString, Point
from shapely.geometry import Polygon as ShapelyPolygon

import fcgrasp
from fcgrasp.errors import InvalidArgumentError
from fcgrasp.record import fields_of

import reference as ref

RECT = [[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [0.0, 1.0]]
U_SHAPE = [[0, 0], [3, 0], [3, 3], [2, 3], [2, 1], [1, 1], [1, 3], [0, 3]]


def regions_on(grasps, i, j, direction=None):
    return [
        ShapelyPolygon(r.polygon)
        for r in grasps
        if tuple(int(e) for e in r.edges) == (i, j) and (direction is None or r.direction == direction)
    ]


def union_area(polys):
    from shapely.ops import unary_union

    return unary_union(polys).area if polys else 0.0


def interior_samples(rng, poly, k):
    """k points drawn uniformly inside a shapely polygon (rejection in its box)."""
    x0, y0, x1, y1 = poly.bounds
    out = []
    while len(out) < k:
        p = rng.uniform([x0, y0], [x1, y1])
        if poly.contains(Point(p)):
            out.append(p)
    return np.array(out)


def test_rectangle_regions_are_the_hand_derived_bands():
    # Bottom x = 2 t_0, top x = 2 (1 - t_2), 1 apart: |x_b - x_a| < mu * 1 is
    # |1 - t_0 - t_2| < mu / 2; the short sides (2 apart, length 1): |1 - t_1 - t_3| < 2 mu.
    for mu in (0.1, 0.3, 0.45):
        g = fcgrasp.antipodal_grasps(RECT, mu)
        assert sorted(tuple(int(e) for e in r.edges) for r in g) == [(0, 2), (1, 3)]
        for (i, j), k in (((0, 2), mu / 2), ((1, 3), 2 * mu)):
            expected = 1 - (1 - min(k, 1)) ** 2
            (got,) = regions_on(g, i, j)
            assert got.area == pytest.approx(expected, abs=1e-12)
            if k < 1:
                # The square less the corners t_0 + t_2 <= 1 - k and >= 1 + k.
                exact = ShapelyPolygon([(1 - k, 0), (1, 0), (1, k), (k, 1), (0, 1), (0, 1 - k)])
                assert got.symmetric_difference(exact).area < 1e-12


def test_rectangle_best_grasp_is_perpendicular_and_central():
    g = fcgrasp.antipodal_grasps(RECT, 0.3)
    for r in g:
        assert r.angle == pytest.approx(0, abs=1e-12)
        assert r.t.tolist() == pytest.approx([0.5, 0.5], abs=1e-6)
        assert r.required_friction == pytest.approx(0, abs=1e-9)
        assert r.epsilon > 0
    # Ties on the angle go to the widest margin: the short sides' band is wider
    # (0.6 / sqrt 2 in arc length against 0.15 / sqrt 2 * 2).
    assert [tuple(int(e) for e in r.edges) for r in g] == [(1, 3), (0, 2)]
    assert g[0].margin == pytest.approx(0.6 / math.sqrt(2), rel=1e-6)
    assert g[1].opening == pytest.approx(1.0)


def test_thin_triangle_corner_is_the_hand_derived_wedge():
    # The corner at (4, 0) has angle beta = atan(1/4) < 2 atan(mu): a chord from
    # x along edge 0 (distance from the corner) to y along edge 1 is force closure
    # iff its angles at both ends lie within atan(mu) of 90 degrees, i.e. by the
    # law of sines y / x in (f(pi/2 - phi), f(pi/2 - beta + phi)), f(g) = sin g / sin(beta + g).
    v = [[0.0, 0.0], [4.0, 0.0], [0.0, 1.0]]
    mu = 0.3
    g = fcgrasp.antipodal_grasps(v, mu)
    assert [tuple(int(e) for e in r.edges) for r in g] == [(0, 1)]
    beta, phi = math.atan2(1, 4), math.atan(mu)
    f = lambda x: math.sin(x) / math.sin(beta + x)  # noqa: E731
    lo, hi = f(math.pi / 2 - phi), f(math.pi / 2 - beta + phi)
    l0, l1 = 4.0, math.hypot(4, 1)
    # x = l0 (1 - t_0), y = l1 t_1: the wedge t_1 in (lo, hi) * l0 (1 - t_0) / l1.
    far = 10.0
    wedge = ShapelyPolygon([(1, 0), (1 - far, lo * l0 * far / l1), (1 - far, hi * l0 * far / l1)])
    exact = wedge.intersection(ShapelyPolygon([(0, 0), (1, 0), (1, 1), (0, 1)]))
    got = ShapelyPolygon(g[0].polygon)
    assert got.symmetric_difference(exact).area < 1e-10 * exact.area + 1e-14
    assert g[0].angle == pytest.approx(beta / 2, rel=1e-9)  # the bisector is reachable
    assert g[0].required_friction == pytest.approx(math.tan(beta / 2), rel=1e-6)


def test_equilateral_triangle_needs_friction_above_tan_30_degrees():
    v = ref.TRIANGLE
    assert len(fcgrasp.antipodal_grasps(v, 0.5)) == 0  # 2 atan(0.5) = 53 degrees < 60
    g = fcgrasp.antipodal_grasps(v, 0.6)  # 2 atan(0.6) = 62 degrees > 60
    assert len(g) == 3 and all(r.angle == pytest.approx(math.pi / 6, rel=1e-9) for r in g)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_complete_and_sound_against_the_lp(seed):
    """Every force-closure pair (SciPy LP on the primitive wrenches) lies in a
    returned region; every point well inside a region is force closure."""
    rng = np.random.default_rng(seed)
    v = ref.random_convex(rng) if seed != 2 else ref.random_star(rng)
    mu = float(rng.uniform(0.2, 0.8))
    g = fcgrasp.antipodal_grasps(v, mu, direction="both", approach="none")
    n = len(v)
    _, _, _, normal = ref.edge_frames(v)
    polys = {}
    for r in g:
        polys.setdefault(tuple(int(e) for e in r.edges), []).append(ShapelyPolygon(r.polygon))
    # Dense random pairs, on edge pairs whose normals face each other (others
    # cannot hold a 2-finger grasp for mu < 1).
    candidates = [(i, j) for i in range(n) for j in range(i + 1, n) if normal[i] @ normal[j] < 0]
    hits = 0
    for _ in range(300):
        i, j = candidates[rng.integers(len(candidates))]
        t = rng.uniform(0.002, 0.998, 2)
        fc = ref.lp_force_closure(ref.primitive_wrenches(v, np.array([i, j]), t, mu))
        inside = [p for p in polys.get((i, j), []) if p.buffer(1e-9).contains(Point(t))]
        if fc:
            hits += 1
            assert inside, f"force-closure pair on edges {i}, {j} at t = {t} is in no region"
    assert hits > 0
    # Sound: points drawn inside every region are force closure.
    for r in list(g)[:6]:
        poly = ShapelyPolygon(r.polygon)
        i, j = (int(e) for e in r.edges)
        for t in interior_samples(rng, poly.buffer(-1e-7), 15):
            assert ref.lp_force_closure(ref.primitive_wrenches(v, np.array([i, j]), t, mu)), (i, j, t)


def test_regions_match_the_independent_half_plane_construction():
    rng = np.random.default_rng(7)
    for _ in range(3):
        v = ref.random_convex(rng)
        mu = float(rng.uniform(0.2, 0.7))
        for direction in ("close", "open"):
            g = fcgrasp.antipodal_grasps(v, mu, direction=direction, edge_margin=0.01)
            n = len(v)
            for i in range(n):
                for j in range(i + 1, n):
                    exact = ref.antipodal_region(v, i, j, mu, direction, margin=0.01)
                    got = regions_on(g, i, j, direction)
                    area = union_area(got)
                    if exact.area < 1e-12:
                        assert area < 1e-12
                        continue
                    assert area == pytest.approx(exact.area, rel=1e-9, abs=1e-13)
                    assert got[0].symmetric_difference(exact).area < 1e-9 * exact.area + 1e-14


def test_max_opening_keeps_a_sound_polygon_missing_at_most_a_thousandth():
    rng = np.random.default_rng(3)
    v = ref.random_convex(rng, 7)
    mu = 0.6
    free = fcgrasp.antipodal_grasps(v, mu)
    widest = max(r.opening for r in free)
    limit = 0.8 * widest
    g = fcgrasp.antipodal_grasps(v, mu, max_opening=limit)
    assert g.max_opening == limit
    checked = 0
    for r in g:
        i, j = (int(e) for e in r.edges)
        exact = ref.antipodal_region(v, i, j, mu).intersection(ref.opening_disc_preimage(v, i, j, limit))
        got = ShapelyPolygon(r.polygon)
        assert got.difference(exact).area <= 1e-9 * exact.area
        assert got.area >= (1 - 1e-3) * exact.area * (1 - 1e-6)
        p, _, _ = ref.contact_frames(v, np.array([i, j]), np.asarray(r.t))
        assert np.linalg.norm(p[1] - p[0]) <= limit
        for t in interior_samples(rng, got, 20):
            p, _, _ = ref.contact_frames(v, np.array([i, j]), t)
            assert np.linalg.norm(p[1] - p[0]) <= limit
        checked += 1
    assert checked > 0
    # Every pair within the limit is kept.
    for r in free:
        if r.opening < limit:
            i, j = (int(e) for e in r.edges)
            assert any(Point(r.t).within(p.buffer(1e-9)) for p in regions_on(g, i, j))


def test_min_opening_can_cut_a_band_in_two_exactly():
    # Long sides of the rectangle: |d|^2 = 1 + 4 (1 - t_0 - t_2)^2; |d| >= 1.1 leaves
    # |1 - t_0 - t_2| >= sqrt(0.21) / 2 = 0.229 of the band |1 - t_0 - t_2| < 0.3 (mu 0.6).
    g = fcgrasp.antipodal_grasps(RECT, 0.6, min_opening=1.1, max_opening=3.0)
    parts = regions_on(g, 0, 2)
    assert len(parts) == 2
    k, m = 0.3, math.sqrt(0.21) / 2
    assert union_area(parts) == pytest.approx((1 - m) ** 2 - (1 - k) ** 2, rel=1e-9)
    assert all(not r.exact for r in g if tuple(r.edges) == (0, 2))


def test_empty_results_keep_their_limits():
    g = fcgrasp.antipodal_grasps(RECT, 0.3, max_opening=0.5)
    assert len(g) == 0 and list(g) == [] and g.max_opening == 0.5
    assert g.to_dict()["regions"] == []
    assert len(fcgrasp.antipodal_grasps(RECT, 0.0)) == 0  # frictionless: never 2 fingers


def test_solve_two_fingers_lands_in_a_region():
    for name in ("rectangle", "hexagon", "irregular", "equilateral_triangle"):
        v = fcgrasp.shapes.get(name)
        result = fcgrasp.solve(v, fingers=2, mu=0.6, seed=5)
        g = fcgrasp.antipodal_grasps(v, 0.6, direction="both", approach="none")
        if not result.force_closure:
            continue
        order = np.argsort(result.edges)
        i, j = (int(e) for e in np.asarray(result.edges)[order])
        t = np.asarray(result.t)[order]
        assert any(p.buffer(1e-9).contains(Point(t)) for p in regions_on(g, i, j)), name


def test_u_slot_open_grasps_and_unreachable_closing_ones():
    u = U_SHAPE
    opened = fcgrasp.antipodal_grasps(u, 0.3, direction="open")
    assert (3, 5) in {tuple(int(e) for e in r.edges) for r in opened}
    assert all(r.direction == "open" for r in opened)
    closed = fcgrasp.antipodal_grasps(u, 0.3)
    unchecked = fcgrasp.antipodal_grasps(u, 0.3, approach="none")
    assert union_area(regions_on(closed, 5, 7)) < 0.1 * union_area(regions_on(unchecked, 5, 7))


@pytest.mark.parametrize("jaw_width", [0.0, 0.3])
def test_reachable_regions_are_reachable(jaw_width):
    """Every sampled grasp of a reach-checked region: the pad band swept from outside
    along ab (shapely) meets no edge but the contact's own."""
    rng = np.random.default_rng(11)
    u = np.asarray(U_SHAPE, dtype=float)
    n = len(u)
    edges = [LineString([u[k], u[(k + 1) % n]]) for k in range(n)]
    g = fcgrasp.antipodal_grasps(u, 0.4, jaw_width=jaw_width)
    assert len(g) > 0
    half = max(jaw_width / 2, 1e-9)
    for r in g:
        i, j = (int(e) for e in r.edges)
        for t in interior_samples(rng, ShapelyPolygon(r.polygon), 5):
            p, _, _ = ref.contact_frames(u, np.array([i, j]), t)
            a, b = p
            w = (b - a) / np.linalg.norm(b - a)
            perp = np.array([-w[1], w[0]])
            for point, k, out in ((a, i, -w), (b, j, w)):
                start, end = point + 1e-6 * out, point + 20 * out
                band = ShapelyPolygon([start - half * perp, end - half * perp, end + half * perp, start + half * perp])
                blockers = [e for m, e in enumerate(edges) if m != k and band.intersects(e)]
                assert not blockers, (r.edges, t, k)


def test_scaling_and_rotation_keep_the_regions():
    rng = np.random.default_rng(5)
    v = ref.random_convex(rng, 6)
    moved = ref.random_similarity(rng, v)
    a = fcgrasp.antipodal_grasps(v, 0.5)
    b = fcgrasp.antipodal_grasps(moved, 0.5)
    assert [tuple(r.edges) for r in a] == [tuple(r.edges) for r in b]
    assert [r.area for r in a] == pytest.approx([r.area for r in b], rel=1e-9)


def test_bad_input_names_the_argument():
    for kwargs, name in (
        ({"max_opening": 0.0}, "max_opening"),
        ({"max_opening": -1.0}, "max_opening"),
        ({"min_opening": -0.1}, "min_opening"),
        ({"min_opening": 2.0, "max_opening": 1.0}, "min_opening"),
        ({"jaw_width": -0.5}, "jaw_width"),
        ({"jaw_width": float("nan")}, "jaw_width"),
        ({"direction": "sideways"}, "direction"),
        ({"approach": "above"}, "approach"),
        ({"edge_margin": -1.0}, "edge_margin"),
        ({"edge_margin": 1.5}, "edge 0"),
        ({"mu": -0.3}, "mu"),
    ):
        with pytest.raises(InvalidArgumentError, match=name):
            fcgrasp.antipodal_grasps(RECT, **kwargs)
    with pytest.raises(TypeError):
        fcgrasp.antipodal_grasps(RECT, max_opening="wide")


def test_records_are_immutable_serialisable_and_pickle():
    g = fcgrasp.antipodal_grasps(U_SHAPE, 0.4, direction="both")
    d = g.to_dict()
    json.dumps(d)
    names = [f.name for f in fields_of("AntipodalRegion")]
    assert list(d["regions"][0]) == names
    assert [k for k in d if k != "regions"] == [f.name for f in fields_of("AntipodalSettings")]
    again = pickle.loads(pickle.dumps(g))
    assert again.to_dict() == d
    region = pickle.loads(pickle.dumps(g[0]))
    assert region.to_dict() == g[0].to_dict()
    assert g[-1].to_dict() == g.regions[-1].to_dict()
    with pytest.raises(IndexError):
        g[len(g)]
    with pytest.raises(AttributeError):
        g[0].area = 1.0  # type: ignore[misc]
    assert repr(g).startswith("AntipodalGrasps(regions=")
    assert "edges=" in repr(g[0])
    # Sorted: the best grasp's angle, then its margin.
    keys = [(round(r.angle * 1e12), -r.margin) for r in g]
    assert keys == sorted(keys)


def test_plot_and_command_line(tmp_path, capsys):
    import fcgrasp.plot
    from fcgrasp.cli import main

    g = fcgrasp.antipodal_grasps(U_SHAPE, 0.4, direction="both")
    ax = fcgrasp.plot.antipodal(U_SHAPE, g, top=3)
    assert len(ax.get_legend().get_texts()) == 1 + 3
    out = tmp_path / "jaws.png"
    assert main(["antipodal", "rectangle", "--max-opening", "5", "--plot", str(out)]) == 0
    assert out.stat().st_size > 0
    text = capsys.readouterr().out
    assert "antipodal regions" in text
    assert main(["antipodal", "rectangle", "--json", "--jaw-width", "0.1"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["jaw_width"] == 0.1 and len(d["regions"]) == 2
    assert main(["antipodal", "rectangle", "--max-opening", "-1"]) == 2
    assert "max_opening" in capsys.readouterr().err


def test_the_stubs_and_docs_follow_the_cores_columns():
    assert ref.stub_properties("AntipodalRegion") == [f.name for f in fields_of("AntipodalRegion")]
    assert [p for p in ref.stub_properties("AntipodalGrasps") if p != "regions"] == [f.name for f in fields_of("AntipodalSettings")]
    for record in ("AntipodalRegion", "AntipodalSettings"):
        for field in fields_of(record):
            assert len(field.doc) > 10, (record, field.name)
    for field in fields_of("AntipodalRegion"):
        assert getattr(fcgrasp.AntipodalRegion, field.name).__doc__.startswith(field.doc)


def test_cli_edge_margin_clips_the_regions():
    """`fcgrasp antipodal --edge-margin`: on the unit square at mu = 0.3 the bottom-top
    region is {t in [m, 1 - m]^2 : 1 - mu <= t_i + t_j <= 1 + mu} (the top edge runs
    backwards), of area (1 - 2m)^2 - 2 (1/2 - m - mu/2)^2 = 0.27 at m = 0.2 (by hand)."""
    import subprocess
    import sys

    out = subprocess.run([sys.executable, "-m", "fcgrasp", "antipodal", "square", "--edge-margin", "0.2", "--json"],
                         capture_output=True, text=True, check=True)
    regions = json.loads(out.stdout)["regions"]
    assert json.loads(out.stdout)["edge_margin"] == 0.2
    assert sorted(tuple(r["edges"]) for r in regions) == [(0, 2), (1, 3)]
    for r in regions:
        t = np.asarray(r["polygon"])
        assert t.min() >= 0.2 - 1e-12 and t.max() <= 0.8 + 1e-12
        assert r["area"] == pytest.approx(0.27, rel=1e-9)
