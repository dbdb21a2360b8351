"""Shapes in and results out: read polygons from files, images or the gallery; write results as JSON and read them back."""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any, Iterable, Iterator, Optional, Union

import numpy as np

from . import shapes
from .errors import FcgraspError, InvalidArgumentError, InvalidPolygonError
from .record import from_json

__all__ = [
    "IMAGE_SUFFIXES",
    "ResultRecord",
    "load_result",
    "load_results",
    "load_shape",
    "read_shape_lines",
    "save_result",
    "save_results",
]

PathLike = Union[str, "os.PathLike[str]"]

#: File suffixes read as images by :func:`load_shape`.
IMAGE_SUFFIXES = (".png", ".jpg", ".jpeg", ".bmp")


def _holed(exterior: Any, holes: Any, where: str) -> Any:
    """The :class:`fcgrasp.Polygon` of ``exterior`` with ``holes``; its errors name ``where``."""
    from .geometry import Polygon

    if not isinstance(holes, (list, tuple)):
        raise InvalidPolygonError(f"{where}: holes must be a list of rings [[[x, y], ...], ...], got {type(holes).__name__}")
    try:
        return Polygon(exterior, holes=list(holes))
    except (InvalidPolygonError, TypeError) as err:
        raise InvalidPolygonError(f"{where}: {err}") from None


def _vertices_from_json(data: Any, where: str) -> Any:
    if isinstance(data, dict) and data.get("type") == "Feature":
        data = data.get("geometry") or {}
    if isinstance(data, dict) and data.get("type") == "Polygon":
        rings = data.get("coordinates")
        if not isinstance(rings, list) or not rings:
            raise FcgraspError(f"{where}: a GeoJSON Polygon needs coordinates [[[x, y], ...]]")
        if len(rings) > 1:
            return _holed(rings[0], rings[1:], where)
        return np.asarray(rings[0], dtype=float)
    if isinstance(data, dict) and "vertices" in data:
        if data.get("holes"):
            return _holed(data["vertices"], data["holes"], where)
        return np.asarray(data["vertices"], dtype=float)
    if isinstance(data, list) and data and all(isinstance(p, list) and len(p) == 2 for p in data):
        return np.asarray(data, dtype=float)  # a bare list of [x, y] vertices
    raise FcgraspError(f'{where}: expected {{"vertices": [[x, y], ...]}}, a list of [x, y] or a GeoJSON Polygon')


def load_shape(spec: PathLike, **image_options: Any) -> Any:
    """Vertices from a gallery name, a JSON file (``{"vertices": ...}``, a bare list
    of ``[x, y]``, or a GeoJSON Polygon or Feature), an image (``.png .jpg .jpeg .bmp``,
    outlined by :func:`fcgrasp.polygon_from_image` with ``image_options``), a CAD drawing
    (``.svg .dxf``, read by :func:`fcgrasp.cad.load_cad`: the largest closed outline,
    in the drawing's units; needs ``fcgrasp[cad]``) or a text file of ``x y`` (or
    ``x,y``) lines (``#`` starts a comment).

    A part with holes (a GeoJSON polygon with inner rings, a JSON object with
    ``"holes"``, a drawing whose part has inner outlines, an image read with
    ``holes=True``) is returned as a :class:`fcgrasp.Polygon` with those holes, which
    every function that takes vertices accepts.

    Parameters
    ----------
    spec : str or path-like
        A file that exists, else a gallery name.
    **image_options
        ``threshold``, ``tolerance``, ``max_vertices``, ``invert`` for images.

    Returns
    -------
    numpy.ndarray (n, 2), or fcgrasp.Polygon for a part with holes

    Raises
    ------
    FcgraspError
        A name that is neither a file nor a gallery shape, or a malformed file (the
        message names the file and line).

    Examples
    --------
    >>> from fcgrasp.io import load_shape
    >>> load_shape("square").shape
    (4, 2)
    """
    path = Path(spec)
    if not path.exists():
        name = os.fspath(spec)
        if name in shapes.names():
            return shapes.get(name)
        if path.suffix or os.sep in name or "/" in name:
            raise FcgraspError(f"no such file: {name}")
        raise FcgraspError(f"{name!r} is neither a file nor a gallery shape ({', '.join(shapes.names())})")
    if path.is_dir():
        raise FcgraspError(f"{path} is a directory, not a shape file")
    suffix = path.suffix.lower()
    if suffix in IMAGE_SUFFIXES:
        from .imaging import polygon_from_image

        return polygon_from_image(path, **image_options)
    if image_options:
        raise InvalidArgumentError(
            f"invalid argument `{next(iter(image_options))}`: image options apply to image files only"
        )
    from .cad import CAD_SUFFIXES, load_cad

    if suffix in CAD_SUFFIXES:
        shape = load_cad(path)
        if shape.holes:
            return _holed(shape.vertices, shape.holes, os.fspath(spec))
        return shape.vertices
    text = path.read_text()
    if suffix in (".json", ".geojson"):
        try:
            data = json.loads(text)
        except json.JSONDecodeError as exc:
            raise FcgraspError(f"{spec}: not valid JSON ({exc})") from None
        return _vertices_from_json(data, os.fspath(spec))
    rows = []
    for number, line in enumerate(text.splitlines(), 1):
        line = line.split("#")[0].strip()
        if not line:
            continue
        parts = line.replace(",", " ").split()
        try:
            rows.append([float(x) for x in parts])
        except ValueError:
            raise FcgraspError(f"{spec}, line {number}: expected two numbers, got {line!r}") from None
        if len(parts) != 2:
            raise FcgraspError(f"{spec}, line {number}: expected two numbers (x y), got {len(parts)}")
    return np.asarray(rows, dtype=float)


