"""One data model: every Python list of fields (stub, result records, batch columns, settings keywords, CLI flags) equals the core's declaration."""

from __future__ import annotations

import json
import math
import pickle
import subprocess
import sys

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import fcgrasp
from fcgrasp import _core
from fcgrasp.batch import RESULT_FIELDS, _parquet_schema
from fcgrasp.io import ResultRecord
from fcgrasp.record import fields_of
from fcgrasp.synth import RESULT_COLUMNS, SETTINGS

from reference import SQUARE, stub_properties

def _names(record: str) -> list[str]:
    return [f.name for f in fields_of(record)]


def test_the_stubs_list_the_cores_columns_in_order():
    assert [n for n in stub_properties("GraspAnalysis") if n != "fitness"] == _names("GraspAnalysis")
    own = _names("Solution")[len(_names("GraspAnalysis")):]
    assert own == ["fitness", "history", "generations", "evaluations", "seed", "elapsed_s", "alternatives", "settings"]
    assert [n for n in stub_properties("Solution") if n != "analysis"] == own
    assert stub_properties("SolveSettings") == _names("SolveSettings")
    assert stub_properties("ThreeForceEquilibrium") == _names("ThreeForceEquilibrium")
    assert stub_properties("NguyenGrasp") == _names("NguyenGrasp")
    assert [n for n in stub_properties("Alternative") if n != "analysis"] == _names("Alternative")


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
        if name != "alternatives":
            assert _same(getattr(record, name), getattr(live, name)), name


def test_alternatives_read_back_column_by_column():
    live = fcgrasp.solve(SQUARE, seed=3, generations=5, alternatives=2)
    record = ResultRecord(json.loads(json.dumps(live.to_dict())))
    assert len(live.alternatives) == len(record.alternatives) == 2
    for read, alternative in zip(record.alternatives, live.alternatives):
        for name in _names("Alternative"):
            assert _same(getattr(read, name), getattr(alternative, name)), name
        assert alternative.to_dict() == {k: v for k, v in read.to_dict().items() if k != "vertices"}


def test_every_column_has_a_doc_and_the_properties_carry_it():
    for record in ("GraspAnalysis", "Solution", "SolveSettings", "QualitySettings", "ThreeForceEquilibrium", "NguyenGrasp", "Alternative"):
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
    assert json_columns == ["alternatives", "settings"]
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


def test_the_defaults_are_the_papers_and_the_documented_ones():
    # The paper: 3 fingers, mu = 0.3, 100 generations, U_s = 1, U_d = 0.5; Q1's lambda
    # 0.1 of the edge; the GA operators as docs/algorithms.md describes them.
    assert _core.SolveSettings().to_dict() == {
        "fingers": 3, "mu": 0.3, "objective": "paper", "static_penalty": 1.0, "dynamic_penalty": 0.5,
        "margin_threshold": 0.1, "finger_extension": None, "finger_length": None, "finger_width": 0.0,
        "population": 100, "generations": 100, "crossover_rate": 0.9, "mutation_rate": 0.3,
        "mutation_scale": 0.1, "elite": None, "tournament": 3, "immigrant_rate": None,
        "stall_generations": None, "approach": None,
        # Limits resolved per polygon (docs/conventions.md §9); no alternatives unless asked.
        "min_spacing": None, "edge_margin": None, "alternatives": 0,
    }


def test_the_settings_reported_can_be_passed_back_to_repeat_the_run():
    first = fcgrasp.solve(SQUARE, seed=4, generations=8, finger_width=0.05)
    again = fcgrasp.solve(SQUARE, seed=first.seed, **first.settings)
    assert again.contacts.tolist() == first.contacts.tolist() and again.history.tolist() == first.history.tolist()


@pytest.mark.parametrize(("name", "value"), [("fingers", True), ("mu", False), ("objective", True)])
def test_the_core_refuses_a_bool_for_a_number_or_a_name(name, value):
    with pytest.raises(TypeError, match=name):
        _core.SolveSettings(**{name: value})


