"""fcgrasp.batch: datasets streamed in chunks, on the local cores and on a Dask LocalCluster
(same records, exactly), error records, seeds, pickling, JSONL and Parquet, the batch command."""

from __future__ import annotations

import itertools
import json
import math
import pickle
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import fcgrasp
from fcgrasp import _core
from fcgrasp.batch import (
    RESULT_FIELDS,
    read_records,
    solve_dataset,
    write_jsonl,
    write_parquet,
    write_records,
)
from reference import BOWTIE, SQUARE, rotation


def needs(module: str):
    """The optional package ``module`` (``fcgrasp[dask]``, ``fcgrasp[parquet]``), or skip."""
    return pytest.importorskip(module)


#: A small GA keeps the 2,000-shape runs to about a second of work.
SMALL = dict(population=20, generations=10)


def varied_shapes(n: int, seed: int = 20240601) -> list[np.ndarray]:
    """``n`` valid polygons: random convex ones (3-12 vertices on an ellipse), random
    star-shaped non-convex ones (5-15 spikes), and gallery shapes; all rotated, scaled
    and moved at random, every fourth one clockwise."""
    rng = np.random.default_rng(seed)
    gallery = [fcgrasp.shapes.get(name) for name in fcgrasp.shapes.names()]
    out = []
    for i in range(n):
        kind = i % 3
        if kind == 0:
            k = int(rng.integers(3, 13))
            angles = (np.arange(k) + rng.uniform(-0.3, 0.3, k)) * 2 * np.pi / k
            a, b = rng.uniform(0.5, 2.0, 2)
            vertices = np.column_stack([a * np.cos(angles), b * np.sin(angles)])
        elif kind == 1:
            k = int(rng.integers(5, 16))
            angles = (np.arange(k) + rng.uniform(-0.2, 0.2, k)) * 2 * np.pi / k
            radii = np.where(np.arange(k) % 2 == 0, 1.0, rng.uniform(0.3, 0.8, k))
            vertices = np.column_stack([radii * np.cos(angles), radii * np.sin(angles)])
        else:
            vertices = np.asarray(gallery[i % len(gallery)], dtype=float)
        rot = rotation(rng.uniform(0, 2 * np.pi))
        vertices = rng.uniform(0.1, 10.0) * vertices @ rot.T + rng.uniform(-5, 5, 2)
        out.append(vertices[::-1].copy() if i % 4 == 3 else vertices)
    return out


def without_elapsed(record: dict) -> dict:
    """Every field but the wall time, which differs between runs."""
    return {k: v for k, v in record.items() if k != "elapsed_s"}


@pytest.fixture(scope="module")
def client():
    """A LocalCluster of 2 worker processes with one thread each, closed after the module."""
    distributed = needs("distributed")
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None)
    dask_client = distributed.Client(cluster)
    try:
        yield dask_client
    finally:
        dask_client.close()
        cluster.close()


@pytest.fixture(scope="module")
def shapes_2000() -> list[np.ndarray]:
    return varied_shapes(2000)


@pytest.fixture(scope="module")
def local_2000(shapes_2000) -> list[dict]:
    return list(solve_dataset(shapes_2000, seed=11, **SMALL))


# ---------------------------------------------------------------- the cluster and the local path


def test_cluster_gives_the_local_records_exactly(client, shapes_2000, local_2000):
    assert sum(client.nthreads().values()) == 2 and len(client.nthreads()) == 2
    on_cluster = list(solve_dataset(shapes_2000, seed=11, client=client, chunk_size=97, **SMALL))
    assert len(on_cluster) == len(local_2000) == 2000
    assert [r["index"] for r in on_cluster] == list(range(2000))
    for mine, theirs in zip(on_cluster, local_2000):
        assert without_elapsed(mine) == without_elapsed(theirs), mine["index"]
    # the shapes are varied: many vertex counts, both approach settings, not all the same grasp
    assert len({len(r["vertices"]) for r in local_2000}) >= 10
    assert {r["settings"]["approach"] for r in local_2000} == {"none", "normal"}
    assert all(r["error"] is None and r["run_seed"] == 11 for r in on_cluster)
    assert sum(r["force_closure"] for r in on_cluster) > 1500


