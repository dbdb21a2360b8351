"""The `fcgrasp` command: solve a gallery shape or a shape file, print the grasp, write a plot."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any, Optional, Sequence

import numpy as np

from . import shapes
from .errors import FcgraspError


def load_shape(spec: str) -> np.ndarray:
    """Vertices from a gallery name, a JSON file (``{"vertices": ...}`` or a GeoJSON
    Polygon) or a text file of ``x y`` (or ``x,y``) lines.

    Examples
    --------
    >>> from fcgrasp.cli import load_shape
    >>> load_shape("square").shape
    (4, 2)
    """
    path = Path(spec)
    if not path.exists():
        if spec in shapes.names():
            return shapes.get(spec)
        raise FcgraspError(f"{spec!r} is neither a file nor a gallery shape ({', '.join(shapes.names())})")
    text = path.read_text()
    if path.suffix.lower() in (".json", ".geojson"):
        try:
            data = json.loads(text)
        except json.JSONDecodeError as exc:
            raise FcgraspError(f"{spec}: not valid JSON ({exc})") from None
        if isinstance(data, dict) and data.get("type") == "Feature":
            data = data.get("geometry", {})
        if isinstance(data, dict) and data.get("type") == "Polygon":
            return np.asarray(data["coordinates"][0], dtype=float)
        if isinstance(data, dict) and "vertices" in data:
            return np.asarray(data["vertices"], dtype=float)
        raise FcgraspError(f"{spec}: expected {{\"vertices\": [[x, y], ...]}} or a GeoJSON Polygon")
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


def _table(result: Any) -> str:
    lines = [
        f"{result.n_fingers}-finger grasp, mu = {result.mu:g}, objective = {result.objective!r}, seed = {result.seed}",
        "",
        "  finger  edge       t         x          y        force_x    force_y",
    ]
    for k in range(result.n_fingers):
        x, y = result.contacts[k]
        fx, fy = result.forces[k]
        lines.append(
            f"  {k:>6}  {result.edges[k]:>4}  {result.t[k]:8.4f}  {x:9.4f}  {y:9.4f}  {fx:9.4f}  {fy:9.4f}"
        )
    focus = "none" if result.focus is None else f"({result.focus[0]:.4f}, {result.focus[1]:.4f})"
    lines += [
        "",
        f"  force closure      {result.force_closure}",
        f"  equilibrium        {result.equilibrium}",
        f"  epsilon            {result.epsilon:.6g}",
        f"  required friction  {result.required_friction:.6g}",
        f"  fitness            {result.fitness:.6g}   (paper: {result.paper_fitness:.6g})",
        f"  grasping margin    {result.grasping_margin:.6g}",
        f"  focus              {focus}   offset {result.focus_offset:.4g}",
        f"  Q1 Q2 Q3           {result.q1:.4g}  {result.q2:.4g}  {result.q3:.4g}",
        f"  time               {result.elapsed_s * 1e3:.2f} ms ({result.generations} generations, "
        f"{result.evaluations} evaluations)",
    ]
    return "\n".join(lines)


def _solve(args: argparse.Namespace) -> int:
    from .solve import solve

    vertices = load_shape(args.shape)
    result = solve(
        vertices,
        fingers=args.fingers,
        mu=args.mu,
        objective=args.objective,
        population=args.population,
        generations=args.generations,
        seed=args.seed,
    )
    print(json.dumps(result.to_dict(), indent=2) if args.json else _table(result))
    if args.plot:
        from . import plot

        plt = plot._pyplot()
        fig, (left, right) = plt.subplots(1, 2, figsize=(11, 5))
        plot.grasp(result, ax=left)
        plot.convergence(result, ax=right)
        fig.tight_layout()
        fig.savefig(args.plot, dpi=120)
        plt.close(fig)
        if not args.json:
            print(f"\nplot written to {args.plot}")
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="fcgrasp",
        description="Find and analyse force-closure point grasps on 2D polygons.",
        epilog="example: fcgrasp solve l_shape --seed 1 --plot grasp.png",
    )
    commands = parser.add_subparsers(dest="command", required=True)
    solve = commands.add_parser(
        "solve",
        help="find a grasp with the paper's genetic algorithm",
        description="Find a grasp with the paper's genetic algorithm and print it.",
        epilog="examples:\n  fcgrasp solve square\n  fcgrasp solve part.json --fingers 4 --plot part.png\n"
        f"gallery shapes: {', '.join(shapes.names())}",
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    solve.add_argument("shape", help="a gallery name, a JSON file or an 'x y' text file")
    solve.add_argument("--fingers", type=int, default=3, help="number of fingers, 2-16 (default 3)")
    solve.add_argument("--mu", type=float, default=0.3, help="friction coefficient (default 0.3)")
    solve.add_argument("--objective", choices=["paper", "epsilon"], default="paper")
    solve.add_argument("--population", type=int, default=100)
    solve.add_argument("--generations", type=int, default=100)
    solve.add_argument("--seed", type=int, default=None, help="seed for a reproducible run")
    solve.add_argument("--json", action="store_true", help="print the result as JSON")
    solve.add_argument("--plot", metavar="PATH", help="write a PNG of the grasp and the convergence")
    solve.set_defaults(run=_solve)
    return parser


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
        return int(args.run(args))
    except (FcgraspError, ValueError, TypeError, OSError) as err:
        print(f"fcgrasp: error: {err}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
