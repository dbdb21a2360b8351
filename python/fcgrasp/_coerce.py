"""Turns user input (lists, arrays, shapely-like objects) into validated float arrays."""

from __future__ import annotations

import numbers
from typing import Any

import numpy as np

from . import _core
from .errors import InvalidArgumentError, InvalidContactError, InvalidPolygonError


def _float_array(obj: Any, name: str, error: type[Exception]) -> np.ndarray:
    """``obj`` as a float64 array; TypeError for non-numeric data, ``error`` for ragged."""
    if isinstance(obj, (str, bytes)):
        raise TypeError(f"{name} must be an array of numbers, got {type(obj).__name__}")
    try:
        arr = np.asarray(obj)
    except ValueError as exc:  # ragged nested sequences
        raise error(f"{name} must be a rectangular array of numbers ({exc})") from None
    if arr.dtype == object:
        raise TypeError(f"{name} must be an array of real numbers; got Python objects (dtype object)")
    if arr.dtype.kind == "b" or arr.dtype.kind not in "iuf":
        raise TypeError(f"{name} must contain real numbers, got dtype {arr.dtype}")
    return np.ascontiguousarray(arr, dtype=np.float64)


def _ring_array(ring: Any, name: str) -> np.ndarray:
    """One ring as a contiguous float64 ``(n, 2)`` array."""
    arr = _float_array(ring, name, InvalidPolygonError)
    if arr.ndim != 2 or arr.shape[1] != 2:
        raise InvalidPolygonError(f"{name} must be an (n, 2) array of x, y pairs, got shape {arr.shape}")
    return arr


def _split_holes(vertices: Any) -> tuple[Any, list[Any]]:
    """The exterior and the hole rings of ``vertices`` when it carries holes: a
    shapely-like polygon (``exterior.coords``, ``interiors``), a GeoJSON Polygon or
    Feature (inner rings), a dict ``{"vertices": ..., "holes": [...]}``, or an object
    with ``vertices`` and ``holes`` attributes (an image outline, a CAD shape)."""
    if isinstance(vertices, (np.ndarray, list)):
        return vertices, []
    if isinstance(vertices, dict):
        if vertices.get("type") == "Feature":
            vertices = vertices.get("geometry") or {}
        if vertices.get("type") == "Polygon":
            rings = vertices.get("coordinates")
            if not isinstance(rings, (list, tuple)) or not rings:
                raise InvalidPolygonError("a GeoJSON Polygon needs coordinates [[[x, y], ...], ...]")
            return rings[0], list(rings[1:])
        if "vertices" in vertices:  # the {"vertices": [[x, y], ...]} of shape files
            return vertices["vertices"], list(vertices.get("holes") or ())
        return vertices, []
    exterior = getattr(vertices, "exterior", None)
    if exterior is not None and hasattr(exterior, "coords"):
        interiors = getattr(vertices, "interiors", None) or ()
        return list(exterior.coords), [list(ring.coords) for ring in interiors]
    if hasattr(vertices, "holes") and hasattr(vertices, "vertices"):
        return vertices.vertices, list(vertices.holes)
    return vertices, []


def core_polygon(vertices: Any, holes: Any = None) -> _core.Polygon:
    """The compiled polygon for ``vertices`` (a :class:`fcgrasp.Polygon`, which
    carries its compiled polygon as ``_core``, an (n, 2) array-like, an object with
    ``exterior.coords`` such as a shapely Polygon (its interiors are holes), a GeoJSON
    Polygon, a gallery name, or a dict ``{"vertices": ..., "holes": ...}`` as in shape
    files), with the hole rings ``holes`` (a list of (m, 2) array-likes) added."""
    if holes is None:
        if isinstance(vertices, _core.Polygon):
            return vertices
        compiled = getattr(vertices, "_core", None)
        if isinstance(compiled, _core.Polygon):
            return compiled
    if isinstance(vertices, str):
        from . import shapes

        if vertices in shapes.names():
            vertices = shapes.get(vertices)
        else:
            raise TypeError(
                f"vertices must be an array of numbers or a gallery name ({', '.join(shapes.names())}), got {vertices!r};"
                " for a file use fcgrasp.io.load_shape(path)"
            )
    if isinstance(vertices, _core.Polygon) or isinstance(getattr(vertices, "_core", None), _core.Polygon):
        compiled = vertices if isinstance(vertices, _core.Polygon) else vertices._core
        vertices, own = compiled.vertices, _core.polygon_holes(compiled)
    else:
        vertices, own = _split_holes(vertices)
    if holes is not None:
        if isinstance(holes, (str, bytes, dict)) or not hasattr(holes, "__iter__"):
            raise TypeError(f"holes must be a list of (m, 2) rings, got {type(holes).__name__}")
        own = list(own) + list(holes)
    if own and np.ndim(own[0]) == 1 and len(own) >= 3 and all(np.ndim(p) == 1 and len(p) == 2 for p in own):
        raise InvalidPolygonError(
            "holes must be a list of rings, each (m, 2); this looks like one ring of points: "
            "wrap it in a list, holes=[[[x, y], ...]]"
        )
    arr = _ring_array(vertices, "vertices")
    if not own:
        return _core.Polygon(arr)
    rings = [_ring_array(ring, f"hole {k}") for k, ring in enumerate(own)]
    return _core.polygon_with_holes(arr, rings)