# ---------------------------------------------------------------- results

def _columns() -> dict[str, Any]:
    """The result columns by name (a GraspResult's and a GraspAnalysis's), from the
    core's declarations."""
    from .record import fields_of
    from .synth import RESULT_COLUMNS

    columns = {f.name: f for f in fields_of("GraspAnalysis")}
    columns.update((f.name, f) for f in RESULT_COLUMNS)
    return columns


class ResultRecord:
    """A result read back from JSON: the fields of a :class:`fcgrasp.GraspResult`
    (or :class:`fcgrasp.GraspAnalysis`) as attributes, with numpy arrays where the
    live object has them.

    ``None`` in the JSON (a non-finite number) becomes ``nan`` again, except
    ``required_friction`` which becomes ``inf`` (no friction admits an equilibrium;
    what each column's null means is in its field table, ``fcgrasp.record.fields_of``).
    JSON cannot tell the two apart, so a ``q2`` or ``q3`` that was ``inf`` (a
    degenerate force arrangement, or ``mu = 0`` with a focus) also comes back as
    ``nan``;
    ``forces`` that were ``None`` become a ``(k, 2)`` array of ``nan``; ``focus``
    stays ``None`` or is a ``(2,)`` array; ``alternatives`` is a tuple of records
    (each with the result's ``vertices``). Keys that are not result fields (such as
    the ``index``, ``line``, ``name``, ``error`` and ``run_seed`` that ``fcgrasp batch``
    adds) are attributes too. An error record (``error`` not None: a shape that
    failed validation) keeps every value as read, its result fields None.
    :meth:`to_dict` returns the JSON object as it was read, so a record can be
    written again unchanged, and the record can be drawn by :mod:`fcgrasp.plot`.

    Examples
    --------
    >>> import fcgrasp
    >>> from fcgrasp.io import ResultRecord
    >>> r = fcgrasp.solve(fcgrasp.shapes.get("square"), seed=1)
    >>> rec = ResultRecord(r.to_dict())
    >>> rec.contacts.shape, rec.force_closure, bool((rec.contacts == r.contacts).all())
    ((3, 2), True, True)
    """

    __slots__ = ("_data", "_fields")

    def __init__(self, data: dict[str, Any]) -> None:
        if not isinstance(data, dict):
            raise TypeError(f"a result record is built from a dict, got {type(data).__name__}")
        if data.get("error") is not None:  # a shape that failed (fcgrasp.batch): no result
            object.__setattr__(self, "_data", json.loads(json.dumps(data)))
            object.__setattr__(self, "_fields", json.loads(json.dumps(data)))
            return
        missing = [k for k in ("vertices", "contacts", "mu") if k not in data]
        if missing:
            raise FcgraspError(f"not a fcgrasp result: missing {', '.join(missing)}")
        columns = _columns()
        rows = len(data["contacts"] or ())
        fields: dict[str, Any] = {}
        for key, value in data.items():
            column = columns.get(key)
            fields[key] = value if column is None else from_json(column, value, rows)
        if isinstance(fields.get("alternatives"), list):  # each on the result's polygon
            fields["alternatives"] = tuple(
                ResultRecord({"vertices": data["vertices"], **alternative}) for alternative in fields["alternatives"]
            )
        if "forces" not in fields:
            fields["forces"] = from_json(columns["forces"], None, rows)
        if "paper_fitness" not in fields and "history" not in fields and "fitness" in fields:
            fields["paper_fitness"] = fields["fitness"]  # an analysis written before the rename
        fields.setdefault("n_fingers", len(fields["contacts"]))
        fields.setdefault("focus", None)
        object.__setattr__(self, "_data", json.loads(json.dumps(data)))
        object.__setattr__(self, "_fields", fields)

    def __getattr__(self, name: str) -> Any:
        fields = object.__getattribute__(self, "_fields")
        try:
            return fields[name]
        except KeyError:
            raise AttributeError(f"this result has no field {name!r}") from None

    def __setattr__(self, name: str, value: Any) -> None:
        raise AttributeError("ResultRecord is immutable")

    def __reduce__(self) -> tuple[Any, ...]:
        return (ResultRecord, (self.to_dict(),))

    def __dir__(self) -> list[str]:
        return sorted(set(object.__dir__(self)) | set(self._fields))

    def keys(self) -> list[str]:
        """The field names, in the JSON's order.

        Examples
        --------
        >>> import fcgrasp
        >>> from fcgrasp.io import ResultRecord
        >>> r = fcgrasp.solve(fcgrasp.shapes.get("square"), seed=1, generations=5)
        >>> ResultRecord(r.to_dict()).keys() == list(r.to_dict())
        True

        A bare record gets the fields every result has (``forces``, ``n_fingers``,
        ``focus``) after its own:

        >>> ResultRecord({"vertices": [[0, 0], [1, 0], [1, 1], [0, 1]], "contacts": [[0.5, 0], [0.5, 1]],
        ...               "mu": 0.3}).keys()
        ['vertices', 'contacts', 'mu', 'forces', 'n_fingers', 'focus']
        """
        return list(self._fields)

    def to_dict(self) -> dict[str, Any]:
        """The JSON object as read (a fresh copy).

        Examples
        --------
        >>> from fcgrasp.io import ResultRecord
        >>> data = {"vertices": [[0, 0], [1, 0], [1, 1], [0, 1]], "contacts": [[0.5, 0], [0.5, 1]], "mu": 0.3}
        >>> rec = ResultRecord(data)
        >>> rec.to_dict() == data, "n_fingers" in rec.to_dict(), "n_fingers" in rec.keys()
        (True, False, True)
        >>> copy = rec.to_dict()
        >>> copy["mu"] = 9.0
        >>> rec.to_dict()["mu"], rec.mu
        (0.3, 0.3)
        """
        return json.loads(json.dumps(self._data))

    def __repr__(self) -> str:
        f = self._fields
        parts = [f"fingers={f.get('n_fingers')}", f"mu={f.get('mu')}"]
        for key in ("objective", "fitness", "force_closure", "epsilon", "seed", "name"):
            if key in f:
                parts.append(f"{key}={f[key]!r}")
        return f"ResultRecord({', '.join(parts)})"


