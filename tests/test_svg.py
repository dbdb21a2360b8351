"""Notebook pictures: the SVG of polygons and results (geometry checked in the picture's own pixels) and the PNG through matplotlib."""

from __future__ import annotations

import math
import sys
import xml.etree.ElementTree as ET

import numpy as np
import pytest

import fcgrasp

NS = {"s": "http://www.w3.org/2000/svg"}
SQUARE = [[0, 0], [1, 0], [1, 1], [0, 1]]


def _pts(element: ET.Element) -> np.ndarray:
    return np.array([[float(v) for v in p.split(",")] for p in element.get("points").split()])


def _labelled(root: ET.Element, tag: str, prefix: str) -> list[ET.Element]:
    out = []
    for el in root.iter(f"{{{NS['s']}}}{tag}"):
        title = el.find("s:title", NS)
        if title is not None and title.text.startswith(prefix):
            out.append(el)
    return out


@pytest.mark.parametrize("name", fcgrasp.shapes.names())
def test_polygon_svg_is_a_similarity_image_of_the_vertices(name):
    vertices = np.asarray(fcgrasp.shapes.get(name), dtype=float)
    root = ET.fromstring(fcgrasp.Polygon(vertices)._repr_svg_())
    (outline,) = _labelled(root, "polygon", "object")
    px = _pts(outline)
    assert px.shape == vertices.shape
    # px = (a x + b, -a y + c): one scale, y flipped (least squares, residual ~ rounding to 0.01 px).
    ones = np.ones(len(vertices))
    ax, res_x = np.linalg.lstsq(np.column_stack([vertices[:, 0], ones]), px[:, 0], rcond=None)[:2]
    ay, res_y = np.linalg.lstsq(np.column_stack([vertices[:, 1], ones]), px[:, 1], rcond=None)[:2]
    assert ax[0] > 0 and ay[0] < 0
    assert ax[0] == pytest.approx(-ay[0], rel=1e-3)
    assert np.max(np.abs(np.column_stack([vertices[:, 0], ones]) @ ax - px[:, 0])) < 0.02
    assert np.max(np.abs(np.column_stack([vertices[:, 1], ones]) @ ay - px[:, 1])) < 0.02
    width = float(root.get("width"))
    assert 0 <= px[:, 0].min() and px[:, 0].max() <= width


@pytest.mark.parametrize("mu", [0.0, 0.3, 1.0])
def test_analysis_svg_shows_each_contact_cone_and_force(mu):
    contacts = [[0.5, 0], [1, 0.5], [0.25, 1]] if mu else [[0.5, 0], [1, 0.5], [0.5, 1], [0, 0.5]]
    a = fcgrasp.analyze(SQUARE, contacts, mu=mu)
    root = ET.fromstring(a._repr_svg_())
    assert len(_labelled(root, "circle", "contact")) == len(contacts)
    cones = _labelled(root, "polyline", "friction cone")
    assert len(cones) == len(contacts)
    for cone in cones:
        left, apex, right = _pts(cone)
        u, v = left - apex, right - apex
        angle = math.acos(np.dot(u, v) / np.linalg.norm(u) / np.linalg.norm(v))
        assert angle == pytest.approx(2 * math.atan(mu), abs=2e-3)
    forces = np.asarray(a.forces)
    expected_arrows = int(np.sum(np.linalg.norm(forces, axis=1) > 1e-9)) if np.all(np.isfinite(forces)) else 0
    assert len(_labelled(root, "polyline", "equilibrium force")) == expected_arrows
    assert len(_labelled(root, "path", "focus")) == (a.focus is not None)
    caption = "".join(root.itertext())
    assert ("not force closure" in caption) == (not a.force_closure)


def test_force_arrows_point_along_the_forces():
    a = fcgrasp.analyze(SQUARE, [[0.5, 0], [0.5, 1]], mu=0.3)
    root = ET.fromstring(a._repr_svg_())
    for arrow, f in zip(_labelled(root, "polyline", "equilibrium force"), np.asarray(a.forces)):
        start, end = _pts(arrow)
        d = (end - start) * [1, -1]  # back to y up
        assert np.dot(d, f) / np.linalg.norm(d) / np.linalg.norm(f) == pytest.approx(1, abs=1e-3)


