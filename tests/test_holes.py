"""Parts with holes: validation, mass properties, rings in edges and perimeter coordinates, contacts on holes, fingers from above, and every input that carries holes — against shapely, hand-derived values and the SciPy LP."""

from __future__ import annotations

import json
import math
import pickle

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from reference import lp_force_closure
from shapely.geometry import LinearRing, Point
from shapely.geometry import Polygon as ShapelyPolygon
from shapely.ops import nearest_points

import fcgrasp

SQUARE4 = [[0, 0], [4, 0], [4, 4], [0, 4]]


def square(x0, y0, side):
    return [[x0, y0], [x0 + side, y0], [x0 + side, y0 + side], [x0, y0 + side]]


def regular(cx, cy, r, n, phase=0.0):
    a = phase + 2 * np.pi * np.arange(n) / n
    return np.c_[cx + r * np.cos(a), cy + r * np.sin(a)]


def composite(exterior, holes):
    """Area and centroid by the composite-area formula: the exterior's shoelace moments
    less each hole's (written here, independent of the code under test)."""

    def moments(v):
        v = np.asarray(v, dtype=float)
        w = np.roll(v, -1, axis=0)
        cross = v[:, 0] * w[:, 1] - w[:, 0] * v[:, 1]
        a = cross.sum() / 2
        return abs(a), np.array([((v[:, 0] + w[:, 0]) * cross).sum(), ((v[:, 1] + w[:, 1]) * cross).sum()]) / (6 * a)

    area, c = moments(exterior)
    moment = area * c
    for h in holes:
        a, ch = moments(h)
        area -= a
        moment = moment - a * ch
    return area, moment / area


# --- mass properties --------------------------------------------------------------


def test_a_4x4_square_with_a_2x2_hole_has_area_12():
    p = fcgrasp.Polygon(SQUARE4, holes=[square(1, 1, 2)])
    assert p.area == 12.0
    assert p.centroid.tolist() == [2.0, 2.0]
    assert p.rho == pytest.approx(math.sqrt(8), rel=1e-15)
    assert p.perimeter == 16.0 + 8.0
    assert (p.n_edges, p.n_holes, p.is_convex) == (8, 1, False)
    assert p.vertices.tolist() == SQUARE4
    assert [h.tolist() for h in p.holes] == [square(1, 1, 2)]


def test_an_off_centre_hole_moves_the_centroid_away_from_it():
    # 16 at (2, 2) less 1 at (0.5 + 0.5, 2.5 + 0.5) = (1, 3): (32 - 1, 32 - 3) / 15.
    p = fcgrasp.Polygon(SQUARE4, holes=[square(0.5, 2.5, 1)])
    assert p.area == 15.0
    np.testing.assert_allclose(p.centroid, [31 / 15, 29 / 15], rtol=1e-15)
    # rho: the farthest vertex from the centroid is the corner behind the hole, (0, 4).
    assert p.rho == pytest.approx(math.hypot(31 / 15, 4 - 29 / 15), rel=1e-14)
    shapely = ShapelyPolygon(SQUARE4, [square(0.5, 2.5, 1)])
    np.testing.assert_allclose(p.centroid, [shapely.centroid.x, shapely.centroid.y], rtol=1e-14)