def test_records_equal_direct_solve_calls(shapes_2000, local_2000):
    for i in (0, 1, 2, 3, 97, 1000, 1999):
        direct = fcgrasp.solve(shapes_2000[i], seed=_core.derive_seed(11, i), **SMALL).to_dict()
        record = local_2000[i]
        assert record["seed"] == _core.derive_seed(11, i)
        assert without_elapsed(record) == {"index": i, "error": None, "run_seed": 11, **without_elapsed(direct)}


def test_result_fields_are_the_keys_of_to_dict():
    result = fcgrasp.solve(SQUARE, seed=1, **SMALL)
    assert tuple(result.to_dict()) == RESULT_FIELDS


@pytest.mark.parametrize("chunk_size", [1, 7, 1000])
def test_chunking_does_not_change_the_records(chunk_size):
    shapes = varied_shapes(60, seed=3)
    shapes[5], shapes[31] = BOWTIE, [[0, 0], [1, 0]]
    reference = [without_elapsed(r) for r in solve_dataset(shapes, seed=2**63 + 5, chunk_size=13, **SMALL)]
    records = [without_elapsed(r) for r in solve_dataset(shapes, seed=2**63 + 5, chunk_size=chunk_size, **SMALL)]
    assert records == reference
    assert [r["seed"] for r in records if r["error"] is None] == [
        _core.derive_seed(2**63 + 5, i) for i in range(60) if i not in (5, 31)
    ]


def test_threads_do_not_change_the_records():
    shapes = varied_shapes(40, seed=4)
    one = [without_elapsed(r) for r in solve_dataset(shapes, seed=8, threads=1, **SMALL)]
    two = [without_elapsed(r) for r in solve_dataset(shapes, seed=8, threads=2, chunk_size=9, **SMALL)]
    assert one == two


def test_without_a_seed_one_run_seed_is_drawn_and_reported():
    shapes = varied_shapes(12, seed=5)
    records = list(solve_dataset(shapes, chunk_size=5, **SMALL))
    run_seeds = {r["run_seed"] for r in records}
    assert len(run_seeds) == 1
    (run_seed,) = run_seeds
    assert [r["seed"] for r in records] == [_core.derive_seed(run_seed, i) for i in range(12)]
    again = [without_elapsed(r) for r in solve_dataset(shapes, seed=run_seed, chunk_size=3, **SMALL)]
    assert again == [without_elapsed(r) for r in records]


def test_derive_seed_is_solve_manys_seed():
    assert [fcgrasp.derive_seed(9, i) for i in range(5)] == [
        r.seed for r in fcgrasp.solve_many([SQUARE] * 5, seed=9, **SMALL)
    ]
    assert fcgrasp.derive_seed(2**64 - 1, 2**64 - 1) == _core.derive_seed(2**64 - 1, 2**64 - 1)


# ---------------------------------------------------------------- invalid shapes


INVALID = {
    3: (BOWTIE, "edges 0 and 2 intersect"),
    4: ([[0, 0], [1, 0], [np.nan, 1]], "vertex 2"),
    8: ([[0, 0], [1, 0]], "at least 3"),
    9: ("no_such_shape", "array of numbers"),
    10: ([[0, 0], [1, 0], [0]], "rectangular"),
    11: (None, "objects"),
    15: ([[0, 0], [1, 1], [2, 2]], "zero area"),
}


def mixed_shapes() -> list:
    shapes: list = varied_shapes(20, seed=6)
    for i, (shape, _) in INVALID.items():
        shapes[i] = shape
    return shapes


def check_error_records(records: list[dict], shapes: list) -> None:
    assert [r["index"] for r in records] == list(range(len(shapes)))
    for i, record in enumerate(records):
        if i in INVALID:
            assert record["error"].startswith(f"polygon {i}: ") and INVALID[i][1] in record["error"], record["error"]
            integers = {"seed": _core.derive_seed(21, i), "n_fingers": 3, "generations": 0, "evaluations": 0}
            assert all(record[key] is None for key in RESULT_FIELDS if key not in integers)
            assert {key: record[key] for key in integers} == integers
            assert record["run_seed"] == 21
        else:
            assert record["error"] is None
            direct = fcgrasp.solve(shapes[i], seed=_core.derive_seed(21, i), **SMALL)
            assert record["contacts"] == direct.contacts.tolist() and record["fitness"] == direct.fitness
    assert list(records[0]) == list(records[3]) == ["index", "error", "run_seed", *RESULT_FIELDS]


