"""The standard measures of analyze (epsilon_inf, volume, singular values, isotropy, contact polygon) and resistance, against SciPy ConvexHull, numpy.linalg.svd and LP."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from scipy.optimize import linprog
from scipy.spatial import ConvexHull

import fcgrasp
from fcgrasp.errors import InvalidArgumentError

from reference import (
    SQUARE,
    centroid,
    contact_frames,
    hull_epsilon,
    lp_force_closure,
    primitive_wrenches,
    random_contacts,
    random_convex,
    random_similarity,
    random_star,
    rho,
    wrench_matrix,
)


def _grasps(count, seed):
    rng = np.random.default_rng(seed)
    out = []
    while len(out) < count:
        v = random_convex(rng) if len(out) % 2 == 0 else random_star(rng)
        k = 2 + len(out) % 4
        mu = float(rng.uniform(0.0, 1.0)) if k >= 4 else float(rng.uniform(0.2, 1.0))
        edges, t = random_contacts(rng, v, k)
        p, _, _ = contact_frames(v, edges, t)
        out.append((v, edges, t, p, mu))
    return out


def _per_contact(w, k):
    per = w.shape[1] // k
    return [w[:, i * per:(i + 1) * per] for i in range(k)]


def _minkowski_points(w, k):
    groups = [np.c_[np.zeros(3), g].T for g in _per_contact(w, k)]
    return np.array([sum(c) for c in itertools.product(*groups)])


def _grasp_matrix(v, edges, t):
    p, tau, n = contact_frames(v, edges, t)
    pts = np.repeat(p, 2, axis=0)
    forces = np.stack([n, tau], axis=1).reshape(-1, 2)
    return wrench_matrix(v, pts, forces)


@pytest.mark.parametrize("case", range(12))
def test_measures_against_scipy_and_numpy(case):
    v, edges, t, p, mu = _grasps(12, 21)[case]
    a = fcgrasp.analyze(v, p, mu=mu)
    w = primitive_wrenches(v, edges, t, mu)
    k = len(edges)
    fc = lp_force_closure(w)
    if fc:
        expected = hull_epsilon(_minkowski_points(w, k).T)
        assert abs(a.epsilon_inf - expected) < 1e-9
        assert a.epsilon_inf >= a.epsilon - 1e-12  # the L1 set lies inside the L-inf one
    elif not a.force_closure:
        assert a.epsilon_inf == 0
    spread = np.linalg.svd(w[:, 1:] - w[:, :1], compute_uv=False) if w.shape[1] >= 4 else np.zeros(3)
    if len(spread) == 3 and spread[2] > 1e-6 * spread[0]:
        assert abs(a.volume - ConvexHull(w.T).volume) < 1e-9 * max(1.0, a.volume)
    else:  # the wrenches lie in one plane (e.g. two fingers on one edge)
        assert a.volume < 1e-12
    s = np.linalg.svd(_grasp_matrix(v, edges, t), compute_uv=False)
    assert abs(a.min_singular - s.min()) < 1e-9
    assert abs(a.isotropy - s.min() / s.max()) < 1e-9
    collinear = k < 3 or np.linalg.matrix_rank(p[1:] - p[0], tol=1e-9) < 2
    area = 0.0 if collinear else ConvexHull(p).volume
    assert abs(a.contact_polygon_area - area) < 1e-9
    assert abs(a.contact_centroid_offset - np.linalg.norm(p.mean(0) - centroid(v)) / rho(v)) < 1e-12


def _lp_resistance(w, k, wrench, norm):
    m = w.shape[1]
    # Variables alpha (m), lambda: W alpha + lambda wrench = 0, maximise lambda.
    a_eq = np.c_[w, np.asarray(wrench, float)]
    c = np.zeros(m + 1)
    c[-1] = -1
    if norm == "l1":
        a_ub = np.r_[np.ones(m), 0.0][None]
        b_ub = [1.0]
    else:
        per = m // k
        a_ub = np.zeros((k, m + 1))
        for i in range(k):
            a_ub[i, i * per:(i + 1) * per] = 1
        b_ub = np.ones(k)
    res = linprog(c, A_ub=a_ub, b_ub=b_ub, A_eq=a_eq, b_eq=np.zeros(3), bounds=[(0, None)] * (m + 1), method="highs")
    assert res.status == 0
    return res.x[-1]


@pytest.mark.parametrize("case", range(12))
def test_resistance_against_an_lp(case):
    v, edges, t, p, mu = _grasps(12, 22)[case]
    rng = np.random.default_rng(case)
    w = primitive_wrenches(v, edges, t, mu)
    a = fcgrasp.analyze(v, p, mu=mu)
    for _ in range(3):
        wrench = rng.normal(size=3)
        for norm in ("l1", "inf"):
            expected = _lp_resistance(w, len(edges), wrench, norm)
            got = fcgrasp.resistance(v, p, wrench, mu=mu, norm=norm)
            assert abs(got - expected) < 1e-7 * max(1.0, expected), (norm, got, expected)
            assert got == a.resistance(list(wrench), norm)


def test_measures_do_not_change_under_similarity_and_reversal():
    rng = np.random.default_rng(5)
    v = random_convex(rng, 7)
    edges, t = random_contacts(rng, v, 3)
    p, _, _ = contact_frames(v, edges, t)
    a = fcgrasp.analyze(v, p, mu=0.5)
    w = random_similarity(np.random.default_rng(6), v)
    fit, *_ = np.linalg.lstsq(np.c_[v, np.ones(len(v))], w, rcond=None)
    scale2 = abs(np.linalg.det(fit[:2]))
    b = fcgrasp.analyze(w, np.c_[p, np.ones(3)] @ fit, mu=0.5)
    c = fcgrasp.analyze(v[::-1], p, mu=0.5)
    for other in (b, c):
        for name in ("epsilon_inf", "volume", "min_singular", "isotropy", "contact_centroid_offset"):
            assert abs(getattr(other, name) - getattr(a, name)) < 1e-9, name
    assert abs(b.contact_polygon_area - scale2 * a.contact_polygon_area) < 1e-9 * b.contact_polygon_area
    assert abs(c.contact_polygon_area - a.contact_polygon_area) < 1e-12


def test_bad_wrench_and_norm_are_named():
    grasp = [[0.5, 0], [0.5, 1]]
    for bad in ([1, 2], [1, 2, float("nan")], [[1, 2, 3]], [1, 2, float("inf")]):
        with pytest.raises(InvalidArgumentError, match="wrench"):
            fcgrasp.resistance(SQUARE, grasp, bad)
    with pytest.raises(InvalidArgumentError, match="norm"):
        fcgrasp.resistance(SQUARE, grasp, [0, 1, 0], norm="l2")
    a = fcgrasp.analyze(SQUARE, grasp)
    with pytest.raises(InvalidArgumentError, match="norm"):
        a.resistance([0, 1, 0], "l2")
    with pytest.raises(InvalidArgumentError, match="wrench"):
        a.resistance([0, 1])
    assert fcgrasp.resistance(SQUARE, grasp, [0, 0, 0]) == float("inf")
