"""The wrench matrix and the exact tests on it: equilibrium, force closure and the Ferrari–Canny epsilon."""

from __future__ import annotations

from typing import Any, Union

import numpy as np

from . import _core
from ._coerce import contact_array, core_polygon, real
from .errors import InvalidContactError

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


def is_force_closure(vertices: Any, contacts: Any, mu: float = DEFAULT_MU, snap: Any = None) -> BoolResult:
    """Whether the grasp is force closure (origin in the interior of the wrench hull).

    ``contacts`` of shape (k, 2) gives a bool; a batch (B, k, 2) gives a (B,) bool
    array, computed in parallel with the GIL released. ``snap``: as in
    :func:`fcgrasp.analyze` (measured contacts are projected onto the boundary).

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
    batch, single = _batch(contacts, polygon, snap)
    out = _core.is_force_closure(polygon, batch, real(mu, "mu"))
    return bool(out[0]) if single else out


def is_equilibrium(vertices: Any, contacts: Any, mu: float = DEFAULT_MU, snap: Any = None) -> BoolResult:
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
    batch, single = _batch(contacts, polygon, snap)
    out = _core.is_equilibrium(polygon, batch, real(mu, "mu"))
    return bool(out[0]) if single else out


def epsilon(
    vertices: Any, contacts: Any, mu: float = DEFAULT_MU, signed: bool = False, snap: Any = None
) -> FloatResult:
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
    batch, single = _batch(contacts, polygon, snap)
    if not isinstance(signed, (bool, np.bool_)):
        raise TypeError(f"signed must be a bool, got {type(signed).__name__}")
    out = _core.epsilon(polygon, batch, real(mu, "mu"), bool(signed))
    return float(out[0]) if single else out
