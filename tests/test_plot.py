"""Plots render to PNG with the Agg backend."""

from __future__ import annotations

from pathlib import Path

import pytest

matplotlib = pytest.importorskip("matplotlib")
matplotlib.use("Agg")

import fcgrasp  # noqa: E402
import fcgrasp.plot  # noqa: E402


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


def test_convergence_plot(tmp_path: Path):
    result = fcgrasp.solve(fcgrasp.shapes.get("circle"), seed=2, generations=30)
    ax = fcgrasp.plot.convergence(result)
    best = ax.get_lines()[0].get_ydata()
    assert len(best) == 31
    ax.figure.savefig(tmp_path / "convergence.png")
    _png(tmp_path / "convergence.png")


def test_nguyen_construction_plot(tmp_path: Path):
    square = [[0, 0], [1, 0], [1, 1], [0, 1]]
    ax = fcgrasp.plot.nguyen(square, fcgrasp.nguyen_grasp(square, [0, 1, 2, 3]))
    labels = {t.get_text() for t in ax.get_legend().get_texts()}
    assert {"object", "Π12", "Π34", "P12 P34", "sector C", "contacts", "back-projection"} <= labels
    assert "depth" in ax.get_title()
    ax.figure.savefig(tmp_path / "nguyen.png")
    _png(tmp_path / "nguyen.png")
    failed = fcgrasp.nguyen_grasp(square, [0, 2, 1, 3], pairing="given")
    ax = fcgrasp.plot.nguyen(square, failed)
    assert "step 1" in ax.get_title()
