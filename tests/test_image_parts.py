"""Outlines of real photographs and random blobs stay simple; several parts and their holes come out of one picture."""

from __future__ import annotations

import numpy as np
import pytest
import shapely
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy import ndimage
from scipy.spatial import cKDTree
from shapely.geometry import Polygon as ShapelyPolygon

import fcgrasp

skimage_data = pytest.importorskip("skimage.data")


def grey(image):
    image = np.asarray(image)
    return image.mean(axis=2).astype(np.uint8) if image.ndim == 3 else image


# Sample pictures that scikit-image ships in its wheel: a silhouette, portraits, a
# pet, coins, text, a micrograph.
PHOTOS = ["horse", "camera", "coffee", "astronaut", "chelsea", "coins", "page", "rocket", "immunohistochemistry"]


def object_mask(image, threshold, invert):
    """The object pixels as polygon_from_image defines them (3 x 3 median, then
    the threshold), computed with SciPy."""
    smooth = ndimage.median_filter(image, size=3, mode="nearest")
    return (smooth <= threshold) if invert else (smooth > threshold)


def off_border(vertices, mask, tolerance):
    """Largest distance, beyond what the outline allows, from points along the
    polygon's edges to the nearest border pixel centre of the mask (object pixels
    with a background 8-neighbour, y up; SciPy's KD-tree). An edge stays within the
    tolerance of the border it replaces; cuts at pinches move that border by at most
    1.5 px; the fitted lines move half a pixel out, and a fitted vertex at most
    max(2 tolerance, 3) px from its breakpoint."""
    border = mask & ~ndimage.binary_erosion(mask, structure=np.ones((3, 3)), border_value=0)
    rows, cols = np.nonzero(border)
    tree = cKDTree(np.column_stack([cols + 0.5, mask.shape[0] - rows - 0.5]))
    v = np.asarray(vertices)
    t = np.linspace(0.0, 1.0, 9)[:, None, None]
    samples = (v[None] + t * (np.roll(v, -1, axis=0) - v)[None]).reshape(-1, 2)
    distance, _ = tree.query(samples)
    allowed = max(2 * tolerance, 3.0) + 2.0
    return float(distance.max() - allowed)


@pytest.mark.parametrize("name", PHOTOS)
@pytest.mark.parametrize("options", [{}, {"tolerance": 1.0}, {"max_vertices": 8}])
def test_real_pictures_outline_to_simple_polygons(name, options):
    image = grey(getattr(skimage_data, name)())
    for invert in (False, True):
        try:
            found = fcgrasp.image_outline(image, invert=invert, **options)
        except fcgrasp.InvalidImageError as err:
            # The one refusal allowed: the "object" is the whole background.
            assert "four image borders" in str(err)
            continue
        poly = ShapelyPolygon(found.vertices)
        assert poly.is_valid and poly.exterior.is_simple, name
        fcgrasp.Polygon(found.vertices)
        if "max_vertices" in options:
            assert len(found.vertices) <= options["max_vertices"]
        # The outline runs along the object's border.
        mask = object_mask(image, found.threshold, invert)
        assert off_border(found.vertices, mask, found.tolerance) <= 0.0, name


@pytest.mark.parametrize("name", PHOTOS)
def test_real_pictures_give_parts_with_valid_holes(name):
    image = grey(getattr(skimage_data, name)())
    invert = name in ("horse", "camera", "astronaut", "page")
    parts = fcgrasp.image_outlines(image, invert=invert, min_area=50, holes=True)
    assert parts
    pixels = [p.pixels for p in parts]
    assert pixels == sorted(pixels, reverse=True)
    for part in parts:
        geometry = ShapelyPolygon(part.vertices, list(part.holes))
        assert geometry.is_valid, (name, shapely.validation.explain_validity(geometry))
        assert part.pixels >= 50


def blob_mask(seed, size, sigma, level):
    """A random blobby mask: smoothed noise above a level."""
    noise = np.random.default_rng(seed).normal(size=(size, size))
    field = ndimage.gaussian_filter(noise, sigma)
    return field > level * field.std()


