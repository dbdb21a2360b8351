"""Force closure at tiny friction, required friction against force closure, and the equilibrium forces that press every finger most, each against SciPy's LP."""

from __future__ import annotations

import math

import numpy as np
import pytest

import fcgrasp
from reference import (
    SQUARE,
    TRIANGLE,
    TRIANGLE_MIDS,
    lp_force_closure,
    lp_max_min_normal,
    random_contacts,
    random_convex,
    random_star,
    rotation,
    whitened,
    wrench_matrix,
    wrenches_at,
)

L_SHAPE = [[0, 0], [50, 0], [50, 20], [30, 20], [30, 60], [0, 60]]
ROTATED = (np.array([[0, 0], [3, 0], [3, 1], [0, 1]]) @ rotation(0.3).T + [5, -2]).tolist()
ROTATED_PAIR = (np.array([[0.7, 0], [0.7, 1]]) @ rotation(0.3).T + [5, -2]).tolist()

CASES = [
    ("square pinched", SQUARE, [[0.5, 0], [0.5, 1]]),
    ("triangle midpoints", TRIANGLE, TRIANGLE_MIDS),
    ("rotated off-centre pair", ROTATED, ROTATED_PAIR),
    ("L opposed", L_SHAPE, [[0, 40], [30, 40]]),
]


@pytest.mark.parametrize("name, v, pts", CASES, ids=[c[0] for c in CASES])
@pytest.mark.parametrize("mu", [1e-6, 1e-7, 1e-9, 1e-10])
def test_tiny_friction_is_force_closure_as_the_lp_says(name, v, pts, mu):
    w = wrenches_at(np.array(v, float), np.array(pts, float), mu)
    assert lp_force_closure(whitened(w))
    assert fcgrasp.is_force_closure(v, pts, mu=mu)
    assert fcgrasp.epsilon(v, pts, mu=mu) > 0
    assert fcgrasp.analyze(v, pts, mu=mu).force_closure
    assert not fcgrasp.is_force_closure(v, pts, mu=0.0)


@pytest.mark.parametrize("mu", [1e-5, 1e-7, 1e-9, 1e-10])
def test_pinched_square_epsilon_is_mu_over_sqrt3(mu):
    # By hand: the wrench hull of the two cones is a tetrahedron whose nearest facet
    # is at mu / sqrt(3) in the frame c = (0.5, 0.5), rho = sqrt(2) / 2.
    got = fcgrasp.epsilon(SQUARE, [[0.5, 0], [0.5, 1]], mu=mu)
    assert got == pytest.approx(mu / math.sqrt(3), rel=1e-6)


def _grasps(seed, count, ks):
    rng = np.random.default_rng(seed)
    for case in range(count):
        v = random_convex(rng) if case % 2 else random_star(rng)
        k = ks[case % len(ks)]
        e, t = random_contacts(rng, v, k)
        pts = np.array([v[a] + b * (v[(a + 1) % len(v)] - v[a]) for a, b in zip(e, t)])
        yield v, pts


def test_force_closure_for_every_mu_above_required_friction():
    checked = 0
    for v, pts in _grasps(5, 160, [2, 3, 3, 4]):
        mu_star = fcgrasp.required_friction(v, pts)
        if not math.isfinite(mu_star):
            assert not fcgrasp.is_force_closure(v, pts, mu=1e5)
            continue
        for factor in (1.001, 1.1, 2.0, 10.0):
            mu = mu_star * factor if mu_star > 0 else factor - 1.0
            assert lp_force_closure(whitened(wrenches_at(v, pts, mu)))
            assert fcgrasp.is_force_closure(v, pts, mu=mu)
        if mu_star > 0:
            assert not fcgrasp.is_force_closure(v, pts, mu=mu_star * 0.999)
        checked += 1
    assert checked > 100


def test_required_friction_mu_is_deprecated():
    with pytest.warns(DeprecationWarning, match="mu is deprecated"):
        assert fcgrasp.required_friction(SQUARE, [[0.5, 0], [0.5, 1]], mu=0.3) == 0.0


def _normal_parts(v, pts, forces):
    normals = fcgrasp.analyze(v, pts, mu=0.3).normals
    return np.einsum("ij,ij->i", forces, normals)


def test_equilibrium_forces_press_every_finger_most():
    # Where several equilibria exist at mu* (here: frictionless ones, mu* = 0), the
    # forces are the equilibrium maximising the smallest normal force (LP).
    seen = 0
    for v, pts in _grasps(11, 400, [4, 5, 6]):
        if fcgrasp.required_friction(v, pts) != 0.0:
            continue
        a = fcgrasp.analyze(v, pts, mu=0.3)
        normal = _normal_parts(v, pts, a.forces)
        assert normal.sum() == pytest.approx(1.0, abs=1e-9)
        want = lp_max_min_normal(wrenches_at(v, pts, 0.0), 1)
        assert want is not None
        assert normal.min() == pytest.approx(want, abs=1e-7)
        seen += 1
    assert seen >= 10


def test_four_fingers_on_the_square_share_the_load():
    mids = [[0.5, 0], [1, 0.5], [0.5, 1], [0, 0.5]]
    a = fcgrasp.analyze(SQUARE, mids, mu=0.3)
    np.testing.assert_allclose(_normal_parts(SQUARE, mids, a.forces), 0.25, atol=1e-12)


def test_grip_forces_press_every_finger_most_at_the_given_friction():
    # grip_forces: at the analysis' own mu, the equilibrium maximising the smallest
    # normal force (normal parts summing to 1), against SciPy's LP; they balance and
    # stay in their cones; a force-closure grasp always has every finger pressing.
    seen_closure = seen_open = 0
    for case, (v, pts) in enumerate(_grasps(21, 240, [2, 3, 3, 4, 5])):
        mu = (0.15, 0.4, 0.8)[case % 3]
        a = fcgrasp.analyze(v, pts, mu=mu)
        want = lp_max_min_normal(wrenches_at(v, pts, mu), 2)
        if want is None:
            assert np.isnan(a.min_normal_force) and np.isnan(a.grip_forces).all()
            seen_open += 1
            continue
        f = a.grip_forces
        normal = np.einsum("ij,ij->i", f, a.normals)
        tangential = np.abs(f[:, 0] * a.normals[:, 1] - f[:, 1] * a.normals[:, 0])
        assert normal.sum() == pytest.approx(1.0, abs=1e-9)
        assert (tangential <= mu * normal + 1e-9).all()
        np.testing.assert_allclose(wrench_matrix(v, pts, f).sum(axis=1), 0.0, atol=1e-9)
        assert a.min_normal_force == pytest.approx(normal.min(), abs=1e-12)
        assert a.min_normal_force == pytest.approx(want, abs=1e-7)
        if lp_force_closure(wrenches_at(v, pts, mu)):
            assert a.min_normal_force > 1e-6
            seen_closure += 1
    assert seen_closure >= 40 and seen_open >= 20


def test_every_finger_of_a_solved_grasp_presses():
    # The forces at mu* may leave a finger idle; the grip forces at mu never do
    # on a force-closure grasp.
    rng = np.random.default_rng(8)
    solved = 0
    for case in range(40):
        v = random_convex(rng) if case % 2 else random_star(rng)
        r = fcgrasp.solve(v, seed=case)
        if not r.force_closure:
            continue
        solved += 1
        normal = np.einsum("ij,ij->i", r.grip_forces, r.normals)
        assert normal.min() > 1e-6, case
        assert r.min_normal_force == pytest.approx(normal.min(), abs=1e-12)
    assert solved >= 30
