"""Simple-polygon validation against shapely's independent simplicity test, on shapes that stress the sweep."""

import math

import numpy as np
import pytest
from shapely.geometry import LinearRing

import fcgrasp


def comb(teeth, along_x=True):
    """A comb whose `teeth` long teeth all cross one line across them."""
    v = [(0.0, 0.0)]
    for k in range(teeth):
        y = 2.0 * k
        v += [(100.0, y), (100.0, y + 1.0), (1.0, y + 1.0), (1.0, y + 2.0)]
    v.append((0.0, 2.0 * teeth))
    return v if along_x else [(y, x) for x, y in v]


def spiral(n, turns=10):
    """A two-armed spiral strip of `n` vertices."""
    half = n // 2
    arm = [(1.0 + a, a) for a in (2 * math.pi * turns * i / half for i in range(half))]
    outer = [(r * math.cos(a), r * math.sin(a)) for r, a in arm]
    inner = [((r + 2.0) * math.cos(a), (r + 2.0) * math.sin(a)) for r, a in reversed(arm)]
    return outer + inner


@pytest.mark.parametrize("along_x", [True, False])
def test_big_combs_and_spirals_are_simple(along_x):
    for vertices in (comb(2_500, along_x), spiral(10_000)):
        assert LinearRing(vertices).is_simple
        assert fcgrasp.Polygon(vertices).n_edges == len(vertices)


@pytest.mark.parametrize("along_x", [True, False])
def test_a_tooth_touching_its_neighbour_is_named(along_x):
    vertices = comb(2_500, along_x)
    # Tooth 1200's upper edge (vertices 4802 -> 4803) drops through its lower edge.
    x, y = vertices[4803]
    vertices[4803] = (x, y - 1.5) if along_x else (x - 1.5, y)
    assert not LinearRing(vertices).is_simple
    with pytest.raises(fcgrasp.InvalidPolygonError, match=r"edges \d+ and \d+ intersect"):
        fcgrasp.Polygon(vertices)


def rounded_star(rng, n, grid):
    angles = 2 * np.pi * (np.arange(n) + 0.4 * rng.uniform(-1, 1, n)) / n
    radii = grid * (0.55 + 0.45 * rng.uniform(-1, 1, n))
    points = np.round(np.c_[radii * np.cos(angles), radii * np.sin(angles)])
    keep = np.r_[True, np.any(points[1:] != points[:-1], axis=1)]
    return points[keep]


def test_verdicts_agree_with_shapely_on_rounded_stars():
    """Stars rounded to a coarse grid: many touch, cross or run along an axis."""
    rng = np.random.default_rng(3)
    seen = {"simple": 0, "not simple": 0}
    for case in range(400):
        v = rounded_star(rng, 20 + case % 300, [8.0, 20.0, 60.0][case % 3])
        if len(v) < 4 or len(np.unique(v, axis=0)) < len(v):
            continue  # repeated vertices have their own message
        simple = LinearRing(v).is_simple
        try:
            fcgrasp.Polygon(v)
            accepted = True
        except fcgrasp.InvalidPolygonError as error:
            accepted = False
            message = str(error)
        if accepted:
            assert simple, v.tolist()
        elif simple:
            # A simple ring may still fold back or enclose no area.
            assert "intersect" not in message, (message, v.tolist())
        seen["simple" if simple else "not simple"] += 1
    assert min(seen.values()) > 30, seen
