"""Fuzzing the public API: random arrays (NaN, inf, huge, tiny, duplicated points)
give a result or a documented exception, never a panic, a crash or a hang."""

from __future__ import annotations

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

import fcgrasp

ALLOWED = (fcgrasp.FcgraspError, TypeError, ValueError)

special = st.sampled_from([0.0, -0.0, 1.0, -1.0, 1e-300, 1e300, 1e-9, 1e9, np.nan, np.inf, -np.inf, 5e-324])
floats = st.one_of(st.floats(allow_nan=True, allow_infinity=True, width=64), special, st.floats(-10, 10))


def arrays(min_rows: int, max_rows: int, last: int | None = 2):
    shape = st.tuples(st.integers(min_rows, max_rows), st.just(last) if last else st.integers(1, 3))
    base = hnp.arrays(np.float64, shape, elements=floats)

    def with_duplicates(a: np.ndarray, data: st.DataObject) -> np.ndarray:
        if len(a) > 1 and data.draw(st.booleans()):
            a = a.copy()
            a[data.draw(st.integers(0, len(a) - 1))] = a[0]
        return a

    return st.builds(lambda a, d: with_duplicates(a, d), base, st.data())


def grid_polygons():
    """Mostly valid polygons (regular polygons with jitter), to reach deep code."""
    return st.builds(
        lambda n, r, jitter: fcgrasp.shapes.regular_polygon(n, r) + jitter[: n * 2].reshape(n, 2)[:n] * r,
        st.integers(3, 12),
        st.sampled_from([1e-9, 1.0, 1e9]),
        hnp.arrays(np.float64, 24, elements=st.floats(-0.2, 0.2)),
    )


def call(fn, *args, **kwargs):
    try:
        return fn(*args, **kwargs)
    except ALLOWED:
        return None


FUZZ = settings(suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])


@FUZZ
@given(vertices=arrays(0, 9, last=None))
def test_polygon_never_panics(vertices):
    p = call(fcgrasp.Polygon, vertices)
    if p is not None:
        assert p.area > 0 and np.isfinite(p.rho) and np.all(np.isfinite(p.centroid))


@FUZZ
@given(vertices=st.one_of(arrays(3, 7), grid_polygons()), contacts=arrays(0, 5, last=None), mu=floats)
def test_analysis_functions_never_panic(vertices, contacts, mu):
    for fn in (fcgrasp.is_force_closure, fcgrasp.is_equilibrium, fcgrasp.epsilon, fcgrasp.wrenches, fcgrasp.analyze):
        call(fn, vertices, contacts, mu)
    call(fcgrasp.required_friction, vertices, contacts)
    call(fcgrasp.epsilon, vertices, contacts, mu, signed=True)


@FUZZ
@given(vertices=grid_polygons(), s=hnp.arrays(np.float64, st.integers(1, 6), elements=st.floats(0, 1)), mu=st.sampled_from([0.0, 0.1, 1.0, 1e3, 1e9]))
def test_results_are_consistent_where_valid(vertices, s, mu):
    contacts = call(fcgrasp.contacts_at, vertices, s)
    if contacts is None:
        return
    a = call(fcgrasp.analyze, vertices, contacts, mu)
    if a is None:
        return
    # Force closure implies equilibrium; epsilon > 0 exactly when force closure.
    assert not a.force_closure or a.equilibrium
    assert (a.epsilon > 0) == a.force_closure
    assert a.epsilon >= 0 and not np.isnan(a.signed_epsilon)
    assert a.required_friction >= 0


@FUZZ
@given(vertices=st.one_of(arrays(3, 6), grid_polygons()), fingers=st.integers(-1, 18), mu=floats, seed=st.integers(-2, 2**64 + 2))
def test_solve_never_panics(vertices, fingers, mu, seed):
    r = call(fcgrasp.solve, vertices, fingers=fingers, mu=mu, seed=seed, population=6, generations=3)
    if r is not None:
        assert r.history.shape == (4, 2) and r.force_closure == fcgrasp.is_force_closure(vertices, r.contacts, r.mu)


@FUZZ
@given(
    vertices=st.one_of(arrays(3, 7), grid_polygons()),
    points=arrays(0, 5, last=None),
    directions=arrays(0, 4, last=None),
    edges=st.lists(st.integers(-2, 14), max_size=6),
    s=hnp.arrays(np.float64, st.integers(0, 5), elements=floats),
    width=floats,
)
def test_the_other_public_functions_never_panic(vertices, points, directions, edges, s, width):
    call(fcgrasp.contacts_at, vertices, s)
    call(fcgrasp.nguyen_grasp, vertices, edges)
    call(fcgrasp.three_force_equilibrium, vertices, points, directions)
    call(fcgrasp.approachable, vertices, points, finger_width=width)
    call(fcgrasp.solve_many, [vertices, vertices], population=4, generations=1, seed=1)


@FUZZ
@given(
    image=hnp.arrays(
        st.sampled_from([np.uint8, np.float64, np.bool_]),
        st.tuples(st.integers(0, 24), st.integers(0, 24)),
    ),
    tolerance=st.one_of(st.none(), floats),
    max_vertices=st.one_of(st.none(), st.integers(-3, 12)),
    invert=st.booleans(),
)
def test_images_never_panic(image, tolerance, max_vertices, invert):
    vertices = call(fcgrasp.polygon_from_image, image, tolerance=tolerance, max_vertices=max_vertices, invert=invert)
    if vertices is not None:
        assert fcgrasp.Polygon(vertices).area > 0