def holed_layouts():
    """An exterior (a star or a regular polygon) and up to 3 holes on a grid inside its
    inscribed disc, of random shapes and orientations."""

    @st.composite
    def build(draw):
        n = draw(st.integers(3, 40))
        radius = draw(st.floats(2.0, 50.0))
        cx, cy = draw(st.floats(-1e3, 1e3)), draw(st.floats(-1e3, 1e3))
        exterior = regular(cx, cy, radius, max(n, 8), draw(st.floats(0, 1)))
        if draw(st.booleans()):
            exterior = exterior[::-1]
        holes = []
        inner = radius * math.cos(math.pi / max(n, 8))
        slots = [(-0.4, -0.4), (0.4, -0.4), (0.0, 0.4)]
        for k in range(draw(st.integers(1, 3))):
            sx, sy = slots[k]
            r = draw(st.floats(0.02, 0.18)) * inner
            m = draw(st.integers(3, 24))
            ring = regular(cx + sx * inner, cy + sy * inner, r, m, draw(st.floats(0, 1)))
            holes.append(ring[::-1] if draw(st.booleans()) else ring)
        return exterior, holes

    return build()


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(holed_layouts())
def test_area_centroid_and_projection_agree_with_shapely(layout):
    exterior, holes = layout
    p = fcgrasp.Polygon(exterior, holes=holes)
    shapely = ShapelyPolygon(exterior, holes)
    assert shapely.is_valid
    assert p.area == pytest.approx(shapely.area, rel=1e-9)
    scale = math.sqrt(shapely.area)
    np.testing.assert_allclose(p.centroid, [shapely.centroid.x, shapely.centroid.y], atol=1e-9 * scale)
    area, c = composite(exterior, holes)
    assert p.area == pytest.approx(area, rel=1e-9)
    np.testing.assert_allclose(p.centroid, c, atol=1e-9 * scale)
    assert p.rho == pytest.approx(max(np.hypot(*(np.asarray(exterior) - c).T)), rel=1e-9)
    assert p.perimeter == pytest.approx(shapely.length, rel=1e-12)
    # Projection considers every ring: the nearest boundary point and distance.
    rng = np.random.default_rng(len(exterior))
    lo, hi = np.min(exterior, axis=0), np.max(exterior, axis=0)
    points = lo + (hi - lo) * rng.random((30, 2))
    proj = p.project(points)
    boundary = shapely.boundary
    for q, got, d in zip(points, proj.points, proj.distances):
        expected = boundary.distance(Point(q))
        assert d == pytest.approx(expected, abs=1e-9 * scale)
        near = nearest_points(boundary, Point(q))[0]
        assert math.dist(got, (near.x, near.y)) <= 1e-7 * scale
    # Edge numbering: exterior first, then each hole; the ring of each projected edge
    # is the ring its point lies on.
    rings = [LinearRing(exterior)] + [LinearRing(h) for h in holes]
    for got, edge in zip(proj.points, proj.edges):
        ring = p.edge_rings[edge]
        assert rings[ring].distance(Point(got)) <= 1e-9 * scale


def test_perimeter_coordinates_run_over_the_exterior_then_each_hole():
    p = fcgrasp.Polygon(square(0, 0, 10), holes=[square(1, 1, 2), square(5, 5, 3)])
    # 40 + 8 + 12 = 60: hole 0 starts at 40 / 60, hole 1 at 48 / 60.
    points = fcgrasp.contacts_at(p, [0.0, 40 / 60, 41 / 60, 48 / 60, 59 / 60])
    np.testing.assert_allclose(points, [[0, 0], [1, 1], [2, 1], [5, 5], [5, 6]], atol=1e-12)
    a = fcgrasp.analyze(p, [[3, 2], [6, 8]])
    assert a.edges.tolist() == [5, 10]
    np.testing.assert_allclose(a.s, [(40 + 2 + 1) / 60, (48 + 6 + 2) / 60], rtol=1e-14)
    assert p.edge_rings.tolist() == [0] * 4 + [1] * 4 + [2] * 4


# --- contacts on holes -------------------------------------------------------------


def hole_wrenches(polygon, contacts, mu):
    """The primitive wrenches of ``contacts`` on ``polygon`` (shapely polygon) written
    from docs/conventions.md §3: the normal of each contact points into the material
    (found by stepping off the boundary), the torque about shapely's centroid over
    rho, the farthest exterior vertex."""
    c = np.array([polygon.centroid.x, polygon.centroid.y])
    rho = max(np.hypot(*(np.asarray(polygon.exterior.coords) - c).T))
    points, tangents, normals = [], [], []
    for q in contacts:
        ring = min([polygon.exterior, *polygon.interiors], key=lambda r: r.distance(Point(q)))
        coords = np.asarray(ring.coords)
        d = [LinearRing(coords[i:i + 2].tolist() + [coords[i].tolist()]).distance(Point(q)) for i in range(len(coords) - 1)]
        i = int(np.argmin(d))
        tau = (coords[i + 1] - coords[i]) / np.linalg.norm(coords[i + 1] - coords[i])
        n = np.array([-tau[1], tau[0]])
        if not polygon.contains(Point(q + 1e-6 * rho * n)):
            n = -n
        points.append(q)
        tangents.append(tau)
        normals.append(n)
    p, t, n = (np.asarray(x, dtype=float) for x in (points, tangents, normals))
    forces = np.stack([n + mu * t, n - mu * t], axis=1).reshape(-1, 2)
    at = np.repeat(p, 2, axis=0) - c
    torque = (at[:, 0] * forces[:, 1] - at[:, 1] * forces[:, 0]) / rho
    return np.vstack([forces[:, 0], forces[:, 1], torque]), n


