"""A catalogue of bad inputs to every public function and the CLI: each raises the
right exception with a message naming the problem; and extreme but valid inputs work."""

from __future__ import annotations

import math
import subprocess
import sys

import numpy as np
import pytest

import fcgrasp
from fcgrasp import InvalidArgumentError as Arg
from fcgrasp import InvalidContactError as Contact
from fcgrasp import InvalidPolygonError as Poly
from fcgrasp.batch import solve_dataset, write_parquet, write_records
from reference import BOWTIE, SQUARE

GOOD = [[0.5, 0.0], [0.5, 1.0]]

fc = fcgrasp.is_force_closure


def _corrupt_png() -> str:
    import tempfile
    from pathlib import Path

    path = Path(tempfile.mkdtemp()) / "corrupt.png"
    path.write_bytes(b"\x89PNG\r\n\x1a\n" + b"not really a png" * 4)
    return str(path)


CASES = [
    # --- polygons: shapes and types
    ("(n,3) vertices", lambda: fcgrasp.Polygon([[0, 0, 0], [1, 0, 0], [0, 1, 0]]), Poly, "(n, 2)"),
    ("1-D vertices", lambda: fcgrasp.Polygon([0, 1, 2, 3]), Poly, "(n, 2)"),
    ("empty list", lambda: fcgrasp.Polygon([]), Poly, "(n, 2)"),
    ("(0,2) array", lambda: fcgrasp.Polygon(np.zeros((0, 2))), Poly, "at least 3"),
    ("ragged list", lambda: fcgrasp.Polygon([[0, 0], [1, 0], [0]]), Poly, "rectangular"),
    ("strings", lambda: fcgrasp.Polygon([["a", "b"], ["c", "d"], ["e", "f"]]), TypeError, "real numbers"),
    ("a string", lambda: fcgrasp.Polygon("no_such_shape"), TypeError, "array of numbers"),
    ("objects", lambda: fcgrasp.Polygon(np.array([[0, 0], [1, None], [0, 1]], dtype=object)), TypeError, "objects"),
    ("complex", lambda: fcgrasp.Polygon(np.array(SQUARE, dtype=complex)), TypeError, "complex"),
    ("booleans", lambda: fcgrasp.Polygon(np.ones((4, 2), dtype=bool)), TypeError, "bool"),
    ("a dict", lambda: fcgrasp.Polygon({"x": 1}), TypeError, "objects"),
    ("None", lambda: fcgrasp.Polygon(None), TypeError, "objects"),
    # --- polygons: values
    ("NaN vertex", lambda: fcgrasp.Polygon([[0, 0], [1, 0], [np.nan, 1]]), Poly, "vertex 2"),
    ("inf vertex", lambda: fcgrasp.Polygon([[0, 0], [np.inf, 0], [0, 1]]), Poly, "vertex 1"),
    ("huge vertex", lambda: fcgrasp.Polygon([[0, 0], [1e120, 0], [0, 1]]), Poly, "vertex 1"),
    ("vanishing polygon", lambda: fcgrasp.Polygon([[0, 0], [1e-200, 0], [0, 1e-200]]), Poly, "across"),
    ("two vertices", lambda: fcgrasp.Polygon([[0, 0], [1, 0]]), Poly, "at least 3"),
    ("two plus closing", lambda: fcgrasp.Polygon([[0, 0], [1, 0], [0, 0]]), Poly, "at least 3"),
    ("repeated vertex", lambda: fcgrasp.Polygon([[0, 0], [2, 0], [1, 1], [2, 2], [0, 2], [1, 1]]), Poly, "vertex 2 and vertex 5"),
    ("zero-length edge", lambda: fcgrasp.Polygon([[0, 0], [1, 0], [1, 0], [0, 1]]), Poly, "edge 1 has zero length"),
    ("collinear", lambda: fcgrasp.Polygon([[0, 0], [1, 1], [2, 2], [3, 3]]), Poly, "zero area"),
    ("bow-tie", lambda: fcgrasp.Polygon(BOWTIE), Poly, "edges 0 and 2 intersect"),
    ("spike crossing back", lambda: fcgrasp.Polygon([[0, 0], [4, 0], [4, 4], [2, 4], [2, -1], [0, 4]]), Poly, "edges 0 and"),
    ("fold back", lambda: fcgrasp.Polygon([[0, 0], [2, 0], [1, 0], [1, 1]]), Poly, "fold"),
    ("touching vertex", lambda: fcgrasp.Polygon([[0, 0], [2, 0], [2, 2], [1, 0], [0, 2]]), Poly, "intersect"),
    # --- perimeter coordinates
    ("s string", lambda: fcgrasp.contacts_at(SQUARE, "a"), TypeError, "s"),
    ("s NaN", lambda: fcgrasp.contacts_at(SQUARE, [0.1, np.nan]), Arg, "perimeter coordinate 1"),
    ("s 2-D", lambda: fcgrasp.contacts_at(SQUARE, [[0.1, 0.2]]), Arg, "1-D"),
    # --- contacts
    ("contact off boundary", lambda: fc(SQUARE, [[0.5, 0], [0.5, 0.5]]), Contact, "contact 1 at (0.5, 0.5) is 0.5 from the boundary"),
    ("contact at vertex", lambda: fc(SQUARE, [[0.5, 0], [1.0, 1.0]]), Contact, "vertex 2"),
    ("contact NaN", lambda: fc(SQUARE, [[0.5, 0], [np.nan, 1.0]]), Contact, "contact 1"),
    ("contact inf", lambda: fcgrasp.analyze(SQUARE, [[np.inf, 0]]), Contact, "contact 0"),
    ("contacts (k,3)", lambda: fc(SQUARE, [[0.5, 0, 0], [0.5, 1, 0]]), Contact, "(k, 2)"),
    ("contacts 1-D", lambda: fc(SQUARE, [0.5, 0.0]), Contact, "(k, 2)"),
    ("contacts empty", lambda: fc(SQUARE, np.zeros((0, 2))), Contact, "empty"),
    ("contacts strings", lambda: fc(SQUARE, [["a", "b"]]), TypeError, "real numbers"),
    ("bad grasp in batch", lambda: fcgrasp.epsilon(SQUARE, [GOOD, [[0.5, 0], [0.5, 0.5]]]), Contact, "grasp 1"),
    ("17 contacts", lambda: fcgrasp.analyze(SQUARE, fcgrasp.contacts_at(SQUARE, (np.arange(17) + 0.5) / 17)), Arg, "1 to 16 contacts, got 17"),
    ("wrenches of a batch", lambda: fcgrasp.wrenches(SQUARE, [GOOD, GOOD]), Contact, "one grasp"),
    ("analyze of a batch", lambda: fcgrasp.analyze(SQUARE, [GOOD, GOOD]), Contact, "one grasp"),
    ("batch of 17 fingers", lambda: fc(SQUARE, [fcgrasp.contacts_at(SQUARE, (np.arange(17) + 0.5) / 17)]), Arg, "1 to 16 contacts"),
    # --- friction and options
    ("mu negative", lambda: fc(SQUARE, GOOD, mu=-0.1), Arg, "mu"),
    ("mu NaN", lambda: fcgrasp.epsilon(SQUARE, GOOD, mu=math.nan), Arg, "mu"),
    ("mu inf", lambda: fcgrasp.is_equilibrium(SQUARE, GOOD, mu=math.inf), Arg, "mu"),
    ("mu string", lambda: fcgrasp.wrenches(SQUARE, GOOD, mu="0.3"), TypeError, "mu"),
    ("mu in required_friction", lambda: fcgrasp.required_friction(SQUARE, GOOD, mu=-1), Arg, "mu"),
    ("signed not bool", lambda: fcgrasp.epsilon(SQUARE, GOOD, signed="yes"), TypeError, "signed"),
    ("static penalty", lambda: fcgrasp.analyze(SQUARE, GOOD, static_penalty=-1), Arg, "static_penalty"),
    ("finger extension", lambda: fcgrasp.analyze(SQUARE, GOOD, finger_extension=0), Arg, "finger_extension"),
    # --- solve
    ("fingers 1", lambda: fcgrasp.solve(SQUARE, fingers=1), Arg, "fingers"),
    ("fingers 17", lambda: fcgrasp.solve(SQUARE, fingers=17), Arg, "fingers"),
    ("fingers float", lambda: fcgrasp.solve(SQUARE, fingers=3.0), TypeError, "fingers"),
    ("frictionless 3", lambda: fcgrasp.solve(SQUARE, fingers=3, mu=0), Arg, "needs at least 4 fingers"),
    ("population 1", lambda: fcgrasp.solve(SQUARE, population=1), Arg, "population"),
    ("population huge", lambda: fcgrasp.solve(SQUARE, population=10**7), Arg, "population"),
    ("population 2**64", lambda: fcgrasp.solve(SQUARE, population=2**64), Arg, "population"),
    ("generations 2**70", lambda: fcgrasp.solve(SQUARE, generations=2**70), Arg, "generations"),
    ("fingers 2**64", lambda: fcgrasp.solve(SQUARE, fingers=2**64), Arg, "fingers"),
    ("threads 2**64", lambda: fcgrasp.solve_many([SQUARE], threads=2**64), Arg, "threads"),
    ("tournament huge", lambda: fcgrasp.solve(SQUARE, tournament=10**6), Arg, "tournament"),
    ("generations -1", lambda: fcgrasp.solve(SQUARE, generations=-1), Arg, "generations"),
    ("objective", lambda: fcgrasp.solve(SQUARE, objective="best"), Arg, "objective"),
    ("objective type", lambda: fcgrasp.solve(SQUARE, objective=3), TypeError, "objective"),
    ("seed negative", lambda: fcgrasp.solve(SQUARE, seed=-1), Arg, "seed"),
    ("seed too big", lambda: fcgrasp.solve(SQUARE, seed=2**64), Arg, "seed"),
    ("seed float", lambda: fcgrasp.solve(SQUARE, seed=1.0), TypeError, "seed"),
    ("seed string", lambda: fcgrasp.solve(SQUARE, seed="7"), TypeError, "seed"),
    ("crossover rate", lambda: fcgrasp.solve(SQUARE, crossover_rate=2), Arg, "crossover_rate"),
    ("mutation scale", lambda: fcgrasp.solve(SQUARE, mutation_scale=0), Arg, "mutation_scale"),
    ("immigrant rate", lambda: fcgrasp.solve(SQUARE, immigrant_rate=-0.5), Arg, "immigrant_rate"),
    ("elite", lambda: fcgrasp.solve(SQUARE, elite=100), Arg, "elite"),
    ("tournament", lambda: fcgrasp.solve(SQUARE, tournament=0), Arg, "tournament"),
    ("stall", lambda: fcgrasp.solve(SQUARE, stall_generations=0), Arg, "stall_generations"),
    ("unknown option", lambda: fcgrasp.solve(SQUARE, colour="red"), TypeError, "colour"),
    ("bad polygon to solve", lambda: fcgrasp.solve(BOWTIE), Poly, "intersect"),
    ("solve_many bad polygon", lambda: fcgrasp.solve_many([SQUARE, [[0, 0], [1, 0]]]), Poly, "polygon 1"),
    ("solve_many strings", lambda: fcgrasp.solve_many([SQUARE, [["a", "b"], ["c", "d"], ["e", "f"]]]), TypeError, "polygon 1"),
    ("solve_many threads", lambda: fcgrasp.solve_many([SQUARE], threads=0), Arg, "threads"),
    ("solve threads 0", lambda: fcgrasp.solve(SQUARE, threads=0), Arg, "threads"),
    ("solve threads text", lambda: fcgrasp.solve(SQUARE, threads="two"), TypeError, "threads"),
    # --- classic constructions and approachability
    ("nguyen 3 edges", lambda: fcgrasp.nguyen_grasp(SQUARE, [0, 1, 2]), Arg, "edges"),
    ("nguyen edge out of range", lambda: fcgrasp.nguyen_grasp(SQUARE, [0, 1, 2, 9]), Arg, "edges"),
    ("nguyen repeated edge", lambda: fcgrasp.nguyen_grasp(SQUARE, [0, 1, 1, 2]), Arg, "edges"),
    ("nguyen pairing", lambda: fcgrasp.nguyen_grasp(SQUARE, [0, 1, 2, 3], pairing="odd"), Arg, "pairing"),
    ("nguyen limit", lambda: fcgrasp.nguyen_grasps(SQUARE, limit=-1), Arg, "limit"),
    ("three forces, two contacts", lambda: fcgrasp.three_force_equilibrium(SQUARE, GOOD, [[0, 1], [0, -1]]), Arg, "3"),
    ("three forces, zero direction", lambda: fcgrasp.three_force_equilibrium(SQUARE, GOOD + [[0, 0.5]], [[0, 1], [0, -1], [0, 0]]), Arg, "direction"),
    ("finger width negative", lambda: fcgrasp.approachable(SQUARE, GOOD, finger_width=-1), Arg, "finger_width"),
    ("approach name", lambda: fcgrasp.solve(SQUARE, approach="sideways"), Arg, "approach"),
    # --- images and files
    ("missing image", lambda: fcgrasp.polygon_from_image("/nonexistent/part.png"), FileNotFoundError, "part.png"),
    ("corrupt image", lambda: fcgrasp.polygon_from_image(_corrupt_png()), fcgrasp.InvalidImageError, "corrupt.png"),
    ("blank image", lambda: fcgrasp.polygon_from_image(np.zeros((40, 40))), fcgrasp.InvalidImageError, "object"),
    ("3-D image array", lambda: fcgrasp.polygon_from_image(np.zeros((4, 4, 4, 4))), fcgrasp.FcgraspError, "2"),
    ("missing result file", lambda: fcgrasp.io.load_result("/nonexistent/result.json"), FileNotFoundError, "result.json"),
    # --- datasets (fcgrasp.batch); checked when solve_dataset is called, before any work
    ("dataset chunk_size 0", lambda: solve_dataset([SQUARE], chunk_size=0), Arg, "chunk_size"),
    ("dataset chunk_size float", lambda: solve_dataset([SQUARE], chunk_size=2.5), TypeError, "chunk_size"),
    ("dataset threads 0", lambda: solve_dataset([SQUARE], threads=0), Arg, "threads"),
    ("dataset max_in_flight 0", lambda: solve_dataset([SQUARE], max_in_flight=0), Arg, "max_in_flight"),
    ("dataset settings", lambda: solve_dataset([SQUARE], fingers=40), Arg, "fingers"),
    ("dataset seed", lambda: solve_dataset([SQUARE], seed=-1), Arg, "seed"),
    ("dataset shapes a number", lambda: solve_dataset(3), TypeError, "iterable of polygons"),
    ("dataset shapes one polygon", lambda: solve_dataset(np.array(SQUARE)), Arg, "one polygon"),
    ("dataset missing file", lambda: solve_dataset("/nonexistent/shapes.jsonl"), FileNotFoundError, "shapes.jsonl"),
    ("dataset client address", lambda: solve_dataset([SQUARE], client="tcp://127.0.0.1:8786"), TypeError, "dask.distributed.Client"),
    ("records suffix", lambda: write_records([], "grasps.csv"), Arg, "suffix"),
    ("parquet row groups", lambda: write_parquet([], "/nonexistent/g.parquet", rows_per_group=0), Arg, "rows_per_group"),
    ("derived seed index", lambda: fcgrasp.derive_seed(1, -1), Arg, "index"),
    ("derived seed None", lambda: fcgrasp.derive_seed(None, 0), TypeError, "seed"),
    # --- shapes
    ("unknown shape", lambda: fcgrasp.shapes.get("blob"), Arg, "unknown shape 'blob'"),
    ("regular 2-gon", lambda: fcgrasp.shapes.regular_polygon(2), Arg, "3 <= n"),
    ("regular float n", lambda: fcgrasp.shapes.regular_polygon(3.0), TypeError, "integer"),
    ("shape name type", lambda: fcgrasp.shapes.get(3), TypeError, "string"),
    ("private core shape", lambda: fcgrasp._core.Polygon(np.zeros((3, 1))), ValueError, "(n, 2)"),
]


