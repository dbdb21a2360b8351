"""Polygons from images (the paper's future work): read an image, outline its largest object."""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Optional, Union

import numpy as np

from . import _core
from .errors import InvalidArgumentError, InvalidImageError

__all__ = [
    "DEFAULT_MIN_AREA",
    "ImageOutline",
    "image_outline",
    "image_outlines",
    "polygon_from_image",
    "polygons_from_image",
    "read_image",
]

#: Default smallest object, in pixels, for :func:`polygons_from_image` and
#: :func:`image_outlines` (smaller specks are noise, not parts).
DEFAULT_MIN_AREA = 100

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
    holes : tuple of numpy.ndarray (m, 2)
        The object's holes (from :func:`image_outlines` with ``holes=True``; else
        empty), each a simple ring strictly inside ``vertices`` and disjoint from the
        others, in the same coordinates.
    pixels : int or None
        The number of object pixels, holes excluded (None from :func:`image_outline`).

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
    holes: tuple[np.ndarray, ...] = ()
    pixels: Optional[int] = None

    @property
    def extent(self) -> tuple[float, float, float, float]:
        """``(0, w, 0, h)``: pass to ``imshow(image, extent=...)`` to draw the image
        under the polygon in the same coordinates.

        Examples
        --------
        A 60 x 40 picture with a bright block in rows 5-24 and columns 10-49: y is up
        from the bottom edge, so the block's rows lie at ``40 - 25 = 15`` to
        ``40 - 5 = 35``, inside the extent:

        >>> import numpy as np, fcgrasp
        >>> picture = np.zeros((40, 60), dtype=np.uint8)
        >>> picture[5:25, 10:50] = 200
        >>> found = fcgrasp.image_outline(picture)
        >>> found.extent
        (0.0, 60.0, 0.0, 40.0)
        >>> found.vertices.min(axis=0).tolist(), found.vertices.max(axis=0).tolist()
        ([10.0, 15.0], [50.0, 35.0])
        """
        h, w = self.image.shape
        return (0.0, float(w), 0.0, float(h))


def _options(
    image: ImageLike, threshold: Any, tolerance: Any, max_vertices: Any
) -> tuple[np.ndarray, Optional[float], Optional[float], Optional[int]]:
    """The grey pixels and the checked options (threshold on the 0-255 scale)."""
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
    return pixels, threshold, tolerance, max_vertices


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
    pixels, threshold, tolerance, max_vertices = _options(image, threshold, tolerance, max_vertices)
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
    holes: bool = False,
) -> Any:
    """The vertices of the largest object in an image, with few straight edges.

    The image is median-filtered (3 x 3) and thresholded; the object is the
    8-connected foreground region with the most pixels (holes are ignored: see
    :func:`image_outlines`), cut at every pixel its border passes twice (a one-pixel
    bridge or a diagonal join; the larger side is kept). Its border is approximated
    by the fewest segments the search finds (Douglas-Peucker, then removal of every
    vertex that is not needed) staying within ``tolerance`` pixels of it; a segment
    that would cross or touch another is split again, so the outline is always a
    simple polygon. The vertices are refined to sub-pixel accuracy by fitting each
    edge's line (kept only where the refined polygon stays simple).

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
    holes : bool
        False (default): the outer ring alone. True: the largest object of
        :func:`image_outlines` (``min_area`` :data:`DEFAULT_MIN_AREA`, holes of fewer
        pixels ignored) as a :class:`fcgrasp.Polygon` with its holes.

    Returns
    -------
    numpy.ndarray (n, 2), or fcgrasp.Polygon with ``holes=True``
        Vertices in pixel units with y pointing up: x from the image's left edge, y
        from its bottom edge (a pixel in column c and row r, counted from the top,
        covers [c, c + 1] x [h - r - 1, h - r]).

    Raises
    ------
    InvalidImageError
        The file is corrupt or not PNG/JPEG/BMP; the image is uniform; no pixel is on
        the object's side of the threshold; the object is too small; or the "object"
        touches all four borders (it is the background: try ``invert``).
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
    >>> image[20:32, 30:45] = 255                         # a 15 x 12 bore
    >>> fcgrasp.polygon_from_image(image, invert=True, holes=True, tolerance=3)
    Polygon(n_edges=8, holes=1, area=1320, convex=False)
    """
    if holes:
        from .geometry import Polygon

        found = image_outlines(
            image, holes=True, threshold=threshold, tolerance=tolerance, max_vertices=max_vertices, invert=invert
        )[0]
        return Polygon(found.vertices, holes=list(found.holes))
    return image_outline(image, threshold, tolerance, max_vertices, invert).vertices