def test_force_closure_of_grasps_on_holes_matches_the_lp():
    rng = np.random.default_rng(5)
    exterior = regular(0, 0, 10, 24)
    holes = [regular(-4, 0, 2.5, 7), regular(4, 1, 2, 5)]
    part = fcgrasp.Polygon(exterior, holes=holes)
    shapely = ShapelyPolygon(exterior, holes)
    agree = 0
    for trial in range(40):
        k = int(rng.integers(2, 5))
        s = rng.random(k)
        contacts = fcgrasp.contacts_at(part, s)
        mu = float(rng.choice([0.2, 0.5, 1.0]))
        a = fcgrasp.analyze(part, contacts, mu)
        w, normals = hole_wrenches(shapely, contacts, mu)
        np.testing.assert_allclose(a.normals, normals, atol=1e-9)
        np.testing.assert_allclose(fcgrasp.wrenches(part, contacts, mu), w, atol=1e-9)
        assert a.force_closure == lp_force_closure(w), (trial, s, mu)
        assert fcgrasp.is_force_closure(part, contacts, mu) == a.force_closure
        agree += a.force_closure
    assert 0 < agree < 40  # both verdicts were checked


def test_a_bore_grasped_from_inside_is_force_closure_and_the_batch_agrees():
    ring = fcgrasp.Polygon(regular(0, 0, 10, 64), holes=[regular(0, 0, 4, 6)])
    # Three fingers pressing outward at alternate sides of the hexagonal bore: the
    # mirror image of the hexagon's edge-midpoint grasp, force closure for mu > 0.
    mids = [(regular(0, 0, 4, 6)[i] + regular(0, 0, 4, 6)[(i + 1) % 6]) / 2 for i in (0, 2, 4)]
    a = fcgrasp.analyze(ring, mids, 0.3)
    assert a.force_closure and set(ring.edge_rings[a.edges]) == {1}
    for n, m in zip(a.normals, mids):
        assert np.dot(n, m) > 0.99 * np.linalg.norm(m)  # away from the bore's centre
    batch = fcgrasp.is_force_closure(ring, np.stack([mids, mids[::-1]]), 0.3)
    assert batch.tolist() == [True, True]
    assert not fcgrasp.is_force_closure(ring, mids, 0.0)
    assert fcgrasp.epsilon(ring, mids, 0.3) == pytest.approx(a.epsilon)
    regions = fcgrasp.contact_regions(ring, mids, 0.3)
    assert regions.radius > 0


def test_measured_points_snap_onto_the_nearest_ring():
    p = fcgrasp.Polygon(SQUARE4, holes=[square(1, 1, 2)])
    snapped = fcgrasp.snap_contacts(p, [[2.0, 1.05], [2.0, -0.02], [3.01, 2.5]], snap=0.1)
    np.testing.assert_allclose(snapped.points, [[2, 1], [2, 0], [3, 2.5]], atol=1e-12)
    assert snapped.edges.tolist() == [4, 0, 5]
    a = fcgrasp.analyze(p, [[2.0, 1.05], [2.0, 3.02], [3.01, 2.5]], snap=0.1)
    assert a.edges.tolist() == [4, 6, 5]


# --- approach ----------------------------------------------------------------------


def ring_part(bore=4.0):
    """A ring: a 96-gon of radius 10 (sides 0.65) around a 12-gon bore."""
    return fcgrasp.Polygon(regular(0, 0, 10, 96), holes=[regular(0, 0, bore, 12)])


def test_in_plane_fingers_cannot_reach_a_hole_but_fingers_from_above_can():
    part = ring_part()
    bore = [[4 * math.cos(math.pi / 12) * math.cos(a), 4 * math.cos(math.pi / 12) * math.sin(a)]
            for a in (math.pi / 12 * 1, math.pi / 12 * 9)]
    bore = fcgrasp.snap_contacts(part, bore, snap=1.0).points
    outside = fcgrasp.contacts_at(part, [0.1, 0.3])
    assert not fcgrasp.approachable(part, bore).any()
    assert fcgrasp.approachable(part, outside).all()
    # The bore's inscribed circle is 7.7 across: a disc finger of 7 fits, one of 8 does not.
    assert fcgrasp.approachable(part, bore, finger_width=7.0, approach="top").all()
    assert not fcgrasp.approachable(part, bore, finger_width=8.0, approach="top").any()
    assert fcgrasp.approachable(part, outside, finger_width=30.0, approach="top").all()
    with pytest.raises(fcgrasp.InvalidArgumentError, match="approach"):
        fcgrasp.approachable(part, bore, approach="side")


