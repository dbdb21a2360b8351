"""Polygons from images (the paper's future work): read an image, outline its largest object."""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Optional, Union

import numpy as np

from . import _core
from .errors import InvalidArgumentError, InvalidImageError

__all__ = ["ImageOutline", "image_outline", "polygon_from_image", "read_image"]

ImageLike = Union[str, "os.PathLike[str]", bytes, np.ndarray, Any]


def read_image(path: Union[str, "os.PathLike[str]", bytes]) -> np.ndarray:
    """Decode a PNG, JPEG or BMP file (or its bytes) into a grey ``(h, w)`` ``uint8`` array.

    Colour is converted to luma by the Rust ``image`` crate; an alpha channel is
    ignored. Row 0 is the top of the picture, as in every image library.

    Parameters
    ----------
    path : str, path-like or bytes
        A file name, or the encoded bytes of an image.

    Returns
    -------
    numpy.ndarray of uint8, shape (h, w)

    Raises
    ------
    FileNotFoundError, IsADirectoryError, PermissionError
        When the file cannot be opened.
    InvalidImageError
        When the data is empty, corrupt or not PNG/JPEG/BMP (the message names the file).

    Examples
    --------
    >>> import fcgrasp
    >>> try:
    ...     fcgrasp.read_image(b"GIF89a...")
    ... except fcgrasp.InvalidImageError as err:
    ...     print("cannot decode")
    cannot decode
    """
    if isinstance(path, (bytes, bytearray, memoryview)):
        return _core.decode_image(bytes(path))
    data = Path(path).read_bytes()
    try:
        return _core.decode_image(data)
    except InvalidImageError as err:
        raise InvalidImageError(f"{os.fspath(path)}: {_strip(err)}") from None


def _strip(err: Exception) -> str:
    text = str(err)
    return text[len("invalid image: "):] if text.startswith("invalid image: ") else text


def _gray(image: Any) -> tuple[np.ndarray, float]:
    """``(pixels as uint8 (h, w), scale of the threshold)`` for an array-like image."""
    if isinstance(image, (str, bytes, bytearray, memoryview, os.PathLike)):
        return read_image(image), 1.0
    arr = np.asarray(image)
    if arr.dtype == object or arr.dtype.kind not in "biuf":
        raise TypeError(f"image must be a path or a 2D array of numbers, got dtype {arr.dtype}")
    if arr.ndim != 2:
        raise InvalidImageError(
            f"image must be a 2D grey array (h, w), got shape {arr.shape}; convert a colour image "
            "to grey first (e.g. arr.mean(axis=2)) or pass its file path"
        )
    if arr.size == 0:
        raise InvalidImageError(f"the image is empty (shape {arr.shape})")
    if arr.dtype.kind == "b":
        return np.where(arr, 255, 0).astype(np.uint8), 1.0
    if arr.dtype == np.uint8:
        return np.ascontiguousarray(arr), 1.0
    values = arr.astype(np.float64)
    if not np.all(np.isfinite(values)):
        raise InvalidImageError("the image contains NaN or infinite values")
    lo, hi = float(values.min()), float(values.max())
    if arr.dtype.kind == "f" and lo >= 0.0 and hi <= 1.0:
        return np.rint(values * 255.0).astype(np.uint8), 255.0
    if lo < 0.0 or hi > 255.0:
        raise InvalidImageError(
            f"pixel values must lie in [0, 255] (or [0, 1] for floats), got {lo:g}..{hi:g}"
        )
    return np.rint(values).astype(np.uint8), 1.0


@dataclass(frozen=True)
class ImageOutline:
    """What :func:`image_outline` found: the polygon and how it was found.

    Attributes
    ----------
    vertices : numpy.ndarray (n, 2)
        Pixel units, y up: the origin is the image's bottom-left corner.
    threshold : float
        The grey level used (Otsu's unless given), on the 0-255 scale.
    tolerance : float
        The tolerance used, in pixels (raised to meet ``max_vertices``).
    border_pixels : int
        Number of pixels on the object's outer border.
    image : numpy.ndarray of uint8 (h, w)
        The grey image that was outlined (row 0 at the top).

    Examples
    --------
    >>> import numpy as np, fcgrasp
    >>> picture = np.zeros((40, 60), dtype=np.uint8)
    >>> picture[5:25, 10:50] = 200
    >>> found = fcgrasp.image_outline(picture)
    >>> found.image.shape, found.threshold, fcgrasp.Polygon(found.vertices).area
    ((40, 60), 0.0, 800.0)
    """

    vertices: np.ndarray
    threshold: float
    tolerance: float
    border_pixels: int
    image: np.ndarray

    @property
    def extent(self) -> tuple[float, float, float, float]:
        """``(0, w, 0, h)``: pass to ``imshow(image, extent=...)`` to draw the image
        under the polygon in the same coordinates."""
        h, w = self.image.shape
        return (0.0, float(w), 0.0, float(h))