def image_outlines(
    image: ImageLike,
    *,
    min_area: int = DEFAULT_MIN_AREA,
    holes: bool = True,
    threshold: Optional[float] = None,
    tolerance: Optional[float] = None,
    max_vertices: Optional[int] = None,
    invert: bool = False,
) -> list[ImageOutline]:
    """Every object of at least ``min_area`` pixels in an image, the largest first,
    each with its holes (``holes=True``), as :class:`ImageOutline` objects.

    The image is thresholded as in :func:`polygon_from_image`; each 8-connected
    region of object pixels is an object (``pixels`` counts its pixels, holes
    excluded). Every ring is simplified at the tolerance (default: 2 % of that
    object's bounding-box diagonal) with the topology kept: the outer ring and the
    holes are simple polygons, the holes strictly inside and disjoint.
    ``max_vertices`` bounds each outer ring.

    Parameters
    ----------
    image, threshold, tolerance, max_vertices, invert
        As :func:`polygon_from_image`.
    min_area : int
        Smallest object (and the size below which nothing is reported), in pixels.
    holes : bool
        Trace each object's holes (``ImageOutline.holes``); False leaves them empty.

    Raises
    ------
    InvalidImageError
        As :func:`polygon_from_image`, and when no object has ``min_area`` pixels
        (the message gives the largest one's size).

    Examples
    --------
    >>> import numpy as np, fcgrasp
    >>> picture = np.zeros((60, 100), dtype=np.uint8)
    >>> picture[10:40, 10:40] = 255; picture[20:30, 20:30] = 0   # a square with a hole
    >>> picture[10:20, 60:70] = 255                              # a small square
    >>> parts = fcgrasp.image_outlines(picture, min_area=50, tolerance=3.0)
    >>> [(p.pixels, len(p.holes)) for p in parts]  # (the median filter rounds corners)
    [(800, 1), (96, 0)]
    >>> parts[0].holes[0].tolist()
    [[20.0, 40.0], [30.0, 40.0], [30.0, 30.0], [20.0, 30.0]]
    """
    if isinstance(min_area, bool) or not isinstance(min_area, (int, np.integer)):
        raise TypeError(f"min_area must be an integer number of pixels, got {type(min_area).__name__}")
    if min_area < 1:
        raise InvalidArgumentError(f"invalid argument `min_area`: must be at least 1 pixel, got {min_area}")
    pixels, threshold, tolerance, max_vertices = _options(image, threshold, tolerance, max_vertices)
    try:
        used, parts = _core.outlines(
            pixels, int(min_area), bool(holes), threshold, tolerance, max_vertices, bool(invert)
        )
    except InvalidImageError as err:
        if isinstance(image, (str, os.PathLike)):
            raise InvalidImageError(f"{os.fspath(image)}: {_strip(err)}") from None
        raise
    return [
        ImageOutline(vertices, used, tol, border, pixels, tuple(rings), count)
        for vertices, rings, count, tol, border in parts
    ]


def polygons_from_image(
    image: ImageLike,
    *,
    min_area: int = DEFAULT_MIN_AREA,
    holes: bool = False,
    threshold: Optional[float] = None,
    tolerance: Optional[float] = None,
    max_vertices: Optional[int] = None,
    invert: bool = False,
) -> list[Any]:
    """The vertices of every object of at least ``min_area`` pixels in an image,
    the largest (most pixels) first.

    Each object is outlined as by :func:`polygon_from_image`; see
    :func:`image_outlines` for the details and for the objects' holes.

    Parameters
    ----------
    image, threshold, tolerance, max_vertices, invert
        As :func:`polygon_from_image`.
    min_area : int
        Smallest object, in pixels (default :data:`DEFAULT_MIN_AREA`).
    holes : bool
        False (default): each object's outer ring. True: each object as a
        :class:`fcgrasp.Polygon` with its holes (of at least ``min_area`` pixels).

    Returns
    -------
    list of numpy.ndarray (n, 2), or of fcgrasp.Polygon with ``holes=True``
        In pixel units, y up (as :func:`polygon_from_image`).

    Raises
    ------
    InvalidImageError
        As :func:`image_outlines`.

    Examples
    --------
    >>> import numpy as np, fcgrasp
    >>> picture = np.zeros((40, 80), dtype=np.uint8)
    >>> picture[5:16, 5:16] = 255      # 121 pixels
    >>> picture[20:35, 40:70] = 255    # 450 pixels
    >>> picture[36:38, 2:4] = 255      # a speck below min_area
    >>> [fcgrasp.Polygon(v).area for v in fcgrasp.polygons_from_image(picture)]
    [450.0, 121.0]
    >>> picture[22:33, 45:65] = 0      # a 20 x 11 window in the larger part
    >>> [p.area for p in fcgrasp.polygons_from_image(picture, holes=True, tolerance=3)]
    [230.0, 121.0]
    """
    found = image_outlines(
        image,
        min_area=min_area,
        holes=bool(holes),
        threshold=threshold,
        tolerance=tolerance,
        max_vertices=max_vertices,
        invert=invert,
    )
    if holes:
        from .geometry import Polygon

        return [Polygon(o.vertices, holes=list(o.holes)) for o in found]
    return [o.vertices for o in found]
