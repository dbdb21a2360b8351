"""Dataset scale: grasp a stream of shapes chunk by chunk, on the local cores or on a Dask cluster, and write one row per shape."""

from __future__ import annotations

import collections
import itertools
import json
import math
import os
import uuid
import warnings
from pathlib import Path
from typing import Any, Iterable, Iterator, Optional, Union

from . import _core
from ._coerce import core_polygon
from .errors import FcgraspError, InvalidArgumentError
from .io import PathLike, _as_dict, _shape_lines, save_results
from .record import Field, parquet_type
from .synth import RESULT_COLUMNS, _integer, _seed, _settings, _solve_seeded, derive_seed

__all__ = [
    "DEFAULT_CHUNK_SIZE",
    "RESULT_FIELDS",
    "NO_HISTORY",
    "read_records",
    "shape_seed",
    "solve_dataset",
    "write_jsonl",
    "write_parquet",
    "write_records",
]

#: Shapes per chunk (one ``solve_many`` call, one Dask task): about 0.8 s of work
#: with the default GA, large enough that a task's overhead (about a millisecond)
#: does not count, small enough to balance a cluster and to show progress.
DEFAULT_CHUNK_SIZE = 256

#: The result fields of every record, in order: the keys of ``GraspResult.to_dict()``
#: (the core's result columns, :data:`fcgrasp.synth.RESULT_COLUMNS`).
RESULT_FIELDS = tuple(f.name for f in RESULT_COLUMNS)

#: The fields a record has besides the result's, with their kinds.
RECORD_COLUMNS = (
    Field("index", "count", False, math.nan, "Position of the shape in the input, from 0."),
    Field("line", "count", True, math.nan, "Line of the shape in a JSONL input, from 1."),
    Field("name", "text", True, math.nan, "The shape's name in a JSONL input (None without one)."),
    Field("error", "text", True, math.nan, "Why the shape has no result (None when it has one)."),
    Field("run_seed", "seed", False, math.nan, "The run's seed; shape i is solved with derive_seed(run_seed, i)."),
)

_JSONL_SUFFIXES = (".jsonl", ".ndjson", ".json")
_PARQUET_SUFFIXES = (".parquet", ".pq")

# One shape on its way to a worker: (global index, input metadata such as the JSONL
# line and name, the shape or None, where it came from for messages, error or None).
_Entry = tuple[int, dict[str, Any], Any, str, Optional[str]]


def _require_distributed() -> Any:
    try:
        import distributed
    except ImportError as err:
        raise ImportError(
            "solving on a Dask cluster needs dask.distributed; install it with: pip install fcgrasp[dask]"
        ) from err
    return distributed


def _require_pyarrow() -> Any:
    try:
        import pyarrow
        import pyarrow.parquet  # noqa: F401
    except ImportError as err:
        raise ImportError("Parquet files need pyarrow; install it with: pip install fcgrasp[parquet]") from err
    return pyarrow


# ---------------------------------------------------------------- input


def _entries(shapes: Any) -> Iterator[_Entry]:
    """The shapes as entries, read lazily (a JSONL file line by line)."""
    if isinstance(shapes, (str, os.PathLike)):
        path = os.fspath(shapes)
        for index, (number, name, vertices, error) in enumerate(_shape_lines(path)):
            yield index, {"line": number, "name": name}, vertices, f"{path}, line {number}", error
    else:
        for index, shape in enumerate(shapes):
            yield index, {}, _payload(shape), f"polygon {index}", None


def _payload(shape: Any) -> Any:
    """What is sent to a worker for ``shape``: validated polygons as their vertices
    (and holes, validated again there), shapely-like polygons as their coordinates
    (and their interiors' as holes), anything
    else as it is (validated on the worker, so that the local and the cluster run
    report the same errors)."""
    from .geometry import Polygon

    if isinstance(shape, (Polygon, _core.Polygon)):
        holes = _core.polygon_holes(shape if isinstance(shape, _core.Polygon) else shape._core)
        return {"vertices": shape.vertices, "holes": holes} if holes else shape.vertices
    exterior = getattr(shape, "exterior", None)
    if exterior is not None and hasattr(exterior, "coords"):
        interiors = [list(ring.coords) for ring in getattr(shape, "interiors", None) or ()]
        return {"vertices": list(exterior.coords), "holes": interiors} if interiors else list(exterior.coords)
    return shape


