"""Whether a finger can reach a contact by moving in along its outward normal."""

from __future__ import annotations

import numbers
from typing import Any, Optional

import numpy as np

from . import _core
from ._coerce import contact_array, core_polygon
from .errors import InvalidArgumentError
from .record import coerce_settings, fields_of

__all__ = ["approachable"]


def approachable(
    vertices: Any,
    contacts: Any,
    finger_length: Optional[float] = None,
    finger_width: Optional[float] = None,
    snap: Any = None,
    approach: str = "normal",
) -> np.ndarray:
    """Per contact, whether a finger can come in along the outward normal (or, with
    ``approach="top"``, be lowered onto it from above).

    The finger is a rod of width ``finger_width`` (centred on the contact, along
    the edge) sliding in along ``-n`` from ``finger_length`` away (None: from
    infinity); ``finger_width`` None is the core's default, 0. The contact is
    approachable when no other part of the boundary lies
    in the region the finger sweeps: outward distance in ``(0, finger_length]``,
    offset along the edge at most ``finger_width / 2``. Width 0 is a parry ray cast
    from just outside the contact; a positive width clips every edge against the
    swept rectangle exactly (so a finger wider than a slot cannot reach its bottom).
    Boundary within ``1e-9 rho`` of the contact's edge line does not count (the
    edge itself, and neighbours meeting it at a convex corner). On a convex polygon
    every contact is approachable. A contact on a hole's boundary is never
    approachable in the plane. ``snap``: as in :func:`fcgrasp.analyze`.

    ``approach="top"``: the finger comes down from above, and its tip, seen from
    above, is a disc of diameter ``finger_width`` tangent to the boundary at the
    contact on the outside of the material; the contact is reachable when that disc
    overlaps no material (``finger_length`` does not apply). A hole's boundary is then
    reachable where the finger fits in the hole (docs/conventions.md §7).

    Returns
    -------
    numpy.ndarray of bool, shape (k,)

    Examples
    --------
    >>> import fcgrasp
    >>> u = [[0, 0], [3, 0], [3, 3], [2, 3], [2, 1], [1, 1], [1, 3], [0, 3]]
    >>> # A point on a slot wall, the slot bottom, the outer bottom.
    >>> fcgrasp.approachable(u, [[2, 2], [1.5, 1], [1.5, 0]]).tolist()
    [False, True, True]
    >>> fcgrasp.approachable(u, [[2, 2], [1.5, 1]], finger_length=0.5, finger_width=1.5).tolist()
    [True, False]
    >>> ring = fcgrasp.Polygon([[0, 0], [6, 0], [6, 6], [0, 6]], holes=[[[2, 2], [4, 2], [4, 4], [2, 4]]])
    >>> fcgrasp.approachable(ring, [[3, 2], [3, 0]], finger_width=1.5, approach="top").tolist()
    [True, True]
    >>> fcgrasp.approachable(ring, [[3, 2], [3, 0]], finger_width=2.5, approach="top").tolist()
    [False, True]
    """
    polygon = core_polygon(vertices)
    if approach == "top":
        arr = contact_array(contacts, polygon, snap)
        if arr.ndim != 2:
            raise TypeError("approachable takes one grasp: contacts of shape (k, 2)")
        width = finger_width if finger_width is not None else 0.0
        if isinstance(width, bool) or not isinstance(width, numbers.Real):
            raise TypeError(f"finger_width must be a real number, got {type(width).__name__}")
        return _core.reachable_from_above(polygon, arr, float(width))
    if approach != "normal":
        raise InvalidArgumentError(f'invalid argument `approach`: expected "normal" or "top", got {approach!r}')
    arr = contact_array(contacts, polygon, snap)
    if arr.ndim != 2:
        raise TypeError("approachable takes one grasp: contacts of shape (k, 2)")
    finger = coerce_settings(fields_of("QualitySettings"), {"finger_length": finger_length, "finger_width": finger_width})
    return _core.approachable(polygon, arr, **finger)
