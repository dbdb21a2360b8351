"""One data model: every Python list of fields (stub, result records, batch columns, settings keywords, CLI flags) equals the core's declaration."""

from __future__ import annotations

import ast
import math
import pickle
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import fcgrasp
from fcgrasp import _core
from fcgrasp.batch import RESULT_FIELDS, _parquet_schema
from fcgrasp.io import ResultRecord
from fcgrasp.record import fields_of
from fcgrasp.synth import RESULT_COLUMNS, SETTINGS

from reference import SQUARE

STUB = Path(fcgrasp.__file__).with_name("_core.pyi")


def _stub_properties(class_name: str) -> list[str]:
    tree = ast.parse(STUB.read_text())
    cls = next(n for n in tree.body if isinstance(n, ast.ClassDef) and n.name == class_name)
    return [
        f.name
        for f in cls.body
        if isinstance(f, ast.FunctionDef) and any(getattr(d, "id", None) == "property" for d in f.decorator_list)
    ]


def _names(record: str) -> list[str]:
    return [f.name for f in fields_of(record)]


def test_the_stubs_list_the_cores_columns_in_order():
    assert [n for n in _stub_properties("GraspAnalysis") if n != "fitness"] == _names("GraspAnalysis")
    own = _names("Solution")[len(_names("GraspAnalysis")):]
    assert own == ["fitness", "history", "generations", "evaluations", "seed", "elapsed_s", "settings"]
    assert [n for n in _stub_properties("Solution") if n != "analysis"] == own
    assert _stub_properties("SolveSettings") == _names("SolveSettings")


def test_a_solution_holds_the_analysis_columns_then_its_own():
    analysis, solution = _names("GraspAnalysis"), _names("Solution")
    assert solution[: len(analysis)] == analysis
    assert len(set(solution)) == len(solution)


def test_result_fields_are_the_keys_of_to_dict_and_the_cores_columns():
    result = fcgrasp.solve(SQUARE, seed=2, generations=5)
    assert tuple(result.to_dict()) == RESULT_FIELDS == tuple(f.name for f in RESULT_COLUMNS)
    analysis = fcgrasp.analyze(SQUARE, [[0.5, 0], [0.5, 1]])
    assert list(analysis.to_dict()) == _names("GraspAnalysis")


def _same(a, b) -> bool:
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        a, b = np.asarray(a), np.asarray(b)
        return a.shape == b.shape and a.dtype.kind == b.dtype.kind and bool(
            np.all((a == b) | (np.isnan(a) & np.isnan(b)) if a.dtype.kind == "f" else a == b)
        )
    if isinstance(a, float) and isinstance(b, float):
        return a == b or (math.isnan(a) and math.isnan(b))
    return a == b


@pytest.mark.parametrize("contacts", [[[0.5, 0], [0.5, 1]], [[0.2, 0], [0.9, 1]], [[0.5, 0]]])
def test_a_record_read_back_gives_every_column_as_the_live_object_does(contacts):
    # Forces missing (no equilibrium), required friction inf, focus None: each kind's
    # JSON null comes back as the live object shows it.
    live = fcgrasp.analyze(SQUARE, contacts, mu=0.3)
    record = ResultRecord(live.to_dict())
    for name in _names("GraspAnalysis"):
        assert _same(getattr(record, name), getattr(live, name)), name


def test_a_solve_result_read_back_gives_every_column_as_the_live_result_does():
    live = fcgrasp.solve(SQUARE, seed=3, generations=5)
    record = ResultRecord(live.to_dict())
    for name in RESULT_FIELDS:
        assert _same(getattr(record, name), getattr(live, name)), name


def test_every_column_has_a_doc_and_the_properties_carry_it():
    for record in ("GraspAnalysis", "Solution", "SolveSettings", "QualityOptions"):
        for field in fields_of(record):
            assert len(field.doc) > 10, (record, field.name)
    for field in fields_of("GraspAnalysis"):
        assert getattr(_core.GraspAnalysis, field.name).__doc__.startswith(field.doc)
        assert getattr(fcgrasp.GraspResult, field.name).__doc__.startswith(field.doc)
    for field in fields_of("SolveSettings"):
        assert getattr(_core.SolveSettings, field.name).__doc__.startswith(field.doc)


def test_every_result_column_has_a_parquet_type_and_settings_are_json():
    pa = pytest.importorskip("pyarrow")
    schema = _parquet_schema(pa, ["index", "line", "name", "error", "run_seed", *RESULT_FIELDS])
    json_columns = [f.name for f in schema if (f.metadata or {}).get(b"fcgrasp.encoding") == b"json"]
    assert json_columns == ["settings"]
    assert schema.field("seed").type == pa.uint64()
    assert schema.field("edges").type == pa.list_(pa.int64())


def test_settings_take_every_declared_name_and_fill_the_rest_from_the_cores_defaults():
    defaults = _core.SolveSettings().to_dict()
    assert list(defaults) == [f.name for f in SETTINGS]
    again = _core.SolveSettings(**defaults)
    assert again.to_dict() == defaults
    changed = _core.SolveSettings(fingers=5, finger_width=0.25, approach="normal")
    assert (changed.fingers, changed.finger_width, changed.approach, changed.mu) == (5, 0.25, "normal", defaults["mu"])
    assert pickle.loads(pickle.dumps(changed)).to_dict() == changed.to_dict()


@pytest.mark.parametrize(
    ("wrong", "suggested"), [("populaton", "population"), ("friction", "mu"), ("finger_widht", "finger_width")]
)
def test_an_unknown_setting_is_a_type_error_suggesting_the_closest(wrong, suggested):
    with pytest.raises(TypeError, match=f"unknown option `{wrong}`; did you mean `{suggested}`"):
        fcgrasp.solve(SQUARE, **{wrong: 1})


def test_the_core_checks_the_ranges_python_passes_them_through():
    with pytest.raises(fcgrasp.InvalidArgumentError, match="`fingers`"):
        fcgrasp.solve(SQUARE, fingers=1)
    with pytest.raises(fcgrasp.InvalidArgumentError, match="`objective`"):
        fcgrasp.solve(SQUARE, objective="fastest")
    with pytest.raises(fcgrasp.InvalidArgumentError, match="`elite`"):
        fcgrasp.solve(SQUARE, population=4, elite=4)


def test_the_default_elite_is_the_cores_and_follows_the_population():
    assert fcgrasp.solve(SQUARE, seed=1, population=2, generations=2).settings["elite"] == 1
    assert fcgrasp.solve(SQUARE, seed=1, population=10, generations=2).settings["elite"] == 2


def test_the_cli_has_a_flag_for_every_setting():
    out = subprocess.run(
        [sys.executable, "-m", "fcgrasp", "solve", "--help"], capture_output=True, text=True, check=True
    ).stdout
    for field in SETTINGS:
        assert "--" + field.name.replace("_", "-") in out, field.name


def test_old_names_still_work_and_say_they_are_deprecated():
    analysis = fcgrasp.analyze(SQUARE, [[0.5, 0], [0.5, 1]])
    with pytest.warns(DeprecationWarning, match="paper_fitness"):
        assert analysis.fitness == analysis.paper_fitness
    from fcgrasp.batch import shape_seed

    with pytest.warns(DeprecationWarning, match="derive_seed"):
        assert shape_seed(5, 2) == fcgrasp.derive_seed(5, 2)
    from fcgrasp.analysis import analyze as old_analyze
    from fcgrasp.solve import solve as old_solve

    assert old_analyze is fcgrasp.analyze and old_solve is fcgrasp.solve