def _check_shapes(shapes: Any) -> Any:
    if isinstance(shapes, (str, os.PathLike)):
        path = Path(shapes)
        if not path.exists():
            raise FileNotFoundError(f"no such shapes file: {os.fspath(shapes)}")
        if path.is_dir():
            raise FcgraspError(f"{os.fspath(shapes)} is a directory, not a JSONL file of shapes")
        return shapes
    if isinstance(shapes, (bytes, dict)):
        raise TypeError(
            f"shapes must be an iterable of polygons or the path of a JSONL file, got {type(shapes).__name__}"
        )
    if getattr(shapes, "ndim", None) == 2:
        raise InvalidArgumentError(
            "invalid argument `shapes`: got one (n, 2) array, i.e. one polygon; pass a list of polygons"
        )
    try:
        iter(shapes)
    except TypeError:
        raise TypeError(
            f"shapes must be an iterable of polygons or the path of a JSONL file, got {type(shapes).__name__}"
        ) from None
    return shapes


def _chunks(entries: Iterator[_Entry], size: int) -> Iterator[list[_Entry]]:
    while True:
        chunk = list(itertools.islice(entries, size))
        if not chunk:
            return
        yield chunk


# ---------------------------------------------------------------- one chunk


def _record(index: int, meta: dict[str, Any], error: Optional[str], run_seed: int, fields: Optional[dict]) -> dict:
    record: dict[str, Any] = {"index": index, **meta, "error": error, "run_seed": run_seed}
    if fields is None:
        record.update(dict.fromkeys(RESULT_FIELDS))
    else:
        record.update(fields)
    return record


def _solve_chunk(
    entries: list[_Entry], settings: Any, run_seed: int, threads: Optional[int]
) -> list[dict[str, Any]]:
    """The records of one chunk, in its order: every shape validated on its own, the
    valid ones solved together by ``solve_many``'s engine, shape ``i`` (its global
    index) with the seed ``derive_seed(run_seed, i)``. Runs in-process on the local
    path and on a worker on a cluster."""
    records: list[Optional[dict[str, Any]]] = [None] * len(entries)
    positions, polygons, seeds = [], [], []
    for position, (index, meta, shape, where, error) in enumerate(entries):
        if error is None:
            try:
                polygons.append(core_polygon(shape))
            except (FcgraspError, ValueError, TypeError) as err:
                error = f"{where}: {err}"
            else:
                positions.append(position)
                seeds.append(_core.derive_seed(run_seed, index))
                continue
        record = _record(index, meta, error, run_seed, None)
        # Integer columns keep a value in error rows, so that readers (pandas) keep
        # them integers: the seed the shape would have had, the fingers asked for,
        # no generations or evaluations run.
        record.update(
            seed=_core.derive_seed(run_seed, index), n_fingers=settings.fingers, generations=0, evaluations=0
        )
        records[position] = record
    if polygons:
        results = _solve_seeded(polygons, settings, seeds, threads)
        for position, result in zip(positions, results):
            index, meta = entries[position][0], entries[position][1]
            records[position] = _record(index, meta, None, run_seed, result.to_dict())
    return records  # type: ignore[return-value]


def _local(chunks: Iterator[list[_Entry]], args: tuple[Any, ...]) -> Iterator[dict[str, Any]]:
    for chunk in chunks:
        yield from _solve_chunk(chunk, *args)


