"""The field tables of the result and settings types, as the core declares them, and the conversions every Python layer derives from them."""

from __future__ import annotations

import math
import numbers
from typing import Any, NamedTuple, Optional

import numpy as np

from .errors import InvalidArgumentError

__all__ = ["Field", "fields_of", "from_json", "coerce_setting", "coerce_settings", "parquet_type"]


class Field(NamedTuple):
    """One column of a record: its name, kind, whether it may be missing, what a
    JSON null stands for when read back (NaN, or inf for ``required_friction``), its
    one-line doc, and whether a missing value reads as ``(k, 2)`` rows of NaN
    (``forces`` without an equilibrium).

    Examples
    --------
    >>> import fcgrasp
    >>> from fcgrasp.record import fields_of
    >>> f = {f.name: f for f in fields_of("GraspAnalysis")}
    >>> f["epsilon"].kind, f["required_friction"].null_means
    ('float', inf)
    """

    name: str
    kind: str
    optional: bool
    null_means: float
    doc: str
    missing_as_rows: bool = False


def fields_of(record: str) -> tuple[Field, ...]:
    """The columns of one of the core's records (``"GraspAnalysis"``,
    ``"Solution"``, ``"SolveSettings"``, ``"QualitySettings"``,
    ``"ThreeForceEquilibrium"``, ``"NguyenGrasp"``), in order.

    Examples
    --------
    >>> import fcgrasp
    >>> from fcgrasp.record import fields_of
    >>> [f.name for f in fields_of("SolveSettings")][:3]
    ['fingers', 'mu', 'objective']
    """
    from . import _core

    return tuple(Field(*row) for row in _core.record_fields(record))


def _float(x: Any, null_means: float) -> float:
    return null_means if x is None else float(x)


def from_json(field: Field, value: Any, rows: int) -> Any:
    """A JSON value of ``field`` as the live object gives it: numpy arrays for
    lists, ``null_means`` for a null real, a ``(rows, 2)`` array of NaN for a column
    whose missing value reads so (no equilibrium forces), None for any other missing
    value.

    Examples
    --------
    >>> from fcgrasp.record import Field, from_json
    >>> from_json(Field("forces", "points", True, float("nan"), "", True), None, 2).shape
    (2, 2)
    >>> from_json(Field("required_friction", "float", False, float("inf"), ""), None, 2)
    inf
    """
    kind = field.kind
    if value is None:
        if field.missing_as_rows:
            return np.full((rows, 2), math.nan)
        if kind == "float":
            return field.null_means
        return None
    if kind == "points":
        return np.array([[_float(x, math.nan) for x in row] for row in value], dtype=float).reshape(-1, 2)
    if kind in ("floats", "point"):
        return np.array([_float(x, math.nan) for x in value], dtype=float)
    if kind == "matrix":
        return np.array([[_float(x, math.nan) for x in row] for row in value], dtype=float)
    if kind == "pairs":
        return tuple(tuple(int(i) for i in pair) for pair in value)
    if kind == "rings":
        return [np.array([[_float(x, math.nan) for x in row] for row in ring], dtype=float).reshape(-1, 2) for ring in value]
    if kind == "indices":
        return np.array(value, dtype=np.int64)
    if kind == "flags":
        return np.array(value, dtype=bool)
    return value


def _count(value: Any, name: str) -> int:
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise TypeError(f"{name} must be an integer, got {type(value).__name__}")
    value = int(value)
    if value < 0:
        raise InvalidArgumentError(f"invalid argument `{name}`: must be a non-negative integer, got {value}")
    if value >= 2**64:
        raise InvalidArgumentError(f"invalid argument `{name}`: must be below 2**64, got {value}")
    return value


def coerce_setting(field: Field, value: Any) -> Any:
    """A settings value checked for type and representability only (the core
    checks every range): an integer for a count or seed, a float for a real, a
    string for a name; None where the setting is optional.

    Examples
    --------
    >>> from fcgrasp.record import Field, coerce_setting
    >>> coerce_setting(Field("mu", "float", False, float("nan"), ""), 1)
    1.0
    """
    name = field.name
    if value is None and field.optional:
        return None
    kind = field.kind
    if kind in ("count", "seed"):
        return _count(value, name)
    if kind == "float":
        if isinstance(value, bool) or not isinstance(value, numbers.Real):
            raise TypeError(f"{name} must be a real number, got {type(value).__name__}")
        return float(value)
    if kind == "text":
        if not isinstance(value, str):
            none = " or None" if field.optional else ""
            raise TypeError(f"{name} must be a string{none}, got {type(value).__name__}")
        return value
    if kind == "bool":
        if not isinstance(value, (bool, np.bool_)):
            raise TypeError(f"{name} must be a bool, got {type(value).__name__}")
        return bool(value)
    raise TypeError(f"{name} cannot be set")


def coerce_settings(table: tuple[Field, ...], options: dict[str, Any]) -> dict[str, Any]:
    """Keyword settings checked by :func:`coerce_setting` against ``table``; None for a
    required setting means "the default" and is left out, and an unknown name is
    passed on for the core to reject (it suggests the closest name).

    Examples
    --------
    >>> import fcgrasp
    >>> from fcgrasp.record import coerce_settings, fields_of
    >>> coerce_settings(fields_of("SolveSettings"), {"mu": 1, "fingers": None})
    {'mu': 1.0}
    """
    by_name = {f.name: f for f in table}
    given = {}
    for name, value in options.items():
        field = by_name.get(name)
        if field is None:
            given[name] = value
        elif value is not None or field.optional:
            given[name] = coerce_setting(field, value)
    return given


def parquet_type(pa: Any, field: Optional[Field]) -> Any:
    """The Parquet type of a column (None: written as JSON text).

    Examples
    --------
    >>> import pyarrow as pa
    >>> from fcgrasp.record import Field, parquet_type
    >>> parquet_type(pa, Field("seed", "seed", False, float("nan"), ""))
    DataType(uint64)
    """
    if field is None:
        return None
    f64 = pa.float64()
    return {
        "bool": pa.bool_(),
        "count": pa.int64(),
        "seed": pa.uint64(),
        "float": f64,
        "text": pa.string(),
        "points": pa.list_(pa.list_(f64)),
        "matrix": pa.list_(pa.list_(f64)),
        "floats": pa.list_(f64),
        "point": pa.list_(f64),
        "indices": pa.list_(pa.int64()),
        "pairs": pa.list_(pa.list_(pa.int64())),
        "rings": pa.list_(pa.list_(pa.list_(f64))),
        "flags": pa.list_(pa.bool_()),
    }.get(field.kind)
