"""Required friction and the full analysis of a grasp: equilibrium forces, focus, the paper's stability measures and Q1–Q3."""

from __future__ import annotations

import warnings
from typing import Any

from . import _core
from ._coerce import contact_array, core_polygon, real, snap_distance
from .closure import DEFAULT_MU, FloatResult, _batch
from .record import coerce_settings, fields_of
from .errors import InvalidContactError

__all__ = ["required_friction", "analyze", "GraspAnalysis"]

GraspAnalysis = _core.GraspAnalysis

#: The settings the analysis takes (the quality ones among the run's settings).
SETTINGS = fields_of("QualitySettings")


def required_friction(vertices: Any, contacts: Any, mu: Any = None, snap: Any = None) -> FloatResult:
    """The least friction coefficient ``mu*`` at which the contacts admit an
    equilibrium (``inf`` if none up to 1e6).

    With two or more contacts the grasp is force closure for every ``mu > mu*``
    and not for ``mu <= mu*`` (docs/conventions.md §3), up to the tolerance: just
    above ``mu*``, where epsilon is below 1e-12, it counts as not force closure; with
    ``mu* = inf`` never. ``mu`` is deprecated: the answer does not depend on it.

    Examples
    --------
    >>> import fcgrasp
    >>> square = [[0, 0], [1, 0], [1, 1], [0, 1]]
    >>> round(fcgrasp.required_friction(square, [[0.25, 0], [0.75, 1]]), 9)
    0.5
    >>> bool(fcgrasp.is_force_closure(square, [[0.25, 0], [0.75, 1]], mu=0.5001))
    True
    """
    polygon = core_polygon(vertices)
    batch, single = _batch(contacts, polygon, snap)
    # A bad mu is still an error (checked by the core) before it is a warning.
    out = _core.required_friction(polygon, batch, DEFAULT_MU if mu is None else real(mu, "mu"))
    if mu is not None:
        warnings.warn(
            "required_friction's mu is deprecated and ignored: the least friction does not depend on it",
            DeprecationWarning,
            stacklevel=2,
        )
    return float(out[0]) if single else out


def analyze(vertices: Any, contacts: Any, mu: float = DEFAULT_MU, snap: Any = None, **options: Any) -> GraspAnalysis:
    """Analyse one grasp: every measure of docs/conventions.md §3 and §4.

    Parameters
    ----------
    vertices : array-like (n, 2) or Polygon
    contacts : array-like (k, 2), 1 <= k <= 16, points on the boundary
    mu : float
        Friction coefficient (>= 0).
    snap : None, bool or float
        Measured contacts: points within this distance (in the polygon's units;
        ``True``: 1 % of ``rho``) of the boundary are projected onto it first, see
        :func:`fcgrasp.snap_contacts`. Default None: within ``1e-6 rho`` only.
        The result's ``contacts`` are the snapped points and its
        ``snap_distances`` how far each point moved.
    **options
        The analysis settings, as in :func:`fcgrasp.solve` (left out: the default):
        ``static_penalty`` and ``dynamic_penalty`` (the paper's ``U_s`` and ``U_d``
        in ``paper_fitness``), ``margin_threshold`` (Q1's ``lambda`` as a fraction
        of the edge length), ``finger_extension`` (Q3's ``eta``; None: ``rho``),
        ``finger_length`` and ``finger_width`` (the finger of the ``approachable``
        check, see :func:`fcgrasp.approachable`; default: unlimited length, zero
        width).

    Returns
    -------
    GraspAnalysis
        Immutable; one attribute per column (``fcgrasp.record.fields_of(GraspAnalysis)``
        lists them with their docs), and ``to_dict()``. ``approachable`` (k,) says
        per contact whether the finger can come in along the outward normal (always
        True on a convex polygon).

    Examples
    --------
    >>> import fcgrasp
    >>> square = [[0, 0], [1, 0], [1, 1], [0, 1]]
    >>> a = fcgrasp.analyze(square, [[0.5, 0], [0.5, 1]], mu=0.3)
    >>> a.force_closure, a.paper_fitness, a.edges.tolist()
    (True, 0.0, [0, 2])
    >>> # Contacts measured 0.004 off the boundary, snapped within 1 % of rho:
    >>> snapped = fcgrasp.analyze(square, [[0.5, -0.004], [0.5, 1.003]], snap=True)
    >>> snapped.contacts.tolist(), snapped.snap_distances.round(6).tolist()
    ([[0.5, 0.0], [0.5, 1.0]], [0.004, 0.003])
    """
    polygon = core_polygon(vertices)
    arr = contact_array(contacts)
    if arr.ndim != 2:
        raise InvalidContactError(f"analyze takes one grasp: contacts of shape (k, 2), got shape {arr.shape}")
    distance = snap_distance(polygon, snap)
    return _core.analyze(polygon, arr, real(mu, "mu"), distance, **coerce_settings(SETTINGS, options))