def test_a_ring_is_solved_from_inside_its_bore_with_fingers_from_above():
    # Its outer sides are shorter than twice the margin: only the bore holds fingers.
    part = ring_part()
    r = fcgrasp.solve(part, seed=3, objective="epsilon", approach="top", finger_width=1.0, edge_margin=0.4,
                      min_spacing=1.0)
    assert r.approach == "top" and r.force_closure
    assert set(part.edge_rings[r.edges]) == {1}
    assert r.approachable.all()
    # A finger wider than the bore, where the outside may hold fingers: none in the bore.
    wide = fcgrasp.solve(part, seed=3, objective="epsilon", approach="top", finger_width=9.0, edge_margin=0.3,
                         min_spacing=1.0)
    assert set(part.edge_rings[wide.edges]) == {0}
    assert wide.approachable.all()


def test_in_plane_solve_keeps_out_of_holes():
    part = fcgrasp.Polygon(SQUARE4, holes=[square(1, 1, 2)])
    r = fcgrasp.solve(part, seed=1)
    assert r.approach == "normal" and set(part.edge_rings[r.edges]) == {0} and r.force_closure


# --- inputs that carry holes ----------------------------------------------------------


def test_every_input_with_holes_gives_the_same_polygon(tmp_path):
    holed = ShapelyPolygon(SQUARE4, [square(0.5, 2.5, 1), square(2.5, 0.5, 1)])
    expected = fcgrasp.Polygon(SQUARE4, holes=[square(0.5, 2.5, 1), square(2.5, 0.5, 1)])
    geojson = {"type": "Polygon", "coordinates": [list(map(list, holed.exterior.coords)),
                                                  *[list(map(list, r.coords)) for r in holed.interiors]]}
    feature = {"type": "Feature", "geometry": geojson, "properties": {}}
    (tmp_path / "part.geojson").write_text(json.dumps(feature))
    (tmp_path / "part.json").write_text(json.dumps(expected.to_dict()))
    for given_ in (holed, geojson, feature, expected.to_dict(), fcgrasp.io.load_shape(tmp_path / "part.geojson"),
                   fcgrasp.io.load_shape(tmp_path / "part.json"), pickle.loads(pickle.dumps(expected)),
                   pickle.loads(pickle.dumps(expected._core))):
        p = fcgrasp.Polygon(given_)
        assert p.area == pytest.approx(holed.area, rel=1e-15)
        np.testing.assert_allclose(p.centroid, [holed.centroid.x, holed.centroid.y], rtol=1e-14)
        assert p.n_holes == 2
    # Holes given twice add up: the polygon's own and the keyword's.
    more = fcgrasp.Polygon(ShapelyPolygon(SQUARE4, [square(0.5, 2.5, 1)]), holes=[square(2.5, 0.5, 1)])
    assert more.area == expected.area
    assert repr(expected) == "Polygon(n_edges=12, holes=2, area=14, convex=False)"
    assert repr(fcgrasp.Polygon(SQUARE4)) == "Polygon(n_edges=4, area=16, convex=True)"
    svg = expected._repr_svg_()
    assert svg.count("<polygon") >= 3 and "2 holes" in svg


def test_images_with_holes_give_holed_polygons():
    picture = np.full((90, 160), 250, dtype=np.uint8)
    picture[10:70, 10:70] = 30  # 60 x 60 plate
    picture[30:50, 30:50] = 250  # 20 x 20 bore
    picture[20:50, 100:150] = 30  # 30 x 50 plate, no hole
    outline = fcgrasp.image_outlines(picture, invert=True, holes=True, tolerance=3.0)
    parts = fcgrasp.polygons_from_image(picture, invert=True, holes=True, tolerance=3.0)
    assert [p.n_holes for p in parts] == [1, 0]
    for got, o in zip(parts, outline):
        shapely = ShapelyPolygon(o.vertices, list(o.holes))
        assert got.area == pytest.approx(shapely.area, rel=1e-12)
    # Hand-derived: 3600 - 400 with the rounded corners the median filter leaves.
    assert parts[0].area == pytest.approx(3200.0, abs=8.0)
    one = fcgrasp.polygon_from_image(picture, invert=True, holes=True, tolerance=3.0)
    assert one.area == parts[0].area and one.n_holes == 1
    r = fcgrasp.solve(one, seed=2, approach="top", finger_width=4.0)
    assert r.force_closure and r.approachable.all()