def _on_cluster(
    client: Any, chunks: Iterator[list[_Entry]], args: tuple[Any, ...], max_in_flight: int
) -> Iterator[dict[str, Any]]:
    """Chunks mapped over the cluster, at most ``max_in_flight`` submitted and not yet
    yielded, yielded in input order (earlier chunks also get a higher priority)."""
    run = uuid.uuid4().hex[:12]
    pending: collections.deque[Any] = collections.deque()
    try:
        for number, chunk in enumerate(chunks):
            pending.append(
                client.submit(
                    _solve_chunk, chunk, *args, key=f"fcgrasp-chunk-{run}-{number}", priority=-number, pure=False
                )
            )
            if len(pending) >= max_in_flight:
                yield from pending.popleft().result()
        while pending:
            yield from pending.popleft().result()
    finally:
        if pending:  # the consumer stopped early, or a chunk failed
            client.cancel(list(pending))


# ---------------------------------------------------------------- the run


def shape_seed(run_seed: int, index: int) -> int:
    """Deprecated name of :func:`fcgrasp.derive_seed` (the one seed derivation).

    Examples
    --------
    >>> import warnings, fcgrasp
    >>> from fcgrasp.batch import shape_seed
    >>> with warnings.catch_warnings():
    ...     warnings.simplefilter("ignore", DeprecationWarning)
    ...     shape_seed(7, 1) == fcgrasp.derive_seed(7, 1)
    True
    """
    warnings.warn(
        "fcgrasp.batch.shape_seed is deprecated; use fcgrasp.derive_seed", DeprecationWarning, stacklevel=2
    )
    if run_seed is None:
        raise TypeError("run_seed must be an integer in [0, 2**64), got None")
    return derive_seed(run_seed, index)