def test_invalid_shapes_give_error_records_and_the_run_goes_on():
    shapes = mixed_shapes()
    records = list(solve_dataset(shapes, seed=21, chunk_size=4, **SMALL))
    check_error_records(records, shapes)


def test_invalid_shapes_on_the_cluster(client):
    shapes = mixed_shapes()
    records = list(solve_dataset(shapes, seed=21, client=client, chunk_size=3, **SMALL))
    check_error_records(records, shapes)
    local = list(solve_dataset(shapes, seed=21, chunk_size=20, **SMALL))
    assert [without_elapsed(r) for r in records] == [without_elapsed(r) for r in local]


def test_every_kind_of_polygon_input_is_accepted():
    shapely = pytest.importorskip("shapely.geometry")
    shapes = [fcgrasp.Polygon(SQUARE), _core.Polygon(np.array(SQUARE)), shapely.Polygon(SQUARE), SQUARE,
              np.array(SQUARE, dtype=np.int32), tuple(map(tuple, SQUARE))]
    records = list(solve_dataset(shapes, seed=4, **SMALL))
    assert all(r["error"] is None for r in records)
    for i, record in enumerate(records):
        assert record["contacts"] == fcgrasp.solve(SQUARE, seed=_core.derive_seed(4, i), **SMALL).contacts.tolist()


def test_a_jsonl_file_with_bad_lines(tmp_path: Path):
    lines = [
        json.dumps({"name": "square"}),
        "",
        "{not json",
        json.dumps({"name": "part", "vertices": BOWTIE}),
        json.dumps({"name": "blob"}),
        json.dumps([1, 2]),
        json.dumps({"vertices": [[0, 0], [2, 0], [1, 2]]}),
        json.dumps({"type": "Polygon", "coordinates": [[[0, 0], [3, 0], [3, 1], [0, 1], [0, 0]]]}),
    ]
    path = tmp_path / "shapes.jsonl"
    path.write_text("\n".join(lines) + "\n")
    records = list(solve_dataset(path, seed=5, chunk_size=2, **SMALL))
    assert [(r["index"], r["line"], r["name"]) for r in records] == [
        (0, 1, "square"), (1, 3, None), (2, 4, "part"), (3, 5, "blob"), (4, 6, None), (5, 7, None), (6, 8, None)
    ]
    errors = {r["line"]: r["error"] for r in records if r["error"] is not None}
    where = f"{path}, line"
    assert errors[3].startswith(f"{where} 3: not valid JSON")
    assert errors[4].startswith(f"{where} 4: invalid polygon: edges 0 and 2 intersect")
    assert errors[5].startswith(f"{where} 5: 'blob' is not a gallery shape")
    assert errors[6].startswith(f"{where} 6: expected a JSON object")
    assert set(errors) == {3, 4, 5, 6}
    solved = {r["index"]: r for r in records if r["error"] is None}
    polygons = {0: fcgrasp.shapes.get("square"), 5: [[0, 0], [2, 0], [1, 2]], 6: [[0, 0], [3, 0], [3, 1], [0, 1]]}
    for i, vertices in polygons.items():
        direct = fcgrasp.solve(vertices, seed=_core.derive_seed(5, i), **SMALL)
        assert without_elapsed(solved[i]) == without_elapsed(
            {"index": i, "line": solved[i]["line"], "name": solved[i]["name"], "error": None, "run_seed": 5,
             **direct.to_dict()}
        )


# ---------------------------------------------------------------- streaming


class CountingShapes:
    """An endless iterable of squares that counts how many were taken."""

    def __init__(self) -> None:
        self.taken = 0

    def __iter__(self):
        while True:
            self.taken += 1
            yield SQUARE


def test_the_local_path_streams():
    source = CountingShapes()
    records = solve_dataset(source, seed=1, chunk_size=10, **SMALL)
    assert source.taken == 0  # nothing is read before the first record is asked for
    first = next(records)
    assert first["index"] == 0 and source.taken == 10
    rest = list(itertools.islice(records, 24))
    assert rest[-1]["index"] == 24 and source.taken == 30