def test_cli_solves_and_draws_a_holed_part(tmp_path, capsys):
    from fcgrasp.cli import main

    part = fcgrasp.Polygon(SQUARE4, holes=[square(1, 1, 2)])
    (tmp_path / "washer.json").write_text(json.dumps(part.to_dict()))
    out = tmp_path / "washer.png"
    assert main(["solve", str(tmp_path / "washer.json"), "--seed", "1", "--generations", "20", "--json",
                 "--plot", str(out)]) == 0
    result = json.loads(capsys.readouterr().out)
    assert result["force_closure"] is True and out.stat().st_size > 0
    assert main(["solve", str(tmp_path / "washer.json"), "--seed", "1", "--generations", "20", "--json",
                 "--approach", "top", "--finger-width", "0.5"]) == 0
    assert json.loads(capsys.readouterr().out)["settings"]["approach"] == "top"


def test_batch_reads_shapes_with_holes(tmp_path):
    part = fcgrasp.Polygon(SQUARE4, holes=[square(1, 1, 2)])
    lines = [json.dumps({"name": "washer", **part.to_dict()}), json.dumps({"name": "square"})]
    (tmp_path / "shapes.jsonl").write_text("\n".join(lines) + "\n")
    records = list(fcgrasp.batch.solve_dataset(tmp_path / "shapes.jsonl", seed=1, generations=20))
    assert [r["name"] for r in records] == ["washer", "square"]
    assert all(r["force_closure"] for r in records)
    # Polygons and shapely polygons with holes keep them on their way to the workers.
    shapely = ShapelyPolygon(SQUARE4, [square(1, 1, 2)])
    again = list(fcgrasp.batch.solve_dataset([part, shapely], seed=1, generations=20))
    direct = fcgrasp.solve(part, seed=fcgrasp.derive_seed(1, 0), generations=20)
    assert again[0]["contacts"] == direct.to_dict()["contacts"]
    assert again[1]["contacts"] == fcgrasp.solve(part, seed=fcgrasp.derive_seed(1, 1), generations=20).to_dict()["contacts"]


# --- bad input -----------------------------------------------------------------------


@pytest.mark.parametrize(
    "holes, message",
    [
        ([[[2, 0], [3, 1], [1, 1]]], r"edge 0 of the exterior and edge \d of hole 0 intersect .*strictly inside"),
        ([square(3, 1, 2)], r"of the exterior and edge \d of hole 0 intersect"),
        ([square(5, 5, 1)], "hole 0 lies outside the exterior"),
        ([square(0.5, 0.5, 1), square(1, 1, 1)], r"edge \d of hole 0 and edge \d of hole 1 intersect .*disjoint"),
        ([square(0.5, 0.5, 1), square(1.5, 1.5, 1)], r"of hole 0 and edge \d of hole 1 intersect"),  # touching corners
        ([square(0.5, 0.5, 3), square(1, 1, 1)], "hole 1 lies inside hole 0; holes must not be nested"),
        ([square(2.5, 2.5, 1), [[1, 1], [2, 2], [2, 1], [1, 2]]], "hole 1: edges 0 and 2 intersect"),
        ([[[1, 1], [2, 2], [3, 3]]], "hole 0: the polygon has zero area"),
        ([[[1, 1], [2, 1]]], "hole 0: a polygon needs at least 3"),
        ([[[1, 1], [np.nan, 2], [2, 1]]], "hole 0: vertex 1"),
        ([[[1, 1], [2, 1], [2, 1], [1, 2]]], "hole 0: edge 1 has zero length"),
    ],
)
def test_bad_holes_name_the_ring_and_the_edges(holes, message):
    with pytest.raises(fcgrasp.InvalidPolygonError, match=message):
        fcgrasp.Polygon(SQUARE4, holes=holes)


