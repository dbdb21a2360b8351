"""Polygons from images: synthetic pictures drawn here give back the polygons they were drawn from."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import shapely
from shapely.geometry import Polygon as ShapelyPolygon

import fcgrasp
from reference import rotation

H, W = 240, 320


def draw(vertices, *, height=H, width=W, object_level=210, background=40, noise=0.0, supersample=1, seed=0):
    """A grey image of a polygon given in y-up pixel coordinates: each pixel's grey
    level mixes object and background by the share of its sub-pixel centres inside
    (shapely decides), plus Gaussian noise."""
    poly = ShapelyPolygon(vertices)
    s = supersample
    rows, cols = np.mgrid[0:height * s, 0:width * s]
    x = (cols + 0.5) / s
    y = height - (rows + 0.5) / s
    inside = shapely.contains_xy(poly, x.ravel(), y.ravel()).reshape(rows.shape)
    coverage = inside.reshape(height, s, width, s).mean(axis=(1, 3))
    image = background + (object_level - background) * coverage
    if noise:
        image = image + np.random.default_rng(seed).normal(0.0, noise, image.shape)
    return np.clip(np.rint(image), 0, 255).astype(np.uint8)


def rotated(vertices, degrees, centre):
    """The vertices turned CCW by ``degrees`` about ``centre``."""
    v = np.asarray(vertices, dtype=float) - centre
    return v @ rotation(math.radians(degrees)).T + centre


def assert_same_vertices(found, expected, within=1.5):
    found, expected = np.asarray(found), np.asarray(expected)
    assert len(found) == len(expected), f"{len(found)} vertices found, {len(expected)} expected:\n{found}"
    for e in expected:
        d = np.hypot(*(found - e).T).min()
        assert d <= within, f"no vertex within {within} px of {e} (nearest {d:.2f}):\n{found}"


RECTANGLE = [[80, 70], [240, 70], [240, 170], [80, 170]]
TRIANGLE = [[75, 65], [245, 85], [135, 185]]
L_SHAPE = [[85, 45], [235, 45], [235, 95], [140, 95], [140, 195], [85, 195]]
CENTRE = np.array([160.0, 120.0])


@pytest.mark.parametrize(
    "name, vertices",
    [
        ("rectangle", RECTANGLE),
        ("rectangle rotated 23 degrees", rotated(RECTANGLE, 23, CENTRE)),
        ("rectangle rotated 45 degrees", rotated(RECTANGLE, 45, CENTRE)),
        ("triangle", TRIANGLE),
        ("triangle rotated 71 degrees", rotated(TRIANGLE, 71, CENTRE)),
        ("L shape", L_SHAPE),
        ("L shape rotated 30 degrees", rotated(L_SHAPE, 30, CENTRE)),
    ],
)
@pytest.mark.parametrize("noise, supersample", [(0.0, 1), (0.0, 4), (25.0, 4), (45.0, 1)])
def test_drawn_polygons_come_back(name, vertices, noise, supersample):
    image = draw(vertices, noise=noise, supersample=supersample, seed=len(name))
    assert_same_vertices(fcgrasp.polygon_from_image(image), vertices)


@pytest.mark.parametrize("radius, noise", [(30, 0.0), (60, 0.0), (100, 0.0), (60, 30.0)])
def test_circle_area_within_2_percent(radius, noise):
    angles = np.linspace(0, 2 * np.pi, 720, endpoint=False)
    circle = CENTRE + radius * np.stack([np.cos(angles), np.sin(angles)], axis=1)
    image = draw(circle, noise=noise, supersample=4)
    vertices = fcgrasp.polygon_from_image(image)
    area = fcgrasp.Polygon(vertices).area
    assert abs(area / (math.pi * radius**2) - 1) < 0.02
    assert 8 <= len(vertices) <= 40


def test_dark_object_on_light_paper_needs_invert():
    image = 255 - draw(RECTANGLE)
    with pytest.raises(fcgrasp.InvalidImageError, match="invert=True"):
        fcgrasp.polygon_from_image(image)
    assert_same_vertices(fcgrasp.polygon_from_image(image, invert=True), RECTANGLE)


def test_largest_object_wins_and_holes_are_ignored():
    small = [[10, 10], [40, 10], [40, 40], [10, 40]]
    big = np.asarray(L_SHAPE, dtype=float) + [40, 0]
    image = np.maximum(draw(small), draw(big))
    hole = (slice(H - 180, H - 120), slice(135, 170))  # rows, columns inside the L's upright
    image[hole] = 40
    assert_same_vertices(fcgrasp.polygon_from_image(image), big)


def test_y_points_up_and_touching_the_border_is_fine():
    mask = np.zeros((100, 150), dtype=bool)
    mask[70:, :50] = True  # the bottom-left 30 x 50 corner of the picture
    assert_same_vertices(fcgrasp.polygon_from_image(mask), [[0, 0], [50, 0], [50, 30], [0, 30]], within=1e-6)


def test_float_images_and_threshold_in_their_own_scale():
    image = draw(RECTANGLE, object_level=180, background=60) / 255.0
    assert_same_vertices(fcgrasp.polygon_from_image(image), RECTANGLE)
    assert_same_vertices(fcgrasp.polygon_from_image(image, threshold=0.5), RECTANGLE)
    with pytest.raises(fcgrasp.InvalidImageError, match="no object"):
        fcgrasp.polygon_from_image(image, threshold=0.9)


def test_tolerance_and_max_vertices_bound_the_vertex_count():
    angles = np.linspace(0, 2 * np.pi, 720, endpoint=False)
    circle = CENTRE + 90 * np.stack([np.cos(angles), np.sin(angles)], axis=1)
    image = draw(circle, supersample=4)
    fine = fcgrasp.image_outline(image, tolerance=0.5)
    coarse = fcgrasp.image_outline(image, tolerance=6.0)
    assert len(fine.vertices) > len(coarse.vertices) >= 6
    capped = fcgrasp.image_outline(image, max_vertices=8)
    assert 3 <= len(capped.vertices) <= 8 and capped.tolerance > 1.0
    # the fewest segments: a regular octagon drawn big comes back as 8 vertices
    octagon = CENTRE + 100 * np.stack([np.cos(angles[::90]), np.sin(angles[::90])], axis=1)
    assert_same_vertices(fcgrasp.polygon_from_image(draw(octagon, supersample=4)), octagon)


def test_png_bmp_and_jpeg_files_give_back_the_drawn_triangle(tmp_path: Path):
    matplotlib = pytest.importorskip("matplotlib")
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    image = draw(rotated(TRIANGLE, 15, CENTRE), supersample=4)
    for suffix in ("png", "bmp", "jpg"):
        path = tmp_path / f"part.{suffix}"
        plt.imsave(path, image, cmap="gray", vmin=0, vmax=255)
        assert fcgrasp.read_image(path).shape == (H, W)
        assert_same_vertices(fcgrasp.polygon_from_image(path), rotated(TRIANGLE, 15, CENTRE))
        assert_same_vertices(fcgrasp.polygon_from_image(str(path)), rotated(TRIANGLE, 15, CENTRE))
        assert_same_vertices(fcgrasp.polygon_from_image(path.read_bytes()), rotated(TRIANGLE, 15, CENTRE))


@pytest.mark.parametrize(
    "image, error, fragment",
    [
        (np.full((50, 50), 128, dtype=np.uint8), fcgrasp.InvalidImageError, "uniform"),
        (np.zeros((50, 50), dtype=bool), fcgrasp.InvalidImageError, "uniform"),
        (np.zeros((0, 5)), fcgrasp.InvalidImageError, "empty"),
        (np.zeros((5, 5, 3), dtype=np.uint8), fcgrasp.InvalidImageError, "2D grey array"),
        (np.array([[0.0, np.nan]]), fcgrasp.InvalidImageError, "NaN"),
        (np.array([[0, 300]]), fcgrasp.InvalidImageError, r"\[0, 255\]"),
        (np.array([["a", "b"]]), TypeError, "dtype"),
    ],
)
def test_images_without_an_object_raise_clear_errors(image, error, fragment):
    with pytest.raises(error, match=fragment):
        fcgrasp.polygon_from_image(image)


def test_single_pixel_speck_is_no_object():
    image = np.zeros((40, 40), dtype=np.uint8)
    image[20, 20] = 255  # the median filter removes a single pixel
    with pytest.raises(fcgrasp.InvalidImageError, match="no object"):
        fcgrasp.polygon_from_image(image)


def test_bad_outline_arguments_name_the_argument():
    image = draw(RECTANGLE)
    with pytest.raises(fcgrasp.InvalidArgumentError, match="max_vertices"):
        fcgrasp.polygon_from_image(image, max_vertices=2)
    with pytest.raises(fcgrasp.InvalidArgumentError, match="tolerance"):
        fcgrasp.polygon_from_image(image, tolerance=-1)
    with pytest.raises(fcgrasp.InvalidArgumentError, match="threshold"):
        fcgrasp.polygon_from_image(image, threshold=256)
    with pytest.raises(TypeError):
        fcgrasp.polygon_from_image(image, threshold="high")


def test_missing_truncated_and_empty_files_raise_naming_the_file(tmp_path: Path):
    with pytest.raises(FileNotFoundError):
        fcgrasp.polygon_from_image(tmp_path / "nothing.png")
    text = tmp_path / "notes.png"
    text.write_text("not a picture")
    with pytest.raises(fcgrasp.InvalidImageError, match=r"notes\.png: not a PNG, JPEG or BMP"):
        fcgrasp.polygon_from_image(text)
    matplotlib = pytest.importorskip("matplotlib")
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    good = tmp_path / "good.png"
    plt.imsave(good, draw(RECTANGLE), cmap="gray")
    truncated = tmp_path / "truncated.png"
    truncated.write_bytes(good.read_bytes()[:300])
    with pytest.raises(fcgrasp.InvalidImageError, match=r"truncated\.png: cannot decode"):
        fcgrasp.polygon_from_image(truncated)
    empty = tmp_path / "empty.bmp"
    empty.write_bytes(b"")
    with pytest.raises(fcgrasp.InvalidImageError, match="empty"):
        fcgrasp.read_image(empty)
    with pytest.raises(IsADirectoryError):
        fcgrasp.read_image(tmp_path)


def test_outline_of_a_noisy_rotated_l_shape_solves_to_force_closure():
    vertices = fcgrasp.polygon_from_image(draw(rotated(L_SHAPE, 30, CENTRE), noise=20, supersample=4))
    result = fcgrasp.solve(vertices, seed=3)
    assert result.force_closure