def solve_dataset(
    shapes: Union[Iterable[Any], PathLike],
    fingers: Optional[int] = None,
    mu: Optional[float] = None,
    objective: Optional[str] = None,
    population: Optional[int] = None,
    generations: Optional[int] = None,
    seed: Optional[int] = None,
    *,
    client: Any = None,
    chunk_size: int = DEFAULT_CHUNK_SIZE,
    threads: Optional[int] = None,
    max_in_flight: Optional[int] = None,
    fields: Optional[Iterable[str]] = None,
    **options: Any,
) -> Iterator[dict[str, Any]]:
    """Grasp every shape of a dataset, streaming: one record per shape, in input order.

    The shapes are read ``chunk_size`` at a time (an iterable is consumed lazily, a
    JSONL file read line by line), so a run of millions of shapes holds only the
    chunks in progress. Each chunk is one call of ``solve_many``'s engine: on the
    local cores without a ``client``, or as one task on a Dask cluster.

    Shape ``i`` (its position in the input, counting from 0) is solved with the seed
    :func:`fcgrasp.derive_seed(seed, i) <fcgrasp.derive_seed>` (as in ``solve_many``),
    whatever the chunking and wherever it runs: the records equal those of
    ``solve(shape_i, ..., seed=derive_seed(seed, i))``, locally and on any cluster
    (except ``elapsed_s``, a wall time).

    Parameters
    ----------
    shapes : iterable or path
        Polygons (``(n, 2)`` array-likes, :class:`fcgrasp.Polygon`, shapely-like
        polygons), or the path of a JSONL file as read by ``fcgrasp batch`` (one
        object per line: ``{"vertices": ...}`` with an optional ``"name"``, a GeoJSON
        Polygon or Feature, or a gallery ``{"name": ...}``).
    fingers, mu, objective, population, generations, **options
        As for :func:`fcgrasp.solve`; checked before any work starts.
    seed : int in [0, 2**64), optional
        The run's seed; ``None`` draws one, reported as ``run_seed`` in every record.
    client : dask.distributed.Client, optional
        Map the chunks over this cluster (needs ``pip install fcgrasp[dask]``, and
        fcgrasp installed on the workers). ``None``: the local cores.
    chunk_size : int
        Shapes per chunk (default :data:`DEFAULT_CHUNK_SIZE`).
    threads : int, optional
        Threads per chunk. Local default: all cores. On a cluster the default is 1:
        every Dask worker thread solves one chunk at a time, so a cluster uses as
        many cores as it has worker threads.
    max_in_flight : int, optional
        On a cluster, at most this many chunks are submitted and not yet yielded
        (default twice the cluster's worker threads when the run starts, at least 2).
        This bounds the memory of a run whatever the input's length.
    fields : iterable of str, optional
        The result fields each record carries, in :data:`RESULT_FIELDS` order (the
        record's ``index``, ``line``, ``name``, ``error`` and ``run_seed`` are always
        there). Default None: every field, the ``(generations + 1, 2)`` ``history``
        included; :data:`NO_HISTORY` is every field but it (``fcgrasp batch
        --no-history``), a tenth of the size of a default record.

    Yields
    ------
    dict
        ``index`` (position in the input), for a JSONL file ``line`` and ``name``
        (None when the line has none), ``error``, ``run_seed``, then the fields of
        :data:`RESULT_FIELDS` (``GraspResult.to_dict()``: JSON-ready, non-finite
        numbers as None). A shape that fails validation (or a JSONL line that is not
        a shape) gives ``error`` = the message, naming the polygon's index or the
        file and line, and None in every result field but the integer ones (``seed``:
        the one it would have had, ``n_fingers``: the count asked for,
        ``generations`` and ``evaluations``: 0, so that readers such as pandas keep
        those columns integers); the run goes on. Otherwise
        ``error`` is None.

    Raises
    ------
    TypeError, InvalidArgumentError
        Bad settings, ``chunk_size``, ``threads``, ``max_in_flight``, ``client`` or
        ``shapes``, before any work starts.
    FileNotFoundError
        ``shapes`` is a path that does not exist.

    Examples
    --------
    >>> import fcgrasp
    >>> from fcgrasp.batch import solve_dataset
    >>> shapes = [fcgrasp.shapes.get("square"), [[0, 0], [1, 1], [1, 0], [0, 1]], fcgrasp.shapes.get("hexagon")]
    >>> records = list(solve_dataset(shapes, seed=7, chunk_size=2, generations=20))
    >>> [(r["index"], r["force_closure"]) for r in records]
    [(0, True), (1, None), (2, True)]
    >>> records[1]["error"]
    'polygon 1: invalid polygon: edges 0 and 2 intersect...'
    >>> direct = fcgrasp.solve(shapes[2], seed=fcgrasp.derive_seed(7, 2), generations=20)
    >>> records[2]["contacts"] == direct.contacts.tolist(), records[2]["seed"] == direct.seed
    (True, True)
    """
    keep = _check_fields(fields)
    shapes = _check_shapes(shapes)
    settings = _settings(
        fingers=fingers, mu=mu, objective=objective, population=population, generations=generations, **options
    )
    run_seed = _seed(seed)
    chunk_size = _integer(chunk_size, "chunk_size", 1, 10**7)
    if threads is not None:
        threads = _integer(threads, "threads", 1, 4096)
    if max_in_flight is not None:
        max_in_flight = _integer(max_in_flight, "max_in_flight", 1, 10**6)
    if client is not None:
        distributed = _require_distributed()
        if not isinstance(client, distributed.Client):
            raise TypeError(f"client must be a dask.distributed.Client or None, got {type(client).__name__}")
    chunks = _chunks(_entries(shapes), chunk_size)
    if client is None:
        return _select(_local(chunks, (settings, run_seed, threads)), keep)
    if max_in_flight is None:
        max_in_flight = max(2, 2 * sum(client.nthreads().values()))
    args = (settings, run_seed, 1 if threads is None else threads)
    return _select(_on_cluster(client, chunks, args, max_in_flight), keep)


#: Every result field but the convergence history: ``solve_dataset(fields=NO_HISTORY)``.
NO_HISTORY = tuple(name for name in RESULT_FIELDS if name != "history")


