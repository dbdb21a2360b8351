"""The wrench matrix and the exact tests on it: equilibrium, force closure and the Ferrari–Canny epsilon."""

from __future__ import annotations

from typing import Any, Optional, Union

import numpy as np

from . import _core
from ._coerce import contact_array, core_polygon, edge_arrays, perimeter_array, real
from .errors import InvalidArgumentError, InvalidContactError

__all__ = ["wrenches", "is_force_closure", "is_equilibrium", "epsilon"]

#: The friction coefficient the functions use when none is given: the core's default.
DEFAULT_MU: float = _core.SolveSettings().mu

BoolResult = Union[bool, np.ndarray]
FloatResult = Union[float, np.ndarray]


def _batch(contacts: Any, polygon: Any = None, snap: Any = None) -> tuple[np.ndarray, bool]:
    arr = contact_array(contacts, polygon, snap)
    if arr.ndim == 2:
        return arr[np.newaxis], True
    return arr, False


def _placed(
    polygon: _core.Polygon, contacts: Any, snap: Any, s: Any, edges: Any, t: Any
) -> tuple[Optional[np.ndarray], dict[str, np.ndarray], bool]:
    """The contacts of a call as the core takes them: a ``(B, k, 2)`` batch of points,
    or the keywords ``s`` / ``edges`` and ``t`` of ``(B, k)`` arrays; and whether one
    grasp was given."""
    given = [name for name, value in (("contacts", contacts), ("s", s)) if value is not None]
    if edges is not None or t is not None:
        given.append("edges and t")
    if len(given) != 1:
        raise InvalidArgumentError(
            "give the contacts as exactly one of: contacts (points on the boundary), s (perimeter"
            f" coordinates) or edges with t; got {' and '.join(given) if given else 'none'}"
        )
    if contacts is not None:
        batch, single = _batch(contacts, polygon, snap)
        return batch, {}, single
    if snap is not None and snap is not False:
        raise InvalidArgumentError(
            "snap projects measured contact points; contacts given as s or as edges and t are on the boundary already"
        )
    if s is not None:
        arr = perimeter_array(s)
        single = arr.ndim == 1
        return None, {"s": arr[np.newaxis] if single else arr}, single
    edge_arr, t_arr = edge_arrays(edges, t)
    if edge_arr.ndim == 1:
        return None, {"edges": edge_arr[np.newaxis], "t": t_arr[np.newaxis]}, True
    return None, {"edges": edge_arr, "t": t_arr}, False


def wrenches(vertices: Any, contacts: Any, mu: float = DEFAULT_MU, snap: Any = None) -> np.ndarray:
    """The (3, m) matrix of primitive wrenches of a grasp.

    Columns follow the contacts; with ``mu > 0`` each contact gives the wrenches of
    its friction-cone edges ``n + mu tau`` then ``n - mu tau``, with ``mu = 0`` the
    wrench of ``n``. A wrench is ``(f_x, f_y, cross(p - c, f) / rho)``.

    Examples
    --------
    >>> import fcgrasp
    >>> square = [[0, 0], [2, 0], [2, 2], [0, 2]]
    >>> (fcgrasp.wrenches(square, [[1, 0], [1, 2]], mu=0) + 0.0).tolist()  # + 0.0: no -0.0
    [[0.0, 0.0], [1.0, -1.0], [0.0, 0.0]]
    """
    polygon = core_polygon(vertices)
    arr = contact_array(contacts, polygon, snap)
    if arr.ndim != 2:
        raise InvalidContactError(f"wrenches takes one grasp: contacts of shape (k, 2), got shape {arr.shape}")
    return _core.wrenches(polygon, arr, real(mu, "mu"))