def test_the_cluster_path_keeps_a_bounded_number_of_chunks_in_flight(client):
    source = CountingShapes()
    records = solve_dataset(source, seed=1, client=client, chunk_size=5, max_in_flight=3, **SMALL)
    taken = list(itertools.islice(records, 12))
    assert [r["index"] for r in taken] == list(range(12))
    # 12 records = 3 chunks yielded (the third in part); at most 3 more chunks were submitted
    assert 15 <= source.taken <= 15 + 3 * 5
    records.close()  # cancels what is still in flight; the client stays usable
    again = list(solve_dataset([SQUARE], seed=1, client=client, **SMALL))
    assert again[0]["contacts"] == taken[0]["contacts"]


def test_arguments_are_checked_before_any_work():
    source = CountingShapes()
    with pytest.raises(fcgrasp.InvalidArgumentError, match="fingers"):
        solve_dataset(source, fingers=40)
    with pytest.raises(fcgrasp.InvalidArgumentError, match="chunk_size"):
        solve_dataset(source, chunk_size=0)
    with pytest.raises(TypeError, match="dask.distributed.Client"):
        solve_dataset(source, client="tcp://127.0.0.1:8786")
    assert source.taken == 0


def test_a_directory_is_not_a_shapes_file(tmp_path: Path):
    with pytest.raises(fcgrasp.FcgraspError, match="directory"):
        solve_dataset(tmp_path)


def test_missing_optional_packages_are_named(monkeypatch, tmp_path: Path):
    monkeypatch.setitem(sys.modules, "distributed", None)
    with pytest.raises(ImportError, match=r"pip install fcgrasp\[dask\]"):
        solve_dataset([SQUARE], client=object())
    monkeypatch.setitem(sys.modules, "pyarrow", None)
    with pytest.raises(ImportError, match=r"pip install fcgrasp\[parquet\]"):
        write_parquet([], tmp_path / "r.parquet")


# ---------------------------------------------------------------- pickle


def assert_same_result(copy, original) -> None:
    assert type(copy) is type(original)
    assert copy.to_dict() == original.to_dict()
    for name in ("contacts", "normals", "forces", "vertices", "centroid", "t", "s", "margins", "history",
                 "edges", "approachable"):
        np.testing.assert_array_equal(getattr(copy, name), getattr(original, name), err_msg=name)
    for name in ("fitness", "paper_fitness", "epsilon", "signed_epsilon", "required_friction", "q1", "q2", "q3",
                 "focus_offset", "rho", "elapsed_s", "seed", "generations", "evaluations", "objective", "approach",
                 "force_closure", "equilibrium", "n_fingers", "mu"):
        a, b = getattr(copy, name), getattr(original, name)
        assert a == b or (isinstance(a, float) and math.isnan(a) and math.isnan(b)), name
    assert copy.settings == original.settings and repr(copy) == repr(original)


@pytest.mark.parametrize("protocol", [2, pickle.HIGHEST_PROTOCOL])
@pytest.mark.parametrize(
    "shape, options",
    [
        ("l_shape", dict(fingers=4, approach="normal", finger_width=0.05, stall_generations=5)),
        ("hexagon", dict(objective="epsilon", mu=0.5, immigrant_rate=0.2, finger_extension=2.0)),
        ("square", dict(fingers=2, finger_length=0.5)),  # Q2 is NaN for 2 fingers
    ],
)
def test_grasp_results_pickle_field_by_field(shape, options, protocol):
    result = fcgrasp.solve(fcgrasp.shapes.get(shape), seed=3, **SMALL, **options)
    copy = pickle.loads(pickle.dumps(result, protocol=protocol))
    assert_same_result(copy, result)
    assert copy.analysis.to_dict() == result.analysis.to_dict()
    # the copy is a live result: the same seed and settings solve to the same grasp
    again = fcgrasp.solve(fcgrasp.shapes.get(shape), seed=copy.seed, **SMALL, **options)
    assert again.to_dict()["contacts"] == copy.to_dict()["contacts"]


def test_an_analysis_without_forces_or_focus_pickles():
    analysis = fcgrasp.analyze(SQUARE, [[0.5, 0.0]], mu=0.3)  # one finger: no equilibrium
    copy = pickle.loads(pickle.dumps(analysis))
    assert copy.focus is None and math.isinf(copy.required_friction) and np.isnan(copy.forces).all()
    assert copy.to_dict() == analysis.to_dict() and repr(copy) == repr(analysis)