def _check_fields(fields: Optional[Iterable[str]]) -> Optional[frozenset[str]]:
    """The result fields to keep (None: all); an unknown name is an error naming it."""
    if fields is None:
        return None
    if isinstance(fields, str):
        fields = [f for f in fields.split(",") if f]
    chosen = [str(f).strip() for f in fields]
    unknown = [f for f in chosen if f not in RESULT_FIELDS]
    if unknown:
        raise InvalidArgumentError(
            f"invalid argument `fields`: unknown field {unknown[0]!r}; the fields are {', '.join(RESULT_FIELDS)}"
        )
    return frozenset(chosen)


def _select(records: Iterator[dict[str, Any]], keep: Optional[frozenset[str]]) -> Iterator[dict[str, Any]]:
    if keep is None:
        yield from records
        return
    result_fields = set(RESULT_FIELDS)
    for record in records:
        yield {k: v for k, v in record.items() if k not in result_fields or k in keep}


# ---------------------------------------------------------------- output


def write_jsonl(records: Iterable[Any], path: PathLike) -> Path:
    """Write records (dicts, or results with ``to_dict()``) as JSON lines, one compact
    strict-JSON object per record, consuming them one at a time.

    Returns
    -------
    pathlib.Path

    Examples
    --------
    >>> import fcgrasp, tempfile, os
    >>> from fcgrasp.batch import read_records, solve_dataset, write_jsonl
    >>> path = os.path.join(tempfile.mkdtemp(), "grasps.jsonl")
    >>> records = list(solve_dataset([fcgrasp.shapes.get("square")], seed=1, generations=10))
    >>> list(read_records(write_jsonl(records, path))) == records
    True
    """
    return save_results(records, path)


def _parquet_type(pa: Any, key: str) -> Any:
    return parquet_type(pa, _COLUMNS.get(key))


_COLUMNS = {f.name: f for f in (*RECORD_COLUMNS, *RESULT_COLUMNS)}


def _parquet_schema(pa: Any, keys: Iterable[str]) -> Any:
    fields = []
    for key in keys:
        kind = _parquet_type(pa, key)
        if kind is None:  # settings and any field we have no type for: JSON text
            fields.append(pa.field(key, pa.string(), metadata={"fcgrasp.encoding": "json"}))
        else:
            fields.append(pa.field(key, kind))
    return pa.schema(fields)


def _is_json_column(field: Any) -> bool:
    return (field.metadata or {}).get(b"fcgrasp.encoding") == b"json"


def write_parquet(records: Iterable[Any], path: PathLike, *, rows_per_group: int = 4096) -> Path:
    """Write records as a Parquet file (needs ``pip install fcgrasp[parquet]``): one row
    per record, consumed ``rows_per_group`` at a time (one row group each).

    The columns are the first record's keys, typed: integers, ``seed`` and
    ``run_seed`` as uint64, floats (None as null), booleans, strings, arrays as
    (nested) lists. ``settings`` (and any key without a known type) is JSON text,
    marked in the field's metadata so that :func:`read_records` decodes it. Every
    record must have the first record's keys (missing ones are written as null).

    Returns
    -------
    pathlib.Path

    Raises
    ------
    ImportError
        Without pyarrow.
    FcgraspError
        A record with a key the first record does not have.

    Examples
    --------
    >>> import fcgrasp, tempfile, os
    >>> from fcgrasp.batch import read_records, solve_dataset, write_parquet
    >>> path = os.path.join(tempfile.mkdtemp(), "grasps.parquet")
    >>> records = list(solve_dataset([fcgrasp.shapes.get("square"), [[0, 0]]], seed=1, generations=10))
    >>> list(read_records(write_parquet(records, path))) == records
    True
    """
    rows_per_group = _integer(rows_per_group, "rows_per_group", 1, 10**8)
    pa = _require_pyarrow()
    import pyarrow.parquet as pq

    path = Path(path)
    rows = (_as_dict(record) for record in records)
    first = next(rows, None)
    keys = list(first) if first is not None else ["index", "error", "run_seed", *RESULT_FIELDS]
    schema = _parquet_schema(pa, keys)
    json_keys = [field.name for field in schema if _is_json_column(field)]
    known = set(keys)
    with pq.ParquetWriter(path, schema) as writer:
        batch: list[dict[str, Any]] = []
        number = 0
        for row in itertools.chain([first] if first is not None else [], rows):
            extra = set(row) - known
            if extra:
                raise FcgraspError(
                    f"{os.fspath(path)}: record {number} has field(s) {', '.join(sorted(extra))} that the first "
                    "record lacks; every row of a Parquet file has the same columns"
                )
            if json_keys:
                row = {**row, **{k: json.dumps(row.get(k), allow_nan=False) for k in json_keys if k in row}}
            batch.append(row)
            number += 1
            if len(batch) >= rows_per_group:
                writer.write_table(pa.Table.from_pylist(batch, schema=schema))
                batch = []
        if batch:
            writer.write_table(pa.Table.from_pylist(batch, schema=schema))
    return path


