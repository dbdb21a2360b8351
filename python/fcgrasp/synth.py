"""Grasp synthesis with the paper's genetic algorithm: `solve` for one shape, `solve_many` for many."""

from __future__ import annotations

import numbers
import secrets
from typing import Any, Iterable, Optional

import numpy as np

from . import _core
from ._coerce import core_polygon
from .errors import FcgraspError, InvalidArgumentError, InvalidPolygonError
from .record import Field, coerce_settings, fields_of

__all__ = ["solve", "solve_many", "derive_seed", "Alternative", "GraspResult", "RESULT_COLUMNS", "SETTINGS"]

#: Another grasp of a run (``GraspResult.alternatives``): its ``fitness``, every
#: column of its ``analysis`` as an attribute, ``to_dict()`` and pickling.
Alternative = _core.Alternative

#: The settings of a run, as the core declares them (name, kind, optional, doc).
SETTINGS: tuple[Field, ...] = fields_of("SolveSettings")
_SETTING = {f.name: f for f in SETTINGS}

#: The columns of a result, in order: the polygon frame and the analysis of the
#: grasp, the run's own fields, then ``objective`` and ``settings``. They are the keys
#: of ``GraspResult.to_dict()``, the batch records' result fields and their columns.
RESULT_COLUMNS: tuple[Field, ...] = tuple(
    f for f in fields_of("Solution") if f.name != "settings"
) + (_SETTING["objective"], next(f for f in fields_of("Solution") if f.name == "settings"))


def derive_seed(seed: int, index: int) -> int:
    """The seed of shape ``index`` (from 0) in a batch run with seed ``seed``: what
    :func:`solve_many`, :func:`fcgrasp.batch.solve_dataset` and ``fcgrasp batch``
    use, so ``fcgrasp.solve(shape, seed=derive_seed(seed, index))`` repeats one shape.

    Examples
    --------
    >>> import fcgrasp
    >>> fcgrasp.derive_seed(7, 0) == fcgrasp.derive_seed(7, 0) != fcgrasp.derive_seed(7, 1)
    True
    """
    if seed is None:
        raise TypeError("seed must be an integer in [0, 2**64), got None")
    return _core.derive_seed(_seed(seed), _integer(index, "index", 0, 2**64 - 1))


class GraspResult:
    """The grasp ``solve`` found (immutable).

    Every column of :data:`RESULT_COLUMNS` is an attribute: the grasp's analysis
    (``contacts edges t s normals forces force_closure equilibrium epsilon ...``,
    see :class:`fcgrasp.GraspAnalysis`), the run's ``fitness`` (the objective's
    value), ``history`` ((generations + 1, 2): best and mean fitness per generation,
    starting with the initial population), ``generations``, ``evaluations``,
    ``seed`` (the one actually used), ``elapsed_s``, ``objective`` and ``settings``
    (every setting of the run, defaults resolved).

    Examples
    --------
    >>> import fcgrasp
    >>> r = fcgrasp.solve(fcgrasp.shapes.get("square"), seed=1)
    >>> r.force_closure, r.history.shape, r.seed
    (True, (101, 2), 1)

    Results pickle (for multiprocessing and Dask): the copy equals the original
    field by field.

    >>> import pickle
    >>> pickle.loads(pickle.dumps(r)).to_dict() == r.to_dict()
    True
    """

    __slots__ = ("_solution", "_analysis")

    def __init__(self, solution: Any) -> None:
        object.__setattr__(self, "_solution", solution)
        object.__setattr__(self, "_analysis", solution.analysis)

    def __setattr__(self, name: str, value: Any) -> None:
        raise AttributeError("GraspResult is immutable")

    def __reduce__(self) -> tuple[Any, ...]:
        return (GraspResult, (self._solution,))

    @property
    def analysis(self) -> _core.GraspAnalysis:
        """The full analysis of the grasp."""
        return self._analysis

    @property
    def objective(self) -> str:
        """The objective the GA minimised: ``"paper"``, ``"epsilon"`` or ``"robust"``."""
        return self._solution.settings["objective"]

    @property
    def approach(self) -> str:
        """The approach check used on this polygon: ``"normal"``, ``"top"`` or ``"none"``."""
        return self._solution.settings["approach"]

    @property
    def min_spacing(self) -> float:
        """The least arc length between two contacts the run allowed (the given
        ``min_spacing`` or its default on this polygon), in the polygon's units."""
        return self._solution.settings["min_spacing"]

    @property
    def edge_margin(self) -> float:
        """The least arc length between a contact and an end of its edge the run
        allowed (the given ``edge_margin`` or its default), in the polygon's units."""
        return self._solution.settings["edge_margin"]

    @property
    def alternatives(self) -> tuple[Alternative, ...]:
        """Up to ``alternatives`` further grasps of the run (a tuple of
        :class:`Alternative`, empty unless asked for), pairwise distinct and distinct
        from the best, best first; each has its ``fitness`` and ``analysis`` and every
        analysis column (``contacts``, ``force_closure``, ``epsilon``, ...).

        Examples
        --------
        >>> import fcgrasp
        >>> r = fcgrasp.solve(fcgrasp.shapes.get("hexagon"), seed=2, alternatives=3)
        >>> len(r.alternatives), all(a.fitness >= r.fitness for a in r.alternatives)
        (3, True)
        """
        return tuple(self._solution._alternatives())

    def to_dict(self) -> dict[str, Any]:
        """A JSON-serialisable dict of every column (non-finite numbers become None).

        Examples
        --------
        >>> import fcgrasp, json
        >>> r = fcgrasp.solve(fcgrasp.shapes.get("square"), seed=1, generations=5)
        >>> d = r.to_dict()
        >>> list(d) == [f.name for f in fcgrasp.synth.RESULT_COLUMNS]
        True
        >>> d["objective"], d["seed"], d["settings"]["generations"], len(d["history"]), len(d["contacts"])
        ('paper', 1, 5, 6, 3)
        >>> json.loads(json.dumps(d, allow_nan=False)) == d
        True
        """
        d = self._solution.to_dict()
        settings = d.pop("settings")
        d["objective"] = settings["objective"]
        d["settings"] = settings
        return d

    def __repr__(self) -> str:
        contacts = np.array2string(self.contacts, precision=4, separator=", ").replace("\n", "")
        return (
            f"GraspResult(objective={self.objective!r}, n_fingers={self.n_fingers}, mu={self.mu}, "
            f"fitness={self.fitness:.6g}, force_closure={self.force_closure}, epsilon={self.epsilon:.6g}, "
            f"contacts={contacts}, generations={self.generations}, seed={self.seed})"
        )