def test_polygons_and_core_settings_pickle():
    polygon = fcgrasp.Polygon([[0, 0], [2, 0], [2, 1], [0, 1], [0, 0]])
    core = _core.Polygon(np.array([[0.0, 0.0], [0.0, 1.0], [3.0, 0.0]]))
    for p in (polygon, core):
        copy = pickle.loads(pickle.dumps(p))
        np.testing.assert_array_equal(copy.vertices, p.vertices)
        assert (copy.area, copy.centroid.tolist(), copy.is_ccw) == (p.area, p.centroid.tolist(), p.is_ccw)
    from fcgrasp.synth import _settings

    core_settings = _settings(
        fingers=4, mu=0.0, objective="epsilon", population=30, generations=7, approach="none", finger_width=0.1
    )
    copy = pickle.loads(pickle.dumps(core_settings))
    assert copy.to_dict() == core_settings.to_dict()
    a = _core.solve(core, core_settings, 5)
    b = _core.solve(core, copy, 5)
    assert pickle.loads(pickle.dumps(a)).analysis.to_dict() == b.analysis.to_dict()
    assert pickle.loads(pickle.dumps(a)).to_dict() == a.to_dict()
    # The run resolves the objective's immigrant rate; the settings leave it open.
    assert copy.immigrant_rate is None and a.settings["immigrant_rate"] == 0.3


def test_a_broken_pickle_state_is_named():
    result = fcgrasp.solve(SQUARE, seed=1, **SMALL)
    _, (vertices, state) = result._solution.__reduce__()
    with pytest.raises(ValueError, match="missing"):
        _core._restore_solution(vertices, {})
    state["analysis"]["mu"] = "high"
    with pytest.raises(ValueError, match="analysis.mu"):
        _core._restore_solution(vertices, state)


# ---------------------------------------------------------------- output


@pytest.fixture(scope="module")
def records_with_errors() -> list[dict]:
    shapes = mixed_shapes()
    return list(solve_dataset(shapes, seed=21, chunk_size=6, **SMALL))


def test_records_with_errors_round_trip_through_jsonl(tmp_path: Path, records_with_errors):
    path = write_records(iter(records_with_errors), tmp_path / "grasps.jsonl")
    assert len(path.read_text().splitlines()) == len(records_with_errors)
    assert list(read_records(path)) == records_with_errors
    loaded = fcgrasp.io.load_results(path)  # the result reader accepts error records too
    assert [r.error for r in loaded] == [r["error"] for r in records_with_errors]
    np.testing.assert_array_equal(loaded[0].contacts, np.array(records_with_errors[0]["contacts"]))
    assert write_jsonl(records_with_errors[:2], tmp_path / "two.ndjson").read_text().count("\n") == 2


def test_parquet_has_one_row_per_shape(tmp_path: Path, records_with_errors):
    pa, pq = needs("pyarrow"), needs("pyarrow.parquet")
    path = write_records(iter(records_with_errors), tmp_path / "grasps.parquet")
    table = pq.read_table(path)
    assert table.num_rows == len(records_with_errors)
    assert table.column_names == list(records_with_errors[0])
    assert table.schema.field("seed").type == pa.uint64() and table.schema.field("force_closure").type == pa.bool_()
    for row, record in zip(table.to_pylist(), records_with_errors):
        for key in ("settings", "alternatives"):  # JSON text columns
            text = row.pop(key)
            assert (json.loads(text) if text is not None else None) == record[key]
        assert row == {k: v for k, v in record.items() if k not in ("settings", "alternatives")}
    assert all(record["seed"] < 2**53 for record in records_with_errors)  # exact as doubles (derive_seed)
    assert list(read_records(path)) == records_with_errors


def test_parquet_row_groups_and_consistent_columns(tmp_path: Path, records_with_errors):
    pq = needs("pyarrow.parquet")
    path = write_parquet(records_with_errors, tmp_path / "grasps.pq", rows_per_group=7)
    assert pq.ParquetFile(path).metadata.num_row_groups == math.ceil(len(records_with_errors) / 7)
    odd = [*records_with_errors[:2], {**records_with_errors[2], "colour": "red"}]
    with pytest.raises(fcgrasp.FcgraspError, match="colour"):
        write_parquet(odd, tmp_path / "odd.parquet")
    empty = write_parquet([], tmp_path / "empty.parquet")
    assert pq.read_table(empty).num_rows == 0 and list(read_records(empty)) == []


