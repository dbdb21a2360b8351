"""Finger spacing, edge margin and alternatives in solve: the defaults keep fingers apart and off the corners, 0 turns the limits off, bad values name their argument, and the alternatives reach every output."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest

import fcgrasp
from fcgrasp.batch import solve_dataset

GALLERY = fcgrasp.shapes.gallery()
RECTANGLE = [[0, 0], [2, 0], [2, 1], [0, 1]]
SQUARE = [[0, 0], [1, 0], [1, 1], [0, 1]]


def edge_lengths(v) -> np.ndarray:
    v = np.asarray(v, float)
    return np.hypot(*(np.roll(v, -1, axis=0) - v).T)


def arc_coordinates(v, result) -> np.ndarray:
    """Each contact's arc length from v[0] along the boundary, from its point and edge."""
    v = np.asarray(v, float)
    lengths = edge_lengths(v)
    start = np.concatenate([[0.0], np.cumsum(lengths)[:-1]])
    return np.array([start[e] + np.hypot(*(p - v[e])) for p, e in zip(result.contacts, result.edges)])


def closest_pair(v, result) -> float:
    s = arc_coordinates(v, result)
    perimeter = edge_lengths(v).sum()
    gaps = np.abs(s[:, None] - s[None, :])
    gaps = np.minimum(gaps, perimeter - gaps)
    return float(np.min(gaps[~np.eye(len(s), dtype=bool)]))


def least_clearance(v, result) -> float:
    """The distance from each contact to the nearer end of its edge, least over contacts."""
    v = np.asarray(v, float)
    n = len(v)
    return float(
        min(min(np.hypot(*(p - v[e])), np.hypot(*(p - v[(e + 1) % n]))) for p, e in zip(result.contacts, result.edges))
    )


def random_polygon(rng: np.random.Generator, n: int) -> np.ndarray:
    """A star-shaped polygon: sorted random angles, random radii (simple by construction)."""
    angles = np.sort(rng.uniform(0, 2 * np.pi, n))
    angles += np.linspace(0, 0.5, n)  # keep the angles apart
    radii = rng.uniform(0.4, 1.0, n) * rng.uniform(1, 50)
    return np.column_stack([radii * np.cos(angles), radii * np.sin(angles)])


def shapes_to_check():
    rng = np.random.default_rng(19)
    yield from GALLERY.items()
    for k in range(8):
        yield f"random {k}", random_polygon(rng, int(rng.integers(4, 12)))


@pytest.mark.parametrize("objective", ["paper", "epsilon", "robust"])
def test_default_results_keep_fingers_apart_and_off_the_corners(objective):
    for name, v in shapes_to_check():
        lengths = edge_lengths(v)
        for seed in (1, 2):
            r = fcgrasp.solve(v, objective=objective, seed=seed, generations=60)
            # The defaults: 1 % of the perimeter, 5 % of the median edge.
            assert r.min_spacing == pytest.approx(0.01 * lengths.sum(), rel=1e-12), name
            assert r.edge_margin == pytest.approx(0.05 * np.median(lengths), rel=1e-12), name
            assert r.settings["min_spacing"] == r.min_spacing and r.settings["edge_margin"] == r.edge_margin
            assert closest_pair(v, r) >= r.min_spacing * (1 - 1e-12), (name, seed)
            assert least_clearance(v, r) >= r.edge_margin * (1 - 1e-12), (name, seed)


def test_the_rectangle_no_longer_puts_two_fingers_on_one_spot():
    r = fcgrasp.solve(RECTANGLE, seed=1)
    assert r.force_closure
    assert closest_pair(RECTANGLE, r) >= 0.06
    # Without the limits, the paper's fitness is 0 with two of the three fingers at
    # the top's midpoint and one at the bottom's: the grasp the GA used to return.
    old = fcgrasp.solve(RECTANGLE, seed=1, min_spacing=0, edge_margin=0)
    np.testing.assert_allclose(old.contacts, [[1, 0], [1, 1], [1, 1]], atol=1e-3)
    assert (old.min_spacing, old.edge_margin) == (0.0, 0.0)


def test_zero_limits_ignore_the_finger_width_defaults():
    a = fcgrasp.solve(GALLERY["hexagon"], seed=4, generations=30, min_spacing=0, edge_margin=0)
    b = fcgrasp.solve(GALLERY["hexagon"], seed=4, generations=30, min_spacing=0, edge_margin=0, finger_width=0.01)
    # The width only changes the approach check, which is off on a convex polygon, and
    # the corner rule, which a 0.01 finger does not meet at these contacts.
    np.testing.assert_array_equal(a.contacts, b.contacts)


def test_a_finger_width_sets_both_defaults_and_keeps_the_face_on_its_edge():
    v = np.array([[0, 0], [80, 0], [80, 60], [0, 60]], float)  # a 80 x 60 mm bracket
    for seed in range(3):
        r = fcgrasp.solve(v, fingers=4, objective="epsilon", finger_width=12, seed=seed)
        assert (r.min_spacing, r.edge_margin) == (12.0, 6.0)
        assert least_clearance(v, r) >= 6.0
        assert closest_pair(v, r) >= 12.0
        assert r.approachable.all()


