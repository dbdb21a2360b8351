"""Independent NumPy/SciPy references for the tests, and the polygons the tests share.

Nothing here imports fcgrasp: every function is written from docs/conventions.md
(§2 geometry, §3 wrenches and the tests) with numpy and scipy only, so that fcgrasp is
only ever the thing under test. The test modules import from here (pytest puts
``tests/`` on ``sys.path``); none keeps its own copy.

Tolerance of the LP force-closure check
---------------------------------------
``lp_force_closure`` decides "the origin is in the interior of conv(W)" with ONE
tolerance, ``FC_TOL = 1e-9``, used twice:

* rank: ``W`` must span R^3, its third singular value above ``FC_TOL`` times its
  largest one (the wrench columns of the tests have norms between 1 and about 2.5,
  so this is 1e-9 absolute within that factor);
* margin: the LP ``max t  s.t.  W lambda = 0, sum lambda = 1, lambda_i >= t`` must
  give ``t* > FC_TOL``.

Both are invariant under a uniform scaling of ``W``. The rank test is needed because a
positive null combination of a rank-2 ``W`` (e.g. frictionless forces whose lines all
meet in one point) has a positive LP margin but is not force closure. NumPy's default
rank tolerance (``max(m, 3) * eps * s_max``, about 1e-15) sits at the rounding level of
the torques, so a structurally rank-2 ``W`` computed in floating point could pass it;
1e-9 leaves six orders of magnitude above rounding and matches the margin threshold.
On every grasp the callers check, the third singular value is at least 1e-5 of the
largest and the LP is either infeasible or has ``t* >= 6e-5``, so neither threshold
is near a decision.
"""

from __future__ import annotations

import itertools
import math

import numpy as np
from scipy.optimize import linprog
from scipy.spatial import ConvexHull, QhullError

# --------------------------------------------------------------------------------------
# Shared polygons and contacts
# --------------------------------------------------------------------------------------

#: The unit square, CCW: centroid (0.5, 0.5), rho = sqrt(2) / 2.
SQUARE = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]
#: The square of side 2, CCW: centroid (1, 1), rho = sqrt(2).
SQUARE_2X2 = [[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]]
#: Height of the equilateral triangle of side 1.
TRIANGLE_HEIGHT = math.sqrt(3) / 2
#: The equilateral triangle of side 1, CCW, base on the x axis.
TRIANGLE = [[0.0, 0.0], [1.0, 0.0], [0.5, TRIANGLE_HEIGHT]]
#: Its edge midpoints, in edge order.
TRIANGLE_MIDS = [[0.5, 0.0], [0.75, TRIANGLE_HEIGHT / 2], [0.25, TRIANGLE_HEIGHT / 2]]
#: An invalid polygon: edges 0 and 2 cross.
BOWTIE = [[0, 0], [1, 1], [1, 0], [0, 1]]

# --------------------------------------------------------------------------------------
# Polygon geometry (conventions §2)
# --------------------------------------------------------------------------------------


def _shoelace(v):
    """Twice the signed area and the area centroid, both computed about v[0] (which
    avoids the cancellation of large coordinates)."""
    v = np.asarray(v, dtype=float)
    o = v[0]
    q = v - o
    qn = np.roll(q, -1, axis=0)
    cr = q[:, 0] * qn[:, 1] - qn[:, 0] * q[:, 1]
    a2 = cr.sum()
    return a2, o + ((q + qn) * cr[:, None]).sum(axis=0) / (3.0 * a2)


def signed_area(v):
    """Shoelace area: positive for CCW vertices, negative for CW."""
    return 0.5 * float(_shoelace(v)[0])


def centroid(v):
    """Area centroid of a simple polygon (shoelace formula)."""
    return _shoelace(v)[1]


def rho(v):
    """Torque scale: the largest distance from the area centroid to a vertex."""
    v = np.asarray(v, dtype=float)
    return float(np.max(np.hypot(*(v - centroid(v)).T)))


