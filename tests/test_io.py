"""Shapes in and results out: fcgrasp.io reads shapes and writes/reads results as JSON."""

from __future__ import annotations

import json
import math
from pathlib import Path

import fcgrasp
import fcgrasp.io as fio
import numpy as np
import pytest


def test_result_round_trip_keeps_every_field(tmp_path: Path):
    result = fcgrasp.solve(fcgrasp.shapes.get("trapezoid"), fingers=4, seed=12)
    record = fio.load_result(fio.save_result(result, tmp_path / "r.json"))
    assert record.to_dict() == json.loads(json.dumps(result.to_dict()))
    for name in ("contacts", "normals", "forces", "vertices", "centroid", "t", "s", "margins", "history"):
        np.testing.assert_array_equal(getattr(record, name), getattr(result, name), err_msg=name)
    np.testing.assert_array_equal(record.edges, result.edges)
    assert record.edges.dtype.kind == "i"
    for name in ("force_closure", "equilibrium", "seed", "objective", "generations", "n_fingers", "mu"):
        assert getattr(record, name) == getattr(result, name), name
    for name in ("epsilon", "fitness", "rho", "required_friction", "q1"):
        assert getattr(record, name) == pytest.approx(getattr(result, name)), name
    assert record.settings == result.settings


def test_non_finite_values_come_back_as_nan_inf_or_none(tmp_path: Path):
    # one finger: no equilibrium, no forces, no focus, infinite required friction
    analysis = fcgrasp.analyze(fcgrasp.shapes.get("square"), [[0.5, 0.0]], mu=0.3)
    path = fio.save_result(analysis, tmp_path / "a.json")
    text = path.read_text()
    assert "NaN" not in text and "Infinity" not in text  # strict JSON
    record = fio.load_result(path)
    assert record.required_friction == math.inf == analysis.required_friction
    assert record.focus is None and np.isnan(record.forces).all() and record.forces.shape == (1, 2)
    assert math.isnan(record.q2) and math.isnan(analysis.q2)


def test_records_are_immutable_and_plot(tmp_path: Path):
    pytest.importorskip("matplotlib").use("Agg")
    import fcgrasp.plot

    result = fcgrasp.solve(fcgrasp.shapes.get("l_shape"), seed=1)
    record = fio.load_result(fio.save_result(result, tmp_path / "r.json"))
    with pytest.raises(AttributeError):
        record.fitness = 0.0
    with pytest.raises(AttributeError, match="no field"):
        _ = record.nonsense
    assert "ResultRecord(" in repr(record) and "fitness" in dir(record)
    ax = fcgrasp.plot.grasp(record)
    fcgrasp.plot.convergence(record)
    ax.figure.savefig(tmp_path / "record.png")
    assert (tmp_path / "record.png").read_bytes()[:4] == b"\x89PNG"


def test_json_lines_round_trip(tmp_path: Path):
    results = fcgrasp.solve_many([fcgrasp.shapes.get("square"), fcgrasp.shapes.get("octagon")], seed=4)
    path = fio.save_results(results, tmp_path / "r.jsonl")
    assert len(path.read_text().splitlines()) == 2
    records = fio.load_results(path)
    assert [r.to_dict() for r in records] == [json.loads(json.dumps(r.to_dict())) for r in results]


@pytest.mark.parametrize(
    "content, fragment",
    [("{broken", "not valid JSON"), ('{"contacts": []}', "missing vertices"), ("[1, 2]", "from a dict")],
)
def test_bad_result_files_raise_naming_the_problem_and_line(tmp_path: Path, content, fragment):
    path = tmp_path / "bad.json"
    path.write_text(content)
    with pytest.raises(fcgrasp.FcgraspError, match=fragment):
        fio.load_result(path)
    lines = tmp_path / "bad.jsonl"
    lines.write_text('{"vertices": [[0, 0]], "contacts": [], "mu": 0.3}\n' + content + "\n")
    with pytest.raises(fcgrasp.FcgraspError, match="line 2"):
        fio.load_results(lines)


def test_load_shape_reads_json_geojson_csv_and_gallery_names(tmp_path: Path):
    expected = [[0.0, 0.0], [3.0, 0.0], [3.0, 1.0], [0.0, 1.0]]
    (tmp_path / "a.json").write_text(json.dumps({"vertices": expected}))
    (tmp_path / "b.geojson").write_text(json.dumps(
        {"type": "Feature", "geometry": {"type": "Polygon", "coordinates": [expected + [expected[0]]]}}))
    (tmp_path / "c.csv").write_text("x,y\n".replace("x,y", "# x,y") + "\n".join(f"{x},{y}" for x, y in expected))
    for name in ("a.json", "b.geojson", "c.csv"):
        vertices = fio.load_shape(tmp_path / name)
        assert vertices[:4].tolist() == expected, name
    assert fio.load_shape("rectangle").tolist() == fcgrasp.shapes.get("rectangle").tolist()
    with pytest.raises(fcgrasp.FcgraspError, match="directory"):
        fio.load_shape(tmp_path)
    with pytest.raises(fcgrasp.InvalidArgumentError, match="image files only"):
        fio.load_shape(tmp_path / "a.json", invert=True)


def test_load_shape_reads_images(tmp_path: Path):
    plt = pytest.importorskip("matplotlib.pyplot")
    image = np.zeros((100, 120), dtype=np.uint8)
    image[20:60, 30:100] = 255  # rows 20..60 from the top: y from 40 to 80
    plt.imsave(tmp_path / "part.png", image, cmap="gray")
    vertices = fio.load_shape(tmp_path / "part.png")
    assert sorted(map(tuple, np.round(vertices, 6).tolist())) == [(30, 40), (30, 80), (100, 40), (100, 80)]


def test_result_records_and_error_records_pickle():
    import pickle

    result = fcgrasp.solve(fcgrasp.shapes.get("pentagon"), seed=3, generations=10)
    record = fio.ResultRecord({"line": 4, **result.to_dict()})
    copy = pickle.loads(pickle.dumps(record))
    assert copy.to_dict() == record.to_dict() and copy.line == 4
    np.testing.assert_array_equal(copy.history, result.history)
    failed = fio.ResultRecord({"index": 2, "error": "polygon 2: invalid polygon", "contacts": None})
    assert pickle.loads(pickle.dumps(failed)).error == "polygon 2: invalid polygon"
