"""A gallery of the paper's kinds of objects: triangles, rectangles, regular polygons, a circle, L and T shapes, an irregular polygon."""

from __future__ import annotations

import numpy as np

from .errors import InvalidArgumentError

__all__ = ["gallery", "get", "names", "regular_polygon"]


def regular_polygon(n: int, radius: float = 1.0) -> np.ndarray:
    """Vertices of a regular ``n``-gon of circumradius ``radius``, counter-clockwise,
    first vertex on the positive x axis.

    Examples
    --------
    >>> from fcgrasp import shapes
    >>> shapes.regular_polygon(4).round(12).tolist()
    [[1.0, 0.0], [0.0, 1.0], [-1.0, 0.0], [-0.0, -1.0]]
    """
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)):
        raise TypeError(f"n must be an integer, got {type(n).__name__}")
    if not 3 <= n <= 10**7:
        raise InvalidArgumentError(f"invalid argument `n`: a regular polygon needs 3 <= n <= 10**7, got {n!r}")
    angles = 2.0 * np.pi * np.arange(n) / n
    return radius * np.stack([np.cos(angles), np.sin(angles)], axis=1)


_H = np.sqrt(3.0) / 2.0

_GALLERY: dict[str, list[list[float]]] = {
    "equilateral_triangle": [[0.0, 0.0], [1.0, 0.0], [0.5, _H]],
    "right_triangle": [[0.0, 0.0], [2.0, 0.0], [0.0, 1.0]],
    "isosceles_triangle": [[0.0, 0.0], [1.0, 0.0], [0.5, 1.5]],
    "square": [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]],
    "rectangle": [[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [0.0, 1.0]],
    "long_rectangle": [[0.0, 0.0], [4.0, 0.0], [4.0, 1.0], [0.0, 1.0]],
    "trapezoid": [[0.0, 0.0], [3.0, 0.0], [2.0, 1.0], [1.0, 1.0]],
    "l_shape": [[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [1.0, 1.0], [1.0, 3.0], [0.0, 3.0]],
    "t_shape": [[1.0, 0.0], [2.0, 0.0], [2.0, 2.0], [3.0, 2.0], [3.0, 3.0], [0.0, 3.0], [0.0, 2.0], [1.0, 2.0]],
    "irregular": [[0.0, 0.0], [2.5, -0.4], [3.6, 1.1], [2.9, 2.8], [1.2, 3.1], [-0.6, 1.7]],
}


def _all() -> dict[str, np.ndarray]:
    shapes = {name: np.array(v, dtype=np.float64) for name, v in _GALLERY.items()}
    shapes["pentagon"] = regular_polygon(5)
    shapes["hexagon"] = regular_polygon(6)
    shapes["octagon"] = regular_polygon(8)
    shapes["circle"] = regular_polygon(32)
    return shapes


def names() -> list[str]:
    """The gallery's shape names, sorted.

    Examples
    --------
    >>> from fcgrasp import shapes
    >>> "square" in shapes.names()
    True
    """
    return sorted(_all())


def gallery() -> dict[str, np.ndarray]:
    """Every gallery shape as ``{name: (n, 2) vertices}`` (fresh arrays each call).

    Examples
    --------
    >>> from fcgrasp import shapes
    >>> g = shapes.gallery()
    >>> g["circle"].shape, g["l_shape"].shape
    ((32, 2), (6, 2))
    """
    return _all()


def get(name: str) -> np.ndarray:
    """The vertices of gallery shape ``name``.

    Examples
    --------
    >>> from fcgrasp import shapes
    >>> shapes.get("rectangle").tolist()
    [[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [0.0, 1.0]]
    """
    if not isinstance(name, str):
        raise TypeError(f"the shape name must be a string, got {type(name).__name__}")
    shapes = _all()
    if name not in shapes:
        raise InvalidArgumentError(f"unknown shape {name!r}; the gallery has: {', '.join(sorted(shapes))}")
    return shapes[name]
