"""Approachability: blocked regions of U-, L- and comb-shaped parts derived by hand,
the approach check in analyze, and solve never returning a blocked contact."""

from __future__ import annotations

import json

import numpy as np
import pytest

import fcgrasp

# Slot x in [1, 2], y in [1, 3] cut into the 3 x 3 square.
U = [[0, 0], [3, 0], [3, 3], [2, 3], [2, 1], [1, 1], [1, 3], [0, 3]]
# Foot [0, 2] x [0, 1], arm [0, 1] x [1, 3].
L = [[0, 0], [2, 0], [2, 1], [1, 1], [1, 3], [0, 3]]
# Base [0, 4] x [0, 1]; teeth x in [0, 1], [1.5, 2.5], [3, 4] up to y = 3;
# gaps (1, 1.5) and (2.5, 3).
COMB = [[0, 0], [4, 0], [4, 3], [3, 3], [3, 1], [2.5, 1], [2.5, 3], [1.5, 3], [1.5, 1], [1, 1], [1, 3], [0, 3]]
GAPS = [(1.0, 1.5), (2.5, 3.0)]


def near(a, b):
    return abs(a - b) < 1e-9


def blocked_u(p, width, length):
    x, y = p
    inner_wall = (near(x, 1) or near(x, 2)) and 1 < y < 3
    if inner_wall:
        # The opposite wall is 1 away; a finger shorter than that is blocked only by
        # the slot bottom, when its side comes within reach of y = 1.
        return length is None or length >= 1 or (width > 0 and y - width / 2 <= 1)
    if near(y, 1) and 1 < x < 2:  # slot bottom: the walls rise from its ends
        return width > 0 and (x - width / 2 <= 1 or x + width / 2 >= 2)
    return False


def blocked_l(p, width, length):
    x, y = p
    if near(y, 1) and 1 < x < 2:  # top of the foot: the arm's wall x = 1 rises at its left end
        return x - width / 2 <= 1
    if near(x, 1) and 1 < y < 3:  # right side of the arm: the foot's top y = 1 at its lower end
        return y - width / 2 <= 1
    return False


def blocked_comb(p, width, length):
    x, y = p
    for lo, hi in GAPS:
        if (near(x, lo) or near(x, hi)) and 1 < y < 3:  # walls facing each other 0.5 apart
            return True
        if near(y, 1) and lo < x < hi:  # gap bottom
            return width > 0 and (x - width / 2 <= lo or x + width / 2 >= hi)
    return False


PARTS = {"u": (U, blocked_u), "l": (L, blocked_l), "comb": (COMB, blocked_comb)}


def overhangs_a_convex_corner(v, p, width):
    """Whether a finger of ``width`` centred on ``p`` hangs over a convex corner at an
    end of p's edge (closer than width / 2 to it), from the vertices alone: the corner
    is convex when the boundary turns the polygon's way there (shoelace orientation)."""
    v = np.asarray(v, float)
    n = len(v)
    x, y = v[:, 0], v[:, 1]
    orientation = np.sign(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))
    for i in range(n):
        a, b = v[i], v[(i + 1) % n]
        d = b - a
        if abs(d[0] * (p[1] - a[1]) - d[1] * (p[0] - a[0])) > 1e-9 * np.hypot(*d):
            continue  # p is not on edge i
        for k in (i, (i + 1) % n):
            before, after = v[k] - v[k - 1], v[(k + 1) % n] - v[k]
            turn = before[0] * after[1] - before[1] * after[0]
            if turn * orientation > 0 and np.hypot(*(p - v[k])) < width / 2:
                return True
    return False


def boundary_samples(v, count=37):
    """Points along every edge at t = (j + 0.43) / count (never on a vertex)."""
    v = np.asarray(v, float)
    nxt = np.roll(v, -1, axis=0)
    t = (np.arange(count) + 0.43) / count
    return np.concatenate([a + t[:, None] * (b - a) for a, b in zip(v, nxt)])


@pytest.mark.parametrize("part", sorted(PARTS))
@pytest.mark.parametrize("width,length", [(0.0, None), (0.3, None), (0.21, None), (0.0, 0.7), (0.4, 0.5), (0.6, None)])
def test_blocked_regions_match_the_hand_derivation(part, width, length):
    v, blocked = PARTS[part]
    points = boundary_samples(v)
    got = fcgrasp.approachable(v, points, finger_length=length, finger_width=width)
    expected = np.array([not (blocked(p, width, length) or overhangs_a_convex_corner(v, p, width)) for p in points])
    wrong = points[got != expected]
    assert len(wrong) == 0, wrong
    # Only a zero-width finger on the L (its walls diverge) and a finger shorter
    # than the U's slot is wide see no blocked region.
    free = (part == "l" and width == 0) or (part == "u" and width == 0 and length is not None)
    assert expected.all() == free


