"""fcgrasp.antipodal_grasps with reachability on: complete up to the finest grid near the blocked border."""

from __future__ import annotations

import numpy as np
import pytest
from shapely.geometry import LineString, Point
from shapely.geometry import Polygon as ShapelyPolygon

import fcgrasp

import reference as ref

U_SHAPE = np.array([[0, 0], [3, 0], [3, 3], [2, 3], [2, 1], [1, 1], [1, 3], [0, 3]], dtype=float)
# A comb: three slots of different widths, with collinear tops (edges along one line).
COMB = np.array(
    [
        [0, 0],
        [4, 0],
        [4, 2],
        [3.4, 2],
        [3.4, 0.8],
        [2.6, 0.8],
        [2.6, 2],
        [2.2, 2],
        [2.2, 0.6],
        [1.0, 0.6],
        [1.0, 2],
        [0, 2],
    ],
    dtype=float,
)


def robustly_reachable(v, i, j, t, half, clearance):
    """Whether the jaws reach the grasp (edges i, j at parameters t) with room to spare:
    shapely's buffers by ``half + clearance`` of the jaws' paths (closing: from each
    contact away from the other; opening: the segment ab) meet no edge they may not
    (a closing path only its contact's edge, an opening one only the two contact
    edges). The buffer's round cap at a contact is the pad reaching half its width
    around it, as the core's certificate takes it (docs/antipodal.md)."""
    n = len(v)
    edges = [LineString([v[k], v[(k + 1) % n]]) for k in range(n)]
    p, _, normal = ref.contact_frames(v, np.array([i, j]), np.asarray(t))
    a, b = p
    w = (b - a) / np.linalg.norm(b - a)
    width = half + clearance
    if w @ normal[0] > 0:  # closing: ab points into the part at a
        for point, k, out in ((a, i, -w), (b, j, w)):
            sweep = LineString([point, point + 20 * out]).buffer(width)
            if any(sweep.intersects(e) for m, e in enumerate(edges) if m != k):
                return False
        return True
    sweep = LineString([a, b]).buffer(width)
    return not any(sweep.intersects(e) for m, e in enumerate(edges) if m not in (i, j))


@pytest.mark.parametrize(
    ("name", "jaw_width", "mu"),
    [("u", 0.0, 0.4), ("u", 0.3, 0.4), ("comb", 0.1, 0.5), ("star", 0.05, 0.6)],
)
def test_complete_with_jaws_against_the_lp_and_shapely(name, jaw_width, mu):
    """Dense random pairs: every force-closure pair (SciPy LP) whose jaws reach it
    with a clearance (shapely bands) lies in a returned region."""
    rng = np.random.default_rng(23)
    v = {"u": U_SHAPE, "comb": COMB, "star": ref.random_star(np.random.default_rng(4))}[name]
    g = fcgrasp.antipodal_grasps(v, mu, jaw_width=jaw_width, direction="both")
    polys = {}
    for r in g:
        polys.setdefault(tuple(int(e) for e in r.edges), []).append(ShapelyPolygon(r.polygon))
    n = len(v)
    diameter = max(np.linalg.norm(p - q) for p in v for q in v)
    # One cell of the finest grid (256 a side over a region's box, at most the unit
    # square) moves a contact by at most 1/256 of its edge and turns ab accordingly:
    # grasps reachable with this clearance are certified.
    clearance = 0.02 * diameter
    pairs = [(i, j) for i in range(n) for j in range(i + 1, n)]
    hits = 0
    for _ in range(500):
        i, j = pairs[rng.integers(len(pairs))]
        t = rng.uniform(0.01, 0.99, 2)
        if not ref.lp_force_closure(ref.primitive_wrenches(v, np.array([i, j]), t, mu)):
            continue
        if not robustly_reachable(v, i, j, t, jaw_width / 2, clearance):
            continue
        hits += 1
        inside = [p for p in polys.get((i, j), []) if p.buffer(1e-9).contains(Point(t))]
        assert inside, f"reachable force-closure pair on edges {i}, {j} at t = {t} is in no region"
    assert hits >= 10


def test_collinear_edges_do_not_block_each_other():
    """The U's two top edges lie on one line: the jaws from above reach both, so the
    whole region of the bottom against either top is kept (hand-derived: a vertical
    band of directions, nothing in the way)."""
    g = fcgrasp.antipodal_grasps(U_SHAPE, 0.4)
    unchecked = fcgrasp.antipodal_grasps(U_SHAPE, 0.4, approach="none")
    for pair in ((0, 2), (0, 6)):
        kept = [r for r in g if tuple(int(e) for e in r.edges) == pair]
        full = [r for r in unchecked if tuple(int(e) for e in r.edges) == pair]
        assert len(kept) == 1 and len(full) == 1
        assert kept[0].area == pytest.approx(full[0].area, rel=1e-12)