@settings(max_examples=250, deadline=None)
@given(
    seed=st.integers(0, 2**32 - 1),
    size=st.integers(16, 72),
    sigma=st.floats(0.6, 5.0),
    level=st.floats(-0.8, 0.8),
    tolerance=st.one_of(st.none(), st.floats(0.3, 10.0)),
    max_vertices=st.one_of(st.none(), st.integers(3, 12)),
)
def test_random_blobs_always_outline_to_simple_nested_rings(seed, size, sigma, level, tolerance, max_vertices):
    mask = blob_mask(seed, size, sigma, level)
    options = dict(tolerance=tolerance, max_vertices=max_vertices)
    try:
        vertices = fcgrasp.polygon_from_image(mask, **options)
    except fcgrasp.InvalidImageError as err:
        # Only a picture without an object to outline may be refused.
        assert any(s in str(err) for s in ("uniform", "too small", "four image borders", "no object")), err
        return
    assert ShapelyPolygon(vertices).is_valid
    if max_vertices is not None:
        assert len(vertices) <= max_vertices
    try:
        parts = fcgrasp.image_outlines(mask, min_area=1, holes=True, **options)
    except fcgrasp.InvalidImageError as err:
        assert "four image borders" in str(err), err
        return
    for part in parts:
        geometry = ShapelyPolygon(part.vertices, list(part.holes))
        assert geometry.is_valid, shapely.validation.explain_validity(geometry)
        if max_vertices is not None:
            assert len(part.vertices) <= max_vertices


def test_pinches_are_cut_and_the_larger_side_kept():
    # A 30 x 30 square and a 10 x 10 one joined only diagonally (a pinch that the
    # median filter keeps: each corner pixel has 5 object pixels of 9).
    mask = np.zeros((60, 80), dtype=bool)
    mask[10:40, 10:40] = True
    mask[40:50, 40:50] = True
    vertices = fcgrasp.polygon_from_image(mask)
    assert ShapelyPolygon(vertices).is_valid
    # The big square alone (y up: rows 10..40 are y 20..50).
    assert fcgrasp.Polygon(vertices).area == pytest.approx(900.0)
    np.testing.assert_allclose(fcgrasp.Polygon(vertices).centroid, [25.0, 35.0], atol=1e-9)
    parts = fcgrasp.image_outlines(mask, min_area=10)
    assert [round(fcgrasp.Polygon(p.vertices).area) for p in parts] == [900, 100]


def test_three_parts_come_largest_first_with_their_holes():
    picture = np.full((90, 160), 250, dtype=np.uint8)   # white paper
    picture[10:70, 10:70] = 20                          # 60 x 60 plate ...
    picture[30:50, 30:50] = 250                         # ... with a 20 x 20 bore
    picture[10:40, 90:150] = 20                         # 60 x 30 bar
    picture[55:80, 100:125] = 20                        # 25 x 25 block
    picture[82:85, 3:6] = 20                            # a speck
    parts = fcgrasp.image_outlines(picture, invert=True, min_area=50, holes=True)
    # The 3 x 3 median filter rounds each square's four corner pixels (and fills
    # the bore's four).
    assert [p.pixels for p in parts] == [3600 - 4 - 400 + 4, 1800 - 4, 625 - 4]
    assert [len(p.holes) for p in parts] == [1, 0, 0]
    plate = ShapelyPolygon(parts[0].vertices, list(parts[0].holes))
    # Hand-derived: 60 x 60 minus 20 x 20 = 3200, centred on the square's centre
    # (x 40, y 90 - 40 = 50); the bore spans x 30..50, y 40..60. The median filter
    # fills the bore's corner pixels, a 2-pixel chamfer that the default tolerance
    # (1.7 px) keeps; a 3 px tolerance gives the square bore.
    assert plate.area == pytest.approx(3200.0, abs=6.0)
    np.testing.assert_allclose([plate.centroid.x, plate.centroid.y], [40.0, 50.0], atol=0.05)
    assert ShapelyPolygon(parts[0].holes[0]).bounds == pytest.approx((30.0, 40.0, 50.0, 60.0))
    exact = fcgrasp.image_outlines(picture, invert=True, min_area=50, tolerance=3.0)[0]
    assert ShapelyPolygon(exact.vertices, list(exact.holes)).area == pytest.approx(3200.0)
    assert [ShapelyPolygon(p.vertices).area for p in parts[1:]] == pytest.approx([1800.0, 625.0])
    outer = fcgrasp.polygons_from_image(picture, invert=True, min_area=50)
    assert [fcgrasp.Polygon(v).area for v in outer] == pytest.approx([3600.0, 1800.0, 625.0])
    speck_too = fcgrasp.image_outlines(picture, invert=True, min_area=1, holes=False)
    assert len(speck_too) == 4 and all(p.holes == () for p in speck_too)