def test_convex_parts_are_approachable_for_any_finger_away_from_the_corners():
    # A line finger reaches every point; a wide one every point at least half its
    # width from both ends of its edge (on a convex part every corner is convex).
    for name, v in fcgrasp.shapes.gallery().items():
        if fcgrasp.Polygon(v).is_convex:
            points = boundary_samples(v, 7)
            assert fcgrasp.approachable(v, points).all(), name
            width = 0.3 * min(np.hypot(*(np.roll(v, -1, axis=0) - v).T))
            got = fcgrasp.approachable(v, points, finger_width=width)
            clear = np.min(np.hypot(*(points[:, None, :] - np.asarray(v, float)[None]).transpose(2, 0, 1)), axis=1)
            np.testing.assert_array_equal(got, clear >= width / 2, err_msg=name)


@pytest.mark.parametrize("part", sorted(PARTS))
@pytest.mark.parametrize("width", [0.0, 0.3])
def test_solve_never_returns_a_blocked_contact(part, width):
    v, blocked = PARTS[part]
    for seed in range(10):
        r = fcgrasp.solve(v, seed=seed, finger_width=width)
        assert r.approach == "normal" and r.settings["approach"] == "normal"
        for p in r.contacts:
            assert not blocked(p, width, None), (seed, p)
        assert r.approachable.all()
        assert r.force_closure, seed
        assert r.fitness == pytest.approx(r.paper_fitness)


def test_solve_with_fingers_and_epsilon_objective_stays_approachable():
    for seed in range(5):
        r = fcgrasp.solve(COMB, fingers=4, objective="epsilon", seed=seed, generations=60)
        assert all(not blocked_comb(p, 0.0, None) for p in r.contacts), r.contacts
        assert r.fitness == pytest.approx(-r.epsilon)


def test_approach_none_turns_the_check_off_and_analyze_reports_it():
    r = fcgrasp.solve(COMB, seed=3, approach="none")
    assert r.approach == "none"
    np.testing.assert_array_equal(r.approachable, fcgrasp.approachable(COMB, r.contacts))
    # Convex polygons resolve to "none"; "normal" can be forced.
    assert fcgrasp.solve(fcgrasp.shapes.get("square"), seed=1).approach == "none"
    assert fcgrasp.solve(fcgrasp.shapes.get("square"), seed=1, approach="normal").approach == "normal"


def test_analyze_reports_approachable_per_contact():
    # Slot wall (2, 2), slot bottom (1.5, 1), outer bottom (1.5, 0).
    a = fcgrasp.analyze(U, [[2, 2], [1.5, 1], [1.5, 0]], mu=0.3)
    assert a.approachable.tolist() == [False, True, True]
    a = fcgrasp.analyze(U, [[2, 2], [1.5, 1], [1.5, 0]], mu=0.3, finger_length=0.5, finger_width=1.5)
    assert a.approachable.tolist() == [True, False, True]
    d = json.loads(json.dumps(a.to_dict(), allow_nan=False))
    assert d["approachable"] == [True, False, True]
    r = fcgrasp.solve(U, seed=1)
    d = json.loads(json.dumps(r.to_dict(), allow_nan=False))
    assert d["approachable"] == [True] * 3 and d["settings"]["approach"] == "normal"


def test_bad_approach_settings_name_the_argument():
    with pytest.raises(fcgrasp.InvalidArgumentError, match="`approach`"):
        fcgrasp.solve(U, approach="side")
    with pytest.raises(TypeError, match="approach"):
        fcgrasp.solve(U, approach=1)
    with pytest.raises(fcgrasp.InvalidArgumentError, match="`finger_width`"):
        fcgrasp.solve(U, finger_width=-0.1)
    with pytest.raises(fcgrasp.InvalidArgumentError, match="`finger_length`"):
        fcgrasp.solve(U, finger_length=0)
    with pytest.raises(fcgrasp.InvalidArgumentError, match="`finger_width`"):
        fcgrasp.approachable(U, [[1.5, 0]], finger_width=float("nan"))
    with pytest.raises(fcgrasp.InvalidArgumentError, match="`finger_length`"):
        fcgrasp.analyze(U, [[1.5, 0]], finger_length=-1.0)
    with pytest.raises(fcgrasp.InvalidContactError, match="contact 0"):
        fcgrasp.approachable(U, [[1.5, 0.5]])
    with pytest.raises(TypeError, match="finger_width"):
        fcgrasp.approachable(U, [[1.5, 0]], finger_width="wide")


def test_solve_many_resolves_the_approach_per_polygon():
    results = fcgrasp.solve_many([U, fcgrasp.shapes.get("square"), COMB], seed=5, generations=40)
    assert [r.approach for r in results] == ["normal", "none", "normal"]
    assert [r.settings["approach"] for r in results] == ["normal", "none", "normal"]
    for r, v, blocked in ((results[0], U, blocked_u), (results[2], COMB, blocked_comb)):
        assert not any(blocked(p, 0.0, None) for p in r.contacts)
        alone = fcgrasp.solve(v, seed=r.seed, generations=40)
        np.testing.assert_array_equal(alone.contacts, r.contacts)
