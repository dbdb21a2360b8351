"""Independent contact regions: how far each finger may land from its point, along its own edge, with the grasp still force closure (certified, not sampled)."""

from __future__ import annotations

from typing import Any, Union

from . import _core
from ._coerce import contact_array, core_polygon, real
from .closure import DEFAULT_MU
from .errors import InvalidArgumentError

__all__ = ["contact_regions", "ContactRegions"]

ContactRegions = _core.ContactRegions


def contact_regions(
    vertices: Any, contacts: Any, mu: float = DEFAULT_MU, *, mode: str = "uniform"
) -> Union[ContactRegions, list[ContactRegions]]:
    """Independent contact regions of a grasp (docs/conventions.md §11).

    One segment of its own edge per contact such that **every** choice of one point
    per segment is force closure. Certified exactly: each contact's wrenches are
    affine in its arc length with the same torque slope for every contact, so the
    whole box of choices is force closure iff its two corners "every finger at its
    lower end" and "every finger at its upper end" are (docs/algorithms.md).

    Parameters
    ----------
    vertices : array-like (n, 2) or Polygon
    contacts : array-like (k, 2), or (B, k, 2) for a batch (computed in parallel)
    mu : float
        Friction coefficient (>= 0).
    mode : {"uniform", "maximal"}
        ``"uniform"``: every region reaches the same arc length ``radius`` either side
        of its contact (clipped at its edge's ends, never reaching a vertex).
        ``"maximal"``: then each end is pushed outward in turn (contact order, lower
        end first) as far as the whole box stays force closure, so that no single end
        can move out.

    Returns
    -------
    ContactRegions, or a list of them for a batch
        Immutable: ``radius``, ``saturated`` (the regions fill their edges; then
        ``radius`` is the least radius that fills every edge), per contact ``edges``,
        ``t_low``, ``t_high``, ``low_points``, ``high_points``, ``ends`` (k, 2, 2),
        ``lengths``; ``force_closure`` of the nominal grasp, ``worst_epsilon`` (the
        least epsilon over the regions), ``to_dict()``. A grasp that is not force
        closure gets ``radius = 0`` and empty regions (NaN ends, zero lengths).

    Raises
    ------
    InvalidArgumentError
        For an unknown ``mode``, a bad ``mu`` or more than 16 contacts.
    InvalidContactError
        For a contact off the boundary or at a vertex.

    Examples
    --------
    >>> import fcgrasp
    >>> square = [[0, 0], [1, 0], [1, 1], [0, 1]]
    >>> r = fcgrasp.contact_regions(square, [[0.5, 0], [0.5, 1]], mu=0.3)
    >>> round(r.radius, 6), r.saturated, r.edges.tolist()
    (0.15, False, [0, 2])
    >>> r.t_low.round(6).tolist(), r.t_high.round(6).tolist()
    ([0.35, 0.35], [0.65, 0.65])
    """
    polygon = core_polygon(vertices)
    arr = contact_array(contacts)
    mu = real(mu, "mu")
    if not isinstance(mode, str):
        raise InvalidArgumentError(f"invalid argument `mode`: must be \"uniform\" or \"maximal\", got {mode!r}")
    if arr.ndim == 3:
        return _core.contact_regions_batch(polygon, arr, mu, mode)
    return _core.contact_regions(polygon, arr, mu, mode)