def perimeter(v):
    """Sum of the edge lengths."""
    v = np.asarray(v, dtype=float)
    return float(np.hypot(*(np.roll(v, -1, axis=0) - v).T).sum())


def is_convex(v):
    """Whether all turns have the same sign; None when a turn is too flat to tell."""
    v = np.asarray(v, dtype=float)
    d = np.roll(v, -1, axis=0) - v
    dn = np.roll(d, -1, axis=0)
    cr = d[:, 0] * dn[:, 1] - d[:, 1] * dn[:, 0]
    scale = np.hypot(*d.T) * np.hypot(*dn.T)
    if np.any(np.abs(cr) < 1e-9 * scale):
        return None
    return bool(np.all(cr > 0) or np.all(cr < 0))


def edge_frames(v):
    """Per edge: start vertex, unit direction tau, length and unit inward normal (the
    left normal for CCW vertices, the right one for CW)."""
    v = np.asarray(v, dtype=float)
    d = np.roll(v, -1, axis=0) - v
    length = np.hypot(*d.T)
    tau = d / length[:, None]
    left = np.stack([-tau[:, 1], tau[:, 0]], axis=1)
    return v, tau, length, left if signed_area(v) > 0 else -left


def contact_frames(v, edges, t):
    """Points, unit tangents and unit inward normals of contacts given as (edge, t);
    ``edges`` and ``t`` may have any (equal) shape."""
    v = np.asarray(v, dtype=float)
    edges = np.asarray(edges)
    t = np.asarray(t, dtype=float)
    a = v[edges]
    d = v[(edges + 1) % len(v)] - a
    tau = d / np.hypot(d[..., 0], d[..., 1])[..., None]
    p = a + t[..., None] * d
    left = np.stack([-tau[..., 1], tau[..., 0]], axis=-1)
    return p, tau, left if signed_area(v) > 0 else -left


def edge_distances(v, points):
    """(P, n) distances from points (P, 2) to each edge of the polygon."""
    v = np.asarray(v, dtype=float)
    points = np.asarray(points, dtype=float)
    a, b = v, np.roll(v, -1, axis=0)
    d = b - a
    w = points[:, None, :] - a[None, :, :]
    u = np.clip((w * d).sum(-1) / (d * d).sum(-1), 0.0, 1.0)
    return np.hypot(*(w - u[..., None] * d).transpose(2, 0, 1))


def nearest_edges(v, points):
    """Index of the edge nearest to each point."""
    return np.argmin(edge_distances(v, points), axis=1)


def point_at_arc_length(v, s):
    """contacts_at by hand: the point at arc length (s mod 1) * perimeter from v[0]."""
    v = np.asarray(v, dtype=float)
    d = np.roll(v, -1, axis=0) - v
    lengths = np.hypot(*d.T)
    cum = np.r_[0.0, np.cumsum(lengths)]
    a = np.mod(s, 1.0) * cum[-1]
    i = np.clip(np.searchsorted(cum, a, side="right") - 1, 0, len(v) - 1)
    u = (a - cum[i]) / lengths[i]
    return v[i] + u[:, None] * d[i]


def rotation(theta):
    """The 2 x 2 matrix of a CCW rotation by theta (apply as ``points @ rotation(theta).T``)."""
    return np.array([[np.cos(theta), -np.sin(theta)], [np.sin(theta), np.cos(theta)]])


# --------------------------------------------------------------------------------------
# Wrenches (conventions §3)
# --------------------------------------------------------------------------------------


def wrench_matrix(v, points, forces):
    """Columns (f_x, f_y, cross(p - c, f) / rho) of forces (m, 2) applied at points (m, 2)."""
    c, r_max = centroid(v), rho(v)
    forces = np.asarray(forces, dtype=float)
    r = np.asarray(points, dtype=float) - c
    torque = (r[:, 0] * forces[:, 1] - r[:, 1] * forces[:, 0]) / r_max
    return np.vstack([forces[:, 0], forces[:, 1], torque])


