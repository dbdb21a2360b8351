"""The `fcgrasp` command, run in a subprocess: output, JSON round trip, plots and exit codes."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import fcgrasp
import fcgrasp.io


def run(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "fcgrasp", *args], capture_output=True, text=True, timeout=120)


def test_solve_prints_a_table():
    out = run("solve", "square", "--seed", "3")
    assert out.returncode == 0, out.stderr
    assert "force closure      True" in out.stdout
    assert "seed = 3" in out.stdout


def test_solve_json_round_trip_matches_the_api():
    out = run("solve", "hexagon", "--seed", "11", "--fingers", "4", "--json")
    assert out.returncode == 0, out.stderr
    data = json.loads(out.stdout)
    direct = fcgrasp.solve(fcgrasp.shapes.get("hexagon"), fingers=4, seed=11)
    np.testing.assert_array_equal(np.array(data["contacts"]), direct.contacts)
    assert data["seed"] == 11 and data["force_closure"] == direct.force_closure


def test_solve_reads_files(tmp_path: Path):
    json_file = tmp_path / "part.json"
    json_file.write_text(json.dumps({"vertices": [[0, 0], [3, 0], [3, 1], [0, 1]]}))
    geojson = tmp_path / "part.geojson"
    geojson.write_text(json.dumps({"type": "Polygon", "coordinates": [[[0, 0], [3, 0], [3, 1], [0, 1], [0, 0]]]}))
    text = tmp_path / "part.txt"
    text.write_text("# x y\n0 0\n3 0\n3 1\n0,1\n")
    results = []
    for f in (json_file, geojson, text):
        out = run("solve", str(f), "--seed", "2", "--json")
        assert out.returncode == 0, out.stderr
        results.append(json.loads(out.stdout)["contacts"])
    assert results[0] == results[1] == results[2]


def test_solve_plot_writes_a_png(tmp_path: Path):
    target = tmp_path / "grasp.png"
    out = run("solve", "l_shape", "--seed", "1", "--plot", str(target))
    assert out.returncode == 0, out.stderr
    data = target.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 10_000


@pytest.mark.parametrize(
    "args, fragment",
    [
        (("solve", "blob"), "neither a file nor a gallery shape"),
        (("solve", "square", "--fingers", "40"), "fingers"),
        (("solve", "square", "--mu", "-1"), "mu"),
        (("solve", "square", "--mu", "0"), "needs at least 4 fingers"),
        (("solve", "square", "--population", "1"), "population"),
    ],
)
def test_bad_solve_arguments_exit_2_with_one_line(args, fragment):
    out = run(*args)
    assert out.returncode == 2
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1 and fragment in lines[0], out.stderr
    assert "Traceback" not in out.stderr


def test_bad_shape_files_exit_2_naming_the_problem(tmp_path: Path):
    bowtie = tmp_path / "bowtie.txt"
    bowtie.write_text("0 0\n1 1\n1 0\n0 1\n")
    broken = tmp_path / "broken.json"
    broken.write_text("{not json")
    words = tmp_path / "words.txt"
    words.write_text("0 0\n1 x\n")
    for f, fragment in ((bowtie, "intersect"), (broken, "not valid JSON"), (words, "line 2")):
        out = run("solve", str(f))
        assert out.returncode == 2 and fragment in out.stderr and "Traceback" not in out.stderr


def test_solve_help_has_an_example():
    out = run("solve", "--help")
    assert out.returncode == 0 and "example" in out.stdout


# ------------------------------------------------------------ images, demo, batch, results


def _png_ok(path: Path, min_size: int = 10_000) -> None:
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > min_size


def _photo(tmp_path: Path, name: str = "part.png", dark: bool = True) -> tuple[Path, np.ndarray]:
    """A 200 x 150 picture of a 100 x 60 rectangle (y up: x 50..150, y 40..100)."""
    plt = pytest.importorskip("matplotlib.pyplot")
    image = np.full((150, 200), 230 if dark else 30, dtype=np.uint8)
    image[150 - 100:150 - 40, 50:150] = 40 if dark else 220
    path = tmp_path / name
    plt.imsave(path, image, cmap="gray", vmin=0, vmax=255)
    return path, np.array([[50, 40], [150, 40], [150, 100], [50, 100]], dtype=float)


def _same_vertices(found, expected, within=1.5):
    found = np.asarray(found)
    assert len(found) == len(expected)
    for e in expected:
        assert np.hypot(*(found - e).T).min() <= within


def test_image_command_outlines_grasps_and_plots(tmp_path: Path):
    photo, rectangle = _photo(tmp_path)
    plot = tmp_path / "grasp.png"
    out = run("image", str(photo), "--invert", "--seed", "4", "--json", "--plot", str(plot))
    assert out.returncode == 0, out.stderr
    data = json.loads(out.stdout)
    _same_vertices(data["vertices"], rectangle)
    assert data["force_closure"] is True
    _png_ok(plot)
    table = run("image", str(photo), "--invert", "--seed", "4")
    assert table.returncode == 0 and "200 x 150 pixels" in table.stdout and "4 vertices" in table.stdout


def test_solve_accepts_an_image_and_image_options_only_for_images(tmp_path: Path):
    photo, rectangle = _photo(tmp_path, "bright.bmp", dark=False)
    out = run("solve", str(photo), "--seed", "1", "--max-vertices", "6", "--json")
    assert out.returncode == 0, out.stderr
    _same_vertices(json.loads(out.stdout)["vertices"], rectangle)
    bad = run("solve", "square", "--invert")
    assert bad.returncode == 2 and "image files only" in bad.stderr


@pytest.mark.parametrize(
    "make, fragment",
    [
        (lambda p: p / "missing.png", "missing.png"),
        (lambda p: (p / "junk.png").write_text("junk") and p / "junk.png", "not a PNG, JPEG or BMP"),
        (lambda p: (p / "blank.bmp").write_bytes(b"") or p / "blank.bmp", "empty"),
    ],
)
def test_image_command_bad_files(tmp_path: Path, make, fragment):
    out = run("image", str(make(tmp_path)))
    assert out.returncode == 2
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1 and fragment in lines[0] and "Traceback" not in out.stderr


def test_image_of_a_dark_object_without_invert_says_so(tmp_path: Path):
    photo, _ = _photo(tmp_path)
    out = run("image", str(photo))
    assert out.returncode == 2 and "--invert" in out.stderr


def test_solve_out_round_trips_through_load_result(tmp_path: Path):
    target = tmp_path / "result.json"
    out = run("solve", "pentagon", "--seed", "9", "--out", str(target))
    assert out.returncode == 0, out.stderr
    record = fcgrasp.io.load_result(target)
    direct = fcgrasp.solve(fcgrasp.shapes.get("pentagon"), seed=9)
    np.testing.assert_array_equal(record.contacts, direct.contacts)
    np.testing.assert_array_equal(record.history, direct.history)
    assert record.force_closure == direct.force_closure and record.seed == 9


def test_demo_writes_figure_6(tmp_path: Path):
    out = run("demo", "--out", str(tmp_path / "fig"), "--generations", "30")
    assert out.returncode == 0, out.stderr
    _png_ok(tmp_path / "fig" / "figure6.png", 50_000)
    records = fcgrasp.io.load_results(tmp_path / "fig" / "figure6.jsonl")
    assert [r.name for r in records] == ["equilateral_triangle", "rectangle", "hexagon", "circle", "irregular"]
    assert all(r.history.shape == (31, 2) for r in records)
    for name in ("equilateral_triangle", "circle"):
        assert name in out.stdout


def test_batch_solves_in_parallel_and_matches_solve_many(tmp_path: Path):
    shapes_file = tmp_path / "shapes.jsonl"
    lines = [{"name": "square"}, {"name": "mine", "vertices": [[0, 0], [3, 0], [3, 1], [0, 1]]}, {},
             {"type": "Polygon", "coordinates": [[[0, 0], [2, 0], [1, 2], [0, 0]]]}]
    lines[2] = {"vertices": fcgrasp.shapes.get("hexagon").tolist()}
    shapes_file.write_text("\n".join(json.dumps(x) for x in lines) + "\n\n")
    target = tmp_path / "results.jsonl"
    out = run("batch", str(shapes_file), "--out", str(target), "--seed", "7", "--threads", "2")
    assert out.returncode == 0, out.stderr
    assert "4 shapes solved" in out.stdout and "\r" not in out.stderr  # no progress bar off a terminal
    records = fcgrasp.io.load_results(target)
    assert [r.line for r in records] == [1, 2, 3, 4]
    # every record has a name: the input's, or None for a line without one
    assert records[0].name == "square" and records[1].name == "mine" and records[2].name is None
    polygons = [fcgrasp.shapes.get("square"), lines[1]["vertices"], lines[2]["vertices"], [[0, 0], [2, 0], [1, 2]]]
    direct = fcgrasp.solve_many(polygons, seed=7)
    for record, result in zip(records, direct):
        np.testing.assert_array_equal(record.contacts, result.contacts)
        assert record.seed == result.seed


def test_batch_chunks_give_the_same_results(tmp_path: Path):
    names = fcgrasp.shapes.names() * 3  # more shapes than one chunk
    shapes_file = tmp_path / "many.jsonl"
    shapes_file.write_text("".join(json.dumps({"name": n}) + "\n" for n in names))
    out = run("batch", str(shapes_file), "--out", "-", "--seed", "3", "--threads", "1", "--generations", "10")
    assert out.returncode == 0, out.stderr
    records = [json.loads(line) for line in out.stdout.splitlines()]
    direct = fcgrasp.solve_many([fcgrasp.shapes.get(n) for n in names], seed=3, generations=10)
    assert [r["contacts"] for r in records] == [d.contacts.tolist() for d in direct]


@pytest.mark.parametrize(
    "content, fragment",
    [
        ('{"name": "square"}\n{not json}\n', "line 2: not valid JSON"),
        ('{"name": "blob"}\n', "line 1: 'blob' is not a gallery shape"),
        ('{"vertices": [[0, 0], [1, 1], [1, 0], [0, 1]]}\n', "line 1: invalid polygon"),
        ('[1, 2]\n', "line 1: expected a JSON object"),
        ('{"size": 3}\n', 'line 1: expected "vertices" or a gallery "name"'),
        ('\n', "no shapes"),
    ],
)
def test_batch_bad_input_names_the_line(tmp_path: Path, content, fragment):
    shapes_file = tmp_path / "bad.jsonl"
    shapes_file.write_text(content)
    out = run("batch", str(shapes_file), "--out", str(tmp_path / "r.jsonl"))
    assert out.returncode == 2
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1 and fragment in lines[0], out.stderr


def test_batch_progress_bar_on_a_terminal(tmp_path: Path):
    pty = pytest.importorskip("pty")
    import os

    shapes_file = tmp_path / "shapes.jsonl"
    shapes_file.write_text('{"name": "square"}\n{"name": "hexagon"}\n')
    main_fd, child_fd = pty.openpty()
    proc = subprocess.run(
        [sys.executable, "-m", "fcgrasp", "batch", str(shapes_file), "--out", str(tmp_path / "r.jsonl")],
        stdout=subprocess.PIPE, stderr=child_fd, timeout=120,
    )
    os.close(child_fd)
    data = os.read(main_fd, 65536).decode()
    os.close(main_fd)
    assert proc.returncode == 0
    assert "2/2 shapes" in data and "[" in data


@pytest.mark.parametrize("command", ["solve", "image", "demo", "batch"])
def test_every_command_has_help_with_an_example(command):
    out = run(command, "--help")
    assert out.returncode == 0 and "example" in out.stdout and f"fcgrasp {command}" in out.stdout


@pytest.mark.parametrize(
    "args, fragment",
    [
        ((), "required"),
        (("frobnicate",), "invalid choice"),
        (("solve",), "SHAPE"),
        (("batch", "x.jsonl"), "--out"),
        (("solve", "square", "--fingers", "three"), "invalid int value"),
        (("demo", "--generations", "-1"), "generations"),
        (("batch", "missing.jsonl", "--out", "r.jsonl"), "missing.jsonl"),
    ],
)
def test_usage_errors_are_one_line_exit_2(args, fragment):
    out = run(*args)
    assert out.returncode == 2
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1 and fragment in lines[0] and "Traceback" not in out.stderr, out.stderr