def test_bad_hole_arguments():
    with pytest.raises(fcgrasp.InvalidPolygonError, match="the exterior: edges 0 and 2 intersect"):
        fcgrasp.Polygon([[0, 0], [1, 1], [1, 0], [0, 1]], holes=[square(0.4, 0.1, 0.1)])
    with pytest.raises(fcgrasp.InvalidPolygonError, match=r"hole 0 must be an \(n, 2\) array"):
        fcgrasp.Polygon(SQUARE4, holes=[[1, 2, 3]])
    with pytest.raises(TypeError, match="holes must be a list"):
        fcgrasp.Polygon(SQUARE4, holes=3)
    with pytest.raises(TypeError):
        fcgrasp.Polygon(SQUARE4, holes=[["a", "b"]])
    assert fcgrasp.Polygon(SQUARE4, holes=[]).n_holes == 0


@settings(max_examples=300, deadline=None)
@given(st.lists(st.lists(st.tuples(st.floats(-5, 9, allow_nan=False), st.floats(-5, 9, allow_nan=False)),
                         min_size=0, max_size=6), min_size=1, max_size=3))
def test_random_holes_are_accepted_exactly_when_shapely_finds_them_valid_and_apart(holes):
    message = ""
    try:
        p = fcgrasp.Polygon(SQUARE4, holes=holes)
    except fcgrasp.InvalidPolygonError as err:
        message = str(err)
        assert message.startswith(("hole ", "edge ")) or "hole" in message
        accepted = False
    else:
        accepted = True
    rings = []
    for h in holes:
        pts = list(dict.fromkeys(map(tuple, h)))
        rings.append(h if len(pts) >= 3 else None)
    valid = all(r is not None for r in rings)
    if valid:
        shapes = [ShapelyPolygon(r) for r in rings]
        valid = all(s.is_valid and s.area > 1e-9 for s in shapes)
        valid = valid and all(LinearRing(r).is_simple for r in rings)
        outer = ShapelyPolygon(SQUARE4)
        valid = valid and all(outer.exterior.distance(s) > 0 and outer.contains(s) for s in shapes)
        valid = valid and all(a.distance(b) > 0 for i, a in enumerate(shapes) for b in shapes[i + 1:])
    if accepted:
        assert valid
        assert p.area == pytest.approx(ShapelyPolygon(SQUARE4, rings).area, rel=1e-9)
    elif valid:
        # Rejections of shapely-valid rings are the near-degenerate ones fcgrasp's
        # checks name: (nearly) zero area, a (nearly) collinear ring, a short edge.
        assert any(word in message for word in ("zero area", "zero length", "collinear")), message


def test_cli_image_with_holes_grips_a_washer_from_inside(tmp_path, capsys):
    from PIL import Image  # matplotlib's dependency

    from fcgrasp.cli import main

    picture = np.full((120, 120), 250, dtype=np.uint8)
    yy, xx = np.mgrid[:120, :120]
    r = np.hypot(xx - 60, yy - 60)
    picture[(r < 50) & (r > 22)] = 30  # a dark washer, bore 44 px across
    Image.fromarray(picture).save(tmp_path / "washer.png")
    code = main(["image", str(tmp_path / "washer.png"), "--invert", "--holes", "--approach", "top",
                 "--finger-width", "6", "--seed", "1", "--generations", "30", "--json",
                 "--plot", str(tmp_path / "washer_grasp.png")])
    captured = capsys.readouterr()
    assert code == 0, captured.err
    result = json.loads(captured.out)
    assert result["force_closure"] is True and all(result["approachable"])
    assert (tmp_path / "washer_grasp.png").stat().st_size > 0


def test_the_explorer_refuses_a_part_with_holes_by_name(tmp_path):
    from fcgrasp.explore import load_part

    (tmp_path / "washer.json").write_text(json.dumps(fcgrasp.Polygon(SQUARE4, holes=[square(1, 1, 2)]).to_dict()))
    with pytest.raises(fcgrasp.InvalidPolygonError, match=r"washer\.json: the part has 1 hole"):
        load_part(str(tmp_path / "washer.json"))
    assert load_part("square").vertices.shape == (4, 2)


extreme = st.one_of(st.floats(-10, 10), st.just(0.0), st.just(float("nan")), st.just(float("inf")),
                    st.just(1e300), st.just(1e-300), st.floats(allow_nan=True, allow_infinity=True))