def unit_force_wrenches(v, points, directions):
    """Wrench matrix of unit forces along the given directions (normalised here)."""
    u = np.asarray(directions, dtype=float)
    return wrench_matrix(v, points, u / np.linalg.norm(u, axis=1)[:, None])


def cone_wrenches(v, points, tau, normal, mu):
    """Primitive wrenches n + mu tau, n - mu tau of each contact, in contact order (just n
    when mu = 0)."""
    points, tau, normal = (np.asarray(x, dtype=float) for x in (points, tau, normal))
    if mu > 0:
        forces = np.stack([normal + mu * tau, normal - mu * tau], axis=1).reshape(-1, 2)
        return wrench_matrix(v, np.repeat(points, 2, axis=0), forces)
    return wrench_matrix(v, points, normal)


def primitive_wrenches(v, edges, t, mu):
    """The 3 x m primitive wrench matrix of contacts given as (edge, t)."""
    p, tau, n = contact_frames(v, edges, t)
    return cone_wrenches(v, p, tau, n, mu)


def wrenches_at(v, points, mu):
    """The 3 x m primitive wrench matrix of contact points, each on its nearest edge."""
    _, tau, _, normal = edge_frames(v)
    edges = nearest_edges(v, points)
    return cone_wrenches(v, points, tau[edges], normal[edges], mu)


# --------------------------------------------------------------------------------------
# Linear programs (scipy.optimize.linprog with HiGHS)
# --------------------------------------------------------------------------------------

#: The tolerance of lp_force_closure (rank and LP margin; see the module docstring).
FC_TOL = 1e-9

_TIGHT = {"primal_feasibility_tolerance": 1e-10, "dual_feasibility_tolerance": 1e-10}


def unit_columns(w):
    """W with every column scaled to length 1 (the cone W spans is unchanged)."""
    return w / np.linalg.norm(w, axis=0)


def _linprog(*args, tight=False, **kwargs):
    """linprog with HiGHS; None when HiGHS gives up (status 4, numerical trouble),
    which only happens with the tight tolerances on near-degenerate problems."""
    res = linprog(*args, method="highs", options=_TIGHT if tight else None, **kwargs)
    if res.status == 4 and tight:
        res = linprog(*args, method="highs", **kwargs)
    if res.status == 4:
        return None
    assert res.status in (0, 2), f"linprog failed: {res.message}"
    return res


def _equilibrium_lp(w, tight):
    m = w.shape[1]
    a_eq = np.vstack([w, np.ones((1, m))])
    b_eq = np.array([0.0, 0.0, 0.0, 1.0])
    return _linprog(np.zeros(m), A_eq=a_eq, b_eq=b_eq, bounds=(0, None), tight=tight)


def lp_equilibrium(w, tight=False):
    """Whether lambda >= 0, sum lambda = 1, W lambda = 0 is feasible (the origin is in
    conv(W)); None when HiGHS gives up."""
    res = _equilibrium_lp(w, tight)
    return None if res is None else res.status == 0


def equilibrium_weights(w):
    """A feasible lambda of lp_equilibrium (in W's own column scale), or None."""
    res = _equilibrium_lp(w, tight=False)
    return res.x if res is not None and res.status == 0 else None


def lp_interior_margin(w, tight=False):
    """max t s.t. W lambda = 0, sum lambda = 1, lambda_i >= t >= 0: > 0 iff the origin
    is in the relative interior of conv(W). None when the origin is not in conv(W) (or
    HiGHS gives up); t is at most 1/m."""
    m = w.shape[1]
    c = np.zeros(m + 1)
    c[-1] = -1.0
    a_ub = np.hstack([-np.eye(m), np.ones((m, 1))])
    a_eq = np.vstack([np.hstack([w, np.zeros((3, 1))]), np.r_[np.ones(m), 0.0]])
    b_eq = np.array([0.0, 0.0, 0.0, 1.0])
    res = _linprog(
        c,
        A_ub=a_ub,
        b_ub=np.zeros(m),
        A_eq=a_eq,
        b_eq=b_eq,
        bounds=[(0, None)] * m + [(0, 1)],
        tight=tight,
    )
    return float(res.x[-1]) if res is not None and res.status == 0 else None


