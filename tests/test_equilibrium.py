"""Three-force equilibrium (the paper's Mishra section): hand-derived cases and
agreement with scipy's linprog on random ones."""

from __future__ import annotations

import json

import numpy as np
import pytest

import fcgrasp
from reference import (
    FC_TOL,
    SQUARE_2X2,
    TRIANGLE,
    TRIANGLE_MIDS,
    equilibrium_weights,
    lp_conv_meets_lin,
    lp_interior_margin,
    unit_force_wrenches,
)
from reference import TRIANGLE_HEIGHT as H

# --- hand-derived ------------------------------------------------------------------


def test_concurrent_normals_of_the_triangle_balance_equally():
    inward = [[0, 1], [-H, -0.5], [H, -0.5]]  # all through the centroid, 120 degrees apart
    r = fcgrasp.three_force_equilibrium(TRIANGLE, TRIANGLE_MIDS, inward)
    assert r.rank == 2 and r.conv_meets_lin and r.origin_in_interior and r.equilibrium
    np.testing.assert_allclose(r.magnitudes, [1 / 3] * 3, atol=1e-12)
    np.testing.assert_allclose(r.wrenches, unit_force_wrenches(TRIANGLE, TRIANGLE_MIDS, inward), atol=1e-15)


def test_concurrent_forces_off_the_centroid():
    # Bottom (1, 0) pushing up; left (0, 1.5) along (1, -0.5); right (2, 1.5) along
    # (-1, -0.5): all three lines pass through (1, 1). Force balance: x gives
    # b = c, y gives a = (b + c) 0.5 / sqrt(1.25) = b / sqrt(1.25); a + 2b = 1.
    r = fcgrasp.three_force_equilibrium(SQUARE_2X2, [[1, 0], [0, 1.5], [2, 1.5]], [[0, 3], [2, -1], [-1, -0.5]])
    k = 1.25 ** 0.5
    b = 1 / (2 + 1 / k)
    assert r.rank == 2 and r.origin_in_interior and r.conv_meets_lin
    np.testing.assert_allclose(r.magnitudes, [b / k, b, b], atol=1e-12)
    np.testing.assert_allclose(r.directions[0], [0, 1])


def test_concurrent_but_one_force_reversed():
    # As above with the bottom force pulling down: the null vector is (-1/k, 1, 1) b,
    # so f1 and f2 have opposite signs: no equilibrium, conv(w1, w2) misses lin(w3);
    # reversing F1 again ("changing the direction of F3" in the paper's terms)
    # restores the interior case.
    r = fcgrasp.three_force_equilibrium(SQUARE_2X2, [[1, 0], [0, 1.5], [2, 1.5]], [[0, -1], [1, -0.5], [-1, -0.5]])
    assert r.rank == 2
    assert not r.conv_meets_lin and not r.origin_in_interior
    assert r.magnitudes is None and not r.equilibrium
    # Put the reversed force third: w1, w2 (same-signed weights) meet lin(w3).
    r = fcgrasp.three_force_equilibrium(SQUARE_2X2, [[0, 1.5], [2, 1.5], [1, 0]], [[1, -0.5], [-1, -0.5], [0, -1]])
    assert r.conv_meets_lin and not r.origin_in_interior and r.magnitudes is None


def test_non_concurrent_forces_have_full_rank():
    # Up at x = 0.5, left at y = 1.5, down at x = 1: lines x = 0.5 and y = 1.5 meet
    # at (0.5, 1.5), which is not on x = 1.
    r = fcgrasp.three_force_equilibrium(SQUARE_2X2, [[0.5, 0], [2, 1.5], [1, 2]], [[0, 1], [-1, 0], [0, -1]])
    assert r.rank == 3
    assert not r.conv_meets_lin and not r.origin_in_interior and r.magnitudes is None


def test_parallel_forces_have_rank_two():
    # Up at x = 0.5 and x = 1.5, down at x = 1: parallel lines; torques about (1, 1)
    # are -0.5 f1 + 0.5 f2 = 0, and f1 + f2 = f3: f = (1/4, 1/4, 1/2).
    r = fcgrasp.three_force_equilibrium(SQUARE_2X2, [[0.5, 0], [1.5, 0], [1, 2]], [[0, 1], [0, 1], [0, -1]])
    assert r.rank == 2 and r.origin_in_interior
    np.testing.assert_allclose(r.magnitudes, [0.25, 0.25, 0.5], atol=1e-12)


def test_two_opposite_forces_and_an_idle_third():
    r = fcgrasp.three_force_equilibrium(SQUARE_2X2, [[1, 0], [1, 2], [0, 1]], [[0, 1], [0, -1], [1, 0]])
    assert r.rank == 2 and r.conv_meets_lin and not r.origin_in_interior
    np.testing.assert_allclose(r.magnitudes, [0.5, 0.5, 0.0], atol=1e-12)


