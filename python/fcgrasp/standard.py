"""The standard quality measures' function form: the resistance of a grasp to a given external wrench."""

from __future__ import annotations

from typing import Any

import numpy as np

from . import _core
from ._coerce import _float_array, contact_array, core_polygon, real
from .closure import DEFAULT_MU
from .errors import InvalidArgumentError, InvalidContactError

__all__ = ["resistance"]


def resistance(vertices: Any, contacts: Any, wrench: Any, mu: float = DEFAULT_MU, *, norm: str = "l1") -> float:
    """The largest multiple of an external wrench that the contacts can balance
    (docs/conventions.md §11).

    ``wrench`` acts on the part, in the conventions' frame ``(f_x, f_y, torque / rho)``
    (for example its weight on a tilted tray). The answer is the largest
    ``lambda >= 0`` such that admissible contact forces — normal forces summing to at
    most 1 (``norm="l1"``) or each at most 1 (``norm="inf"``) — balance
    ``lambda * wrench``; 0 when they cannot, ``inf`` for a zero wrench. The same is
    ``GraspAnalysis.resistance(wrench, norm)``.

    Examples
    --------
    >>> import fcgrasp
    >>> square = [[0, 0], [1, 0], [1, 1], [0, 1]]
    >>> fcgrasp.resistance(square, [[0.5, 0], [0.5, 1]], [0, -1, 0])  # its weight: the bottom finger holds 1
    1.0
    >>> round(fcgrasp.resistance(square, [[0.5, 0], [0.5, 1]], [1, 0, 0], mu=0.3), 12)  # sideways: by friction
    0.3
    """
    polygon = core_polygon(vertices)
    arr = contact_array(contacts)
    if arr.ndim != 2:
        raise InvalidContactError(f"resistance takes one grasp: contacts of shape (k, 2), got shape {arr.shape}")
    w = _float_array(wrench, "wrench", InvalidArgumentError)
    if w.shape != (3,) or not np.all(np.isfinite(w)):
        raise InvalidArgumentError(
            f"invalid argument `wrench`: must be 3 finite numbers (f_x, f_y, torque / rho), got {np.asarray(wrench).tolist()}"
        )
    if not isinstance(norm, str):
        raise InvalidArgumentError(f"invalid argument `norm`: must be \"l1\" or \"inf\", got {norm!r}")
    return _core.resistance(polygon, arr, real(mu, "mu"), w.tolist(), norm)