def test_the_epsilon_corner_grasp_of_a_square_moves_inward_with_the_margin():
    means = []
    for margin in (0.0, 0.1, 0.2):
        r = fcgrasp.solve(SQUARE, fingers=4, objective="epsilon", seed=3, edge_margin=margin, min_spacing=0)
        clearance = np.minimum(r.t, 1 - r.t)  # unit edges
        assert clearance.min() >= margin
        means.append(clearance.mean())
    assert means[0] < 0.06 < means[1] < means[2], means


@pytest.mark.parametrize(
    ("options", "name"),
    [
        (dict(min_spacing=-0.1), "min_spacing"),
        (dict(min_spacing=float("nan")), "min_spacing"),
        (dict(min_spacing=2.01), "min_spacing"),  # perimeter 6 / 3 fingers
        (dict(edge_margin=-1.0), "edge_margin"),
        (dict(edge_margin=float("inf")), "edge_margin"),
        (dict(edge_margin=1.0), "edge_margin"),  # the longest edge is 2
        (dict(alternatives=-1), "alternatives"),
        (dict(alternatives=10**6), "alternatives"),
    ],
)
def test_bad_limits_name_their_argument(options, name):
    with pytest.raises(fcgrasp.InvalidArgumentError, match=f"`{name}`"):
        fcgrasp.solve(RECTANGLE, seed=1, generations=2, **options)


def test_a_margin_without_room_names_the_longest_edge():
    with pytest.raises(fcgrasp.InvalidArgumentError, match="edge 0"):
        fcgrasp.solve(RECTANGLE, seed=1, edge_margin=1.5)
    # The largest admissible spacing is the perimeter over the fingers.
    r = fcgrasp.solve(RECTANGLE, seed=1, generations=5, min_spacing=2.0)
    assert r.min_spacing == 2.0


def _same_grasp(a, b, tolerance) -> bool:
    """The same multiset of edges, and each contact within ``tolerance`` of its
    counterpart (matched in perimeter order)."""
    if sorted(a.edges.tolist()) != sorted(b.edges.tolist()):
        return False
    sa, sb = np.sort(a.s), np.sort(b.s)
    d = np.abs(sa - sb)
    return bool(np.all(np.minimum(d, 1 - d) <= tolerance))


def test_alternatives_are_distinct_best_first_and_each_analysed():
    v = GALLERY["irregular"]
    r = fcgrasp.solve(v, seed=5, alternatives=4)
    assert len(r.alternatives) == 4
    tolerance = r.min_spacing / edge_lengths(v).sum()
    grasps = [r, *r.alternatives]
    for i, a in enumerate(grasps):
        for b in grasps[i + 1:]:
            assert not _same_grasp(a, b, tolerance)
    fitness = [a.fitness for a in r.alternatives]
    assert fitness == sorted(fitness) and fitness[0] >= r.fitness
    for a in r.alternatives:
        assert a.force_closure == fcgrasp.is_force_closure(v, a.contacts, 0.3)
        assert a.fitness == pytest.approx(a.analysis.paper_fitness)
        assert closest_pair(v, a) >= r.min_spacing * (1 - 1e-12)
        assert least_clearance(v, a) >= r.edge_margin * (1 - 1e-12)
    d = json.loads(json.dumps(r.to_dict(), allow_nan=False))
    assert [x["contacts"] for x in d["alternatives"]] == [a.contacts.tolist() for a in r.alternatives]
    import pickle

    copy = pickle.loads(pickle.dumps(r.alternatives[0]))
    assert copy.to_dict() == r.alternatives[0].to_dict()
    assert "Alternative(" in repr(copy)
    assert fcgrasp.solve(v, seed=5).alternatives == ()


def test_solve_many_and_batch_records_carry_the_alternatives():
    shapes = [GALLERY["square"], GALLERY["l_shape"]]
    many = fcgrasp.solve_many(shapes, seed=2, generations=20, alternatives=2)
    records = list(solve_dataset(shapes, seed=2, generations=20, alternatives=2))
    for result, record in zip(many, records):
        assert len(result.alternatives) == 2
        assert record["alternatives"] == [a.to_dict() for a in result.alternatives]


def test_solve_prints_the_alternatives():
    out = subprocess.run(
        [sys.executable, "-m", "fcgrasp", "solve", "rectangle", "--seed", "1", "--generations", "30",
         "--alternatives", "2", "--edge-margin", "0.05", "--min-spacing", "0.1"],
        capture_output=True, text=True, check=True,
    ).stdout
    assert "2 alternative(s)" in out and "more than 0.1 away" in out
    lines = out.strip().splitlines()
    assert lines[-1].strip().startswith("2 ") and lines[-2].strip().startswith("1 ")