def test_forces_on_one_line_have_rank_one():
    r = fcgrasp.three_force_equilibrium(SQUARE_2X2, [[1, 0], [1, 2], [1, 0]], [[0, 1], [0, -1], [0, 1]])
    assert r.rank == 1 and r.conv_meets_lin and r.origin_in_interior
    np.testing.assert_allclose(r.magnitudes, [0.25, 0.5, 0.25], atol=1e-12)
    assert unit_force_wrenches(SQUARE_2X2, [[1, 0], [1, 2], [1, 0]], [[0, 1], [0, -1], [0, 1]]) @ r.magnitudes == pytest.approx(0)


# --- random cases against linprog --------------------------------------------------------


def random_case(rng, concurrent):
    v = np.array(SQUARE_2X2, float) + rng.normal(0, 0.05, (4, 2)) * [[0, 0], [1, 0], [1, 1], [0, 1]]
    edges = rng.integers(0, 4, 3)
    t = rng.uniform(0.05, 0.95, 3)
    nxt = np.roll(v, -1, axis=0)
    points = v[edges] + t[:, None] * (nxt[edges] - v[edges])
    if concurrent:
        q = rng.uniform(-1, 3, 2)
        directions = (q - points) * rng.choice([-1, 1], 3)[:, None]
        directions[np.linalg.norm(directions, axis=1) < 1e-3] = [1.0, 0.0]
    else:
        directions = rng.normal(size=(3, 2))
    return v, points, directions


@pytest.mark.parametrize("concurrent", [True, False])
def test_random_three_force_cases_agree_with_linprog(concurrent):
    rng = np.random.default_rng(11 if concurrent else 12)
    kinds = set()
    for _ in range(150):
        v, points, directions = random_case(rng, concurrent)
        r = fcgrasp.three_force_equilibrium(v, points, directions)
        a = unit_force_wrenches(v, r.contacts, directions)
        np.testing.assert_allclose(r.wrenches, a, atol=1e-9)
        assert r.rank == np.linalg.matrix_rank(a, tol=1e-8)
        f = equilibrium_weights(a) if r.rank < 3 else None
        margin = lp_interior_margin(a) if r.rank < 3 else None
        assert (r.magnitudes is not None) == (f is not None)
        if f is not None:
            np.testing.assert_allclose(r.magnitudes, f, atol=1e-6)
            np.testing.assert_allclose(a @ r.magnitudes, 0, atol=1e-8)
        assert r.origin_in_interior == (margin is not None and margin > FC_TOL)
        assert r.conv_meets_lin == (r.rank < 3 and lp_conv_meets_lin(a))
        kinds.add((r.rank, r.conv_meets_lin, r.origin_in_interior))
    if concurrent:
        # All cases seen: interior, line-meeting without equilibrium in the given senses, neither.
        assert {(2, True, True), (2, True, False), (2, False, False)} <= kinds, kinds
    else:
        assert kinds == {(3, False, False)}


# --- API ------------------------------------------------------------------------------------


def test_bad_input_names_the_argument():
    with pytest.raises(fcgrasp.InvalidArgumentError, match=r"direction 2 is \(0, 0\)"):
        fcgrasp.three_force_equilibrium(TRIANGLE, TRIANGLE_MIDS, [[0, 1], [1, 0], [0, 0]])
    with pytest.raises(fcgrasp.InvalidArgumentError, match="direction 0"):
        fcgrasp.three_force_equilibrium(TRIANGLE, TRIANGLE_MIDS, [[np.nan, 1], [1, 0], [0, 1]])
    with pytest.raises(fcgrasp.InvalidArgumentError, match=r"`directions`.*\(3, 2\)"):
        fcgrasp.three_force_equilibrium(TRIANGLE, TRIANGLE_MIDS, [[0, 1], [1, 0]])
    with pytest.raises(fcgrasp.InvalidArgumentError, match=r"`contacts`.*exactly 3"):
        fcgrasp.three_force_equilibrium(TRIANGLE, TRIANGLE_MIDS[:2], [[0, 1], [1, 0], [0, 1]])
    with pytest.raises(fcgrasp.InvalidContactError, match="contact 1"):
        fcgrasp.three_force_equilibrium(TRIANGLE, [[0.5, 0], [0.5, 0.5], [0.25, H / 2]], [[0, 1], [1, 0], [0, 1]])
    with pytest.raises(TypeError):
        fcgrasp.three_force_equilibrium(TRIANGLE, TRIANGLE_MIDS, "up")


def test_three_force_result_is_immutable_and_json_serialisable():
    r = fcgrasp.three_force_equilibrium(SQUARE_2X2, [[0.5, 0], [2, 1.5], [1, 2]], [[0, 1], [-1, 0], [0, -1]])
    d = json.loads(json.dumps(r.to_dict(), allow_nan=False))
    assert d["rank"] == 3 and d["magnitudes"] is None and len(d["wrenches"]) == 3
    assert repr(r).startswith("ThreeForceEquilibrium(rank=3")
    with pytest.raises(AttributeError):
        r.rank = 2