@pytest.mark.parametrize("name, call, error, fragment", CASES, ids=[c[0] for c in CASES])
def test_bad_input_is_named(name, call, error, fragment):
    with pytest.raises(error) as info:
        call()
    assert fragment in str(info.value), f"{name}: {info.value}"
    if error not in (TypeError, FileNotFoundError) and not name.startswith("private"):
        assert isinstance(info.value, fcgrasp.FcgraspError) and isinstance(info.value, ValueError)


def test_catalogue_has_at_least_40_cases():
    assert len(CASES) >= 40


@pytest.mark.parametrize(
    "args, fragment",
    [
        (["solve", "missing.json"], "no such file: missing.json"),
        (["solve", "no_such_shape"], "neither a file nor a gallery shape"),
        (["solve", "square", "--seed", "-4"], "seed"),
        (["solve", "square", "--objective", "best"], "unknown objective"),
        (["solve", "square", "--generations", "-2"], "generations"),
        (["solve", "square", "--population", "99999999999999999999999"], "population"),
        (["batch", "missing.jsonl", "--out", "r.jsonl", "--workers", "2", "--scheduler", "tcp://h:1"], "not allowed with"),
        (["batch", "missing.jsonl", "--out", "r.jsonl", "--workers", "two"], "invalid int value"),
    ],
)
def test_cli_bad_input_exits_2_without_a_traceback(args, fragment):
    out = subprocess.run([sys.executable, "-m", "fcgrasp", *args], capture_output=True, text=True, timeout=60)
    assert out.returncode == 2, out
    assert fragment in out.stderr and "Traceback" not in out.stderr


