"""Every antipodal (parallel-jaw) grasp of a polygon, exactly: per edge pair, the region of contact parameters."""

from __future__ import annotations

from typing import Any, Optional

from . import _core
from ._coerce import core_polygon
from .record import coerce_settings, fields_of

__all__ = ["antipodal_grasps", "AntipodalGrasps", "AntipodalRegion"]

AntipodalGrasps = _core.AntipodalGrasps
AntipodalRegion = _core.AntipodalRegion

SETTINGS = fields_of("AntipodalSettings")


def antipodal_grasps(
    vertices: Any,
    mu: Optional[float] = None,
    *,
    max_opening: Optional[float] = None,
    min_opening: Optional[float] = None,
    jaw_width: Optional[float] = None,
    direction: Optional[str] = None,
    approach: Optional[str] = None,
    edge_margin: Optional[float] = None,
) -> AntipodalGrasps:
    """Every force-closure grasp of a parallel-jaw gripper on a polygon, as regions.

    Two contacts ``a`` on edge ``i`` (``a = v[i] + t_i (v[i+1] - v[i])``) and ``b``
    on edge ``j > i`` are a force-closure jaw grasp exactly when ``b - a`` lies
    strictly inside the friction cone at ``a`` and ``a - b`` inside the one at ``b``
    (the jaws close on the part); ``direction="open"`` asks for the mirrored grasps
    (jaws opening inside a slot or bore, pushing outward), ``"both"`` for both. On
    an edge pair the set of such ``(t_i, t_j)`` is a convex polygon, computed
    exactly (four half-planes of the cone conditions, clipped to the unit square
    less ``edge_margin``); edge pairs whose normals are farther than
    ``2 atan(mu)`` from opposite are skipped before any clipping.

    The opening limits ``min_opening <= |b - a| <= max_opening`` are conics in
    ``(t_i, t_j)``: a region they cut is reported as a polygon inside the true one
    (every point still within the limits) that misses at most 0.1 % of its area,
    with ``exact`` False; ``min_opening`` can cut a region in two, each part
    reported on its own. With ``approach="normal"`` (on a non-convex part) the jaws
    must reach their contacts: a closing jaw, a pad ``jaw_width`` wide
    perpendicular to ``ab``, comes in along ``ab`` from outside and no edge but
    the contact's own may meet the band it sweeps; opening jaws sweep the segment
    ``ab``. A region that is not reachable as a whole is cut to the cells of a
    32 x 32 grid over it that are certified reachable, merged along rows (each a
    convex piece, a region of its own). ``approach="none"`` turns this off; on a
    convex part every grasp is reachable. See ``docs/antipodal.md``.

    Parameters
    ----------
    vertices : array-like (n, 2), Polygon or shapely-like polygon
    mu, max_opening, min_opening, jaw_width, direction, approach, edge_margin
        None or left out: the default. Every setting, with its default:

{options}

    Returns
    -------
    AntipodalGrasps
        Immutable: a sequence of :class:`AntipodalRegion`, best first (smallest
        ``angle`` of the best grasp, then widest ``margin``), with the settings as
        attributes and ``to_dict()``; empty (with its settings) when no grasp
        meets the limits. Each region has ``edges`` ``(i, j)``, ``direction``,
        ``polygon`` (m, 2) in ``(t_i, t_j)``, ``area`` (in that plane), ``exact``,
        and its best grasp: the one whose larger angle between ``ab`` and the cone
        axes is least, ties to the widest margin to the region's border (in arc
        length), with ``t``, ``contacts`` (2, 2), ``opening``, ``angle``
        (radians), ``required_friction`` (its ``tan``), ``epsilon`` at ``mu`` and
        ``margin``.

    Raises
    ------
    InvalidArgumentError
        For ``mu`` < 0, ``max_opening`` <= 0, ``min_opening`` < 0 or above
        ``max_opening``, ``jaw_width`` < 0, an unknown ``direction`` or
        ``approach``, or an ``edge_margin`` < 0 or so large that no edge keeps an
        admissible point (the message names the longest edge).

    Examples
    --------
    >>> import fcgrasp
    >>> grasps = fcgrasp.antipodal_grasps([[0, 0], [2, 0], [2, 1], [0, 1]])
    >>> [(tuple(int(e) for e in r.edges), round(r.area, 4)) for r in grasps]
    [((1, 3), 0.84), ((0, 2), 0.2775)]
    >>> best = grasps[0]
    >>> best.contacts.round(6).tolist(), round(best.opening, 6), best.required_friction < 1e-9
    ([[2.0, 0.5], [0.0, 0.5]], 2.0, True)
    >>> len(fcgrasp.antipodal_grasps([[0, 0], [2, 0], [2, 1], [0, 1]], max_opening=0.5))
    0
    """
    polygon = core_polygon(vertices)
    given = {
        "mu": mu,
        "max_opening": max_opening,
        "min_opening": min_opening,
        "jaw_width": jaw_width,
        "direction": direction,
        "approach": approach,
        "edge_margin": edge_margin,
    }
    if max_opening is None:
        del given["max_opening"]
    return _core.antipodal_grasps(polygon, **coerce_settings(SETTINGS, given))


def _options_doc() -> str:
    triangle = core_polygon([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]])
    defaults = _core.antipodal_grasps(triangle).to_dict()
    return "\n".join(f"        * ``{f.name}`` ({defaults[f.name]!r}): {f.doc}" for f in SETTINGS)


if antipodal_grasps.__doc__:
    antipodal_grasps.__doc__ = antipodal_grasps.__doc__.replace("{options}", _options_doc())