def lp_force_closure(w):
    """Origin in the interior of conv(W): rank 3 and a strictly positive null
    combination, both to FC_TOL (see the module docstring)."""
    s = np.linalg.svd(w, compute_uv=False)
    if len(s) < 3 or s[2] <= FC_TOL * s[0]:
        return False
    t = lp_interior_margin(w)
    return t is not None and t > FC_TOL


def separation_margin(w, tight=False):
    """Verified margin of the best separating plane: min_j a.u_j / |a| for the plane a
    the LP ``max t s.t. a . u_j >= t`` returns (u_j the unit columns). > 0 proves the
    origin is outside conv(W), at distance at least that times min_j |w_j|."""
    u = unit_columns(w)
    m = u.shape[1]
    c = np.array([0.0, 0.0, 0.0, -1.0])
    a_ub = np.hstack([-u.T, np.ones((m, 1))])
    res = _linprog(c, A_ub=a_ub, b_ub=np.zeros(m), bounds=[(-1, 1)] * 3 + [(0, None)], tight=tight)
    if res is None:
        return 0.0
    a = res.x[:3]
    na = np.linalg.norm(a)
    if na == 0.0:
        return 0.0
    return float(np.min(a @ u) / na)


def relative_rank3_gap(w):
    """Smallest / largest singular value of the unit-column W (0 when m < 3)."""
    s = np.linalg.svd(unit_columns(w), compute_uv=False)
    return float(s[2] / s[0]) if len(s) == 3 else 0.0


def lp_conv_meets_lin(a):
    """Three columns: whether lambda a_1 + (1 - lambda) a_2 = s a_3 for some lambda in
    [0, 1] and real s (the segment conv(a_1, a_2) meets the line lin(a_3))."""
    # Variables lambda, s: lambda (a1 - a2) - s a3 = -a2.
    a_eq = np.column_stack([a[:, 0] - a[:, 1], -a[:, 2]])
    res = _linprog(np.zeros(2), A_eq=a_eq, b_eq=-a[:, 1], bounds=[(0, 1), (None, None)])
    return res is not None and res.status == 0


def lp_nguyen_step4_margin(v, order):
    """Nguyen's steps 1-4 by LP: the largest s such that P12, P34 exist with every band
    coordinate in [s, 1 - s] and P34 - P12 = a1 n1 + a2 n2 = -(a3 n3 + a4 n4) (or the
    same with the sign of the difference flipped), every a_i >= s. The construction's
    steps 1-4 succeed iff s > 0."""
    start, tau, length, normal = edge_frames(v)
    e = list(order)
    best = -np.inf
    for sign in (1.0, -1.0):
        # Variables: P12 (2), P34 (2), a1..a4, s.  Maximise s.
        nv = 9
        a_eq, b_eq, a_ub, b_ub = [], [], [], []
        for k in range(2):  # P34 - P12 = sign (a1 n1 + a2 n2), and = -sign (a3 n3 + a4 n4)
            row = np.zeros(nv)
            row[2 + k], row[k] = 1.0, -1.0
            row[4] = -sign * normal[e[0]][k]
            row[5] = -sign * normal[e[1]][k]
            a_eq.append(row)
            b_eq.append(0.0)
            row = np.zeros(nv)
            row[2 + k], row[k] = 1.0, -1.0
            row[6] = sign * normal[e[2]][k]
            row[7] = sign * normal[e[3]][k]
            a_eq.append(row)
            b_eq.append(0.0)
        for point, edge in [(0, e[0]), (0, e[1]), (1, e[2]), (1, e[3])]:
            # t = (P - a) . tau / l in [s, 1 - s]
            g = np.zeros(nv)
            g[2 * point:2 * point + 2] = tau[edge] / length[edge]
            off = np.dot(start[edge], tau[edge]) / length[edge]
            row = -g.copy()
            row[8] = 1.0
            a_ub.append(row)  # s - t <= 0
            b_ub.append(-off)
            row = g.copy()
            row[8] = 1.0
            a_ub.append(row)  # t + s <= 1
            b_ub.append(1.0 + off)
        for k in range(4):
            row = np.zeros(nv)
            row[4 + k], row[8] = -1.0, 1.0  # s <= a_k
            a_ub.append(row)
            b_ub.append(0.0)
        c = np.zeros(nv)
        c[8] = -1.0
        bounds = [(None, None)] * 4 + [(0, None)] * 4 + [(None, 1)]
        res = _linprog(c, A_ub=np.array(a_ub), b_ub=b_ub, A_eq=np.array(a_eq), b_eq=b_eq, bounds=bounds)
        if res is not None and res.status == 0:
            best = max(best, -res.fun)
    return best