def snap_distance(polygon: _core.Polygon, snap: Any) -> float | None:
    """The snap distance in the polygon's units for ``snap``: None or False for none,
    True for ``DEFAULT_SNAP_FRACTION`` (1 %) of ``rho``, or a distance >= 0."""
    if snap is None or snap is False:
        return None
    if snap is True:
        return float(_core.DEFAULT_SNAP_FRACTION * polygon.rho)
    if isinstance(snap, (bool, np.bool_)) or not isinstance(snap, numbers.Real):
        raise TypeError(f"snap must be None, True, False or a distance, got {type(snap).__name__}")
    return float(snap)


def contact_array(contacts: Any, polygon: _core.Polygon | None = None, snap: Any = None) -> np.ndarray:
    """Contacts as a float64 ``(k, 2)`` or ``(B, k, 2)`` array; with ``snap`` (see
    :func:`snap_distance`) every point is replaced by its snapped contact on
    ``polygon``'s boundary (the core's one snapping rule)."""
    arr = _float_array(contacts, "contacts", InvalidContactError)
    if arr.ndim not in (2, 3) or arr.shape[-1] != 2:
        raise InvalidContactError(
            f"contacts must be a (k, 2) array of points or a (B, k, 2) batch, got shape {arr.shape}"
        )
    if arr.shape[-2] == 0:
        raise InvalidContactError("contacts is empty; a grasp needs at least one contact")
    distance = None if polygon is None else snap_distance(polygon, snap)
    if distance is not None:
        points = _core.snap_contacts(polygon, np.ascontiguousarray(arr.reshape(-1, 2)), distance)[0]
        arr = np.ascontiguousarray(points.reshape(arr.shape))
    return arr


def real(value: Any, name: str) -> float:
    """``value`` as a float; TypeError when it is not a real number."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} must be a real number, got {type(value).__name__}")
    return float(value)


def perimeter_array(s: Any) -> np.ndarray:
    """Perimeter coordinates as a float64 ``(k,)`` or ``(B, k)`` array (each contact's
    arc length from vertex 0 over the perimeter; wrapped into [0, 1) by the core)."""
    arr = _float_array(s, "s", InvalidContactError)
    if arr.ndim not in (1, 2):
        raise InvalidContactError(
            f"s must be a (k,) array of perimeter coordinates or a (B, k) batch, got shape {arr.shape}"
        )
    if arr.shape[-1] == 0:
        raise InvalidContactError("s is empty; a grasp needs at least one contact")
    return arr


def edge_arrays(edges: Any, t: Any) -> tuple[np.ndarray, np.ndarray]:
    """Edge indices (int64) and parameters along them (float64), both ``(k,)`` or
    ``(B, k)`` of the same shape."""
    if edges is None or t is None:
        missing = "t" if t is None else "edges"
        raise InvalidArgumentError(f"contacts on edges need both edges and t; {missing} is missing")
    if isinstance(edges, (str, bytes)):
        raise TypeError(f"edges must be an array of edge indices, got {type(edges).__name__}")
    try:
        edge_arr = np.asarray(edges)
    except ValueError as exc:  # ragged nested sequences
        raise InvalidContactError(f"edges must be a rectangular array of edge indices ({exc})") from None
    if edge_arr.dtype.kind not in "iu":
        raise TypeError(f"edges must contain integers (edge indices), got dtype {edge_arr.dtype}")
    t_arr = _float_array(t, "t", InvalidContactError)
    if edge_arr.shape != t_arr.shape:
        raise InvalidContactError(
            f"edges and t must have the same shape, got {edge_arr.shape} and {t_arr.shape}"
        )
    if t_arr.ndim not in (1, 2):
        raise InvalidContactError(f"edges and t must be (k,) arrays or a (B, k) batch, got shape {t_arr.shape}")
    if t_arr.shape[-1] == 0:
        raise InvalidContactError("edges and t are empty; a grasp needs at least one contact")
    if edge_arr.dtype.kind == "u" and edge_arr.size and int(edge_arr.max()) > np.iinfo(np.int64).max:
        raise InvalidContactError(f"edges holds {int(edge_arr.max())}, which is no edge of any polygon")
    return np.ascontiguousarray(edge_arr, dtype=np.int64), t_arr
