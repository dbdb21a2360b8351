"""Parts from CAD drawings: the closed outlines of an SVG or DXF file, flattened to polygons (needs ``fcgrasp[cad]``)."""

from __future__ import annotations

import math
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Iterator, Optional, Union

import numpy as np

from .errors import InvalidArgumentError, InvalidPolygonError

__all__ = ["CAD_SUFFIXES", "DEFAULT_CHORD_TOLERANCE", "CadShape", "load_cad"]

#: File suffixes read as CAD drawings by :func:`load_cad` (and :func:`fcgrasp.io.load_shape`).
CAD_SUFFIXES = (".svg", ".dxf")

#: Default chordal tolerance of the flattened curves, as a share of the drawing's extent.
DEFAULT_CHORD_TOLERANCE = 1e-3

# Lengths of the CSS units in px (96 px per inch), for an SVG's width attribute.
_SVG_UNITS = {"px": 1.0, "in": 96.0, "mm": 96.0 / 25.4, "cm": 96.0 / 2.54, "pt": 96.0 / 72.0, "pc": 16.0}


# DXF $INSUNITS codes of the common units, by their symbols.
_DXF_UNITS = {1: "in", 2: "ft", 3: "mi", 4: "mm", 5: "cm", 6: "m", 7: "km", 8: "uin", 9: "mil", 10: "yd", 13: "um"}


@dataclass(frozen=True)
class CadShape:
    """The part found in a CAD drawing.

    Attributes
    ----------
    vertices : numpy.ndarray (n, 2)
        The largest closed outline, in the drawing's units, y up.
    holes : tuple of numpy.ndarray (m, 2)
        The closed outlines inside it (the part's holes), largest first.
    units : str
        The drawing's length unit: for DXF the ``$INSUNITS`` header (``"unitless"``
        when unset), for SVG the unit of the root ``width`` (``"px"`` without one).
    source : str
        The file read.
    others : int
        Closed outlines outside the part (other parts, ignored).

    Examples
    --------
    >>> import fcgrasp.cad, tempfile, pathlib
    >>> p = pathlib.Path(tempfile.mkdtemp()) / "plate.svg"
    >>> _ = p.write_text('<svg xmlns="http://www.w3.org/2000/svg" width="40mm" height="20mm" '
    ...                  'viewBox="0 0 40 20"><rect width="40" height="20"/></svg>')
    >>> shape = fcgrasp.cad.load_cad(p)  # doctest: +SKIP
    >>> shape.units, abs(fcgrasp.Polygon(shape.vertices).area)  # doctest: +SKIP
    ('mm', 800.0)
    """

    vertices: np.ndarray
    holes: tuple[np.ndarray, ...]
    units: str
    source: str
    others: int = 0


def _error(path: Union[str, "os.PathLike[str]"], message: str) -> InvalidPolygonError:
    return InvalidPolygonError(f"{os.fspath(path)}: {message}")


def _require(module: str) -> Any:
    import importlib

    try:
        return importlib.import_module(module)
    except ImportError:
        raise ImportError(
            f"reading SVG and DXF files needs {module}: pip install 'fcgrasp[cad]'"
        ) from None


def _ring(points: Any) -> Optional[np.ndarray]:
    """Points as an (n, 2) ring without repeats or a closing duplicate (points within
    1e-9 of the ring's extent of the one before, or of the first: the rounding of a
    flattened curve); None when fewer than 3 distinct points remain or it encloses no
    area."""
    arr = np.asarray(points, dtype=float).reshape(-1, 2)
    if len(arr) and not np.all(np.isfinite(arr)):
        return None
    if not len(arr):
        return None
    tolerance = 1e-9 * float(np.hypot(*(arr.max(axis=0) - arr.min(axis=0))))
    keep = [0]
    for i in range(1, len(arr)):
        if np.hypot(*(arr[i] - arr[keep[-1]])) > tolerance:
            keep.append(i)
    arr = arr[keep]
    while len(arr) > 1 and np.hypot(*(arr[0] - arr[-1])) <= tolerance:
        arr = arr[:-1]
    if len(arr) < 3 or _area(arr) == 0.0:
        return None
    return arr


def _area(ring: np.ndarray) -> float:
    x, y = ring[:, 0], ring[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))