# --------------------------------------------------------------------------------------
# Hulls, distances and closed forms
# --------------------------------------------------------------------------------------


def hull_epsilon(w):
    """Least distance from the origin to a facet plane of conv(W) (scipy's ConvexHull,
    unit facet normals): epsilon when the origin is inside, <= 0 otherwise."""
    hull = ConvexHull(w.T)
    return float(np.min(-hull.equations[:, 3]))


def distance_outside(w):
    """Distance from the origin to conv(W), assuming the origin is outside conv(W):
    the least distance to a vertex, an edge or a triangle of the columns of W."""
    pts = w.T
    m = len(pts)
    best = float(np.min(np.linalg.norm(pts, axis=1)))
    if m >= 2:
        i, j = np.array(list(itertools.combinations(range(m), 2))).T
        a, e = pts[i], pts[j] - pts[i]
        ee = (e * e).sum(1)
        s = np.clip(-(a * e).sum(1) / np.where(ee > 0, ee, 1.0), 0.0, 1.0)
        best = min(best, float(np.min(np.linalg.norm(a + s[:, None] * e, axis=1))))
    if m >= 3:
        i, j, k = np.array(list(itertools.combinations(range(m), 3))).T
        a, e1, e2 = pts[i], pts[j] - pts[i], pts[k] - pts[i]
        g11, g12, g22 = (e1 * e1).sum(1), (e1 * e2).sum(1), (e2 * e2).sum(1)
        r1, r2 = -(a * e1).sum(1), -(a * e2).sum(1)
        det = g11 * g22 - g12 * g12
        ok = det > 1e-12 * g11 * g22
        det = np.where(ok, det, 1.0)
        x = (r1 * g22 - r2 * g12) / det
        y = (g11 * r2 - g12 * r1) / det
        inside = ok & (x >= 0) & (y >= 0) & (x + y <= 1)
        if inside.any():
            nrm = np.cross(e1[inside], e2[inside])
            dist = np.abs((nrm * a[inside]).sum(1)) / np.linalg.norm(nrm, axis=1)
            best = min(best, float(np.min(dist)))
    return best


def two_finger_required_friction(p, tau, n):
    """Closed form for 2 fingers. Zero net force and torque make the two forces
    opposite and directed along the line p0 p1 (d its direction). Both can have a
    positive normal component iff d.n_0 and d.n_1 have opposite signs, and then
    mu* = max_i |d.tau_i| / |d.n_i|; otherwise no friction suffices (inf)."""
    d = p[1] - p[0]
    if not np.any(d):
        return math.inf  # one point: the forces share a normal and cannot cancel
    d = d / np.linalg.norm(d)
    dn = n @ d
    if not dn[0] * dn[1] < 0:
        return math.inf
    return float(np.max(np.abs(tau @ d) / np.abs(dn)))


# --------------------------------------------------------------------------------------
# Random polygons and grasps
# --------------------------------------------------------------------------------------


