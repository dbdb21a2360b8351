"""The `fcgrasp` command, run in a subprocess: output, JSON round trip, plots and exit codes."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import fcgrasp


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


def test_plot_is_written(tmp_path: Path):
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
def test_bad_input_exits_2_with_one_line(args, fragment):
    out = run(*args)
    assert out.returncode == 2
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1 and fragment in lines[0], out.stderr
    assert "Traceback" not in out.stderr


def test_bad_files_exit_2(tmp_path: Path):
    bowtie = tmp_path / "bowtie.txt"
    bowtie.write_text("0 0\n1 1\n1 0\n0 1\n")
    broken = tmp_path / "broken.json"
    broken.write_text("{not json")
    words = tmp_path / "words.txt"
    words.write_text("0 0\n1 x\n")
    for f, fragment in ((bowtie, "intersect"), (broken, "not valid JSON"), (words, "line 2")):
        out = run("solve", str(f))
        assert out.returncode == 2 and fragment in out.stderr and "Traceback" not in out.stderr


def test_help_has_examples():
    out = run("solve", "--help")
    assert out.returncode == 0 and "example" in out.stdout