def _format(path: PathLike) -> str:
    suffix = Path(path).suffix.lower()
    if suffix in _PARQUET_SUFFIXES:
        return "parquet"
    if suffix in _JSONL_SUFFIXES:
        return "jsonl"
    raise InvalidArgumentError(
        f"invalid argument `path`: cannot tell the format of {os.fspath(path)!r} from its suffix; "
        f"use {', '.join(_JSONL_SUFFIXES)} for JSON lines or {', '.join(_PARQUET_SUFFIXES)} for Parquet"
    )


def write_records(records: Iterable[Any], path: PathLike) -> Path:
    """Write records as JSON lines (``.jsonl``, ``.ndjson``, ``.json``) or Parquet
    (``.parquet``, ``.pq``), chosen by the file's suffix.

    Examples
    --------
    >>> import fcgrasp, tempfile, os
    >>> from fcgrasp.batch import solve_dataset, write_records
    >>> folder = tempfile.mkdtemp()
    >>> records = list(solve_dataset([fcgrasp.shapes.get("square")], seed=1, generations=10))
    >>> write_records(records, os.path.join(folder, "grasps.parquet")).suffix
    '.parquet'
    """
    if _format(path) == "parquet":
        return write_parquet(records, path)
    return write_jsonl(records, path)


def read_records(path: PathLike) -> Iterator[dict[str, Any]]:
    """Read back, lazily, the records written by :func:`write_records` (or
    ``fcgrasp batch``) as dicts equal to those written: JSON lines or Parquet by suffix.

    Examples
    --------
    >>> import fcgrasp, tempfile, os
    >>> from fcgrasp.batch import read_records, solve_dataset, write_records
    >>> path = os.path.join(tempfile.mkdtemp(), "grasps.jsonl")
    >>> _ = write_records(solve_dataset([fcgrasp.shapes.get("hexagon")], seed=3, generations=10), path)
    >>> [(r["index"], r["error"], r["force_closure"]) for r in read_records(path)]
    [(0, None, True)]
    """
    fmt = _format(path)
    if not Path(path).exists():
        raise FileNotFoundError(f"no such file: {os.fspath(path)}")
    return _read_parquet(path) if fmt == "parquet" else _read_jsonl(path)


def _read_jsonl(path: PathLike) -> Iterator[dict[str, Any]]:
    with Path(path).open() as lines:
        for number, line in enumerate(lines, 1):
            if not line.strip():
                continue
            try:
                yield json.loads(line)
            except json.JSONDecodeError as exc:
                raise FcgraspError(f"{os.fspath(path)}, line {number}: not valid JSON ({exc})") from None


def _read_parquet(path: PathLike) -> Iterator[dict[str, Any]]:
    _require_pyarrow()
    import pyarrow.parquet as pq

    source = pq.ParquetFile(path)
    json_keys = [field.name for field in source.schema_arrow if _is_json_column(field)]
    for batch in source.iter_batches():
        for row in batch.to_pylist():
            for key in json_keys:
                if row[key] is not None:
                    row[key] = json.loads(row[key])
            yield row

