"""Grasp synthesis with the paper's genetic algorithm: `solve` for one shape, `solve_many` for many."""

from __future__ import annotations

import math
import numbers
import secrets
from typing import Any, Iterable, Optional

import numpy as np

from . import _core
from ._coerce import core_polygon, friction, real
from .errors import FcgraspError, InvalidArgumentError, InvalidPolygonError

__all__ = ["solve", "solve_many", "GraspResult"]

_ANALYSIS_FIELDS = (
    "vertices", "centroid", "rho", "contacts", "edges", "t", "s", "normals", "forces", "n_fingers", "mu", "force_closure",
    "equilibrium", "epsilon", "signed_epsilon", "required_friction", "force_arrangement_fit",
    "grasping_margin", "margins", "approachable", "real_focus_fit", "q1", "q2", "q3", "focus", "focus_offset",
)


def _finite_or_none(x: float) -> Optional[float]:
    return float(x) if math.isfinite(x) else None


class GraspResult:
    """The grasp ``solve`` found (immutable).

    Every field of :class:`GraspAnalysis` (``contacts edges t s normals forces
    force_closure equilibrium epsilon ...``) plus ``fitness`` (the objective's value),
    ``paper_fitness``, ``history`` ((generations + 1, 2): best and mean fitness per
    generation, starting with the initial population), ``generations``,
    ``evaluations``, ``seed`` (the one actually used), ``elapsed_s``, ``objective``
    and ``settings``.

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

    __slots__ = ("_solution", "_analysis", "_settings")

    def __init__(self, solution: Any, settings: dict[str, Any]) -> None:
        object.__setattr__(self, "_solution", solution)
        object.__setattr__(self, "_analysis", solution.analysis)
        object.__setattr__(self, "_settings", {**settings, "approach": solution.approach})

    def __setattr__(self, name: str, value: Any) -> None:
        raise AttributeError("GraspResult is immutable")

    def __reduce__(self) -> tuple[Any, ...]:
        # The compiled Solution pickles itself field by field (exact floats); the
        # settings dict is plain Python.
        return (GraspResult, (self._solution, self._settings))

    @property
    def analysis(self) -> _core.GraspAnalysis:
        """The full analysis of the grasp."""
        return self._analysis

    @property
    def fitness(self) -> float:
        """The objective's value at the grasp (lower is better)."""
        return self._solution.fitness

    @property
    def paper_fitness(self) -> float:
        """The paper's fitness of the grasp, whatever the objective."""
        return self._analysis.fitness

    @property
    def history(self) -> np.ndarray:
        """Best and mean fitness per generation, shape (generations + 1, 2)."""
        return self._solution.history

    @property
    def generations(self) -> int:
        """Generations run (fewer than asked after a stall)."""
        return self._solution.generations

    @property
    def evaluations(self) -> int:
        """Fitness evaluations performed."""
        return self._solution.evaluations

    @property
    def seed(self) -> int:
        """The seed used; pass it back to repeat the run exactly."""
        return self._solution.seed

    @property
    def elapsed_s(self) -> float:
        """Wall time of the run in seconds."""
        return self._solution.elapsed_s

    @property
    def objective(self) -> str:
        """``"paper"`` or ``"epsilon"``."""
        return self._solution.objective

    @property
    def approach(self) -> str:
        """The approach check used on this polygon: ``"normal"`` or ``"none"``."""
        return self._solution.approach

    @property
    def settings(self) -> dict[str, Any]:
        """The settings used (a copy)."""
        return dict(self._settings)

    def to_dict(self) -> dict[str, Any]:
        """A JSON-serialisable dict of every field (non-finite numbers become None)."""
        d = self._analysis.to_dict()
        d.update(
            fitness=_finite_or_none(self.fitness),
            paper_fitness=d.pop("fitness"),
            history=[[_finite_or_none(b), _finite_or_none(m)] for b, m in self.history.tolist()],
            generations=self.generations,
            evaluations=self.evaluations,
            seed=self.seed,
            elapsed_s=self.elapsed_s,
            objective=self.objective,
            settings=self.settings,
        )
        return d

    def __repr__(self) -> str:
        contacts = np.array2string(self.contacts, precision=4, separator=", ").replace("\n", "")
        return (
            f"GraspResult(objective={self.objective!r}, fingers={self.n_fingers}, mu={self.mu}, "
            f"fitness={self.fitness:.6g}, force_closure={self.force_closure}, epsilon={self.epsilon:.6g}, "
            f"contacts={contacts}, generations={self.generations}, seed={self.seed})"
        )


