"""Validated polygons and perimeter coordinates."""

from __future__ import annotations

from typing import Any, NamedTuple

import numpy as np

from . import _core
from ._coerce import _float_array, core_polygon
from .errors import InvalidArgumentError

__all__ = ["Polygon", "contacts_at", "snap_contacts", "BoundaryProjection"]


class BoundaryProjection(NamedTuple):
    """Where points went on the boundary: what :meth:`Polygon.project` and
    :func:`snap_contacts` return."""

    #: The boundary points (m, 2), in the polygon's units.
    points: np.ndarray
    #: The edge of each (m,), in the caller's vertex order.
    edges: np.ndarray
    #: The parameter of each along its edge (m,), in [0, 1].
    t: np.ndarray
    #: Distance from each given point to its boundary point (m,), in the polygon's units.
    distances: np.ndarray


def _points(points: Any) -> np.ndarray:
    arr = _float_array(points, "points", InvalidArgumentError)
    if arr.ndim == 1 and arr.shape == (2,):
        arr = arr[np.newaxis]
    if arr.ndim != 2 or arr.shape[1] != 2:
        raise InvalidArgumentError(f"points must be an (m, 2) array of x, y pairs, got shape {arr.shape}")
    return arr


class Polygon:
    """A validated simple polygon, possibly with holes (immutable).

    Parameters
    ----------
    vertices : array-like of shape (n, 2), Polygon, or shapely-like object
        Vertices in either orientation; a closing vertex equal to the first is
        dropped. Invalid input raises :class:`~fcgrasp.InvalidPolygonError` naming the
        vertex or edges at fault. A shapely polygon's interiors, a GeoJSON Polygon's
        inner rings and an image outline's or CAD shape's holes become holes.
    holes : list of array-like (m, 2), optional
        Hole rings, each simple, in either orientation, strictly inside the exterior
        and apart from the others (docs/conventions.md §10); errors name the ring
        (``hole 1: ...``) and the edges. Edges and perimeter coordinates run over the
        exterior first, then each hole in order; normals point into the material.

    Examples
    --------
    >>> import fcgrasp
    >>> p = fcgrasp.Polygon([[0, 0], [2, 0], [2, 1], [0, 1]])
    >>> p.area, p.perimeter, p.n_edges, p.is_convex, p.is_ccw
    (2.0, 6.0, 4, True, True)
    >>> p.centroid.tolist()
    [1.0, 0.5]

    A 4 x 4 square with a 2 x 2 hole off its centre (area 16 - 4; centroid
    ``(16 (2, 2) - 4 (1.5, 2)) / 12``):

    >>> washer = fcgrasp.Polygon([[0, 0], [4, 0], [4, 4], [0, 4]], holes=[[[0.5, 1], [2.5, 1], [2.5, 3], [0.5, 3]]])
    >>> washer
    Polygon(n_edges=8, holes=1, area=12, convex=False)
    >>> washer.centroid.round(12).tolist(), washer.n_holes, washer.edge_rings.tolist()
    ([2.166666666667, 2.0], 1, [0, 0, 0, 0, 1, 1, 1, 1])
    """

    __slots__ = ("_core",)
    _core: _core.Polygon

    def __init__(self, vertices: Any, holes: Any = None) -> None:
        object.__setattr__(self, "_core", core_polygon(vertices, holes))

    def __setattr__(self, name: str, value: Any) -> None:
        raise AttributeError("Polygon is immutable")

    def __reduce__(self) -> tuple[Any, ...]:
        holes = self.holes
        return (Polygon, (self.vertices, holes) if holes else (self.vertices,))

    @property
    def vertices(self) -> np.ndarray:
        """The vertices, shape (n, 2), without a closing duplicate (the exterior's,
        for a polygon with holes)."""
        return self._core.vertices

    @property
    def holes(self) -> list[np.ndarray]:
        """The hole rings, each (m, 2) in the caller's order (empty without holes)."""
        return _core.polygon_holes(self._core)

    @property
    def n_holes(self) -> int:
        """Number of holes."""
        return len(self.holes)

    def to_dict(self) -> dict[str, Any]:
        """``{"vertices": [[x, y], ...], "holes": [[[x, y], ...], ...]}``, plain JSON
        values (``holes`` only when there are some): what shape files hold, and what
        ``Polygon`` accepts back.

        Examples
        --------
        >>> import fcgrasp
        >>> ring = fcgrasp.Polygon([[0, 0], [3, 0], [0, 3]], holes=[[[0.5, 0.5], [1, 0.5], [0.5, 1]]])
        >>> ring.to_dict()
        {'vertices': [[0.0, 0.0], [3.0, 0.0], [0.0, 3.0]], 'holes': [[[0.5, 0.5], [1.0, 0.5], [0.5, 1.0]]]}
        >>> fcgrasp.Polygon(ring.to_dict()).area == ring.area
        True
        """
        out: dict[str, Any] = {"vertices": self.vertices.tolist()}
        holes = self.holes
        if holes:
            out["holes"] = [h.tolist() for h in holes]
        return out

    @property
    def edge_rings(self) -> np.ndarray:
        """The ring of each edge (n_edges,): 0 for the exterior, ``k + 1`` for hole ``k``."""
        return _core.edge_rings(self._core)

    @property
    def centroid(self) -> np.ndarray:
        """The area centroid, shape (2,)."""
        return self._core.centroid

    @property
    def area(self) -> float:
        """Enclosed area (positive)."""
        return self._core.area

    @property
    def perimeter(self) -> float:
        """Boundary length."""
        return self._core.perimeter

    @property
    def rho(self) -> float:
        """Torque scale: the largest distance from the centroid to a vertex."""
        return self._core.rho

    @property
    def n_edges(self) -> int:
        """Number of edges (= number of vertices, holes included)."""
        return self._core.n_edges

    @property
    def is_convex(self) -> bool:
        """Whether every interior angle is at most 180 degrees."""
        return self._core.is_convex

    @property
    def is_ccw(self) -> bool:
        """Whether the (exterior's) vertices run counter-clockwise."""
        return self._core.is_ccw

    def project(self, points: Any) -> BoundaryProjection:
        """The nearest boundary point of each point, with its edge, ``t`` and distance.

        A point nearest a vertex gets ``t`` 0 or 1 (the lower-numbered edge on a
        tie); :func:`snap_contacts` moves such points off the corner.

        Examples
        --------
        >>> import fcgrasp
        >>> p = fcgrasp.Polygon([[0, 0], [2, 0], [2, 1], [0, 1]])
        >>> proj = p.project([[1, -0.5], [2.5, 0.75]])
        >>> proj.points.tolist(), proj.edges.tolist(), proj.t.tolist(), proj.distances.tolist()
        ([[1.0, 0.0], [2.0, 0.75]], [0, 1], [0.5, 0.75], [0.5, 0.5])
        """
        return BoundaryProjection(*_core.project_points(self._core, _points(points)))

    def __repr__(self) -> str:
        return repr(self._core)


