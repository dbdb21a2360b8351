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


def named_edges(message):
    """The two edge indices of an "edges i and j intersect" message."""
    words = message.split("edges ", 1)[1].split()
    return int(words[0]), int(words[2])


def edge(vertices, i):
    from shapely.geometry import LineString

    return LineString([vertices[i], vertices[(i + 1) % len(vertices)]])


@pytest.mark.parametrize("size", [10, 100, 1_000, 4_000])
def test_combs_and_spirals_of_several_sizes_agree_with_shapely(size):
    """Simple combs (both ways) and spirals (few and many turns), then each with one
    vertex moved across or onto a far edge: fcgrasp accepts exactly the simple ones,
    and the two edges it names do touch (by shapely)."""
    rng = np.random.default_rng(size)
    shapes = [comb(max(1, (size - 2) // 4)), comb(max(1, (size - 2) // 4), along_x=False)]
    shapes += [spiral(size, turns) for turns in (1, 3, max(1, size // 100))]
    checked = {"simple": 0, "not simple": 0}
    for base in shapes:
        variants = [base]
        n = len(base)
        for _ in range(3):
            k = int(rng.integers(n))
            a, b = np.asarray(base[(k + n // 2) % n]), np.asarray(base[(k + n // 2 + 1) % n])
            mid = (a + b) / 2
            variants.append(base[:k] + [tuple(mid)] + base[k + 1 :])  # onto the edge
            variants.append(base[:k] + [tuple(mid + (mid - np.asarray(base[k])) * 0.01)] + base[k + 1 :])
        for v in variants:
            if len(set(v)) < len(v):
                continue  # a repeated vertex has its own message
            simple = LinearRing(v).is_simple
            try:
                fcgrasp.Polygon(v)
                accepted = True
            except fcgrasp.InvalidPolygonError as error:
                accepted = False
                message = str(error)
            assert accepted == simple or (simple and "intersect" not in message), (size, message)
            if not accepted and "intersect" in message:
                i, j = named_edges(message)
                assert edge(v, i).intersects(edge(v, j)), message
            checked["simple" if simple else "not simple"] += 1
    assert checked["simple"] >= 2 and checked["not simple"] >= len(shapes), checked


def test_boundaries_that_turn_back_often_agree_with_shapely():
    """Stars of a few thousand vertices with random radii turn back along both axes at
    almost every vertex: many monotone chains cross the sweep line at once."""
    rng = np.random.default_rng(8)
    seen = set()
    for case in range(6):
        n = 3_000
        angles = 2 * np.pi * np.arange(n) / n
        radii = 1.0 + (0.9 if case % 2 else 0.02) * rng.uniform(0, 1, n)
        v = np.c_[radii * np.cos(angles), radii * np.sin(angles)]
        if case >= 2:  # two vertices swapped: four edges cross the boundary
            k = int(rng.integers(n))
            v[[k, (k + n // 3) % n]] = v[[(k + n // 3) % n, k]]
        simple = LinearRing(v).is_simple
        try:
            fcgrasp.Polygon(v)
            accepted = True
        except fcgrasp.InvalidPolygonError as error:
            accepted = False
            i, j = named_edges(str(error))
            assert edge(v.tolist(), i).intersects(edge(v.tolist(), j)), str(error)
        assert accepted == simple, case
        seen.add(simple)
    assert seen == {True, False}