def _delegate(name: str) -> property:
    def get(self: GraspResult) -> Any:
        return getattr(self._analysis, name)

    get.__doc__ = f"The grasp's ``{name}`` (see :class:`GraspAnalysis`)."
    return property(get)


for _name in _ANALYSIS_FIELDS:
    setattr(GraspResult, _name, _delegate(_name))


def _integer(value: Any, name: str, minimum: int, maximum: int = 10**6) -> int:
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise TypeError(f"{name} must be an integer, got {type(value).__name__}")
    value = int(value)
    if not minimum <= value <= maximum:
        raise InvalidArgumentError(f"invalid argument `{name}`: must lie in {minimum}..={maximum}, got {value}")
    return value


def _seed(seed: Any) -> int:
    if seed is None:
        return secrets.randbits(64)
    if isinstance(seed, bool) or not isinstance(seed, numbers.Integral):
        raise TypeError(f"seed must be an integer in [0, 2**64) or None, got {type(seed).__name__}")
    seed = int(seed)
    if not 0 <= seed < 2**64:
        raise InvalidArgumentError(f"invalid argument `seed`: must lie in [0, 2**64), got {seed}")
    return seed


def _approach(value: Any) -> Optional[str]:
    if value is None:
        return None
    if not isinstance(value, str):
        raise TypeError(f"approach must be a string or None, got {type(value).__name__}")
    if value not in ("normal", "none"):
        raise InvalidArgumentError(
            f"invalid argument `approach`: expected \"normal\", \"none\" or None (normal on non-convex polygons), got {value!r}"
        )
    return value


def _settings(
    fingers: Any, mu: Any, objective: Any, population: Any, generations: Any, options: dict[str, Any]
) -> tuple[Any, dict[str, Any]]:
    defaults = dict(
        crossover_rate=0.9, mutation_rate=0.3, mutation_scale=0.1, elite=None, tournament=3, immigrant_rate=None,
        stall_generations=None, static_penalty=1.0, dynamic_penalty=0.5, margin_threshold=0.1,
        finger_extension=None, approach=None, finger_length=None, finger_width=0.0,
    )
    unknown = sorted(set(options) - set(defaults))
    if unknown:
        raise TypeError(f"unknown option(s) {', '.join(unknown)}; expected some of {', '.join(defaults)}")
    merged = {**defaults, **options}
    if not isinstance(objective, str):
        raise TypeError(f"objective must be a string, got {type(objective).__name__}")
    settings = dict(
        fingers=_integer(fingers, "fingers", 0),
        mu=friction(mu),
        objective=objective,
        population=_integer(population, "population", 0),
        generations=_integer(generations, "generations", 0),
        crossover_rate=real(merged["crossover_rate"], "crossover_rate"),
        mutation_rate=real(merged["mutation_rate"], "mutation_rate"),
        mutation_scale=real(merged["mutation_scale"], "mutation_scale"),
        elite=min(2, max(int(population) - 1, 0))
        if merged["elite"] is None and isinstance(population, numbers.Integral)
        else _integer(merged["elite"], "elite", 0),
        tournament=_integer(merged["tournament"], "tournament", 0),
        immigrant_rate=None
        if merged["immigrant_rate"] is None
        else real(merged["immigrant_rate"], "immigrant_rate"),
        stall_generations=None
        if merged["stall_generations"] is None
        else _integer(merged["stall_generations"], "stall_generations", 1),
        static_penalty=real(merged["static_penalty"], "static_penalty"),
        dynamic_penalty=real(merged["dynamic_penalty"], "dynamic_penalty"),
        margin_threshold=real(merged["margin_threshold"], "margin_threshold"),
        finger_extension=None
        if merged["finger_extension"] is None
        else real(merged["finger_extension"], "finger_extension"),
        approach=_approach(merged["approach"]),
        finger_length=None if merged["finger_length"] is None else real(merged["finger_length"], "finger_length"),
        finger_width=real(merged["finger_width"], "finger_width"),
    )
    core_settings = _core.SolveSettings(**settings)
    settings["immigrant_rate"] = core_settings.immigrant_rate
    return core_settings, settings