def contacts_at(vertices: Any, s: Any) -> np.ndarray:
    """Boundary points at perimeter coordinates ``s``.

    ``s`` is the arc length from vertex 0 along the edges in input order, divided by
    the perimeter; it wraps around (``s`` and ``s + 1`` are the same point).

    Parameters
    ----------
    vertices : array-like (n, 2) or Polygon
    s : float or array-like (k,)

    Returns
    -------
    ndarray of shape (k, 2)

    Examples
    --------
    >>> import fcgrasp
    >>> fcgrasp.contacts_at([[0, 0], [1, 0], [1, 1], [0, 1]], [0.125, 0.375, 1.625]).tolist()
    [[0.5, 0.0], [1.0, 0.5], [0.5, 1.0]]
    """
    polygon = core_polygon(vertices)
    coords = _float_array(s, "s", InvalidArgumentError)
    if coords.ndim > 1:
        raise InvalidArgumentError(f"s must be a number or a 1-D array of numbers, got shape {coords.shape}")
    return _core.contacts_at(polygon, np.atleast_1d(coords))


def snap_contacts(vertices: Any, contacts: Any, snap: Any = True) -> BoundaryProjection:
    """Measured contacts snapped onto the boundary: where each went and how far.

    Each point within ``snap`` of the boundary (a distance in the polygon's units, or
    ``True`` for 1 % of ``rho``) goes to its nearest boundary point; one that lands on
    a vertex (a convex corner) is moved along the edge it projects onto to ``t = 1e-6``
    from the vertex, where the normal is defined. A point farther than ``snap`` is an
    :class:`~fcgrasp.InvalidContactError`. Every function that takes contacts takes
    ``snap=`` and uses these points.

    Examples
    --------
    >>> import fcgrasp
    >>> square = [[0, 0], [1, 0], [1, 1], [0, 1]]
    >>> s = fcgrasp.snap_contacts(square, [[0.5, -0.004], [1.002, 1.001]])
    >>> s.points.round(9).tolist(), s.edges.tolist(), s.t.tolist()
    ([[0.5, 0.0], [1.0, 0.999999]], [0, 1], [0.5, 0.999999])
    >>> round(float(s.distances[0]), 12)
    0.004
    """
    from ._coerce import snap_distance

    polygon = core_polygon(vertices)
    distance = snap_distance(polygon, snap)
    return BoundaryProjection(*_core.snap_contacts(polygon, _points(contacts), 0.0 if distance is None else distance))