def _delegate(field: Field, part: str) -> property:
    name = field.name

    def get(self: GraspResult) -> Any:
        return getattr(getattr(self, part), name)

    get.__doc__ = f"{field.doc} ({field.kind})"
    return property(get)


_ANALYSIS_COLUMNS = {f.name for f in fields_of("GraspAnalysis")}
for _field in RESULT_COLUMNS:
    if not hasattr(GraspResult, _field.name):
        _part = "_analysis" if _field.name in _ANALYSIS_COLUMNS else "_solution"
        setattr(GraspResult, _field.name, _delegate(_field, _part))


def _integer(value: Any, name: str, minimum: int, maximum: int = 10**6) -> int:
    """An integer argument of the Python layer itself (threads, chunk sizes)."""
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise TypeError(f"{name} must be an integer, got {type(value).__name__}")
    value = int(value)
    if not minimum <= value <= maximum:
        raise InvalidArgumentError(f"invalid argument `{name}`: must lie in {minimum}..={maximum}, got {value}")
    return value


def _seed(seed: Any) -> int:
    if seed is None:
        # Below 2**53, as derive_seed's: exact in JSON readers that hold doubles.
        return secrets.randbits(53)
    if isinstance(seed, bool) or not isinstance(seed, numbers.Integral):
        raise TypeError(f"seed must be an integer in [0, 2**64) or None, got {type(seed).__name__}")
    seed = int(seed)
    if not 0 <= seed < 2**64:
        raise InvalidArgumentError(f"invalid argument `seed`: must lie in [0, 2**64), got {seed}")
    return seed


def _settings(**options: Any) -> Any:
    """The core's settings from keyword options: each given option (None: the core's
    default) checked for its type, the rest filled in, and every range checked, by
    the core; an unknown name is a TypeError that suggests the closest one."""
    return _core.SolveSettings(**coerce_settings(SETTINGS, options))


def _options_doc() -> str:
    defaults = _core.SolveSettings().to_dict()
    return "\n".join(
        f"        * ``{f.name}`` ({defaults[f.name]!r}): {f.doc}" for f in SETTINGS
    )