def _as_dict(result: Any) -> dict[str, Any]:
    if isinstance(result, dict):
        return result
    to_dict = getattr(result, "to_dict", None)
    if to_dict is None:
        raise TypeError(f"cannot save a {type(result).__name__}: expected a result with to_dict() or a dict")
    return to_dict()


def save_result(result: Any, path: PathLike) -> Path:
    """Write one result (``GraspResult``, ``GraspAnalysis``, :class:`ResultRecord` or a
    dict) as an indented, strict JSON object (non-finite numbers are ``null``).

    Returns
    -------
    pathlib.Path
        The path written.

    Examples
    --------
    >>> import fcgrasp, fcgrasp.io, tempfile, os
    >>> r = fcgrasp.solve(fcgrasp.shapes.get("hexagon"), seed=2)
    >>> path = fcgrasp.io.save_result(r, os.path.join(tempfile.mkdtemp(), "hexagon.json"))
    >>> fcgrasp.io.load_result(path).contacts.tolist() == r.contacts.tolist()
    True
    """
    path = Path(path)
    path.write_text(json.dumps(_as_dict(result), indent=2, allow_nan=False) + "\n")
    return path


def load_result(path: PathLike) -> ResultRecord:
    """Read a result written by :func:`save_result` or ``fcgrasp solve --json``.

    Raises
    ------
    FcgraspError
        When the file is not JSON or not a result (the message names the file).

    Examples
    --------
    >>> import fcgrasp, fcgrasp.io, tempfile, os
    >>> a = fcgrasp.analyze(fcgrasp.shapes.get("square"), [[0.5, 0], [0.5, 1]], mu=0.3)
    >>> rec = fcgrasp.io.load_result(fcgrasp.io.save_result(a, os.path.join(tempfile.mkdtemp(), "a.json")))
    >>> rec.force_closure, rec.required_friction, rec.focus is None
    (True, 0.0, True)
    """
    text = Path(path).read_text()
    try:
        data = json.loads(text)
    except json.JSONDecodeError as exc:
        raise FcgraspError(f"{os.fspath(path)}: not valid JSON ({exc})") from None
    try:
        return ResultRecord(data)
    except (FcgraspError, TypeError, ValueError) as err:
        raise FcgraspError(f"{os.fspath(path)}: {err}") from None


