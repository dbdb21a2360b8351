"""Grasp quality under uncertainty: Monte Carlo over where the fingers land and over the friction coefficient."""

from __future__ import annotations

import numbers
from typing import Any, Optional

from . import _core
from ._coerce import contact_array, core_polygon, real
from .closure import DEFAULT_MU
from .errors import InvalidArgumentError, InvalidContactError
from .synth import _seed

__all__ = ["robust_quality", "RobustQuality"]

RobustQuality = _core.RobustQuality


def robust_quality(
    vertices: Any,
    contacts: Any,
    mu: float = DEFAULT_MU,
    *,
    position_sigma: float,
    mu_sigma: float = 0.0,
    samples: int = 1000,
    seed: Optional[int] = None,
) -> RobustQuality:
    """Monte Carlo quality of a grasp whose fingers land off their points and whose
    friction is uncertain (docs/conventions.md §11).

    Each sample slides every contact along the boundary by an independent Gaussian
    arc length of deviation ``position_sigma`` (crossing vertices onto the next edges,
    as a real finger would) and draws one friction coefficient, shared by all
    contacts, from a Gaussian of mean ``mu`` and deviation ``mu_sigma`` truncated at
    0 (redrawn while negative). The epsilon statistics count 0 for samples that are
    not force closure. Deterministic per ``seed``, whatever the number of threads.

    Parameters
    ----------
    vertices : array-like (n, 2) or Polygon
    contacts : array-like (k, 2)
    mu : float
        Nominal friction coefficient (>= 0).
    position_sigma : float
        Deviation of each finger's slide, in the polygon's units (>= 0).
    mu_sigma : float
        Deviation of the friction coefficient (>= 0).
    samples : int
        Number of samples, 1 to 10,000,000.
    seed : int or None
        None draws a fresh seed (reported as ``seed``).

    Returns
    -------
    RobustQuality
        Immutable: ``p_force_closure``, ``standard_error``, ``epsilon_mean``,
        ``epsilon_quantiles`` (5 %, 50 %, 95 %), ``samples``, ``seed``, the inputs,
        ``to_dict()``.

    Examples
    --------
    >>> import fcgrasp
    >>> square = [[0, 0], [1, 0], [1, 1], [0, 1]]
    >>> q = fcgrasp.robust_quality(square, [[0.5, 0], [0.5, 1]], mu=0.3, position_sigma=0.001, seed=1)
    >>> q.p_force_closure, q.samples
    (1.0, 1000)
    >>> wide = fcgrasp.robust_quality(square, [[0.5, 0], [0.5, 1]], position_sigma=0.15, samples=20000, seed=1)
    >>> abs(wide.p_force_closure - 0.8427) < 4 * wide.standard_error  # erf(mu / (2 sigma))
    True
    """
    polygon = core_polygon(vertices)
    arr = contact_array(contacts)
    if arr.ndim != 2:
        raise InvalidContactError(f"robust_quality takes one grasp: contacts of shape (k, 2), got shape {arr.shape}")
    if isinstance(samples, bool) or not isinstance(samples, numbers.Integral):
        raise TypeError(f"samples must be an integer, got {type(samples).__name__}")
    if not 0 <= samples < 2**63:
        raise InvalidArgumentError(f"invalid argument `samples`: must be a positive number of samples, got {samples}")
    return _core.robust_quality(
        polygon,
        arr,
        real(mu, "mu"),
        real(position_sigma, "position_sigma"),
        real(mu_sigma, "mu_sigma"),
        int(samples),
        _seed(seed),
    )
