"""What a new user trips over: shapes by name or dict, CLI input forms and messages, a closed pipe, the table's legend, a CLI flag for every solve setting."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

import fcgrasp
from fcgrasp.record import fields_of

SQUARE = [[0, 0], [1, 0], [1, 1], [0, 1]]


def run(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "fcgrasp", *args], capture_output=True, text=True, timeout=120)


def test_gallery_names_and_vertex_dicts_are_shapes_in_python():
    by_name = fcgrasp.solve("l_shape", seed=1, generations=3)
    by_array = fcgrasp.solve(fcgrasp.shapes.get("l_shape"), seed=1, generations=3)
    assert by_name.contacts.tolist() == by_array.contacts.tolist()
    by_dict = fcgrasp.solve({"vertices": SQUARE}, seed=1, generations=3)
    assert by_dict.contacts.tolist() == fcgrasp.solve(SQUARE, seed=1, generations=3).contacts.tolist()
    assert fcgrasp.analyze("square", [[0.5, 0], [0.5, 1]]).force_closure
    with pytest.raises(TypeError, match="gallery name.*load_shape"):
        fcgrasp.solve("part.json")


def test_unknown_option_suggests_the_closest_name():
    with pytest.raises(TypeError, match="did you mean `mu`"):
        fcgrasp.solve(SQUARE, friction=0.4)


def test_the_repr_names_the_attribute():
    r = fcgrasp.solve(SQUARE, seed=1, generations=2)
    assert "n_fingers=3" in repr(r) and r.n_fingers == 3


def test_cli_reads_a_bare_json_list_and_names_a_missing_file(tmp_path: Path):
    part = tmp_path / "part.json"
    part.write_text(json.dumps([[0, 0], [3, 0], [3, 1], [0, 1]]))
    out = run("solve", str(part), "--generations", "3", "--seed", "1")
    assert out.returncode == 0, out.stderr
    out = run("solve", str(tmp_path / "missing.json"))
    assert out.returncode == 2 and "no such file" in out.stderr, out.stderr


def test_a_closed_pipe_is_not_an_error(tmp_path: Path):
    part = tmp_path / "part.txt"
    part.write_text("0 0\n50 0\n50 20\n30 20\n30 60\n0 60\n")
    command = f'"{sys.executable}" -m fcgrasp solve "{part}" | head -4 > /dev/null; echo "${{PIPESTATUS[0]}}"'
    for _ in range(5):
        out = subprocess.run(["bash", "-c", command], capture_output=True, text=True, timeout=120)
        assert out.stdout.strip() == "0" and out.stderr == "", (out.stdout, out.stderr)


def test_the_table_has_a_legend():
    out = run("solve", "square", "--seed", "1", "--generations", "3")
    assert "count from 0" in out.stdout and "epsilon higher" in out.stdout and "lower" in out.stdout


@pytest.mark.parametrize("command", ["solve", "image", "batch"])
def test_every_solve_setting_has_a_flag(command):
    help_text = run(command, "--help").stdout
    names = [f.name for f in fields_of("SolveSettings")]
    assert {"finger_width", "finger_length", "approach"} <= set(names)
    missing = [n for n in names if f"--{n.replace('_', '-')}" not in help_text]
    assert not missing, f"{command} lacks {missing}"


def test_finger_flags_reach_the_solver():
    # The gallery's L is 2 x 3 units: a finger 0.25 wide and 0.5 long.
    out = run("solve", "l_shape", "--finger-width", "0.25", "--finger-length", "0.5", "--seed", "1",
              "--generations", "3", "--json")
    assert out.returncode == 0, out.stderr
    settings = json.loads(out.stdout)["settings"]
    assert settings["finger_width"] == 0.25 and settings["finger_length"] == 0.5
