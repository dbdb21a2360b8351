"""Equilibrium of three applied forces of given directions (the paper's Mishra section)."""

from __future__ import annotations

from typing import Any

from . import _core
from ._coerce import _float_array, contact_array, core_polygon
from .errors import InvalidArgumentError

__all__ = ["three_force_equilibrium", "ThreeForceEquilibrium"]

ThreeForceEquilibrium = _core.ThreeForceEquilibrium


def three_force_equilibrium(vertices: Any, contacts: Any, directions: Any, snap: Any = None) -> ThreeForceEquilibrium:
    """Analyse three forces of the given directions applied at three contacts.

    The unit forces ``u_i`` along ``directions`` (normalised) at the contacts have
    wrenches ``w_i = (u_ix, u_iy, cross(p_i - c, u_i) / rho)``, the columns of the
    3 x 3 matrix ``A`` of the paper's equation (1), ``A f = 0``.

    Parameters
    ----------
    vertices : array-like (n, 2) or Polygon
    contacts : array-like (3, 2)
        Points on the boundary (not at vertices).
    directions : array-like (3, 2)
        Finite, non-zero force directions (any length; any direction, not only
        inside a friction cone).
    snap : None, bool or float
        Measured contacts: points within this distance (in the polygon's units;
        ``True``: 1 % of ``rho``) of the boundary are projected onto it first, see
        :func:`fcgrasp.snap_contacts`. Default None: within ``1e-6 rho`` only.

    Returns
    -------
    ThreeForceEquilibrium
        Immutable, with

        * ``rank``: numerical rank of ``A`` (singular values above 1e-10 of the
          largest): 3 when the lines of action are not concurrent (no equilibrium),
          2 when they meet in one point or are parallel, 1 when all three lie on
          one line;
        * ``conv_meets_lin``: ``conv(w1, w2)`` meets the line ``lin(w3)`` (some
          balance with non-negative ``f1, f2`` and ``f3`` of either sign);
        * ``origin_in_interior``: the origin lies in the relative interior of
          ``conv(w1, w2, w3)`` (relative to their plane or line): a balance with
          every magnitude strictly positive;
        * ``magnitudes``: (3,) non-negative magnitudes summing to 1 with
          ``A f = 0`` when such exist, else None (unique for rank 2; for rank 1
          the balanced choice with weight ``1 / (count |w_i|)`` on each side);
        * ``equilibrium`` (``magnitudes is not None``), ``contacts``,
          ``directions`` (unit), ``wrenches`` (3, 3) and ``to_dict()``.

    Raises
    ------
    InvalidArgumentError
        Unless there are exactly 3 contacts and 3 finite non-zero directions (the
        message names the bad one).
    InvalidContactError
        For a contact off the boundary or at a vertex.

    Examples
    --------
    >>> import fcgrasp
    >>> h = 3 ** 0.5 / 2
    >>> triangle = [[0, 0], [1, 0], [0.5, h]]
    >>> mids = [[0.5, 0], [0.75, h / 2], [0.25, h / 2]]
    >>> inward = [[0, 1], [-h, -0.5], [h, -0.5]]
    >>> r = fcgrasp.three_force_equilibrium(triangle, mids, inward)
    >>> r.rank, r.conv_meets_lin, r.origin_in_interior, r.magnitudes.round(12).tolist()
    (2, True, True, [0.333333333333, 0.333333333333, 0.333333333333])
    >>> fcgrasp.three_force_equilibrium(triangle, mids, [[0, 1], [0, 1], [1, 0]]).magnitudes is None
    True
    """
    polygon = core_polygon(vertices)
    points = contact_array(contacts, polygon, snap)
    if points.ndim != 2 or points.shape[0] != 3:
        raise InvalidArgumentError(
            f"invalid argument `contacts`: the three-force analysis needs exactly 3 contacts, got shape {points.shape}"
        )
    dirs = _float_array(directions, "directions", InvalidArgumentError)
    if dirs.shape != (3, 2):
        raise InvalidArgumentError(
            f"invalid argument `directions`: must be a (3, 2) array, one direction per contact, got shape {dirs.shape}"
        )
    return _core.three_force_equilibrium(polygon, points, dirs)