def test_results_and_the_gallery_write_as_records(tmp_path: Path):
    needs("pyarrow")
    results = fcgrasp.solve_many([SQUARE, fcgrasp.shapes.get("pentagon")], seed=2, **SMALL)
    path = write_records(results, tmp_path / "results.parquet")
    assert [r["contacts"] for r in read_records(path)] == [r.contacts.tolist() for r in results]


def test_unknown_suffix_is_refused(tmp_path: Path):
    with pytest.raises(fcgrasp.InvalidArgumentError, match="suffix"):
        write_records([], tmp_path / "grasps.csv")
    with pytest.raises(FileNotFoundError, match="none.jsonl"):
        read_records(tmp_path / "none.jsonl")


# ---------------------------------------------------------------- the batch command


def run(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "fcgrasp", *args], capture_output=True, text=True, timeout=180)


@pytest.fixture()
def shapes_file(tmp_path: Path) -> Path:
    lines = [{"name": "square"}, {"name": "bowtie", "vertices": BOWTIE}, {"name": "hexagon"},
             {"vertices": [[0, 0], [3, 0], [3, 1], [0, 1]]}, {"name": "l_shape"}]
    path = tmp_path / "shapes.jsonl"
    path.write_text("".join(json.dumps(line) + "\n" for line in lines) + "{oops\n")
    return path


def expected_records(shapes_file: Path) -> list[dict]:
    return [without_elapsed(r) for r in solve_dataset(shapes_file, seed=6, **SMALL)]


def test_batch_on_a_local_cluster_of_two_workers(tmp_path: Path, shapes_file: Path):
    needs("distributed"), needs("pyarrow")
    target = tmp_path / "results.parquet"
    out = run("batch", str(shapes_file), "--out", str(target), "--seed", "6", "--population", "20",
              "--generations", "10", "--workers", "2", "--chunk-size", "2", "--on-error", "record")
    assert out.returncode == 0, out.stderr
    assert "6 shapes solved" in out.stdout and "2 invalid" in out.stdout
    records = [without_elapsed(r) for r in read_records(target)]
    assert records == expected_records(shapes_file)
    assert [r["error"] is not None for r in records] == [False, True, False, False, False, True]


def test_batch_on_a_running_scheduler(client, tmp_path: Path, shapes_file: Path):
    address = client.scheduler.address
    out = run("batch", str(shapes_file), "--out", "-", "--seed", "6", "--population", "20", "--generations", "10",
              "--scheduler", address, "--on-error", "record")
    assert out.returncode == 0, out.stderr
    records = [without_elapsed(json.loads(line)) for line in out.stdout.splitlines()]
    assert records == expected_records(shapes_file)


def test_batch_stops_at_a_bad_line_by_default(tmp_path: Path, shapes_file: Path):
    needs("distributed")
    target = tmp_path / "results.jsonl"
    out = run("batch", str(shapes_file), "--out", str(target), "--workers", "2")
    assert out.returncode == 2 and not target.exists()
    assert out.stderr.strip().splitlines() == [
        f"fcgrasp: error: {shapes_file}, line 2: invalid polygon: edges 0 and 2 intersect; "
        "the polygon must be simple (no crossing or touching edges)"
    ]


@pytest.mark.parametrize(
    "extra, fragment",
    [
        (("--chunk-size", "0"), "chunk_size"),
        (("--workers", "0"), "workers"),
        (("--threads", "0"), "threads"),
        (("--workers", "2", "--scheduler", "tcp://127.0.0.1:1"), "not allowed with"),
        (("--on-error", "skip"), "invalid choice"),
    ],
)
def test_batch_bad_options_exit_2(tmp_path: Path, shapes_file: Path, extra, fragment):
    out = run("batch", str(shapes_file), "--out", str(tmp_path / "r.jsonl"), "--on-error", "record", *extra)
    assert out.returncode == 2
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1 and fragment in lines[0] and "Traceback" not in out.stderr, out.stderr
