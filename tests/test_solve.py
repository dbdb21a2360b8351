"""The GA: quality against independent brute force, reproducibility, solve_many, settings and errors."""

from __future__ import annotations

import itertools
import json
import threading

import numpy as np
import pytest

import fcgrasp
from reference import BOWTIE, lp_force_closure, wrenches_at

GALLERY = fcgrasp.shapes.gallery()
SEEDS = range(20)
MU = 0.3


def midpoint_triple_exists(vertices: np.ndarray) -> bool:
    """Whether three edge midpoints of the polygon make a force-closure grasp at MU (LP)."""
    mids = (vertices + np.roll(vertices, -1, axis=0)) / 2
    return any(
        lp_force_closure(wrenches_at(vertices, mids[list(c)], MU))
        for c in itertools.combinations(range(len(vertices)), 3)
    )


@pytest.mark.parametrize("name", sorted(GALLERY))
def test_paper_objective_reaches_the_midpoint_optimum(name):
    vertices = GALLERY[name]
    results = [fcgrasp.solve(vertices, seed=seed) for seed in SEEDS]
    for r in results:
        # The returned grasp's flags agree with the analysis functions and the LP.
        assert r.force_closure == fcgrasp.is_force_closure(vertices, r.contacts, MU)
        assert r.equilibrium == fcgrasp.is_equilibrium(vertices, r.contacts, MU)
        assert r.force_closure == lp_force_closure(wrenches_at(vertices, r.contacts, MU))
        assert r.fitness == pytest.approx(r.paper_fitness)
    if midpoint_triple_exists(vertices):
        good = sum(r.fitness <= 0.005 and r.force_closure for r in results)
        assert good >= 19, [round(r.fitness, 4) for r in results]


@pytest.mark.parametrize("name", sorted(GALLERY))
def test_epsilon_objective_near_the_grid_optimum(name):
    vertices = GALLERY[name]
    positions = 48
    # An offset grid never lands on a vertex of the gallery shapes.
    s = (np.arange(positions) + 0.37) / positions
    points = fcgrasp.contacts_at(vertices, s)
    triples = np.array(list(itertools.combinations(range(positions), 3)))
    # Only the grid grasps that the default limits admit (docs/conventions.md §9):
    # contacts at least 5 % of the median edge from a vertex, 1 % of the perimeter apart.
    v = np.asarray(vertices, float)
    lengths = np.hypot(*(np.roll(v, -1, axis=0) - v).T)
    clearance = np.min(np.hypot(*(points[:, None, :] - v[None]).transpose(2, 0, 1)), axis=1)
    gaps = np.abs(s[triples][:, :, None] - s[triples][:, None, :])
    spacing = np.min(np.where(np.eye(3, dtype=bool), 1.0, np.minimum(gaps, 1 - gaps)), axis=(1, 2))
    admitted = (clearance[triples].min(axis=1) >= 0.05 * np.median(lengths)) & (spacing >= 0.01)
    grid_best = fcgrasp.epsilon(vertices, points[triples[admitted]], mu=MU).max()
    assert grid_best > 0
    ratios = [fcgrasp.solve(vertices, objective="epsilon", seed=seed).epsilon / grid_best for seed in SEEDS]
    assert sum(r >= 0.95 for r in ratios) >= 19, np.round(ratios, 3)


def test_same_seed_same_result_and_different_seeds_differ():
    v = GALLERY["irregular"]
    a = fcgrasp.solve(v, seed=123)
    b = fcgrasp.solve(v, seed=123)
    np.testing.assert_array_equal(a.contacts, b.contacts)
    np.testing.assert_array_equal(a.history, b.history)
    assert a.evaluations == b.evaluations
    c = fcgrasp.solve(v, seed=124)
    assert not np.array_equal(a.history, c.history)


def test_solve_many_equals_solve_with_the_reported_seeds():
    shapes = [GALLERY[n] for n in ("square", "l_shape", "circle", "trapezoid", "irregular")]
    many = fcgrasp.solve_many(shapes, seed=99, generations=30)
    one_thread = fcgrasp.solve_many(shapes, seed=99, generations=30, threads=1)
    assert len({r.seed for r in many}) == len(shapes)
    for shape, r, r1 in zip(shapes, many, one_thread):
        alone = fcgrasp.solve(shape, seed=r.seed, generations=30)
        np.testing.assert_array_equal(r.contacts, alone.contacts)
        np.testing.assert_array_equal(r.history, alone.history)
        np.testing.assert_array_equal(r.contacts, r1.contacts)


