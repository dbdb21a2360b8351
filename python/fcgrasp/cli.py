"""The `fcgrasp` command: solve a shape, a photo or a batch of shapes, reproduce the paper's Figure 6."""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
import textwrap
import time
from pathlib import Path
from typing import Any, NoReturn, Optional, Sequence, TextIO

from . import shapes
from .errors import FcgraspError
from .io import IMAGE_SUFFIXES, load_shape  # noqa: F401  (load_shape: re-exported for scripts)

__all__ = ["build_parser", "load_shape", "main"]

#: The five gallery shapes of ``fcgrasp demo`` (the paper's kinds of objects).
DEMO_SHAPES = ("equilateral_triangle", "rectangle", "hexagon", "circle", "irregular")


class _Parser(argparse.ArgumentParser):
    """argparse with a one-line error message (exit code 2, no usage dump)."""

    def error(self, message: str) -> NoReturn:
        self.exit(2, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def _wrap(text: str) -> str:
    return textwrap.fill(text, width=88)


#: The table's legend: which way each figure is better (the fields' docs say more).
LEGEND = (
    "  fingers and edges count from 0; force: the equilibrium at the required friction, grip: at mu"
    " pressing every finger most, normal parts summing to 1. Better: force closure True;"
    " epsilon higher (at mu 0.3: 0.17 a pinched square, 0.21 its four edge midpoints, 0.01 fragile);"
    " min normal force higher (1/k when all press equally);"
    " required friction, fitness (0 best), grasping margin, focus offset, Q1 Q2 Q3 lower."
)


def _table(result: Any) -> str:
    lines = [
        f"{result.n_fingers}-finger grasp, mu = {result.mu:g}, objective = {result.objective!r}, seed = {result.seed}",
        "",
        "  finger  edge       t         x          y        force_x    force_y     grip_x     grip_y",
    ]
    for k in range(result.n_fingers):
        x, y = result.contacts[k]
        fx, fy = result.forces[k]
        gx, gy = result.grip_forces[k]
        lines.append(
            f"  {k:>6}  {result.edges[k]:>4}  {result.t[k]:8.4f}  {x:9.4f}  {y:9.4f}  {fx:9.4f}  {fy:9.4f}"
            f"  {gx:9.4f}  {gy:9.4f}"
        )
    focus = "none" if result.focus is None else f"({result.focus[0]:.4f}, {result.focus[1]:.4f})"
    lines += [
        "",
        f"  force closure      {result.force_closure}",
        f"  equilibrium        {result.equilibrium}",
        f"  epsilon            {result.epsilon:.6g}",
        f"  required friction  {result.required_friction:.6g}",
        f"  min normal force   {result.min_normal_force:.4g}",
        f"  fitness            {result.fitness:.6g}   (paper: {result.paper_fitness:.6g})",
        f"  grasping margin    {result.grasping_margin:.6g}",
        f"  focus              {focus}   offset {result.focus_offset:.4g}",
        f"  Q1 Q2 Q3           {result.q1:.4g}  {result.q2:.4g}  {result.q3:.4g}",
        f"  time               {result.elapsed_s * 1e3:.2f} ms ({result.generations} generations, "
        f"{result.evaluations} evaluations)",
        "",
        LEGEND,
    ]
    lines += _alternatives_table(result)
    return "\n".join(lines)


def _alternatives_table(result: Any) -> list[str]:
    """The alternatives of ``solve --alternatives K``, one line each (none: no lines)."""
    alternatives = getattr(result, "alternatives", ())
    if not alternatives:
        return []
    lines = [
        "",
        f"  {len(alternatives)} alternative(s), best first "
        f"(distinct: other edges, or a contact more than {result.min_spacing:.4g} away):",
        "       #    fitness  closure    epsilon  contacts (edge: x, y)",
    ]
    for number, alternative in enumerate(alternatives, 1):
        contacts = "  ".join(
            f"{edge}: {x:.4f}, {y:.4f}" for edge, (x, y) in zip(alternative.edges, alternative.contacts)
        )
        lines.append(
            f"  {number:>6}  {alternative.fitness:9.4g}  {str(alternative.force_closure):>7}  "
            f"{alternative.epsilon:9.4g}  {contacts}"
        )
    return lines


def _ga_options(args: argparse.Namespace) -> dict[str, Any]:
    """The settings given on the command line (the rest: the core's defaults), and the seed."""
    from .synth import SETTINGS

    given = {f.name: getattr(args, f.name) for f in SETTINGS}
    return {**{name: value for name, value in given.items() if value is not None}, "seed": args.seed}


def _image_options(args: argparse.Namespace) -> dict[str, Any]:
    return dict(threshold=args.threshold, tolerance=args.tolerance, max_vertices=args.max_vertices, invert=args.invert)


def _is_image(spec: str) -> bool:
    return Path(spec).suffix.lower() in IMAGE_SUFFIXES and Path(spec).exists()


def _write_plot(result: Any, path: str, outline: Any = None, holes: Any = None) -> None:
    from . import plot

    plt = plot._pyplot()
    fig, (left, right) = plt.subplots(1, 2, figsize=(12, 5.5), gridspec_kw=dict(width_ratios=[1.15, 1]))
    plot.grasp(result, ax=left, background=outline, holes=holes)
    plot.convergence(result, ax=right)
    fig.tight_layout()
    fig.savefig(path, dpi=120, bbox_inches="tight")
    plt.close(fig)


def _report(result: Any, args: argparse.Namespace, outline: Any = None, holes: Any = None) -> int:
    from .io import save_result

    if args.json:
        print(json.dumps(result.to_dict(), indent=2))
    else:
        if outline is not None:
            h, w = outline.image.shape
            print(
                f"{args.shape}: {w} x {h} pixels, threshold {outline.threshold:g}, "
                f"{len(outline.vertices)} vertices within {outline.tolerance:.3g} px\n"
            )
        print(_table(result))
    if args.out:
        save_result(result, args.out)
        if not args.json:
            print(f"\nresult written to {args.out}")
    if args.plot:
        _write_plot(result, args.plot, outline, holes)
        if not args.json:
            print(f"plot written to {args.plot}")
    return 0


def _solve(args: argparse.Namespace) -> int:
    from .synth import solve

    if _is_image(args.shape):
        return _image(args)
    image_options = {k: v for k, v in _image_options(args).items() if v not in (None, False)}
    if getattr(args, "holes", False):
        image_options["holes"] = True
    if image_options:
        raise FcgraspError(f"--{next(iter(image_options)).replace('_', '-')} applies to image files only")
    shape = load_shape(args.shape)
    result = solve(shape, **_ga_options(args))
    holes = getattr(shape, "holes", None)
    status = _report(result, args, holes=holes)
    _report_robustness(result, args, shape if holes else None)
    return status


def _report_robustness(result: Any, args: argparse.Namespace, polygon: Any = None) -> None:
    """--regions: the independent contact regions; --robust SIGMA: p_force_closure
    (on ``polygon`` when given: a part with holes, which the result's vertices lack)."""
    part = result.vertices if polygon is None else polygon
    if getattr(args, "regions", False):
        from .regions import contact_regions

        r = contact_regions(part, result.contacts, mu=result.mu)
        print(f"contact regions: radius = {r.radius:.6g}{' (saturated)' if r.saturated else ''}")
        for i, (e, lo, hi, length) in enumerate(zip(r.edges, r.t_low, r.t_high, r.lengths)):
            print(f"  finger {i}: edge {e}, t in [{lo:.6g}, {hi:.6g}], length {length:.6g}")
    if getattr(args, "robust", None) is not None:
        from .robust import robust_quality

        q = robust_quality(part, result.contacts, mu=result.mu, position_sigma=args.robust, seed=result.seed)
        print(f"p_force_closure = {q.p_force_closure:.4f} +- {q.standard_error:.4f} "
              f"(position sigma {args.robust:g}, {q.samples} samples), epsilon mean {q.epsilon_mean:.6g}")


def _image(args: argparse.Namespace) -> int:
    from .imaging import image_outline
    from .synth import solve

    path = Path(args.shape)
    if not path.exists():
        raise FileNotFoundError(f"no such image: {args.shape}")
    if getattr(args, "all", False):
        return _image_parts(args)
    if getattr(args, "min_area", None) is not None:
        raise FcgraspError("--min-area applies with --all only")
    if getattr(args, "holes", False):
        from .geometry import Polygon
        from .imaging import image_outlines

        outline = image_outlines(path, holes=True, **_image_options(args))[0]
        result = solve(Polygon(outline.vertices, holes=list(outline.holes)), **_ga_options(args))
        return _report(result, args, outline, holes=outline.holes)
    outline = image_outline(path, **_image_options(args))
    result = solve(outline.vertices, **_ga_options(args))
    return _report(result, args, outline)


def _parts_of_image(path: str, args: argparse.Namespace) -> list[Any]:
    """The outlines of every part of the image ``path`` (``--min-area`` and the
    image options), largest first."""
    from .imaging import DEFAULT_MIN_AREA, image_outlines

    min_area = DEFAULT_MIN_AREA if args.min_area is None else args.min_area
    return image_outlines(path, min_area=min_area, holes=True, **_image_options(args))


def _hole_note(index: int, outline: Any) -> str:
    n = len(outline.holes)
    return f"part {index} has {n} hole{'s' if n > 1 else ''}, kept as holes" if n else ""


def _part_polygon(outline: Any) -> Any:
    """The polygon of one part of a photo, with its holes."""
    from .geometry import Polygon

    return Polygon(outline.vertices, holes=list(outline.holes))


def _image_parts(args: argparse.Namespace) -> int:
    """``fcgrasp image PHOTO --all``: grasp every part, draw them on one picture."""
    from .io import save_results
    from .synth import solve_many

    parts = _parts_of_image(args.shape, args)
    results = solve_many([_part_polygon(p) for p in parts], **_ga_options(args))
    records = [
        dict(part=i, pixels=p.pixels, **r.to_dict()) for i, (p, r) in enumerate(zip(parts, results))
    ]
    if args.json:
        print(json.dumps(records, indent=2))
    else:
        h, w = parts[0].image.shape
        print(f"{args.shape}: {w} x {h} pixels, threshold {parts[0].threshold:g}, {len(parts)} parts\n")
        for i, (part, result) in enumerate(zip(parts, results)):
            print(f"part {i}: {part.pixels} pixels, {len(part.vertices)} vertices within {part.tolerance:.3g} px")
            print(_table(result) + "\n")
    for i, part in enumerate(parts):
        if part.holes:
            print(f"fcgrasp: note: {_hole_note(i, part)}", file=sys.stderr)
    if args.out:
        save_results(records, args.out)
        if not args.json:
            print(f"results written to {args.out}")
    if args.plot:
        from . import plot

        plt = plot._pyplot()
        fig, ax = plt.subplots(figsize=(9, 7))
        plot.grasps(results, ax=ax, background=parts[0], holes=[p.holes for p in parts])
        fig.savefig(args.plot, dpi=120, bbox_inches="tight")
        plt.close(fig)
        if not args.json:
            print(f"plot written to {args.plot}")
    return 0


def _demo(args: argparse.Namespace) -> int:
    from . import plot
    from .io import save_results
    from .synth import solve_many

    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    results = solve_many(
        [shapes.get(name) for name in DEMO_SHAPES],
        fingers=3,
        mu=args.mu,
        population=args.population,
        generations=args.generations,
        seed=args.seed,
    )
    print(f"the paper's Figure 6: 3 fingers, mu = {args.mu:g}, {args.generations} generations, seed = {args.seed}\n")
    print(f"  {'shape':<22}{'force closure':>14}{'fitness':>11}{'epsilon':>10}{'focus offset':>14}{'time':>10}")
    for name, r in zip(DEMO_SHAPES, results):
        print(
            f"  {name:<22}{str(r.force_closure):>14}{r.fitness:>11.4g}{r.epsilon:>10.4g}"
            f"{r.focus_offset:>14.3g}{r.elapsed_s * 1e3:>8.1f}ms"
        )
    figure_path = out / "figure6.png"
    plt = plot._pyplot()
    fig = plot.figure6(results, [name.replace("_", " ") for name in DEMO_SHAPES])
    fig.savefig(figure_path, dpi=110)
    plt.close(fig)
    records = [dict(name=name, **r.to_dict()) for name, r in zip(DEMO_SHAPES, results)]
    save_results(records, out / "figure6.jsonl")
    print(f"\nfigure written to {figure_path}, results to {out / 'figure6.jsonl'}")
    return 0


def _explore(args: argparse.Namespace) -> int:
    from .explore import serve

    options = {k: v for k, v in _image_options(args).items() if v not in (None, False)}
    return serve(args.shape, port=args.port, open_browser=not args.no_browser, **options)


def _progress(stream: TextIO, done: int, total: int, started: float) -> None:
    width = 30
    filled = width * done // max(total, 1)
    elapsed = time.monotonic() - started
    stream.write(f"\r  [{'#' * filled}{'.' * (width - filled)}] {done}/{total} shapes  {elapsed:5.1f}s")
    if done == total:
        stream.write("\n")
    stream.flush()


def _count_shapes(source: Path, stop_at_errors: bool) -> int:
    """The number of shape lines; with ``stop_at_errors`` every line is also checked
    (parsed and validated) and the first bad one raises, before any work starts."""
    from ._coerce import core_polygon
    from .io import _shape_lines

    count = 0
    for number, _, vertices, error in _shape_lines(source):
        if stop_at_errors:
            if error is not None:
                raise FcgraspError(error)
            try:
                core_polygon(vertices)
            except (FcgraspError, ValueError, TypeError) as err:
                raise FcgraspError(f"{source}, line {number}: {err}") from None
        count += 1
    return count


def _dask_client(args: argparse.Namespace) -> tuple[Any, Any]:
    """``(client, cluster)`` for ``--scheduler`` or ``--workers`` (None, None without)."""
    from .batch import _require_distributed
    from .synth import _integer

    if args.scheduler is None and args.workers is None:
        return None, None
    workers = None if args.workers is None else _integer(args.workers, "workers", 1, 1024)
    distributed = _require_distributed()
    if workers is None:
        return distributed.Client(args.scheduler), None
    cluster = distributed.LocalCluster(
        n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None
    )
    try:
        return distributed.Client(cluster), cluster
    except BaseException:
        cluster.close()
        raise


def _batch(args: argparse.Namespace) -> int:
    from .batch import DEFAULT_CHUNK_SIZE, NO_HISTORY, _require_pyarrow, solve_dataset, write_parquet
    from .synth import _integer, _seed, _settings

    source = Path(args.shapes)
    if not source.exists():
        raise FileNotFoundError(f"no such file: {args.shapes}")
    image_given = {k: v for k, v in _image_options(args).items() if v not in (None, False)}
    if args.min_area is not None:
        image_given["min_area"] = args.min_area
    if image_given and not _is_image(args.shapes):
        raise FcgraspError(f"--{next(iter(image_given)).replace('_', '-')} applies to image files only")
    parquet = args.out != "-" and Path(args.out).suffix.lower() in (".parquet", ".pq")
    if parquet:
        _require_pyarrow()
    # every setting is checked before the file is read and a cluster started
    options = {**_ga_options(args), "seed": _seed(args.seed)}
    _settings(**{k: v for k, v in options.items() if k != "seed"})
    chunk_size = DEFAULT_CHUNK_SIZE if args.chunk_size is None else _integer(args.chunk_size, "chunk_size", 1, 10**7)
    if args.threads is not None:
        _integer(args.threads, "threads", 1, 4096)
    parts: Optional[list[Any]] = None
    if _is_image(args.shapes):
        # A photo: every part of it is a shape, named "part i".
        parts = _parts_of_image(args.shapes, args)
        for i, part in enumerate(parts):
            if part.holes:
                print(f"fcgrasp: note: {_hole_note(i, part)}", file=sys.stderr)
        total = len(parts)
    else:
        total = _count_shapes(source, stop_at_errors=args.on_error == "stop")
    if not total:
        raise FcgraspError(f"{args.shapes}: no shapes (expected one JSON object per line)")
    client, cluster = _dask_client(args)
    show = sys.stderr.isatty() and not args.quiet
    started = time.monotonic()
    counts = {"done": 0, "closures": 0, "with_closure": 0, "errors": 0}
    try:
        fields = NO_HISTORY if args.no_history else args.fields
        if parts is None:
            records = solve_dataset(
                source, **options, client=client, chunk_size=chunk_size, threads=args.threads, fields=fields
            )
        else:
            records = (
                {"name": f"part {r['index']}", "pixels": parts[r["index"]].pixels, **r}
                for r in solve_dataset(
                    [_part_polygon(p) for p in parts], **options, client=client, chunk_size=chunk_size,
                    threads=args.threads, fields=fields,
                )
            )

        def counted() -> Any:
            shown = 0.0
            if show:
                _progress(sys.stderr, 0, total, started)
            for record in records:
                counts["done"] += 1
                counts["closures"] += bool(record.get("force_closure"))
                counts["with_closure"] += "force_closure" in record
                counts["errors"] += record["error"] is not None
                now = time.monotonic()
                if show and (now - shown > 0.1 or counts["done"] == total):
                    _progress(sys.stderr, counts["done"], total, started)
                    shown = now
                yield record

        if parquet:
            write_parquet(counted(), args.out)
        else:
            out: TextIO = sys.stdout if args.out == "-" else open(args.out, "w")
            try:
                for record in counted():
                    out.write(json.dumps(record, allow_nan=False) + "\n")
            finally:
                if out is not sys.stdout:
                    out.close()
    finally:
        if client is not None:
            client.close()
        if cluster is not None:
            cluster.close()
    if args.out != "-":
        invalid = f", {counts['errors']} invalid (error records)" if counts["errors"] else ""
        closures = f", {counts['closures']} force closure" if counts["with_closure"] else ""
        print(
            f"{counts['done']} shapes solved in {time.monotonic() - started:.2f} s (seed {options['seed']})"
            f"{closures}{invalid}; results written to {args.out}"
        )
    return 0


def _add_ga_arguments(p: argparse.ArgumentParser, seed_default: Optional[int] = None) -> None:
    """One flag per setting of the core (``--finger-width`` for ``finger_width``), with
    the core's doc and default."""
    from . import _core
    from .synth import SETTINGS

    ga = p.add_argument_group("genetic algorithm and finger (every setting of fcgrasp.solve)")
    defaults = _core.SolveSettings().to_dict()
    types = {"count": int, "seed": int, "float": float, "text": str}
    for f in SETTINGS:
        default = defaults[f.name]
        shown = "unset" if default is None else default
        flag = "--" + f.name.replace("_", "-")
        help = f"{f.doc} (default {shown})".replace("%", "%%")  # argparse formats help with %
        if f.kind == "bool":
            ga.add_argument(flag, dest=f.name, action=argparse.BooleanOptionalAction, default=None, help=help)
        else:
            ga.add_argument(flag, dest=f.name, type=types[f.kind], default=None, metavar=f.kind.upper(), help=help)
    ga.add_argument(
        "--seed", type=int, default=seed_default,
        help="seed for a reproducible run" + (f" (default {seed_default})" if seed_default is not None else ""),
    )


def _add_image_arguments(p: argparse.ArgumentParser) -> None:
    im = p.add_argument_group("image (PNG, JPEG or BMP)")
    im.add_argument("--invert", action="store_true", help="the object is darker than its background")
    im.add_argument("--threshold", type=float, help="grey level 0-255 between object and background (default Otsu's)")
    im.add_argument("--tolerance", type=float, help="largest distance of the outline from the polygon, in pixels")
    im.add_argument("--max-vertices", type=int, help="at most this many polygon vertices")
    im.add_argument("--holes", action="store_true",
                    help="keep the object's holes (fingers reach them with --approach top)")


def _add_parts_arguments(p: argparse.ArgumentParser, all_flag: bool) -> None:
    from .imaging import DEFAULT_MIN_AREA

    g = p.add_argument_group("several parts in one photo")
    if all_flag:
        g.add_argument(
            "--all", action="store_true",
            help="grasp every part of the photo (largest first) and draw them all on one picture",
        )
    g.add_argument(
        "--min-area", type=int, default=None, metavar="PIXELS",
        help=f"smallest part (and hole), in pixels (default {DEFAULT_MIN_AREA})",
    )


def _add_output_arguments(p: argparse.ArgumentParser) -> None:
    o = p.add_argument_group("output")
    o.add_argument("--json", action="store_true", help="print the result as JSON instead of a table")
    o.add_argument("--out", metavar="RESULT.json", help="also write the result as JSON (read it back with fcgrasp.io.load_result)")
    o.add_argument("--plot", metavar="PATH", help="write a PNG of the grasp and the GA's convergence")


def build_parser() -> argparse.ArgumentParser:
    """The ``fcgrasp`` argument parser (five commands: solve, image, demo, batch, explore).

    Examples
    --------
    >>> from fcgrasp.cli import build_parser
    >>> build_parser().parse_args(["demo"]).out
    '.'
    """
    raw = argparse.RawDescriptionHelpFormatter
    parser = _Parser(
        prog="fcgrasp",
        description="Find and analyse force-closure point grasps on 2D polygons.",
        epilog="examples:\n  fcgrasp demo\n  fcgrasp solve l_shape --seed 1 --plot grasp.png\n"
        "  fcgrasp image part.png --invert --plot part_grasp.png\n  fcgrasp batch shapes.jsonl --out results.jsonl",
        formatter_class=raw,
    )
    commands = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    solve = commands.add_parser(
        "solve",
        help="find a grasp of a gallery shape, a shape file or an image",
        description=_wrap("Find a grasp with the paper's genetic algorithm and print it."),
        epilog="examples:\n  fcgrasp solve square\n  fcgrasp solve part.json --fingers 4 --plot part.png\n"
        "  fcgrasp solve part.png --invert --out part_result.json\n\n"
        "SHAPE: a gallery name, a JSON file ({\"vertices\": [[x, y], ...]} or a GeoJSON Polygon),\n"
        "a text file of 'x y' lines, or a PNG/JPEG/BMP image.\n"
        f"gallery shapes: {', '.join(shapes.names())}",
        formatter_class=raw,
    )
    solve.add_argument("shape", metavar="SHAPE", help="a gallery name, a JSON or 'x y' text file, or an image")
    _add_ga_arguments(solve)
    _add_image_arguments(solve)
    _add_output_arguments(solve)
    solve.add_argument("--regions", action="store_true", help="print the independent contact regions of the grasp")
    solve.add_argument("--robust", metavar="SIGMA", type=float,
                       help="print p_force_closure with each finger sliding N(0, SIGMA^2) along the boundary")
    solve.set_defaults(run=_solve)

    image = commands.add_parser(
        "image",
        help="outline the object in a photo and grasp it",
        description=_wrap(
            "Outline the largest object in a photo (PNG, JPEG or BMP) with few straight edges, "
            "find a grasp of it, and draw the grasp over the photo. Coordinates are pixels, y up."
        ),
        epilog="examples:\n  fcgrasp image part.png --plot part_grasp.png\n"
        "  fcgrasp image dark_part_on_paper.jpg --invert --max-vertices 8 --plot grasp.png\n"
        "  fcgrasp image tray.png --invert --all --min-area 200 --plot parts.png",
        formatter_class=raw,
    )
    image.add_argument("shape", metavar="PHOTO", help="a PNG, JPEG or BMP image")
    _add_ga_arguments(image)
    _add_image_arguments(image)
    _add_parts_arguments(image, all_flag=True)
    _add_output_arguments(image)
    image.set_defaults(run=_image)

    demo = commands.add_parser(
        "demo",
        help="reproduce the paper's Figure 6 (five shapes, one PNG)",
        description=_wrap(
            "Reproduce the paper's Figure 6: the GA's convergence over 100 generations and the "
            f"optimal grasp points for five gallery shapes ({', '.join(DEMO_SHAPES)}), in one PNG "
            "(DIR/figure6.png), with the results as JSON lines (DIR/figure6.jsonl)."
        ),
        epilog="examples:\n  fcgrasp demo\n  fcgrasp demo --out docs --seed 1",
        formatter_class=raw,
    )
    demo.add_argument("--out", metavar="DIR", default=".", help="folder for figure6.png and figure6.jsonl (default .)")
    demo.add_argument("--mu", type=float, default=0.3, help="friction coefficient (default 0.3)")
    demo.add_argument("--population", type=int, default=100, help="individuals per generation (default 100)")
    demo.add_argument("--generations", type=int, default=100, help="generations (default 100)")
    demo.add_argument("--seed", type=int, default=1, help="seed (default 1: the same figure every time)")
    demo.set_defaults(run=_demo)

    batch = commands.add_parser(
        "batch",
        help="solve many shapes in parallel, locally or on a Dask cluster (JSON lines in, JSON lines or Parquet out)",
        description=_wrap(
            "Solve every shape of a JSON-lines file in parallel and write one result per line. "
            'Each input line is an object with "vertices": [[x, y], ...] (and optionally a "name"), '
            'a GeoJSON Polygon, or just the "name" of a gallery shape. Each output line is the result '
            '(as fcgrasp solve --json) with the shape\'s "index" (from 0), the input\'s "line" number '
            'and "name", "error" (null) and the run\'s seed "run_seed". Shape i gets the seed derived '
            "from --seed and i, so a run is reproducible, in any chunks and on any cluster. The shapes "
            "are streamed in chunks: on the local cores, on a running Dask cluster (--scheduler) or on "
            "a local one started for the run (--workers). A progress bar shows on a terminal."
        ),
        epilog="examples:\n  fcgrasp batch shapes.jsonl --out results.jsonl --seed 7\n"
        "  fcgrasp batch shapes.jsonl --out results.parquet --workers 4 --on-error record\n"
        "  fcgrasp batch shapes.jsonl --out results.jsonl --scheduler tcp://10.0.0.5:8786\n\n"
        'shapes.jsonl:\n  {"name": "square"}\n  {"name": "part 7", "vertices": [[0, 0], [3, 0], [3, 1], [0, 1]]}',
        formatter_class=raw,
    )
    batch.add_argument(
        "shapes", metavar="SHAPES.jsonl",
        help="one JSON object per line, or a PNG/JPEG/BMP photo (every part of it is a shape, \"part i\")",
    )
    batch.add_argument(
        "--out", metavar="RESULTS", required=True,
        help="where to write the results: .parquet or .pq for Parquet (needs pyarrow), else JSON lines ('-': stdout)",
    )
    _add_ga_arguments(batch)
    run = batch.add_argument_group("where it runs")
    run.add_argument(
        "--threads", type=int, default=None,
        help="threads per chunk (default: all cores locally, 1 per chunk on a Dask cluster)",
    )
    where = run.add_mutually_exclusive_group()
    where.add_argument(
        "--scheduler", metavar="ADDRESS", default=None,
        help="run on the Dask cluster of this scheduler, e.g. tcp://HOST:8786 (needs fcgrasp[dask])",
    )
    where.add_argument(
        "--workers", type=int, default=None, metavar="N",
        help="start a local Dask cluster of N worker processes (1 thread each) for the run",
    )
    run.add_argument(
        "--chunk-size", type=int, default=None, metavar="N",
        help="shapes per chunk, i.e. per solve_many call or Dask task (default 256)",
    )
    batch.add_argument(
        "--on-error", choices=["stop", "record"], default="stop",
        help="stop (default): check every line first and exit with code 2 at the first bad one; "
        "record: write an error record for each bad line and go on",
    )
    batch.add_argument("--quiet", action="store_true", help="no progress bar")
    _add_image_arguments(batch)
    _add_parts_arguments(batch, all_flag=False)
    chosen = batch.add_mutually_exclusive_group()
    chosen.add_argument(
        "--fields", default=None, metavar="A,B,...",
        help="the result fields each record carries, comma-separated (default: all, the history included)",
    )
    chosen.add_argument(
        "--no-history", action="store_true",
        help="every result field but the convergence history (a tenth of the size)",
    )
    batch.set_defaults(run=_batch)

    explore = commands.add_parser(
        "explore",
        help="drag fingers along a part in the browser and watch its grasp measures live",
        description=_wrap(
            "Start the grasp explorer: a page on 127.0.0.1 (a free port unless --port) where you drag "
            "each finger along the part and watch the friction cones, equilibrium forces, focus and "
            "verdicts live, run the GA (Solve), load a vertices file or a photo, and download the grasp "
            "as JSON. Ctrl-C stops it."
        ),
        epilog="examples:\n  fcgrasp explore\n  fcgrasp explore hexagon --port 8000 --no-browser\n"
        "  fcgrasp explore part.png --invert",
        formatter_class=raw,
    )
    explore.add_argument("shape", metavar="SHAPE", nargs="?", default="l_shape",
                         help="a gallery name, a JSON or 'x y' text file, or an image (default l_shape)")
    explore.add_argument("--port", type=int, default=0, help="port on 127.0.0.1 (default: a free one, printed)")
    explore.add_argument("--no-browser", action="store_true", help="do not open a browser")
    _add_image_arguments(explore)
    explore.set_defaults(run=_explore)
    antipodal = commands.add_parser(
        "antipodal",
        help="every parallel-jaw grasp of a shape, exactly (regions per edge pair)",
        description=_wrap(
            "List every antipodal (parallel-jaw) force-closure grasp region of a shape, best first: "
            "per edge pair, the exact polygon of contact parameters (t_i, t_j), with its best grasp."
        ),
        epilog="examples:\n  fcgrasp antipodal l_shape\n  fcgrasp antipodal part.json --max-opening 2 --plot jaws.png\n"
        "  fcgrasp antipodal t_shape --direction both --json",
        formatter_class=raw,
    )
    antipodal.add_argument("shape", metavar="PART", help="a gallery name, a JSON or 'x y' text file, or an image")
    antipodal.add_argument("--mu", type=float, default=None, help="friction coefficient (default 0.3)")
    antipodal.add_argument("--max-opening", type=float, default=None, metavar="W", help="largest jaw opening")
    antipodal.add_argument("--min-opening", type=float, default=None, metavar="W", help="smallest jaw opening")
    antipodal.add_argument("--jaw-width", type=float, default=None, metavar="P", help="width of each jaw's pad")
    antipodal.add_argument("--edge-margin", type=float, default=None, metavar="D",
                           help="least arc length between a contact and either end of its edge (default 0)")
    antipodal.add_argument("--direction", choices=["close", "open", "both"], default=None,
                           help="jaws closing on the part (default), opening inside it, or both")
    antipodal.add_argument("--approach", choices=["normal", "none"], default=None,
                           help="keep only grasps the jaws can reach (normal, default) or all (none)")
    antipodal.add_argument("--top", type=int, default=10, metavar="K", help="regions to print and draw (default 10)")
    antipodal.add_argument("--plot", metavar="PNG", default=None, help="draw the best grasps into this PNG")
    antipodal.add_argument("--json", action="store_true", help="print every region as JSON instead of a table")
    antipodal.set_defaults(run=_antipodal)
    return parser


def _antipodal(args: argparse.Namespace) -> int:
    from .antipodal import antipodal_grasps

    vertices = load_shape(args.shape)
    grasps = antipodal_grasps(
        vertices, args.mu, max_opening=args.max_opening, min_opening=args.min_opening,
        jaw_width=args.jaw_width, direction=args.direction, approach=args.approach,
        edge_margin=args.edge_margin,
    )
    if args.json:
        json.dump(grasps.to_dict(), sys.stdout)
        print()
    else:
        print(f"{len(grasps)} antipodal regions, mu = {grasps.mu:g}; the best {min(args.top, len(grasps))}:\n")
        print("  rank  edges     dir      area    angle°  opening   epsilon   t_i      t_j")
        for rank, r in enumerate(list(grasps)[: args.top]):
            i, j = (int(e) for e in r.edges)
            print(f"  {rank + 1:>4}  {i:>3} {j:>3}  {r.direction:<6} {r.area:8.4f}  {math.degrees(r.angle):6.2f}  "
                  f"{r.opening:7.4f}  {r.epsilon:8.4g}  {r.t[0]:.4f}   {r.t[1]:.4f}")
    if args.plot:
        from . import plot

        ax = plot.antipodal(vertices, grasps, top=args.top)
        ax.figure.savefig(args.plot, dpi=120, bbox_inches="tight")
        print(f"wrote {args.plot}", file=sys.stderr)
    return 0


def main(argv: Optional[Sequence[str]] = None) -> int:
    """Entry point of the ``fcgrasp`` command; returns the exit code (2 on bad input).

    Examples
    --------
    >>> from fcgrasp.cli import main
    >>> main(["solve", "no_such_shape"])  # prints a one-line error on stderr
    2
    """
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        code = int(args.run(args))
        # Flush here, not at exit: a reader that closed the pipe after the last write
        # (`| head -4`) would otherwise make the interpreter's final flush fail.
        sys.stdout.flush()
        return code
    except BrokenPipeError:  # e.g. `fcgrasp solve square | head`: not an error
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return 0
    except (FcgraspError, ValueError, TypeError, OSError) as err:
        message = str(err).replace("\n", " ")
        if isinstance(err, OSError) and err.filename is not None and err.strerror:
            message = f"{err.strerror}: {err.filename}"
        print(f"fcgrasp: error: {message}", file=sys.stderr)
        return 2
    except ImportError as err:
        print(f"fcgrasp: error: {err}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("fcgrasp: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