def test_result_svg_has_the_grasp_and_the_convergence_curve():
    r = fcgrasp.solve(fcgrasp.shapes.get("l_shape"), seed=1, generations=12)
    root = ET.fromstring(r._repr_svg_())
    (best,) = _labelled(root, "polyline", "best fitness")
    assert len(_pts(best)) == r.generations + 1
    # Best fitness never rises (elitism): the curve never goes up on screen (y down).
    assert np.all(np.diff(_pts(best)[:, 1]) >= -1e-9)
    assert len(_labelled(root, "circle", "contact")) == r.n_fingers


def test_nguyen_svg_success_and_failure():
    ok = fcgrasp.nguyen_grasp(SQUARE, [0, 1, 2, 3])
    root = ET.fromstring(ok._repr_svg_())
    assert len(_labelled(root, "circle", "contact")) == 4
    assert len(_labelled(root, "polygon", "Π")) == 2
    bad = fcgrasp.nguyen_grasp(SQUARE, [0, 2, 1, 3], pairing="given")
    text = "".join(ET.fromstring(bad._repr_svg_()).itertext())
    assert "fails at step 1" in text


def test_png_through_matplotlib_or_none_without_it(monkeypatch):
    pytest.importorskip("matplotlib")
    a = fcgrasp.analyze(SQUARE, [[0.5, 0], [0.5, 1]], mu=0.3)
    assert a._repr_png_()[:8] == b"\x89PNG\r\n\x1a\n"
    monkeypatch.setitem(sys.modules, "matplotlib", None)
    assert a._repr_png_() is None
    assert a._repr_svg_().startswith("<svg")


def test_register_gives_a_new_result_type_a_picture():
    class Regions:
        vertices = SQUARE
        regions = [np.array([[0.2, 0], [0.8, 0]]), np.array([[0.2, 1], [0.8, 1]])]

    fcgrasp.svg.register(Regions)
    root = ET.fromstring(Regions()._repr_svg_())
    assert len(_labelled(root, "polyline", "contact region")) == 2
    assert len(_labelled(root, "polygon", "object")) == 1


def _pixel_map(root: ET.Element, vertices: np.ndarray):
    """The picture's map from part coordinates to pixels, read off its outline."""
    (outline,) = _labelled(root, "polygon", "object")
    px = _pts(outline)
    ones = np.ones(len(vertices))
    ax = np.linalg.lstsq(np.column_stack([vertices[:, 0], ones]), px[:, 0], rcond=None)[0]
    ay = np.linalg.lstsq(np.column_stack([vertices[:, 1], ones]), px[:, 1], rcond=None)[0]
    return lambda p: np.array([ax[0] * p[0] + ax[1], ay[0] * p[1] + ay[1]])


def test_contact_regions_svg_draws_each_region_on_its_edge():
    # Two opposite fingers on the unit square at mu = 0.5: contacts (x1, 0), (x2, 1) are
    # force closure while |x2 - x1| < mu, so each region reaches r = mu / 2 either side.
    r = fcgrasp.contact_regions(SQUARE, [[0.5, 0], [0.5, 1]], mu=0.5)
    assert r.radius == pytest.approx(0.25, rel=1e-5)
    root = ET.fromstring(r._repr_svg_())
    to_px = _pixel_map(root, np.asarray(SQUARE, dtype=float))
    pieces = _labelled(root, "polyline", "contact region")
    assert len(pieces) == 2
    for piece, y in zip(pieces, [0.0, 1.0]):
        drawn = _pts(piece)
        expected = np.array([to_px([0.5 - r.radius, y]), to_px([0.5 + r.radius, y])])
        assert np.allclose(np.sort(drawn, axis=0), np.sort(expected, axis=0), atol=0.02)
    assert len(_labelled(root, "circle", "contact")) == 2


def test_antipodal_svg_draws_a_jaw_line_per_region():
    grasps = fcgrasp.antipodal_grasps(SQUARE)
    root = ET.fromstring(grasps._repr_svg_())
    lines = _labelled(root, "polyline", "region")
    assert len(lines) == min(20, len(grasps)) > 0