# ---------------------------------------------------------------- extreme but valid


@pytest.mark.parametrize("scale", [1e-9, 1e9])
def test_solve_at_tiny_and_huge_scales_gives_the_scaled_grasp(scale):
    base = fcgrasp.solve(SQUARE, seed=3)
    scaled = fcgrasp.solve(np.array(SQUARE) * scale, seed=3)
    assert scaled.force_closure == base.force_closure
    np.testing.assert_allclose(scaled.contacts / scale, base.contacts, atol=1e-9)
    assert scaled.epsilon == pytest.approx(base.epsilon, rel=1e-9)


def test_ten_thousand_vertex_circle_is_valid_and_solves():
    circle = fcgrasp.shapes.regular_polygon(10_000)
    p = fcgrasp.Polygon(circle)
    assert p.n_edges == 10_000 and p.area == pytest.approx(math.pi, rel=1e-6)
    r = fcgrasp.solve(circle, seed=1, generations=30)
    assert r.force_closure
    assert fcgrasp.is_force_closure(circle, r.contacts, 0.3)


def test_ten_thousand_vertex_star_is_validated():
    # A non-convex star: the simplicity check must stay fast and correct.
    k = 5_000
    angles = 2 * np.pi * np.arange(2 * k) / (2 * k)
    radii = np.where(np.arange(2 * k) % 2 == 0, 1.0, 0.9)
    star = np.stack([radii * np.cos(angles), radii * np.sin(angles)], 1)
    assert not fcgrasp.Polygon(star).is_convex
    bad = star.copy()
    bad[10] = [-1.5, 0.0]  # a spike through the body and out past the far side
    with pytest.raises(Poly, match="intersect"):
        fcgrasp.Polygon(bad)


def test_sliver_of_aspect_one_million_closes_across_its_width():
    sliver = [[0, 0], [1e6, 0], [1e6, 1], [0, 1]]
    p = fcgrasp.Polygon(sliver)
    assert p.area == 1e6
    # Opposite contacts across the thin direction close the grasp (cone rule).
    assert fcgrasp.is_force_closure(sliver, [[5e5, 0], [5e5, 1]], mu=0.3)
    r = fcgrasp.solve(sliver, seed=2)
    assert r.force_closure == fcgrasp.is_force_closure(sliver, r.contacts, 0.3)


def test_collinear_edges_and_cw_order_keep_the_square_verdicts():
    with_collinear = [[0, 0], [0.5, 0], [1, 0], [1, 1], [0, 1], [0, 0.5]]
    assert fcgrasp.Polygon(with_collinear).n_edges == 6
    cw = SQUARE[::-1]
    for contacts in ([[0.3, 0], [0.3, 1]], [[0.2, 0], [0.9, 1]]):
        for mu in (0.0, 0.3):
            assert fc(cw, contacts, mu) == fc(SQUARE, contacts, mu) == fc(with_collinear, contacts, mu)