def image_outline(
    image: ImageLike,
    threshold: Optional[float] = None,
    tolerance: Optional[float] = None,
    max_vertices: Optional[int] = None,
    invert: bool = False,
) -> ImageOutline:
    """Like :func:`polygon_from_image`, but also returns the threshold and tolerance
    used and the grey image.

    Examples
    --------
    >>> import numpy as np, fcgrasp
    >>> mask = np.zeros((50, 80), dtype=bool)
    >>> mask[10:40, 20:60] = True
    >>> found = fcgrasp.image_outline(mask)
    >>> len(found.vertices), found.extent
    (4, (0.0, 80.0, 0.0, 50.0))
    """
    pixels, scale = _gray(image)
    if threshold is not None:
        if isinstance(threshold, bool) or not isinstance(threshold, (int, float, np.integer, np.floating)):
            raise TypeError(f"threshold must be a number or None, got {type(threshold).__name__}")
        threshold = float(threshold) * scale
    if tolerance is not None:
        if isinstance(tolerance, bool) or not isinstance(tolerance, (int, float, np.integer, np.floating)):
            raise TypeError(f"tolerance must be a number or None, got {type(tolerance).__name__}")
        tolerance = float(tolerance)
    if max_vertices is not None:
        if isinstance(max_vertices, bool) or not isinstance(max_vertices, (int, np.integer)):
            raise TypeError(f"max_vertices must be an integer or None, got {type(max_vertices).__name__}")
        if max_vertices < 3:
            raise InvalidArgumentError(
                f"invalid argument `max_vertices`: a polygon needs at least 3 vertices, got {max_vertices}"
            )
        max_vertices = int(max_vertices)
    try:
        vertices, used, tol, border = _core.outline(pixels, threshold, tolerance, max_vertices, bool(invert))
    except InvalidImageError as err:
        if isinstance(image, (str, os.PathLike)):
            raise InvalidImageError(f"{os.fspath(image)}: {_strip(err)}") from None
        raise
    return ImageOutline(vertices, used, tol, border, pixels)


def polygon_from_image(
    image: ImageLike,
    threshold: Optional[float] = None,
    tolerance: Optional[float] = None,
    max_vertices: Optional[int] = None,
    invert: bool = False,
) -> np.ndarray:
    """The vertices of the largest object in an image, with few straight edges.

    The image is median-filtered (3 x 3) and thresholded; the object is the
    foreground region whose outer border encloses the largest area (holes are
    ignored); its border is approximated by the fewest segments the search finds
    (Douglas-Peucker, then removal of every vertex that is not needed) staying within
    ``tolerance`` pixels of it, and the vertices are refined to sub-pixel accuracy by
    fitting each edge's line. The result is checked to be a valid simple polygon.

    Parameters
    ----------
    image : str, path-like, bytes or array-like (h, w)
        A PNG, JPEG or BMP file (or its bytes), or a grey image: ``bool`` (True is
        object), integers in [0, 255], or floats in [0, 1] (or [0, 255]).
    threshold : float, optional
        Grey level separating object and background, in the image's own scale (0-255,
        or 0-1 for a float image in [0, 1]); default Otsu's level.
    tolerance : float, optional
        Largest distance in pixels from the object's border to the polygon (before
        the sub-pixel refinement); default 2 % of the object's bounding-box diagonal,
        at least 1.5 pixels. Smaller keeps more detail (and more noise).
    max_vertices : int, optional
        At most this many vertices (>= 3): the tolerance is raised until it holds.
    invert : bool
        False: the object is brighter than the threshold (a mask, a part on a dark
        table); True: the object is at most as bright (a dark part on white paper).

    Returns
    -------
    numpy.ndarray (n, 2)
        Vertices in pixel units with y pointing up: x from the image's left edge, y
        from its bottom edge (a pixel in column c and row r, counted from the top,
        covers [c, c + 1] x [h - r - 1, h - r]).

    Raises
    ------
    InvalidImageError
        The file is corrupt or not PNG/JPEG/BMP; the image is uniform; no pixel is on
        the object's side of the threshold; the object is too small; the "object"
        touches all four borders (it is the background: try ``invert``); or no simple
        polygon approximates it.
    FileNotFoundError
        When the path does not exist.

    Examples
    --------
    >>> import numpy as np, fcgrasp
    >>> image = np.full((60, 100), 255, dtype=np.uint8)  # white paper
    >>> image[10:40, 20:70] = 40                          # a dark 50 x 30 part
    >>> fcgrasp.polygon_from_image(image, invert=True).tolist()
    [[20.0, 50.0], [20.0, 20.0], [70.0, 20.0], [70.0, 50.0]]
    >>> fcgrasp.Polygon(_).area
    1500.0
    """
    return image_outline(image, threshold, tolerance, max_vertices, invert).vertices
