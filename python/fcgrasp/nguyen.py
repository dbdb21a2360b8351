"""Nguyen's construction of frictionless 4-finger force-closure grasps on four edges."""

from __future__ import annotations

import numbers
from typing import Any, Optional

import numpy as np

from . import _core
from ._coerce import core_polygon
from .errors import InvalidArgumentError

__all__ = ["nguyen_grasp", "nguyen_grasps", "NguyenGrasp"]

NguyenGrasp = _core.NguyenGrasp


def _edges(edges: Any) -> list[int]:
    if isinstance(edges, (str, bytes)) or np.ndim(edges) != 1:
        raise InvalidArgumentError(
            f"invalid argument `edges`: must be 4 distinct edge indices, got {edges!r}"
        )
    out = []
    for i, e in enumerate(edges):
        if isinstance(e, (bool, np.bool_)) or not isinstance(e, numbers.Integral):
            raise TypeError(f"edges must be integers; entry {i} is {type(e).__name__}")
        out.append(int(e))
    return out


def nguyen_grasp(vertices: Any, edges: Any, *, pairing: str = "best") -> NguyenGrasp:
    """Nguyen's construction of a frictionless force-closure grasp on four edges.

    The paper's six steps (see :mod:`fcgrasp` README, "Nguyen's construction"):
    pair ``e1, e2`` against ``e3, e4`` so that the sectors ``C12`` and ``C34`` are
    non-null (step 1), check that they counter-overlap, ``C = C12 ∩ -C34`` (step 2),
    build the parallelograms ``Π12`` and ``Π34`` from the bands perpendicular to the
    edges (step 3), pick ``P12 ∈ Π12`` and ``P34 ∈ Π34`` with the line
    ``P12 P34`` along a direction of ``C`` (step 4), back-project along the normals
    onto the edges (step 5), and confirm force closure with the exact frictionless
    test (step 6).

    Sign convention: the paper's sector "between ``-n1`` and ``-n2``" uses Nguyen's
    outward normals; with fcgrasp's inward normals ``n`` (the directions in which
    frictionless fingers push) ``C12`` is the cone spanned by ``n1`` and ``n2``.

    Robust choice of ``P12``, ``P34``: the construction maximises ``depth``, the
    smallest of six margins that are 1 at the ideal and 0 where the construction
    breaks down: the direction ``P12 → P34`` relative to the bisector of ``C``
    (0 on its bounding rays), each contact's ``1 - |2 t - 1|`` (0 at a vertex), and
    ``|P34 - P12|`` relative to the largest separation the parallelograms allow
    (0 when all four lines of action meet in one point). It is found to 2^-40 by a
    safeguarded root search on the depth (the ITP method) over shrunk
    parallelograms and sectors.

    Parameters
    ----------
    vertices : array-like (n, 2) or Polygon
    edges : sequence of 4 distinct edge indices
    pairing : {"best", "given"}
        ``"best"``: try the three ways of pairing the four edges and keep the
        deepest success; ``"given"``: ``edges[0], edges[1]`` against
        ``edges[2], edges[3]``.

    Returns
    -------
    NguyenGrasp
        Immutable; always returned, also when the construction fails. ``ok`` (also
        ``bool(result)``) says whether it succeeded; on failure ``failed_step``
        (1–6) and ``reason`` (naming the step and the edges) say why, and
        ``contacts`` is None. Fields: ``edges`` (in construction order
        ``e1..e4``), ``pairing`` ``((e1, e2), (e3, e4))``, ``normals`` (4, 2)
        inward, ``sector12``, ``sector34``, ``sector`` (``C``) as angle intervals
        ``[start, end]`` in radians (counter-clockwise) and as ``*_directions``
        (2, 2) bounding unit vectors, ``parallelogram12``, ``parallelogram34``
        (4, 2) counter-clockwise, ``p12``, ``p34`` (2,), ``depth``, ``contacts``
        (4, 2), ``t`` (4,), ``magnitudes`` (4,) (positive normal forces summing to
        1 that balance), ``force_closure``, ``epsilon`` (at ``mu = 0``), and
        ``to_dict()``. Parts the construction did not reach are None.

    Raises
    ------
    InvalidArgumentError
        Unless ``edges`` are 4 distinct valid edge indices (the message names the
        entry), or for an unknown ``pairing``.

    Examples
    --------
    >>> import fcgrasp
    >>> square = [[0, 0], [1, 0], [1, 1], [0, 1]]
    >>> g = fcgrasp.nguyen_grasp(square, [0, 1, 2, 3])
    >>> g.ok, g.pairing, g.contacts.round(6).tolist()
    (True, ((0, 1), (2, 3)), [[0.75, 0.0], [1.0, 0.25], [0.25, 1.0], [0.0, 0.75]])
    >>> bad = fcgrasp.nguyen_grasp(square, [0, 2, 1, 3], pairing="given")
    >>> bool(bad), bad.failed_step
    (False, 1)
    >>> bad.reason
    'step 1: sector C12 is null: the normals of edges 0 and 2 are parallel, so their lines of action never meet in one point'
    """
    polygon = core_polygon(vertices)
    if pairing not in ("best", "given"):
        raise InvalidArgumentError(f"invalid argument `pairing`: expected \"best\" or \"given\", got {pairing!r}")
    return _core.nguyen_grasp(polygon, _edges(edges), pairing == "best")


def nguyen_grasps(vertices: Any, limit: Optional[int] = None) -> list[NguyenGrasp]:
    """Every edge quadruple and pairing that admits Nguyen's construction.

    Quadruples ``i < j < k < l`` in lexicographic order, each with its pairings
    ``(i, j | k, l)``, ``(i, k | j, l)``, ``(i, l | j, k)`` that succeed (see
    :func:`nguyen_grasp` for the construction and the fields); every returned grasp
    is verified frictionless force closure by the exact test. ``limit`` stops after
    that many; without it the search runs in parallel with the GIL released (a
    32-gon has about 36,000 quadruples and takes a second or two).

    Examples
    --------
    >>> import fcgrasp
    >>> grasps = fcgrasp.nguyen_grasps([[0, 0], [1, 0], [1, 1], [0, 1]])
    >>> [g.pairing for g in grasps]
    [((0, 1), (2, 3)), ((0, 3), (1, 2))]
    >>> all(g.force_closure for g in grasps)
    True
    >>> fcgrasp.nguyen_grasps([[0, 0], [1, 0], [0, 1]])
    []
    """
    polygon = core_polygon(vertices)
    if limit is not None:
        if isinstance(limit, bool) or not isinstance(limit, numbers.Integral):
            raise TypeError(f"limit must be an integer or None, got {type(limit).__name__}")
        if limit < 0:
            raise InvalidArgumentError(f"invalid argument `limit`: must be >= 0, got {limit}")
        limit = int(limit)
    return _core.nguyen_grasps(polygon, limit)