def solve(
    vertices: Any,
    fingers: int = 3,
    mu: float = 0.3,
    objective: str = "paper",
    population: int = 100,
    generations: int = 100,
    seed: Optional[int] = None,
    threads: Optional[int] = None,
    **options: Any,
) -> GraspResult:
    """Find where to put ``fingers`` fingers on a polygon with the paper's GA.

    Parameters
    ----------
    vertices : array-like (n, 2), Polygon or shapely-like polygon
    fingers : int
        2 to 16 (at least 4 when ``mu == 0``).
    mu : float
        Friction coefficient.
    objective : {"paper", "epsilon"}
        ``"paper"``: the paper's three stability measures (static penalties
        ``static_penalty`` for failing equilibrium or force closure, dynamic penalty
        ``dynamic_penalty`` times the mean distance from the edge midpoints);
        ``"epsilon"``: maximise the Ferrari–Canny epsilon.
    population, generations : int
        GA size (the paper: 100 generations).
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
    **options
        ``crossover_rate`` (0.9), ``mutation_rate`` (0.3 per gene), ``mutation_scale``
        (0.1 of the perimeter), ``elite`` (2, or population - 1 if smaller), ``tournament`` (3), ``immigrant_rate``
        (share of each generation drawn at random; None: 0.1 for ``"paper"``, 0.3
        for ``"epsilon"``),
        ``stall_generations`` (None: stop after this many generations without
        improvement), ``static_penalty`` (1.0), ``dynamic_penalty`` (0.5),
        ``margin_threshold`` (0.1), ``finger_extension`` (None = rho),
        ``approach`` (None: ``"normal"`` on non-convex polygons, ``"none"`` on
        convex ones; ``"normal"`` penalises every contact that a finger cannot
        reach along its outward normal, see :func:`fcgrasp.approachable`, by more
        than the objective's whole range, so returned grasps are approachable
        whenever the GA finds such a grasp; ``"none"`` turns the check off; the
        value used is ``result.approach``), ``finger_length`` (None: unlimited)
        and ``finger_width`` (0.0) of that finger.

    With ``mu = 0`` (frictionless) at least 4 fingers are needed; the GA then has
    the same defaults (on every convex gallery shape where Nguyen's construction
    finds a grasp, 4 fingers find a frictionless force-closure grasp for each of
    20 seeds tried).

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
    core_settings, settings = _settings(fingers, mu, objective, population, generations, options)
    if threads is not None:
        threads = _integer(threads, "threads", 1)
    solution = _core.solve(polygon, core_settings, _seed(seed), threads)
    return GraspResult(solution, settings)


def solve_many(
    polygons: Iterable[Any],
    fingers: int = 3,
    mu: float = 0.3,
    objective: str = "paper",
    population: int = 100,
    generations: int = 100,
    seed: Optional[int] = None,
    threads: Optional[int] = None,
    **options: Any,
) -> list[GraspResult]:
    """Solve many polygons in parallel (in Rust, with the GIL released).

    Shape ``i`` is searched with the seed ``derive_seed(seed, i)`` (reported in its
    ``result.seed``), so ``solve(polygons[i], ..., seed=results[i].seed)`` gives the
    identical result. Every polygon is validated before any work starts; an invalid
    one raises :class:`InvalidPolygonError` naming its index. ``threads`` defaults to
    all cores.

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
    core_settings, settings = _settings(fingers, mu, objective, population, generations, options)
    base = _seed(seed)
    if threads is not None:
        threads = _integer(threads, "threads", 1)
    return _run_many(shapes, core_settings, settings, base, 0, threads)


def _run_many(
    shapes: list[Any], core_settings: Any, settings: dict[str, Any], base: int, first: int, threads: Optional[int]
) -> list[GraspResult]:
    """Solve validated core polygons ``shapes``, numbered from ``first`` for the seeds
    (so that solving a long list in chunks gives what one ``solve_many`` call gives)."""
    seeds = [_core.derive_seed(base, first + i) for i in range(len(shapes))]
    return _solve_seeded(shapes, core_settings, settings, seeds, threads)


def _solve_seeded(
    shapes: list[Any], core_settings: Any, settings: dict[str, Any], seeds: list[int], threads: Optional[int]
) -> list[GraspResult]:
    """Solve validated core polygons in parallel, ``shapes[i]`` with ``seeds[i]`` (the
    engine of ``solve_many`` and of ``fcgrasp.batch``)."""
    solutions = _core.solve_many(shapes, core_settings, seeds, threads)
    return [GraspResult(solution, settings) for solution in solutions]