def is_force_closure(
    vertices: Any,
    contacts: Any = None,
    mu: float = DEFAULT_MU,
    snap: Any = None,
    *,
    s: Any = None,
    edges: Any = None,
    t: Any = None,
) -> BoolResult:
    """Whether the grasp is force closure (origin in the interior of the wrench hull).

    The contacts are given as exactly one of:

    * ``contacts``: points on the boundary, (k, 2) for one grasp or (B, k, 2) for a
      batch; each is projected onto the boundary (within ``1e-6 rho``; ``snap``: as
      in :func:`fcgrasp.analyze`, for measured contacts);
    * ``s``: perimeter coordinates (arc length from vertex 0 over the perimeter,
      wrapped into [0, 1)), (k,) or (B, k): no projection, the fastest batch;
    * ``edges`` with ``t``: edge indices and parameters along them (the point
      ``v[e] + t (v[e+1] - v[e])``, ``t`` in (0, 1)), both (k,) or (B, k).

    One grasp gives a bool, a batch a (B,) bool array, computed in parallel with the
    GIL released. A contact on a vertex (within ``1e-9`` of an edge length) has no
    normal and raises :class:`~fcgrasp.InvalidContactError` naming the grasp, the
    contact and its input.

    Examples
    --------
    >>> import fcgrasp
    >>> h = 3 ** 0.5 / 2
    >>> triangle = [[0, 0], [1, 0], [0.5, h]]
    >>> mids = [[0.5, 0], [0.75, h / 2], [0.25, h / 2]]
    >>> fcgrasp.is_force_closure(triangle, mids, mu=0.3), fcgrasp.is_force_closure(triangle, mids, mu=0)
    (True, False)
    >>> fcgrasp.is_force_closure(triangle, s=[1 / 6, 1 / 2, 5 / 6], mu=0.3)
    True
    >>> fcgrasp.is_force_closure(triangle, edges=[[0, 1, 2], [0, 0, 0]], t=[[0.5] * 3, [0.2, 0.5, 0.8]]).tolist()
    [True, False]
    """
    if snap is None and s is None and edges is None and t is None:
        direct = _core._is_force_closure_direct(vertices, contacts, mu)
        if direct is not None:
            return direct
    polygon = core_polygon(vertices)
    batch, keywords, single = _placed(polygon, contacts, snap, s, edges, t)
    out = _core.is_force_closure(polygon, batch, real(mu, "mu"), **keywords)
    return bool(out[0]) if single else out


def is_equilibrium(
    vertices: Any,
    contacts: Any = None,
    mu: float = DEFAULT_MU,
    snap: Any = None,
    *,
    s: Any = None,
    edges: Any = None,
    t: Any = None,
) -> BoolResult:
    """Whether admissible contact forces can balance (origin in the wrench hull).

    The contacts: as in :func:`is_force_closure` (points, ``s``, or ``edges`` with ``t``).

    Examples
    --------
    >>> import fcgrasp
    >>> square = [[0, 0], [1, 0], [1, 1], [0, 1]]
    >>> fcgrasp.is_equilibrium(square, [[0.5, 0], [0.5, 1]], mu=0)
    True
    >>> fcgrasp.is_equilibrium(square, [[0.2, 0], [0.8, 1]], mu=0.3)
    False
    >>> fcgrasp.is_equilibrium(square, s=[[0.125, 0.625], [0.05, 0.575]], mu=0).tolist()
    [True, False]
    """
    if snap is None and s is None and edges is None and t is None:
        direct = _core._is_equilibrium_direct(vertices, contacts, mu)
        if direct is not None:
            return direct
    polygon = core_polygon(vertices)
    batch, keywords, single = _placed(polygon, contacts, snap, s, edges, t)
    out = _core.is_equilibrium(polygon, batch, real(mu, "mu"), **keywords)
    return bool(out[0]) if single else out


def epsilon(
    vertices: Any,
    contacts: Any = None,
    mu: float = DEFAULT_MU,
    signed: bool = False,
    snap: Any = None,
    *,
    s: Any = None,
    edges: Any = None,
    t: Any = None,
) -> FloatResult:
    """Ferrari–Canny epsilon (L1): radius of the largest origin-centred ball inside the
    hull of the primitive wrenches; 0 when not force closure.

    With ``signed=True`` a grasp that is not force closure gets minus the distance
    from the origin to the hull (0 on its boundary), which guides a search. The
    contacts: as in :func:`is_force_closure` (points, ``s``, or ``edges`` with ``t``).

    Examples
    --------
    >>> import fcgrasp
    >>> square = [[0, 0], [1, 0], [1, 1], [0, 1]]
    >>> round(fcgrasp.epsilon(square, [[0.5, 0], [0.5, 1]], mu=1.0), 12)
    0.5
    >>> round(fcgrasp.epsilon(square, edges=[0, 2], t=[0.5, 0.5], mu=1.0), 12)
    0.5
    """
    if snap is None and s is None and edges is None and t is None:
        direct = _core._epsilon_direct(vertices, contacts, mu, signed)
        if direct is not None:
            return direct
    polygon = core_polygon(vertices)
    batch, keywords, single = _placed(polygon, contacts, snap, s, edges, t)
    if not isinstance(signed, (bool, np.bool_)):
        raise TypeError(f"signed must be a bool, got {type(signed).__name__}")
    out = _core.epsilon(polygon, batch, real(mu, "mu"), bool(signed), **keywords)
    return float(out[0]) if single else out