def solve(
    vertices: Any,
    fingers: Optional[int] = None,
    mu: Optional[float] = None,
    objective: Optional[str] = None,
    population: Optional[int] = None,
    generations: Optional[int] = None,
    seed: Optional[int] = None,
    threads: Optional[int] = None,
    **options: Any,
) -> GraspResult:
    """Find where to put ``fingers`` fingers on a polygon with the paper's GA.

    Parameters
    ----------
    vertices : array-like (n, 2), Polygon or shapely-like polygon
    fingers, mu, objective, population, generations, **options
        The settings of the run (None or left out: the default). Every setting,
        with its default:

{options}

        ``objective="paper"``: the paper's three stability measures (static
        penalties for failing equilibrium or force closure, a dynamic penalty on the
        mean distance from the edge midpoints); ``"epsilon"``: maximise the
        Ferrari–Canny epsilon. ``approach`` None means ``"normal"`` on non-convex
        polygons and ``"none"`` on convex ones; ``"normal"`` penalises every contact
        that a finger cannot reach along its outward normal (see
        :func:`fcgrasp.approachable`) by more than the objective's whole range, so
        returned grasps are approachable whenever the GA finds such a grasp;
        ``"top"`` penalises instead every contact that a finger lowered from above
        cannot reach (a disc of ``finger_width`` tangent at the contact must fit
        outside the material, so a part with holes can be gripped from inside a
        bore; see docs/conventions.md §7). With
        ``mu = 0`` (frictionless) at least 4 fingers are needed. ``min_spacing``
        and ``edge_margin`` keep the fingers apart and off the corners: a grasp that
        falls short of either is penalised by more than the objective's whole range
        (``0`` turns a limit off; the values used are ``result.min_spacing`` and
        ``result.edge_margin``). ``alternatives=k`` also returns up to ``k`` further
        distinct grasps of the run in ``result.alternatives``.
    seed : int in [0, 2**64), optional
        Same seed, same result on every machine; ``None`` draws one (reported in
        ``result.seed``).
    threads : int, optional
        ``None`` (default): when a generation is long enough to gain from it (about
        5 fingers or more at the default population; the default 3-finger run is
        not) and a core is spare, a second thread evaluates half of every
        generation, and both cores are busy while the call lasts. ``1``: one thread.
        Any larger number: as ``None`` (at most one partner thread is used). The
        result is the same either way.

    Returns
    -------
    GraspResult

    Examples
    --------
    >>> import fcgrasp
    >>> result = fcgrasp.solve(fcgrasp.shapes.get("equilateral_triangle"), seed=7)
    >>> result.force_closure, result.fitness < 0.005
    (True, True)
    """
    polygon = core_polygon(vertices)
    settings = _settings(
        fingers=fingers, mu=mu, objective=objective, population=population, generations=generations, **options
    )
    if threads is not None:
        threads = _integer(threads, "threads", 1)
    return GraspResult(_core.solve(polygon, settings, _seed(seed), threads))


def solve_many(
    polygons: Iterable[Any],
    fingers: Optional[int] = None,
    mu: Optional[float] = None,
    objective: Optional[str] = None,
    population: Optional[int] = None,
    generations: Optional[int] = None,
    seed: Optional[int] = None,
    threads: Optional[int] = None,
    **options: Any,
) -> list[GraspResult]:
    """Solve many polygons in parallel (in Rust, with the GIL released).

    The settings are those of :func:`solve`. Shape ``i`` is searched with the seed
    :func:`derive_seed(seed, i) <derive_seed>` (reported in its ``result.seed``), so
    ``solve(polygons[i], ..., seed=results[i].seed)`` gives the identical result.
    Every polygon is validated before any work starts; an invalid one raises
    :class:`InvalidPolygonError` naming its index. ``threads`` defaults to all cores.

    Examples
    --------
    >>> import fcgrasp
    >>> g = fcgrasp.shapes.gallery()
    >>> results = fcgrasp.solve_many([g["square"], g["hexagon"]], seed=3)
    >>> [r.force_closure for r in results]
    [True, True]
    >>> fcgrasp.solve(g["hexagon"], seed=results[1].seed).contacts.tolist() == results[1].contacts.tolist()
    True
    """
    shapes = []
    for index, vertices in enumerate(polygons):
        try:
            shapes.append(core_polygon(vertices))
        except TypeError as err:
            raise TypeError(f"polygon {index}: {err}") from err
        except (FcgraspError, ValueError) as err:
            raise InvalidPolygonError(f"polygon {index}: {err}") from err
    settings = _settings(
        fingers=fingers, mu=mu, objective=objective, population=population, generations=generations, **options
    )
    base = _seed(seed)
    if threads is not None:
        threads = _integer(threads, "threads", 1)
    seeds = [_core.derive_seed(base, i) for i in range(len(shapes))]
    return _solve_seeded(shapes, settings, seeds, threads)


def _solve_seeded(shapes: list[Any], settings: Any, seeds: list[int], threads: Optional[int]) -> list[GraspResult]:
    """Solve validated core polygons in parallel, ``shapes[i]`` with ``seeds[i]`` (the
    engine of ``solve_many`` and of ``fcgrasp.batch``)."""
    return [GraspResult(solution) for solution in _core.solve_many(shapes, settings, seeds, threads)]


for _function in (solve, solve_many):
    if _function.__doc__:
        _function.__doc__ = _function.__doc__.replace("{options}", _options_doc())