def _inside(ring: np.ndarray, q: np.ndarray) -> bool:
    """Whether ``q`` is inside ``ring`` (crossing number)."""
    x, y = ring[:, 0], ring[:, 1]
    x2, y2 = np.roll(x, -1), np.roll(y, -1)
    crosses = (y > q[1]) != (y2 > q[1])
    with np.errstate(divide="ignore", invalid="ignore"):
        at = x + (q[1] - y) * (x2 - x) / (y2 - y)
    return bool(np.count_nonzero(crosses & (q[0] < at)) % 2)


def _assemble(rings: list[np.ndarray], path: Any, units: str, found: str) -> CadShape:
    if not rings:
        raise _error(path, f"no closed outline to take as the part ({found})")
    rings = sorted(rings, key=lambda r: -abs(_area(r)))
    outer, rest = rings[0], rings[1:]
    holes = tuple(r for r in rest if _inside(outer, r[0]))
    return CadShape(outer, holes, units, os.fspath(path), len(rest) - len(holes))


def _xy(p: Any) -> complex:
    """An svgelements point as a Python complex."""
    return complex(float(p.x), float(p.y))


def _flatten(point: Any, t0: float, t1: float, tol: float, depth: int = 0) -> Iterator[complex]:
    """Points of a curve ``point(t)`` on ``(t0, t1]`` within ``tol`` of its chords
    (midpoint subdivision, at most 2^10 pieces per segment)."""
    a, b = _xy(point(t0)), _xy(point(t1))
    tm = 0.5 * (t0 + t1)
    m = _xy(point(tm))
    q1, q3 = _xy(point(0.5 * (t0 + tm))), _xy(point(0.5 * (tm + t1)))
    chord = b - a

    def off(p: complex) -> float:
        if abs(chord) == 0.0:
            return abs(p - a)
        return abs(((p - a) * chord.conjugate()).imag) / abs(chord)

    if depth >= 10 or max(off(m), off(q1), off(q3)) <= tol:
        yield b
        return
    yield from _flatten(point, t0, tm, tol, depth + 1)
    yield from _flatten(point, tm, t1, tol, depth + 1)


def _svg(path: Path, tolerance: Optional[float]) -> CadShape:
    svgelements = _require("svgelements")
    try:
        svg = svgelements.SVG.parse(str(path), reify=True)
        elements = [e for e in svg.elements() if isinstance(e, svgelements.Shape)]
    except Exception as err:  # the parser's errors are of many kinds
        raise _error(path, f"not a readable SVG file ({type(err).__name__}: {err})") from None
    width = str(getattr(svg, "values", {}).get("width", "") or "").strip()
    unit = "".join(c for c in width if c.isalpha()) or "px"
    if unit not in _SVG_UNITS:
        unit = "px"
    # svgelements gives px (96 per inch); back to the unit of the root's width, by
    # the ratio of the width as written to the width it computed.
    try:
        written = float(width[: len(width) - len(unit)] if width.endswith(unit) else width)
        scale = written / float(svg.width) if unit != "px" and float(svg.width) > 0 else 1.0
    except (TypeError, ValueError):
        scale = 1.0 / _SVG_UNITS[unit]
    if not (math.isfinite(scale) and scale > 0):
        scale = 1.0 / _SVG_UNITS[unit]
    shapes_seen, open_seen = 0, 0
    rings: list[np.ndarray] = []
    subpaths = []
    for element in elements:
        try:
            p = svgelements.Path(element)
            p.reify()
            subpaths.extend(p.as_subpaths())
        except Exception as err:
            raise _error(path, f"cannot read the SVG element {type(element).__name__} ({err})") from None
        shapes_seen += 1
    boxes = [s.bbox() for s in (svgelements.Path(sp) for sp in subpaths) if s.bbox() is not None]
    extent = max((math.hypot(b[2] - b[0], b[3] - b[1]) for b in boxes), default=0.0)
    if not math.isfinite(extent):
        raise _error(path, "the drawing has non-finite coordinates")
    tol = DEFAULT_CHORD_TOLERANCE * extent if tolerance is None else tolerance / scale
    for sub in subpaths:
        segments = [s for s in sub if not isinstance(s, svgelements.Move)]
        if not segments:
            continue
        start = _xy(segments[0].start) if segments[0].start is not None else None
        end = _xy(segments[-1].end) if segments[-1].end is not None else None
        closed = isinstance(segments[-1], svgelements.Close) or (
            start is not None and end is not None and abs(start - end) <= 1e-9 * max(extent, 1e-300)
        )
        if not closed:
            open_seen += 1
            continue
        points: list[complex] = [start] if start is not None else []
        for seg in segments:
            if isinstance(seg, (svgelements.Line, svgelements.Close)):
                if seg.end is not None:
                    points.append(_xy(seg.end))
            elif tol > 0:
                points.extend(_flatten(seg.point, 0.0, 1.0, tol))
            elif seg.end is not None:
                points.append(_xy(seg.end))
        ring = _ring([[p.real * scale, -p.imag * scale] for p in points])
        if ring is not None:
            rings.append(ring)
    found = f"{shapes_seen} shape{'s' if shapes_seen != 1 else ''}, {open_seen} open path{'s' if open_seen != 1 else ''}"
    return _assemble(rings, path, unit, found)


