"""Plots render to PNG with the Agg backend."""

from __future__ import annotations

from pathlib import Path

import numpy as np

import pytest

matplotlib = pytest.importorskip("matplotlib")
matplotlib.use("Agg")

import fcgrasp  # noqa: E402
import fcgrasp.plot  # noqa: E402
from reference import SQUARE  # noqa: E402


def _png(path: Path) -> bytes:
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    return data


def test_grasp_plot_of_a_result_and_an_analysis(tmp_path: Path):
    result = fcgrasp.solve(fcgrasp.shapes.get("trapezoid"), seed=4)
    ax = fcgrasp.plot.grasp(result)
    labels = {t.get_text() for t in ax.get_legend().get_texts()}
    assert {"object", "friction cone", "contacts", "centroid", "equilibrium forces"} <= labels
    assert "force closure" in ax.get_title()
    ax.figure.savefig(tmp_path / "result.png")
    assert len(_png(tmp_path / "result.png")) > 5_000
    analysis = fcgrasp.analyze(fcgrasp.shapes.get("square"), [[0.5, 0.0]], mu=0.3)
    ax = fcgrasp.plot.grasp(analysis)
    assert "NOT force closure" in ax.get_title()
    ax.figure.savefig(tmp_path / "analysis.png")
    _png(tmp_path / "analysis.png")


def test_convergence_plot_has_one_point_per_generation(tmp_path: Path):
    result = fcgrasp.solve(fcgrasp.shapes.get("circle"), seed=2, generations=30)
    ax = fcgrasp.plot.convergence(result)
    best = ax.get_lines()[0].get_ydata()
    assert len(best) == 31
    ax.figure.savefig(tmp_path / "convergence.png")
    _png(tmp_path / "convergence.png")


def test_legend_sits_below_the_axes_clear_of_the_object(tmp_path: Path):
    result = fcgrasp.solve(fcgrasp.shapes.get("l_shape"), seed=1)
    ax = fcgrasp.plot.grasp(result)
    ax.figure.savefig(tmp_path / "l.png")
    renderer = ax.figure.canvas.get_renderer()
    legend_box = ax.get_legend().get_window_extent(renderer)
    axes_box = ax.get_window_extent(renderer)
    assert legend_box.y1 <= axes_box.y0 + 1  # entirely below the plotting area
    texts = [t.get_text() for t in ax.texts if t.get_text()]
    assert sorted(texts) == ["0", "1", "2"]  # fingers are numbered from 0, as in the table and arrays


def test_fingers_at_one_point_share_a_label():
    square = fcgrasp.shapes.get("square")
    analysis = fcgrasp.analyze(square, [[0.5, 0.0], [0.5, 1.0], [0.5, 1.0]], mu=0.3)
    ax = fcgrasp.plot.grasp(analysis)
    assert sorted(t.get_text() for t in ax.texts if t.get_text()) == ["0", "1,2"]


def test_grasp_drawn_over_an_image_outline(tmp_path: Path):
    mask = np.zeros((120, 160), dtype=bool)
    mask[30:90, 40:130] = True
    outline = fcgrasp.image_outline(mask)
    result = fcgrasp.solve(outline.vertices, seed=2)
    ax = fcgrasp.plot.grasp(result, background=outline)
    images = ax.get_images()
    assert len(images) == 1 and tuple(images[0].get_extent()) == (0.0, 160.0, 0.0, 120.0)
    ax.figure.savefig(tmp_path / "overlay.png")
    assert len(_png(tmp_path / "overlay.png")) > 5_000
    with pytest.raises(ValueError, match="background"):
        fcgrasp.plot.grasp(result, background=np.zeros(5))


def test_figure6_has_paired_panels(tmp_path: Path):
    names = ["equilateral_triangle", "rectangle", "hexagon", "circle", "irregular"]
    results = fcgrasp.solve_many([fcgrasp.shapes.get(n) for n in names], seed=1)
    fig = fcgrasp.plot.figure6(results, names)
    titles = sorted(ax.get_title() for ax in fig.axes)
    assert [t[:3] for t in titles] == ["(a)", "(b)", "(c)", "(d)", "(e)", "(f)", "(g)", "(h)", "(i)", "(j)"]
    assert len(fig.legends) == 1
    fig.savefig(tmp_path / "figure6.png")
    assert len(_png(tmp_path / "figure6.png")) > 50_000
    with pytest.raises(ValueError):
        fcgrasp.plot.figure6(results, names[:2])


def test_nguyen_plot_labels_the_construction_and_a_failed_step(tmp_path: Path):
    ax = fcgrasp.plot.nguyen(SQUARE, fcgrasp.nguyen_grasp(SQUARE, [0, 1, 2, 3]))
    labels = {t.get_text() for t in ax.get_legend().get_texts()}
    assert {"object", "Π12", "Π34", "P12 P34", "sector C", "contacts", "back-projection"} <= labels
    assert "depth" in ax.get_title()
    ax.figure.savefig(tmp_path / "nguyen.png")
    _png(tmp_path / "nguyen.png")
    failed = fcgrasp.nguyen_grasp(SQUARE, [0, 2, 1, 3], pairing="given")
    ax = fcgrasp.plot.nguyen(SQUARE, failed)
    assert "step 1" in ax.get_title()