def random_convex(rng, n=None):
    """A random convex polygon, CCW, area > 0.05, inside the unit disc: the hull of
    random points at random radii. With n, redrawn until the hull has exactly n
    vertices; without, 3-12 points are drawn and the hull may have fewer."""
    exact = n is not None
    if not exact:
        n = int(rng.integers(3, 13))
    while True:
        ang = rng.uniform(0, 2 * np.pi, n)
        r = rng.uniform(rng.uniform(0.2, 0.95), 1.0, n)
        pts = np.c_[r * np.cos(ang), r * np.sin(ang)]
        try:
            hull = ConvexHull(pts)
        except QhullError:  # degenerate draw: redraw
            continue
        if hull.volume > 0.05 and (not exact or len(hull.vertices) == n):
            return pts[hull.vertices]  # CCW


def random_star(rng):
    """A random star-shaped (generally non-convex) simple polygon, CCW, 3-12 vertices:
    sorted random angles (no gap of 0.9 pi or more) at random radii."""
    n = int(rng.integers(3, 13))
    while True:
        ang = np.sort(rng.uniform(0, 2 * np.pi, n))
        gaps = np.diff(np.r_[ang, ang[0] + 2 * np.pi])
        if gaps.max() < 0.9 * np.pi and gaps.min() > 0.05:
            break
    r = rng.uniform(0.2, 1.0, n)
    return np.c_[r * np.cos(ang), r * np.sin(ang)]  # CCW, star-shaped about 0


def random_similarity(rng, v):
    """v rotated, scaled by 10^U(-1, 1) and moved by up to 5 at random."""
    rot = rotation(rng.uniform(0, 2 * np.pi))
    scale = 10.0 ** rng.uniform(-1, 1)
    shift = rng.uniform(-5, 5, 2)
    return scale * v @ rot.T + shift


def random_contacts(rng, v, k):
    """k contacts (edge, t), t in (0.02, 0.98), each at least 1e-5 rho away from every
    other edge (so that the point names its edge unambiguously)."""
    n_v = len(v)
    r_max = rho(v)
    edges = np.empty(k, dtype=np.int64)
    ts = np.empty(k)
    for f in range(k):
        while True:
            e = int(rng.integers(0, n_v))
            t = float(rng.uniform(0.02, 0.98))
            p = v[e] + t * (v[(e + 1) % n_v] - v[e])
            dist = edge_distances(v, p[None])[0]
            dist[e] = np.inf
            if dist.min() > 1e-5 * r_max:
                break
        edges[f], ts[f] = e, t
    return edges, ts


# --------------------------------------------------------------------------------------
# Tiny friction and the equilibrium that presses every finger most
# --------------------------------------------------------------------------------------


def whitened(w):
    """W mapped by the invertible linear map that makes its rows orthonormal (from its
    SVD). Force closure (the origin interior to conv(W)) is invariant under invertible
    linear maps, and the map makes the thin hulls of tiny friction well scaled for the
    LP."""
    u, s, _ = np.linalg.svd(w, full_matrices=False)
    return (u.T @ w) / s[:, None]


def lp_max_min_normal(w, per_finger):
    """max s s.t. W lambda = 0, sum lambda = 1, lambda >= 0 and each finger's normal
    force (the sum of its ``per_finger`` cone-edge weights, each edge of normal
    component 1) >= s. Returns s, or None when there is no equilibrium."""
    m = w.shape[1]
    k = m // per_finger
    c = np.zeros(m + 1)
    c[-1] = -1.0
    a_ub = np.zeros((k, m + 1))
    for i in range(k):
        a_ub[i, i * per_finger:(i + 1) * per_finger] = -1.0
        a_ub[i, -1] = 1.0
    a_eq = np.vstack([np.hstack([w, np.zeros((3, 1))]), np.r_[np.ones(m), 0.0]])
    res = _linprog(c, A_ub=a_ub, b_ub=np.zeros(k), A_eq=a_eq, b_eq=[0, 0, 0, 1],
                   bounds=[(0, None)] * m + [(None, None)])
    return float(res.x[-1]) if res is not None and res.status == 0 else None