def _dxf(path: Path, tolerance: Optional[float]) -> CadShape:
    ezdxf = _require("ezdxf")
    from ezdxf import bbox as dxf_bbox
    from ezdxf import path as dxf_path
    from ezdxf import units as dxf_units

    try:
        doc = ezdxf.readfile(str(path))
        msp = doc.modelspace()
        entities = list(msp)
    except Exception as err:
        raise _error(path, f"not a readable DXF file ({type(err).__name__}: {err})") from None
    try:
        code = int(doc.header.get("$INSUNITS", 0))
        units = _DXF_UNITS.get(code) or (dxf_units.unit_name(code).lower() if code else "unitless")
    except Exception:
        units = "unitless"
    kinds = ("LWPOLYLINE", "POLYLINE", "CIRCLE", "ELLIPSE", "SPLINE", "LINE", "ARC")
    usable = [e for e in entities if e.dxftype() in kinds]
    try:
        box = dxf_bbox.extents(usable)
        extent = float(box.size.magnitude) if box.has_data else 0.0
    except Exception as err:
        raise _error(path, f"cannot measure the drawing ({type(err).__name__}: {err})") from None
    if not math.isfinite(extent):
        raise _error(path, "the drawing has non-finite coordinates")
    tol = DEFAULT_CHORD_TOLERANCE * extent if tolerance is None else tolerance
    tol = tol if tol > 0 else 1.0
    rings: list[np.ndarray] = []
    pieces: list[list[tuple[float, float]]] = []
    open_count = 0
    for e in usable:
        kind = e.dxftype()
        try:
            if kind in ("LINE", "ARC"):
                p = dxf_path.make_path(e)
                pieces.append([(v.x, v.y) for v in p.flattening(tol)])
                continue
            if kind in ("LWPOLYLINE", "POLYLINE"):
                closed = bool(e.closed if kind == "LWPOLYLINE" else e.is_closed)
            elif kind in ("CIRCLE",):
                closed = True
            else:
                closed = bool(getattr(e, "closed", False)) or kind == "ELLIPSE" and abs(
                    (e.dxf.end_param - e.dxf.start_param) - 2 * math.pi
                ) < 1e-9
            p = dxf_path.make_path(e)
            points = [(v.x, v.y) for v in p.flattening(tol)]
        except Exception as err:
            raise _error(path, f"cannot read the {kind} entity ({type(err).__name__}: {err})") from None
        if not closed and points and math.dist(points[0], points[-1]) > 1e-9 * max(extent, 1e-300):
            open_count += 1
            continue
        ring = _ring(points)
        if ring is not None:
            rings.append(ring)
    chained, left = _chain(pieces, 1e-6 * max(extent, 1e-300))
    rings.extend(r for r in (_ring(c) for c in chained) if r is not None)
    found = (
        f"{len(entities)} entities, {len(usable)} of them outlines; "
        f"{open_count + left} open polyline{'s' if open_count + left != 1 else ''} or LINE/ARC chain{'s' if open_count + left != 1 else ''}"
    )
    return _assemble(rings, path, units, found)