@settings(max_examples=200, deadline=None)
@given(st.lists(st.tuples(extreme, extreme), min_size=0, max_size=6),
       st.lists(st.lists(st.tuples(extreme, extreme), min_size=0, max_size=6), min_size=0, max_size=3))
def test_arbitrary_rings_never_crash(exterior, holes):
    # Any input gives a polygon or an InvalidPolygonError, never another exception.
    try:
        p = fcgrasp.Polygon(exterior if exterior else np.zeros((0, 2)), holes=holes)
    except fcgrasp.InvalidPolygonError:
        return
    assert p.area > 0 and np.all(np.isfinite(p.centroid)) and p.rho > 0
    assert len(p.holes) == len(holes)


# --- results keep their holes ---------------------------------------------------------


def test_results_carry_their_holes_through_dicts_pickles_files_and_plots(tmp_path):
    pytest.importorskip("matplotlib")
    import fcgrasp.plot

    hole = square(1, 1, 2)
    part = fcgrasp.Polygon(SQUARE4, holes=[hole])
    analysis = fcgrasp.analyze(part, [[2, 0], [2, 4]])
    result = fcgrasp.solve(part, seed=1)
    for r in (analysis, result):
        assert len(r.holes) == 1
        np.testing.assert_array_equal(r.holes[0], np.array(hole, float))
        assert r.to_dict()["holes"] == [np.array(hole, float).tolist()]
        again = pickle.loads(pickle.dumps(r))
        np.testing.assert_array_equal(again.holes[0], r.holes[0])
        assert again.to_dict() == r.to_dict()
    # A simple polygon's results have none.
    assert fcgrasp.analyze(SQUARE4, [[2, 0], [2, 4]]).holes == []
    # Through a results file and back.
    path = fcgrasp.io.save_results([result], tmp_path / "holed.jsonl")
    np.testing.assert_array_equal(fcgrasp.io.load_results(path)[0].holes[0], r.holes[0])
    # The plot cuts the hole out without being told: one drawn ring more than a
    # simple part's picture.
    simple = fcgrasp.solve(SQUARE4, seed=1)
    lines_with = len(fcgrasp.plot.grasp(result).lines)
    lines_without = len(fcgrasp.plot.grasp(simple).lines)
    assert lines_with == lines_without + 1
    # The notebook picture draws it as well.
    assert result._repr_svg_().count("<polygon") == simple._repr_svg_().count("<polygon") + 1


def test_fingers_from_above_need_no_face_so_their_width_sets_no_edge_margin():
    # A washer flattened like a CAD circle: chords about 1 and 0.98 long, shorter than
    # a 4-wide finger. In the plane the default margin (half the width) leaves no
    # admissible point; from above the default is 5 % of the median edge, as without a
    # finger.
    outer, inner = regular(0, 0, 20, 128), regular(0, 0, 10, 64)
    washer = fcgrasp.Polygon(outer, holes=[inner])
    lengths = [np.hypot(*(np.roll(ring, -1, axis=0) - ring).T) for ring in (np.array(outer), np.array(inner))]
    median = float(np.median(np.concatenate(lengths)))
    r = fcgrasp.solve(washer, seed=2, approach="top", finger_width=4.0)
    assert r.edge_margin == pytest.approx(0.05 * median, rel=1e-12)
    assert r.force_closure and r.approachable.all()
    with pytest.raises(fcgrasp.InvalidArgumentError, match="edge_margin"):
        fcgrasp.solve(washer, seed=2, approach="normal", finger_width=4.0)


@pytest.mark.parametrize("holes, message", [
    (5, "holes must be a list of rings .* got int"),
    ("abc", "holes must be a list of rings .* got str"),
    ({"a": 1}, "holes must be a list of rings .* got dict"),
    ([[1, 1], [1, 3], [3, 3]], "looks like one ring of points: wrap it in a list"),
])
def test_malformed_holes_in_a_shape_file_name_the_file_and_the_fix(tmp_path, holes, message):
    path = tmp_path / "part.json"
    path.write_text(json.dumps({"vertices": SQUARE4, "holes": holes}))
    with pytest.raises(fcgrasp.InvalidPolygonError, match=message) as err:
        fcgrasp.io.load_shape(path)
    assert str(path) in str(err.value)
