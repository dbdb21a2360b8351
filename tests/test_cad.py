"""Parts from SVG and DXF drawings made here with svgelements and ezdxf; holes are kept as holes, never dropped; corrupt files give named errors."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from shapely.geometry import Polygon as ShapelyPolygon

import fcgrasp
from fcgrasp.cad import load_cad
from fcgrasp.cli import main
from fcgrasp.io import load_shape

ezdxf = pytest.importorskip("ezdxf")
svgelements = pytest.importorskip("svgelements")

SVG_HEAD = '<svg xmlns="http://www.w3.org/2000/svg"'


def write(tmp_path, name, text):
    path = tmp_path / name
    path.write_text(text)
    return path


def area(vertices):
    return ShapelyPolygon(vertices).area


def test_svg_rect_keeps_the_drawing_units(tmp_path):
    p = write(tmp_path, "plate.svg", f'{SVG_HEAD} width="40mm" height="20mm" viewBox="0 0 40 20">'
              '<rect x="0" y="0" width="40" height="20"/></svg>')
    shape = load_cad(p)
    assert shape.units == "mm" and shape.holes == () and shape.source == str(p)
    assert area(shape.vertices) == pytest.approx(800.0)
    # y is negated (SVG's y points down), so the part is not mirrored.
    np.testing.assert_allclose(ShapelyPolygon(shape.vertices).bounds, (0.0, -20.0, 40.0, 0.0), atol=1e-9)
    np.testing.assert_allclose(load_shape(p), shape.vertices)


def test_svg_curves_are_flattened_within_the_chordal_tolerance(tmp_path):
    # A circle of radius 10, and a path made with svgelements: a 20 x 10 box whose
    # top is a cubic Bezier and right side an arc.
    curve = svgelements.Path(
        svgelements.Move((100, 0)),
        svgelements.Line((100, 0), (120, 0)),
        svgelements.Arc(start=(120, 0), end=(120, 10), control=(125, 5)),
        svgelements.CubicBezier((120, 10), (115, 20), (105, 0), (100, 10)),
        svgelements.Close((100, 10), (100, 0)),
    )
    p = write(tmp_path, "curves.svg", f'{SVG_HEAD}><circle cx="0" cy="0" r="10"/><path d="{curve.d()}"/></svg>')
    shape = load_cad(p, tolerance=0.01)
    r = np.hypot(*shape.vertices.T)
    assert np.all(r <= 10 + 1e-9) and np.all(r >= 10 - 0.01 - 1e-9)
    # Inscribed polygon: area within perimeter x tolerance of pi r^2.
    assert area(shape.vertices) == pytest.approx(math.pi * 100, abs=2 * math.pi * 10 * 0.01)
    assert shape.others == 1  # the curved box is another part


def test_svg_nested_transforms_polygon_polyline_and_ellipse(tmp_path):
    p = write(tmp_path, "nested.svg", f'{SVG_HEAD}>'
              '<g transform="translate(10,5)"><g transform="scale(2)"><rect width="5" height="3"/></g></g>'
              '<polygon points="100,0 103,0 103,1"/>'
              '<polyline points="200,0 210,0 210,5"/>'
              '</svg>')
    shape = load_cad(p)
    np.testing.assert_allclose(ShapelyPolygon(shape.vertices).bounds, (10.0, -11.0, 20.0, -5.0), atol=1e-9)
    assert area(shape.vertices) == pytest.approx(60.0)
    assert shape.others == 1  # the triangle; the open polyline is no outline
    e = write(tmp_path, "ellipse.svg", f'{SVG_HEAD}><ellipse cx="0" cy="0" rx="20" ry="10"/></svg>')
    assert area(load_cad(e).vertices) == pytest.approx(math.pi * 200, rel=2e-3)


def test_svg_holes_are_returned_and_kept_as_holes(tmp_path):
    p = write(tmp_path, "ring.svg", f'{SVG_HEAD}><rect width="40" height="40"/>'
              '<rect x="10" y="10" width="20" height="10"/><circle cx="30" cy="30" r="4"/></svg>')
    shape = load_cad(p)
    assert len(shape.holes) == 2
    # Largest first: the 20 x 10 rectangle, then the disc.
    assert area(shape.holes[0]) == pytest.approx(200.0)
    holed = ShapelyPolygon(shape.vertices, list(shape.holes))
    assert holed.is_valid
    part = load_shape(p)
    assert part.n_holes == 2
    assert part.area == pytest.approx(holed.area, rel=1e-12)
    np.testing.assert_allclose(part.centroid, [holed.centroid.x, holed.centroid.y], rtol=1e-12)


@pytest.mark.parametrize("radius", [3.0, 5.5, 7.0, 8.0, 10.0, 12.5])
def test_svg_circles_of_any_radius_load_alone_and_as_holes(tmp_path, radius):
    # A flattened circle may end a rounding error away from where it started.
    alone = load_shape(write(tmp_path, "disc.svg", f'{SVG_HEAD} viewBox="0 0 40 40">'
                             f'<circle cx="20" cy="20" r="{radius}"/></svg>'))
    # Inscribed in the circle, within the chordal tolerance (0.1 % of the extent):
    # the area it misses is at most the tolerance times the circumference.
    def inscribed(ring, extent):
        missing = 1e-3 * extent * 2 * math.pi * radius
        return math.pi * radius**2 - missing < area(ring) < math.pi * radius**2

    assert inscribed(np.asarray(alone), 2 * radius * math.sqrt(2))
    holed = load_shape(write(tmp_path, "plate.svg", f'{SVG_HEAD} viewBox="0 0 40 40"><rect width="40" height="40"/>'
                             f'<circle cx="20" cy="20" r="{radius}"/></svg>'))
    assert holed.n_holes == 1 and inscribed(holed.holes[0], 40 * math.sqrt(2))
    assert holed.area == pytest.approx(1600.0 - area(holed.holes[0]), rel=1e-12)


def bulged_plate(path, units=4):
    """A 50 x 30 plate whose right side is a half circle (bulge 1), a bore of
    radius 3 at (10, 10) and a slot made of LINEs and an ARC."""
    doc = ezdxf.new(units=units)
    msp = doc.modelspace()
    msp.add_lwpolyline([(0, 0, 0), (50, 0, 1), (50, 30, 0), (0, 30, 0)], format="xyb", close=True)
    msp.add_circle((10, 10), 3)
    msp.add_line((30, 10), (40, 10))
    msp.add_line((40, 10), (40, 20))
    msp.add_arc((35, 20), 5, 0, 180)
    msp.add_line((30, 20), (30, 10))
    doc.saveas(path)
    return path


def test_dxf_bulges_circles_and_line_arc_chains(tmp_path):
    shape = load_cad(bulged_plate(tmp_path / "plate.dxf"), tolerance=0.005)
    assert shape.units == "mm"
    # Hand-derived: 50 x 30 plus a half disc of radius 15 (the bulge on the
    # right side, counter-clockwise, so outward).
    assert area(shape.vertices) == pytest.approx(1500 + math.pi * 225 / 2, abs=0.005 * 200)
    assert ShapelyPolygon(shape.vertices).bounds == pytest.approx((0.0, 0.0, 65.0, 30.0), abs=0.01)
    assert len(shape.holes) == 2
    areas = sorted(area(h) for h in shape.holes)
    # The bore, pi 3^2; the slot, 10 x 10 plus a half disc of radius 5.
    assert areas == pytest.approx([math.pi * 9, 100 + math.pi * 25 / 2], abs=0.005 * 40)
    # Hand-derived centroid of the holed plate: sum of the pieces' moments.
    pieces = [  # (area, cx, cy), holes negative
        (1500.0, 25.0, 15.0),
        (math.pi * 225 / 2, 50 + 4 * 15 / (3 * math.pi), 15.0),
        (-math.pi * 9, 10.0, 10.0),
        (-100.0, 35.0, 15.0),
        (-math.pi * 25 / 2, 35.0, 20 + 4 * 5 / (3 * math.pi)),
    ]
    total = sum(a for a, _, _ in pieces)
    expected = [sum(a * x for a, x, _ in pieces) / total, sum(a * y for a, _, y in pieces) / total]
    holed = ShapelyPolygon(shape.vertices, list(shape.holes))
    assert holed.area == pytest.approx(total, abs=0.5)
    np.testing.assert_allclose([holed.centroid.x, holed.centroid.y], expected, atol=0.01)


def test_dxf_units_and_closed_polyline(tmp_path):
    doc = ezdxf.new(units=1)
    doc.modelspace().add_polyline2d([(0, 0), (4, 0), (4, 2), (0, 2)], close=True)
    doc.saveas(tmp_path / "inch.dxf")
    shape = load_cad(tmp_path / "inch.dxf")
    assert shape.units == "in" and area(shape.vertices) == pytest.approx(8.0)
    assert fcgrasp.Polygon(load_shape(tmp_path / "inch.dxf")).area == pytest.approx(8.0)


def test_cli_solves_a_dxf_part(tmp_path, capsys):
    doc = ezdxf.new(units=4)
    doc.modelspace().add_lwpolyline([(0, 0), (30, 0), (30, 10), (0, 10)], close=True)
    doc.saveas(tmp_path / "bar.dxf")
    assert main(["solve", str(tmp_path / "bar.dxf"), "--seed", "1", "--generations", "20", "--json"]) == 0
    result = json.loads(capsys.readouterr().out)
    assert result["force_closure"] is True
    assert main(["solve", str(bulged_plate(tmp_path / "holed.dxf")), "--seed", "1", "--generations", "20",
                 "--json"]) == 0
    result = json.loads(capsys.readouterr().out)
    assert result["force_closure"] is True


@pytest.mark.parametrize(
    "name, text, message",
    [
        ("empty.svg", "", "the file is empty"),
        ("junk.svg", "<svg><rect", "not a readable SVG"),
        ("open.svg", f'{SVG_HEAD}><path d="M 0 0 L 10 0 L 10 5"/><line x1="0" y1="0" x2="5" y2="5"/></svg>',
         "no closed outline to take as the part"),
        ("nothing.svg", f"{SVG_HEAD}></svg>", "no closed outline .*0 shapes"),
        ("junk.dxf", "0\nSECTION\n2\nGARBAGE\n", "no closed outline|not a readable DXF"),
        ("text.dxf", "hello", "not a readable DXF"),
        ("empty.dxf", "", "the file is empty"),
    ],
)
def test_bad_drawings_name_the_file(tmp_path, name, text, message):
    p = write(tmp_path, name, text)
    with pytest.raises(fcgrasp.InvalidPolygonError, match=message) as info:
        load_cad(p)
    assert str(p) in str(info.value)


def test_dxf_with_only_open_lines(tmp_path):
    doc = ezdxf.new()
    doc.modelspace().add_line((0, 0), (1, 0))
    doc.modelspace().add_lwpolyline([(0, 0), (3, 0), (3, 1)])
    doc.saveas(tmp_path / "open.dxf")
    with pytest.raises(fcgrasp.InvalidPolygonError, match=r"open\.dxf: no closed outline .*2 open"):
        load_cad(tmp_path / "open.dxf")


def test_bad_arguments():
    with pytest.raises(fcgrasp.InvalidArgumentError, match="tolerance"):
        load_cad("x.svg", tolerance=-1.0)
    with pytest.raises(fcgrasp.InvalidArgumentError, match="not a .svg or .dxf"):
        load_cad("x.txt")
    with pytest.raises(FileNotFoundError):
        load_cad("no/such/file.dxf")


def test_holes_are_kept_not_dropped(tmp_path):
    # A 4 x 4 square with a 2 x 2 hole: 12, not 16.
    holed = ShapelyPolygon([(0, 0), (4, 0), (4, 4), (0, 4)], [[(1, 1), (3, 1), (3, 3), (1, 3)]])
    assert holed.area == 12.0
    assert fcgrasp.Polygon(holed).area == 12.0
    assert fcgrasp.Polygon(holed).n_holes == 1
    geojson = {"type": "Polygon", "coordinates": [list(map(list, holed.exterior.coords)),
                                                  list(map(list, holed.interiors[0].coords))]}
    (tmp_path / "holed.geojson").write_text(json.dumps(geojson))
    assert load_shape(tmp_path / "holed.geojson").area == 12.0
    assert fcgrasp.Polygon(geojson).area == 12.0
    # A shapely polygon without holes is still fine.
    assert fcgrasp.Polygon(ShapelyPolygon(holed.exterior)).area == 16.0


def valid_files(tmp_path_factory):
    d = tmp_path_factory.mktemp("cad")
    svg = (f'{SVG_HEAD} width="40mm"><rect width="40" height="20"/><circle cx="10" cy="10" r="4"/>'
           '<path d="M 25 5 L 35 5 A 5 5 0 0 1 25 5 Z"/></svg>').encode()
    return svg, bulged_plate(d / "seed.dxf").read_bytes()


@pytest.fixture(scope="module")
def seeds(tmp_path_factory):
    return valid_files(tmp_path_factory)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(data=st.data(), suffix=st.sampled_from([".svg", ".dxf"]))
def test_corrupt_drawings_give_named_errors_never_crashes(tmp_path, seeds, data, suffix):
    original = seeds[0] if suffix == ".svg" else seeds[1]
    kind = data.draw(st.sampled_from(["truncate", "flip", "splice", "random"]))
    if kind == "truncate":
        blob = original[: data.draw(st.integers(0, len(original)))]
    elif kind == "flip":
        blob = bytearray(original)
        for i in data.draw(st.lists(st.integers(0, len(blob) - 1), min_size=1, max_size=8)):
            blob[i] = data.draw(st.integers(0, 255))
        blob = bytes(blob)
    elif kind == "splice":
        i = data.draw(st.integers(0, len(original)))
        blob = original[:i] + data.draw(st.binary(max_size=40)) + original[i:]
    else:
        blob = data.draw(st.binary(max_size=300))
    path = tmp_path / f"fuzz{suffix}"
    path.write_bytes(blob)
    try:
        shape = load_cad(path)
    except fcgrasp.InvalidPolygonError as err:
        assert str(path) in str(err)
        return
    assert shape.vertices.ndim == 2 and shape.vertices.shape[1] == 2 and len(shape.vertices) >= 3
    assert np.all(np.isfinite(shape.vertices))