def _chain(pieces: list[list[tuple[float, float]]], eps: float) -> tuple[list[list[tuple[float, float]]], int]:
    """Closed loops made of open pieces joined end to end (within ``eps``), and the
    number of pieces left over."""
    pieces = [p for p in pieces if len(p) >= 2]
    loops = []
    left = 0
    used = [False] * len(pieces)
    for i in range(len(pieces)):
        if used[i]:
            continue
        used[i] = True
        chain = list(pieces[i])
        grew = True
        while grew and math.dist(chain[0], chain[-1]) > eps:
            grew = False
            for j in range(len(pieces)):
                if used[j]:
                    continue
                p = pieces[j]
                if math.dist(chain[-1], p[0]) <= eps:
                    chain.extend(p[1:])
                elif math.dist(chain[-1], p[-1]) <= eps:
                    chain.extend(reversed(p[:-1]))
                else:
                    continue
                used[j] = True
                grew = True
                break
        if math.dist(chain[0], chain[-1]) <= eps and len(chain) > 3:
            loops.append(chain)
        else:
            left += 1
    return loops, left


def load_cad(path: Union[str, "os.PathLike[str]"], *, tolerance: Optional[float] = None) -> CadShape:
    """Read the part drawn in an SVG or DXF file.

    Every closed outline is flattened to a polygon: in SVG a ``<path>`` subpath that
    is closed (``Z`` or ending where it started; lines, arcs and Bézier curves),
    ``<polygon>``, a ``<polyline>`` ending where it started, ``<rect>``,
    ``<circle>``, ``<ellipse>``, with every transform applied; in DXF a closed
    ``LWPOLYLINE``/``POLYLINE`` (bulges are arcs), ``CIRCLE``, a full ``ELLIPSE``,
    a closed ``SPLINE``, and closed chains of ``LINE`` and ``ARC``. The largest
    outline is the part; the outlines inside it are its holes. SVG's y axis points
    down: y is negated so that the part is not mirrored (y up, as everywhere in
    fcgrasp).

    Parameters
    ----------
    path : str or path-like
        A ``.svg`` or ``.dxf`` file.
    tolerance : float, optional
        Largest distance of a flattened curve from its chords, in the drawing's
        units (default :data:`DEFAULT_CHORD_TOLERANCE` of the drawing's extent).

    Returns
    -------
    CadShape

    Raises
    ------
    InvalidPolygonError
        The file is empty, corrupt, or has no closed outline (the message names the
        file and says what was found).
    ImportError
        When ``svgelements`` / ``ezdxf`` are not installed (``pip install 'fcgrasp[cad]'``).

    Examples
    --------
    >>> import fcgrasp.cad, tempfile, pathlib
    >>> p = pathlib.Path(tempfile.mkdtemp()) / "open.svg"
    >>> _ = p.write_text('<svg xmlns="http://www.w3.org/2000/svg"><path d="M 0 0 L 10 0 L 10 5"/></svg>')
    >>> try:
    ...     fcgrasp.cad.load_cad(p)
    ... except fcgrasp.InvalidPolygonError as err:
    ...     print(str(err).split(": ", 1)[1])
    no closed outline to take as the part (1 shape, 1 open path)
    """
    p = Path(path)
    suffix = p.suffix.lower()
    if suffix not in CAD_SUFFIXES:
        raise InvalidArgumentError(f"invalid argument `path`: {os.fspath(path)} is not a .svg or .dxf file")
    if tolerance is not None:
        if isinstance(tolerance, bool) or not isinstance(tolerance, (int, float, np.integer, np.floating)):
            raise TypeError(f"tolerance must be a number or None, got {type(tolerance).__name__}")
        if not (math.isfinite(tolerance) and tolerance > 0):
            raise InvalidArgumentError(f"invalid argument `tolerance`: must be a positive length, got {tolerance}")
    if not p.exists():
        raise FileNotFoundError(f"no such file: {os.fspath(path)}")
    if p.stat().st_size == 0:
        raise _error(path, "the file is empty")
    try:
        return _svg(p, tolerance) if suffix == ".svg" else _dxf(p, tolerance)
    except (InvalidPolygonError, ImportError, KeyboardInterrupt):
        raise
    except Exception as err:  # a library's error on a malformed drawing
        raise _error(path, f"cannot read the drawing ({type(err).__name__}: {err})") from None
