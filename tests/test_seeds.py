"""Seeds and integer columns survive pandas (read_json, read_parquet), JavaScript-style doubles and Parquet, with error rows present; batch records carry the fields asked for."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

import fcgrasp
from fcgrasp.batch import NO_HISTORY, RESULT_FIELDS, read_records, solve_dataset, write_jsonl, write_parquet

SHAPES = [
    fcgrasp.shapes.get("l_shape"),
    [[0, 0], [1, 1], [1, 0], [0, 1]],  # invalid: an error row
    fcgrasp.shapes.get("hexagon"),
    fcgrasp.shapes.get("t_shape"),
]


@pytest.fixture(scope="module")
def records():
    return list(solve_dataset(SHAPES, seed=7191089600892374487, generations=5))


def test_derived_and_drawn_seeds_are_exact_as_doubles():
    rng = np.random.default_rng(0)
    for base in [0, 1, 2**53, 2**64 - 1, *rng.integers(0, 2**63, 50).tolist()]:
        for index in (0, 1, 999_999):
            s = fcgrasp.derive_seed(base, index)
            assert 0 <= s < 2**53 and int(float(s)) == s
    for _ in range(20):
        s = fcgrasp.solve(SHAPES[0], generations=1).seed
        assert s < 2**53 and json.loads(json.dumps(float(s))) == s


def _check_frame(frame, records):
    assert frame["error"].notna().tolist() == [r["error"] is not None for r in records]
    for column in ("seed", "n_fingers", "generations", "evaluations"):
        assert pd.api.types.is_integer_dtype(frame[column]), (column, frame[column].dtype)
    assert frame["seed"].tolist() == [r["seed"] for r in records]
    # Re-solving with a seed read back gives the same grasp.
    row = frame.iloc[2]
    again = fcgrasp.solve(SHAPES[2], seed=int(row["seed"]), generations=5)
    assert again.contacts.tolist() == records[2]["contacts"]


def test_seeds_round_trip_through_pandas_json(records, tmp_path: Path):
    path = write_jsonl(records, tmp_path / "res.jsonl")
    _check_frame(pd.read_json(path, lines=True), records)
    # A JavaScript reader holds every number as a double.
    for line, r in zip(path.read_text().splitlines(), records):
        as_double = json.loads(line, parse_int=float)
        assert int(as_double["seed"]) == r["seed"] == fcgrasp.derive_seed(7191089600892374487, r["index"])


def test_seeds_round_trip_through_parquet(records, tmp_path: Path):
    path = write_parquet(records, tmp_path / "res.parquet")
    _check_frame(pd.read_parquet(path), records)
    back = list(read_records(path))
    assert [r["seed"] for r in back] == [r["seed"] for r in records]


def test_error_rows_keep_integers(records):
    bad = records[1]
    assert bad["error"] and bad["force_closure"] is None
    assert bad["seed"] == fcgrasp.derive_seed(7191089600892374487, 1)
    assert (bad["n_fingers"], bad["generations"], bad["evaluations"]) == (3, 0, 0)


def test_fields_choose_the_record_columns(records):
    light = list(solve_dataset(SHAPES, seed=7191089600892374487, generations=5, fields=NO_HISTORY))
    assert "history" not in light[0] and set(NO_HISTORY) <= set(light[0])
    assert {k: v for k, v in records[0].items() if k not in ("history", "elapsed_s")} == {
        k: v for k, v in light[0].items() if k != "elapsed_s"
    }
    few = list(solve_dataset(SHAPES, seed=1, generations=5, fields=["seed", "epsilon"]))
    assert [k for k in few[0] if k in RESULT_FIELDS] == ["epsilon", "seed"] or set(few[0]) & set(RESULT_FIELDS) == {
        "seed",
        "epsilon",
    }
    assert set(few[0]) == {"index", "error", "run_seed", "seed", "epsilon"}
    with pytest.raises(fcgrasp.InvalidArgumentError, match="unknown field 'epsilom'"):
        solve_dataset(SHAPES, fields=["epsilom"])


def test_batch_no_history_and_fields_flags(tmp_path: Path):
    shapes = tmp_path / "shapes.jsonl"
    shapes.write_text("\n".join(json.dumps({"name": n}) for n in ("square", "hexagon")) + "\n")
    for flags, absent, present in [(["--no-history"], {"history"}, {"contacts", "seed"}),
                                   (["--fields", "seed,epsilon"], {"history", "contacts"}, {"seed", "epsilon"})]:
        out = tmp_path / "out.jsonl"
        run = subprocess.run([sys.executable, "-m", "fcgrasp", "batch", str(shapes), "--out", str(out), "--quiet",
                              "--generations", "3", *flags], capture_output=True, text=True, timeout=120)
        assert run.returncode == 0, run.stderr
        rows = [json.loads(line) for line in out.read_text().splitlines()]
        assert len(rows) == 2 and not (absent & set(rows[0])) and present <= set(rows[0])