def save_results(results: Iterable[Any], path: PathLike) -> Path:
    """Write results as JSON lines (one compact object per line), as ``fcgrasp batch`` does.

    Examples
    --------
    >>> import fcgrasp, fcgrasp.io, tempfile, os
    >>> rs = fcgrasp.solve_many([fcgrasp.shapes.get("square"), fcgrasp.shapes.get("pentagon")], seed=5)
    >>> path = fcgrasp.io.save_results(rs, os.path.join(tempfile.mkdtemp(), "rs.jsonl"))
    >>> [rec.seed for rec in fcgrasp.io.load_results(path)] == [r.seed for r in rs]
    True
    """
    path = Path(path)
    with path.open("w") as out:
        for result in results:
            out.write(json.dumps(_as_dict(result), allow_nan=False) + "\n")
    return path


def _lines(path: PathLike) -> Iterator[tuple[int, str]]:
    with Path(path).open() as f:
        for number, line in enumerate(f, 1):
            if line.strip():
                yield number, line


def load_results(path: PathLike) -> list[ResultRecord]:
    """Read JSON lines written by :func:`save_results` or ``fcgrasp batch``.

    Raises
    ------
    FcgraspError
        Naming the file and line of the first line that is not a result.

    Examples
    --------
    >>> import fcgrasp.io, tempfile, pathlib
    >>> empty = pathlib.Path(tempfile.mkdtemp()) / "none.jsonl"
    >>> empty.touch()
    >>> fcgrasp.io.load_results(empty)
    []
    """
    records = []
    for number, line in _lines(path):
        try:
            records.append(ResultRecord(json.loads(line)))
        except json.JSONDecodeError as exc:
            raise FcgraspError(f"{os.fspath(path)}, line {number}: not valid JSON ({exc})") from None
        except (FcgraspError, TypeError, ValueError) as err:
            raise FcgraspError(f"{os.fspath(path)}, line {number}: {err}") from None
    return records


def read_shape_lines(path: PathLike) -> list[tuple[int, Optional[str], np.ndarray]]:
    """``(line number, name or None, vertices)`` for each line of a shapes JSONL file:
    objects with ``vertices`` (optionally a ``name``), a GeoJSON Polygon/Feature, or a
    gallery ``name`` alone. Used by ``fcgrasp batch``.

    Raises
    ------
    FcgraspError
        At the first line that is not a shape (the message names the file and line).

    Examples
    --------
    >>> import fcgrasp.io, tempfile, pathlib
    >>> p = pathlib.Path(tempfile.mkdtemp()) / "shapes.jsonl"
    >>> _ = p.write_text('{"name": "square"}\\n{"vertices": [[0, 0], [2, 0], [0, 1]]}\\n')
    >>> [(n, name, v.shape) for n, name, v in fcgrasp.io.read_shape_lines(p)]
    [(1, 'square', (4, 2)), (2, None, (3, 2))]
    """
    out = []
    for number, name, vertices, error in _shape_lines(path):
        if error is not None:
            raise FcgraspError(error)
        assert vertices is not None
        out.append((number, name, vertices))
    return out


def _shape_lines(path: PathLike) -> Iterator[tuple[int, Optional[str], Optional[np.ndarray], Optional[str]]]:
    """``(line number, name, vertices, None)`` for each shape line of a JSONL file, read
    lazily; a line that is not a shape gives ``(line number, name or None, None,
    message)`` instead, the message naming the file and line. Blank lines are skipped."""
    for number, line in _lines(path):
        where = f"{os.fspath(path)}, line {number}"
        try:
            data = json.loads(line)
        except json.JSONDecodeError as exc:
            yield number, None, None, f"{where}: not valid JSON ({exc})"
            continue
        if not isinstance(data, dict):
            yield number, None, None, f'{where}: expected a JSON object with "vertices" or a gallery "name"'
            continue
        name = data.get("name")
        if name is not None and not isinstance(name, str):
            yield number, None, None, f"{where}: name must be a string"
            continue
        try:
            if "vertices" in data or data.get("type") in ("Polygon", "Feature"):
                vertices = _vertices_from_json(data, where)
            elif name is not None:
                if name not in shapes.names():
                    raise FcgraspError(
                        f"{where}: {name!r} is not a gallery shape ({', '.join(shapes.names())}); "
                        'give "vertices" for your own shapes'
                    )
                vertices = shapes.get(name)
            else:
                raise FcgraspError(f'{where}: expected "vertices" or a gallery "name"')
        except FcgraspError as err:
            yield number, name, None, str(err)
            continue
        except (ValueError, TypeError) as err:
            yield number, name, None, f"{where}: vertices must be [[x, y], ...] numbers ({err})"
            continue
        yield number, name, vertices, None