@pytest.mark.parametrize(("name", "value"), [("population", -1), ("finger_width", "wide"), ("elite", 2.5)])
def test_a_bad_value_for_the_core_names_its_setting(name, value):
    with pytest.raises((fcgrasp.InvalidArgumentError, TypeError), match=f"`{name}`"):
        _core.SolveSettings(**{name: value})


def test_a_flag_reaches_the_run():
    out = subprocess.run(
        [sys.executable, "-m", "fcgrasp", "solve", "square", "--seed", "1", "--generations", "3",
         "--finger-width", "0.1", "--approach", "normal", "--json"],
        capture_output=True, text=True, check=True,
    ).stdout
    import json

    settings = json.loads(out)["settings"]
    assert (settings["finger_width"], settings["approach"], settings["generations"]) == (0.1, "normal", 3)


def test_an_analysis_saved_before_paper_fitness_was_named_reads_back():
    data = fcgrasp.analyze(SQUARE, [[0.5, 0], [0.5, 1]]).to_dict()
    data["fitness"] = data.pop("paper_fitness")
    assert ResultRecord(data).paper_fitness == 0.0


def test_the_three_force_record_matches_its_hand_derived_case():
    # Concurrent forces at the square's centre: rank 2, a positive equilibrium.
    r = fcgrasp.three_force_equilibrium(
        [[0, 0], [2, 0], [2, 2], [0, 2]], [[1, 0], [0, 1.5], [2, 1.5]], [[0, 1], [1, -0.5], [-1, -0.5]]
    )
    d = r.to_dict()
    assert list(d) == _names("ThreeForceEquilibrium")
    assert (d["rank"], d["equilibrium"], d["origin_in_interior"], d["edges"]) == (2, True, True, [0, 3, 1])
    assert r.wrenches.shape == (3, 3) and r.directions.shape == (3, 2)


_ANY_VALUE = st.one_of(
    st.none(), st.booleans(), st.integers(min_value=-(2**70), max_value=2**70),
    st.floats(allow_nan=True, allow_infinity=True), st.text(max_size=8), st.lists(st.integers(), max_size=2),
)


@given(st.dictionaries(st.sampled_from([f.name for f in SETTINGS] + ["seed", "friction"]), _ANY_VALUE, max_size=4))
def test_any_settings_are_accepted_or_refused_with_a_named_error(options):
    # Straight to the core (no Python coercion): whatever arrives, the answer is
    # settings or a TypeError / InvalidArgumentError (a ValueError), never a panic.
    try:
        settings = _core.SolveSettings(**options)
    except (TypeError, ValueError) as err:
        assert str(err)
    else:
        assert set(settings.to_dict()) == {f.name for f in SETTINGS}


def test_nguyen_grasps_keep_their_view_and_pickle():
    # The unit square, bottom and right against top and left: the pinwheel of
    # docs/algorithms.md, contacts (3/4, 0), (1, 1/4), (1/4, 1), (0, 3/4).
    g = fcgrasp.nguyen_grasp(SQUARE, [0, 1, 2, 3], pairing="given")
    d = g.to_dict()
    assert list(d) == _names("NguyenGrasp")
    assert (d["ok"], d["failed_step"], d["reason"], d["pairing"]) == (True, None, None, [[0, 1], [2, 3]])
    assert g.pairing == ((0, 1), (2, 3)) and g.normals.shape == (4, 2) and g.sector12_directions.shape == (2, 2)
    np.testing.assert_allclose(g.contacts, [[0.75, 0], [1, 0.25], [0.25, 1], [0, 0.75]], atol=1e-5)
    copy = pickle.loads(pickle.dumps(g))
    assert copy.to_dict() == d and bool(copy)
    bad = fcgrasp.nguyen_grasp(SQUARE, [0, 2, 1, 3], pairing="given")
    assert (bad.ok, bad.failed_step, bad.contacts, bad.t) == (False, 1, None, None)
    assert bad.to_dict()["reason"].startswith("step 1:")
