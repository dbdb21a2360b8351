"""Wrenches, equilibrium, force closure, epsilon, required friction and full analysis."""

from __future__ import annotations

from typing import Any, Optional, Union

import numpy as np

from . import _core
from ._coerce import contact_array, core_polygon, friction, real
from .errors import InvalidContactError
from .approach import finger

__all__ = [
    "wrenches",
    "is_force_closure",
    "is_equilibrium",
    "epsilon",
    "required_friction",
    "analyze",
    "GraspAnalysis",
]

GraspAnalysis = _core.GraspAnalysis

BoolResult = Union[bool, np.ndarray]
FloatResult = Union[float, np.ndarray]


def _batch(contacts: Any) -> tuple[np.ndarray, bool]:
    arr = contact_array(contacts)
    if arr.ndim == 2:
        return arr[np.newaxis], True
    return arr, False


def wrenches(vertices: Any, contacts: Any, mu: float = 0.3) -> np.ndarray:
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
    arr = contact_array(contacts)
    if arr.ndim != 2:
        raise InvalidContactError(f"wrenches takes one grasp: contacts of shape (k, 2), got shape {arr.shape}")
    return _core.wrenches(polygon, arr, friction(mu))


def is_force_closure(vertices: Any, contacts: Any, mu: float = 0.3) -> BoolResult:
    """Whether the grasp is force closure (origin in the interior of the wrench hull).

    ``contacts`` of shape (k, 2) gives a bool; a batch (B, k, 2) gives a (B,) bool
    array, computed in parallel with the GIL released.

    Examples
    --------
    >>> import fcgrasp
    >>> h = 3 ** 0.5 / 2
    >>> triangle = [[0, 0], [1, 0], [0.5, h]]
    >>> mids = [[0.5, 0], [0.75, h / 2], [0.25, h / 2]]
    >>> fcgrasp.is_force_closure(triangle, mids, mu=0.3), fcgrasp.is_force_closure(triangle, mids, mu=0)
    (True, False)
    """
    polygon = core_polygon(vertices)
    batch, single = _batch(contacts)
    out = _core.is_force_closure(polygon, batch, friction(mu))
    return bool(out[0]) if single else out


def is_equilibrium(vertices: Any, contacts: Any, mu: float = 0.3) -> BoolResult:
    """Whether admissible contact forces can balance (origin in the wrench hull).

    Examples
    --------
    >>> import fcgrasp
    >>> square = [[0, 0], [1, 0], [1, 1], [0, 1]]
    >>> fcgrasp.is_equilibrium(square, [[0.5, 0], [0.5, 1]], mu=0)
    True
    >>> fcgrasp.is_equilibrium(square, [[0.2, 0], [0.8, 1]], mu=0.3)
    False
    """
    polygon = core_polygon(vertices)
    batch, single = _batch(contacts)
    out = _core.is_equilibrium(polygon, batch, friction(mu))
    return bool(out[0]) if single else out


def epsilon(vertices: Any, contacts: Any, mu: float = 0.3, signed: bool = False) -> FloatResult:
    """Ferrari–Canny epsilon (L1): radius of the largest origin-centred ball inside the
    hull of the primitive wrenches; 0 when not force closure.

    With ``signed=True`` a grasp that is not force closure gets minus the distance
    from the origin to the hull (0 on its boundary), which guides a search.

    Examples
    --------
    >>> import fcgrasp
    >>> square = [[0, 0], [1, 0], [1, 1], [0, 1]]
    >>> round(fcgrasp.epsilon(square, [[0.5, 0], [0.5, 1]], mu=1.0), 12)
    0.5
    """
    polygon = core_polygon(vertices)
    batch, single = _batch(contacts)
    if not isinstance(signed, (bool, np.bool_)):
        raise TypeError(f"signed must be a bool, got {type(signed).__name__}")
    out = _core.epsilon(polygon, batch, friction(mu), bool(signed))
    return float(out[0]) if single else out


def required_friction(vertices: Any, contacts: Any, mu: float = 0.3) -> FloatResult:
    """The least friction coefficient at which the contacts admit an equilibrium
    (``inf`` if none up to 1e6). ``mu`` is accepted (and checked) for a signature
    uniform with the other tests; the answer does not depend on it.

    Examples
    --------
    >>> import fcgrasp
    >>> square = [[0, 0], [1, 0], [1, 1], [0, 1]]
    >>> round(fcgrasp.required_friction(square, [[0.25, 0], [0.75, 1]]), 9)
    0.5
    """
    polygon = core_polygon(vertices)
    batch, single = _batch(contacts)
    friction(mu)
    out = _core.required_friction(polygon, batch)
    return float(out[0]) if single else out


def analyze(
    vertices: Any,
    contacts: Any,
    mu: float = 0.3,
    *,
    static_penalty: float = 1.0,
    dynamic_penalty: float = 0.5,
    margin_threshold: float = 0.1,
    finger_extension: Optional[float] = None,
    finger_length: Optional[float] = None,
    finger_width: float = 0.0,
) -> GraspAnalysis:
    """Analyse one grasp: every measure of SPEC sections 3 and 4.

    Parameters
    ----------
    vertices : array-like (n, 2) or Polygon
    contacts : array-like (k, 2), 1 <= k <= 16, points on the boundary
    mu : float
        Friction coefficient (>= 0).
    static_penalty, dynamic_penalty : float
        The paper's ``U_s`` and ``U_d`` in ``fitness``.
    margin_threshold : float
        Q1's ``lambda`` as a fraction of the edge length.
    finger_extension : float, optional
        Q3's ``eta`` (default ``rho``).
    finger_length, finger_width : float
        The finger of the ``approachable`` check (see :func:`fcgrasp.approachable`;
        default: unlimited length, zero width).

    Returns
    -------
    GraspAnalysis
        Immutable; fields ``contacts edges t s normals forces force_closure
        equilibrium epsilon signed_epsilon required_friction force_arrangement_fit
        grasping_margin margins approachable real_focus_fit fitness q1 q2 q3 focus
        focus_offset``, and ``to_dict()``. ``approachable`` (k,) says per contact
        whether the finger can come in along the outward normal (always True on a
        convex polygon).

    Examples
    --------
    >>> import fcgrasp
    >>> square = [[0, 0], [1, 0], [1, 1], [0, 1]]
    >>> a = fcgrasp.analyze(square, [[0.5, 0], [0.5, 1]], mu=0.3)
    >>> a.force_closure, a.fitness, a.edges.tolist()
    (True, 0.0, [0, 2])
    """
    polygon = core_polygon(vertices)
    arr = contact_array(contacts)
    if arr.ndim != 2:
        raise InvalidContactError(f"analyze takes one grasp: contacts of shape (k, 2), got shape {arr.shape}")
    extension = None if finger_extension is None else real(finger_extension, "finger_extension")
    length, width = finger(finger_length, finger_width)
    return _core.analyze(
        polygon,
        arr,
        friction(mu),
        real(static_penalty, "static_penalty"),
        real(dynamic_penalty, "dynamic_penalty"),
        real(margin_threshold, "margin_threshold"),
        extension,
        length,
        width,
    )