@pytest.mark.parametrize("name", ["irregular", "l_shape"])
@pytest.mark.parametrize("fingers", [3, 8])
def test_one_thread_and_a_partner_thread_give_the_same_result(name, fingers):
    # The default shares each generation with a second thread when it pays (8
    # fingers does, 3 does not); with threads=1 everything runs on the calling thread.
    v = GALLERY[name]
    shared = fcgrasp.solve(v, fingers=fingers, seed=5, generations=25)
    alone = fcgrasp.solve(v, fingers=fingers, seed=5, generations=25, threads=1)
    np.testing.assert_array_equal(shared.history, alone.history)
    np.testing.assert_array_equal(shared.contacts, alone.contacts)
    assert shared.fitness == alone.fitness and shared.evaluations == alone.evaluations


def test_threads_at_once_give_the_same_results():
    v = GALLERY["hexagon"]
    expected = [fcgrasp.solve(v, seed=s, generations=40).contacts for s in range(8)]
    got = [None] * 8

    def work(i):
        got[i] = fcgrasp.solve(v, seed=i, generations=40).contacts

    threads = [threading.Thread(target=work, args=(i,)) for i in range(8)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for e, g in zip(expected, got):
        np.testing.assert_array_equal(e, g)


def test_result_fields_history_and_json_of_a_four_finger_solve():
    r = fcgrasp.solve(GALLERY["square"], fingers=4, mu=0.5, population=40, generations=25, seed=5, elite=3)
    assert r.history.shape == (26, 2)
    assert r.generations == 25 and r.seed == 5 and r.n_fingers == 4 and r.mu == 0.5
    assert r.contacts.shape == (4, 2) and r.forces.shape == (4, 2)
    assert r.evaluations == 40 + 25 * (40 - 3)
    # Best fitness never gets worse (elitism); mean >= best.
    assert np.all(np.diff(r.history[:, 0]) <= 0)
    assert np.all(r.history[:, 1] >= r.history[:, 0])
    assert r.settings["population"] == 40 and r.settings["elite"] == 3
    d = json.loads(json.dumps(r.to_dict(), allow_nan=False))
    assert d["seed"] == 5 and len(d["history"]) == 26 and d["settings"]["fingers"] == 4
    assert "GraspResult(" in repr(r) and "seed=5" in repr(r)
    with pytest.raises(AttributeError):
        r.seed = 3  # type: ignore[misc]


def test_seed_none_is_reported_and_repeatable():
    v = GALLERY["pentagon"]
    r = fcgrasp.solve(v, generations=10)
    again = fcgrasp.solve(v, generations=10, seed=r.seed)
    np.testing.assert_array_equal(r.contacts, again.contacts)


def test_stall_generations_stop_early():
    r = fcgrasp.solve(GALLERY["square"], generations=500, stall_generations=5, seed=1)
    assert r.generations < 500 and r.history.shape == (r.generations + 1, 2)


def test_six_fingers_on_the_octagon_reach_force_closure():
    r = fcgrasp.solve(GALLERY["octagon"], fingers=6, seed=2)
    assert r.n_fingers == 6 and r.force_closure


@pytest.mark.parametrize(
    "kwargs, error, fragment",
    [
        (dict(fingers=1), fcgrasp.InvalidArgumentError, "fingers"),
        (dict(fingers=17), fcgrasp.InvalidArgumentError, "fingers"),
        (dict(fingers=3, mu=0.0), fcgrasp.InvalidArgumentError, "needs at least 4 fingers"),
        (dict(population=1), fcgrasp.InvalidArgumentError, "population"),
        (dict(generations=-1), fcgrasp.InvalidArgumentError, "generations"),
        (dict(objective="fastest"), fcgrasp.InvalidArgumentError, "objective"),
        (dict(seed=-1), fcgrasp.InvalidArgumentError, "seed"),
        (dict(seed=2**64), fcgrasp.InvalidArgumentError, "seed"),
        (dict(seed=1.5), TypeError, "seed"),
        (dict(fingers=3.0), TypeError, "fingers"),
        (dict(mutation_rate=1.5), fcgrasp.InvalidArgumentError, "mutation_rate"),
        (dict(elite=100), fcgrasp.InvalidArgumentError, "elite"),
        (dict(colour="red"), TypeError, "colour"),
    ],
)
def test_bad_settings_raise_naming_the_setting(kwargs, error, fragment):
    with pytest.raises(error) as info:
        fcgrasp.solve(GALLERY["square"], **kwargs)
    assert fragment in str(info.value)


def test_solve_many_names_the_bad_polygon_before_working():
    shapes = [GALLERY["square"], BOWTIE, GALLERY["hexagon"]]
    with pytest.raises(fcgrasp.InvalidPolygonError, match="polygon 1: .*edges 0 and 2 intersect"):
        fcgrasp.solve_many(shapes, seed=1)


def test_gallery_shapes_are_valid_and_named():
    assert len(GALLERY) >= 14
    for name, v in GALLERY.items():
        p = fcgrasp.Polygon(v)
        assert p.area > 0, name
    assert fcgrasp.shapes.get("circle").shape == (32, 2)
    with pytest.raises(fcgrasp.InvalidArgumentError, match="unknown shape 'blob'"):
        fcgrasp.shapes.get("blob")