def slide_along_boundary(v, edges, t, delta):
    """Contacts (edge, t) moved by arc lengths ``delta`` (any shape ending in k) along
    the boundary, across vertices and round the perimeter: the new (edges, t)."""
    v = np.asarray(v, dtype=float)
    lengths = np.hypot(*(np.roll(v, -1, axis=0) - v).T)
    cum = np.r_[0.0, np.cumsum(lengths)]
    arc = cum[np.asarray(edges)] + np.asarray(t) * lengths[np.asarray(edges)]
    a = np.mod(arc + np.asarray(delta), cum[-1])
    e = np.clip(np.searchsorted(cum, a, side="right") - 1, 0, len(v) - 1)
    return e, (a - cum[e]) / lengths[e]


def lp_epsilon(w):
    """Epsilon by SciPy: the hull inradius when lp_force_closure, else 0."""
    return max(hull_epsilon(w), 0.0) if lp_force_closure(w) else 0.0

# Antipodal (parallel-jaw) regions
# --------------------------------------------------------------------------------------


def antipodal_region(v, i, j, mu, direction="close", margin=0.0):
    """The exact region of (t_i, t_j) where contacts on edges i, j make a 2-finger
    force-closure jaw grasp closing (or opening) along ab, as a shapely polygon: the
    unit square (less the margin) cut by the four cone half-planes, each built as a
    large shapely half-plane polygon."""
    from shapely.geometry import Polygon as ShapelyPolygon, box

    v, tau, length, normal = edge_frames(v)
    c0 = v[j] - v[i]
    u = -tau[i] * length[i]
    w = tau[j] * length[j]
    mi, mj = margin / length[i], margin / length[j]
    region = box(mi, mj, 1 - mi, 1 - mj)
    sign = 1.0 if direction == "close" else -1.0
    axes = [sign * normal[i], -sign * normal[j]]
    big = 1e3
    for side, k in enumerate((i, j)):
        for s in (1.0, -1.0):
            g = mu * axes[side] + s * tau[k]
            a, b, c = g @ u, g @ w, g @ c0  # a x + b y + c >= 0
            norm = math.hypot(a, b)
            if norm == 0:
                if c < 0:
                    return ShapelyPolygon()
                continue
            nx, ny = a / norm, b / norm
            px, py = -nx * c / norm, -ny * c / norm  # a point on the line
            tx, ty = -ny, nx
            half = ShapelyPolygon([
                (px - big * tx, py - big * ty),
                (px + big * tx, py + big * ty),
                (px + big * tx + big * nx, py + big * ty + big * ny),
                (px - big * tx + big * nx, py - big * ty + big * ny),
            ])
            region = region.intersection(half)
    return region


def opening_disc_preimage(v, i, j, radius, segments=20000):
    """The set of (t_i, t_j) with |b - a| <= radius (edges i, j not parallel), as a
    shapely polygon: a fine regular polygon around the disc |d| <= radius mapped back
    through d = c0 - t_i e_i + t_j e_j (circumscribed, so it holds the true set)."""
    from shapely.geometry import Polygon as ShapelyPolygon

    v, tau, length, _ = edge_frames(v)
    c0 = v[j] - v[i]
    m = np.column_stack([-tau[i] * length[i], tau[j] * length[j]])
    ang = np.linspace(0, 2 * np.pi, segments, endpoint=False)
    r = radius / np.cos(np.pi / segments)
    d = np.c_[r * np.cos(ang), r * np.sin(ang)]
    t = np.linalg.solve(m, (d - c0).T).T
    return ShapelyPolygon(t)


def stub_properties(class_name):
    """The properties the stub file declares for ``class_name``, in order: its own,
    then those of its base classes declared in the stub."""
    import ast
    from pathlib import Path

    import fcgrasp

    tree = ast.parse(Path(fcgrasp.__file__).with_name("_core.pyi").read_text())
    classes = {n.name: n for n in tree.body if isinstance(n, ast.ClassDef)}

    def properties(name):
        cls = classes[name]
        own = [
            f.name
            for f in cls.body
            if isinstance(f, ast.FunctionDef) and any(getattr(d, "id", None) == "property" for d in f.decorator_list)
        ]
        inherited = [p for base in cls.bases if getattr(base, "id", None) in classes for p in properties(base.id)]
        return own + inherited

    return properties(class_name)