def test_parts_bad_input_is_named():
    mask = np.zeros((30, 30), dtype=bool)
    mask[5:10, 5:10] = True  # 25 pixels, 21 once the median filter rounds the corners
    with pytest.raises(fcgrasp.InvalidImageError, match=r"min_area = 100 pixels \(the largest has 21\)"):
        fcgrasp.image_outlines(mask, min_area=100)
    with pytest.raises(fcgrasp.InvalidArgumentError, match="min_area"):
        fcgrasp.image_outlines(mask, min_area=0)
    with pytest.raises(TypeError, match="min_area"):
        fcgrasp.image_outlines(mask, min_area=2.5)


def three_part_photo(path):
    """A PNG of three dark parts on white paper; the largest has a bore."""
    from PIL import Image  # matplotlib's dependency

    picture = np.full((90, 160), 250, dtype=np.uint8)
    picture[10:70, 10:70] = 20
    picture[30:50, 30:50] = 250
    picture[10:40, 90:150] = 20
    picture[55:80, 100:125] = 20
    Image.fromarray(picture).save(path)
    return path


def test_cli_image_all_grasps_every_part_on_one_picture(tmp_path, capsys):
    import json

    from fcgrasp.cli import main

    photo = three_part_photo(tmp_path / "tray.png")
    plot = tmp_path / "parts.png"
    code = main(["image", str(photo), "--invert", "--all", "--seed", "1", "--generations", "20",
                 "--json", "--plot", str(plot), "--out", str(tmp_path / "parts.jsonl")])
    captured = capsys.readouterr()
    assert code == 0, captured.err
    records = json.loads(captured.out)
    assert [r["part"] for r in records] == [0, 1, 2]
    assert [len(r["holes"]) for r in records] == [1, 0, 0]
    assert "part 0 has 1 hole, kept as holes" in captured.err
    assert all(r["force_closure"] for r in records)
    assert plot.stat().st_size > 0
    assert len((tmp_path / "parts.jsonl").read_text().splitlines()) == 3
    # The table form names each part.
    assert main(["image", str(photo), "--invert", "--all", "--seed", "1", "--generations", "5"]) == 0
    out = capsys.readouterr().out
    assert "3 parts" in out and "part 2: 621 pixels" in out
    assert main(["image", str(photo), "--invert", "--min-area", "5"]) == 2
    assert "--min-area applies with --all" in capsys.readouterr().err


def test_cli_batch_accepts_a_photo(tmp_path, capsys):
    import json

    from fcgrasp.cli import main

    photo = three_part_photo(tmp_path / "tray.png")
    out = tmp_path / "results.jsonl"
    code = main(["batch", str(photo), "--invert", "--min-area", "700", "--out", str(out), "--seed", "3",
                 "--generations", "10", "--quiet"])
    assert code == 0, capsys.readouterr().err
    records = [json.loads(line) for line in out.read_text().splitlines()]
    assert [r["name"] for r in records] == ["part 0", "part 1"]
    assert [r["pixels"] for r in records] == [3200, 1796]
    assert all(r["error"] is None for r in records)
    shapes = tmp_path / "shapes.jsonl"
    shapes.write_text('{"name": "square"}\n')
    assert main(["batch", str(shapes), "--invert", "--out", str(out)]) == 2
    assert "--invert applies to image files only" in capsys.readouterr().err
