"""Pictures of grasps: the polygon with contacts, friction cones, forces, centroid and focus; GA convergence curves."""

from __future__ import annotations

import math
from typing import Any, Optional

import numpy as np

__all__ = ["grasp", "convergence", "nguyen"]


def _pyplot() -> Any:
    try:
        import matplotlib

        if matplotlib.get_backend().lower() not in ("agg",) and not _has_display():
            matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as exc:  # pragma: no cover - exercised only without matplotlib
        raise ImportError(
            "fcgrasp.plot needs matplotlib; install it with `pip install fcgrasp[plot]` "
            "(or `pip install matplotlib`)"
        ) from exc
    return plt


def _has_display() -> bool:
    import os

    return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY") or os.name == "nt")


def _axes(ax: Any) -> Any:
    if ax is not None:
        return ax
    plt = _pyplot()
    _, ax = plt.subplots(figsize=(6, 6))
    return ax


def grasp(result: Any, ax: Any = None, *, cone_length: Optional[float] = None, title: bool = True) -> Any:
    """Draw a grasp: polygon, contacts, friction cones, equilibrium forces (arrows),
    centroid and focus, with a legend and the key numbers in the title.

    Parameters
    ----------
    result : GraspResult or GraspAnalysis
    ax : matplotlib Axes, optional
        Drawn into a new figure when omitted.
    cone_length : float, optional
        Length of the drawn friction-cone edges (default ``0.25 rho``).

    Returns
    -------
    matplotlib Axes

    Examples
    --------
    >>> import fcgrasp, fcgrasp.plot
    >>> r = fcgrasp.solve(fcgrasp.shapes.get("l_shape"), seed=1)
    >>> ax = fcgrasp.plot.grasp(r)
    >>> ax.figure.savefig("/tmp/l_shape_grasp.png")
    """
    ax = _axes(ax)
    vertices = np.asarray(result.vertices)
    closed = np.vstack([vertices, vertices[:1]])
    rho = float(result.rho)
    length = 0.25 * rho if cone_length is None else float(cone_length)
    ax.fill(closed[:, 0], closed[:, 1], color="#dfe7f2", zorder=0)
    ax.plot(closed[:, 0], closed[:, 1], color="#34495e", lw=1.5, zorder=1, label="object")
    contacts, normals = np.asarray(result.contacts), np.asarray(result.normals)
    half_angle = math.atan(result.mu)
    for k, (p, n) in enumerate(zip(contacts, normals)):
        for sign in (1, -1):
            c, s = math.cos(sign * half_angle), math.sin(sign * half_angle)
            edge = np.array([c * n[0] - s * n[1], s * n[0] + c * n[1]])
            ax.plot(*np.stack([p, p + length * edge]).T, color="#e67e22", lw=1, zorder=2,
                    label="friction cone" if k == 0 and sign == 1 else None)
    forces = np.asarray(result.forces)
    if np.all(np.isfinite(forces)):
        biggest = max(np.linalg.norm(forces, axis=1).max(), 1e-300)
        scale = 0.6 * rho / biggest
        for k, (p, f) in enumerate(zip(contacts, forces)):
            if np.linalg.norm(f) > 1e-9 * biggest:
                ax.annotate("", xy=p + scale * f, xytext=p,
                            arrowprops=dict(arrowstyle="-|>", color="#c0392b", lw=1.8), zorder=4)
        ax.plot([], [], color="#c0392b", lw=1.8, label="equilibrium forces")
    ax.scatter(contacts[:, 0], contacts[:, 1], s=60, color="#2c3e50", zorder=5, label="contacts")
    centroid = np.asarray(result.centroid)
    ax.scatter(*centroid, marker="+", s=120, color="#27ae60", zorder=6, label="centroid")
    if result.focus is not None:
        ax.scatter(*result.focus, marker="x", s=80, color="#8e44ad", zorder=6, label="focus")
    ax.set_aspect("equal")
    ax.legend(loc="best", fontsize=8, framealpha=0.85)
    if title:
        closure = "force closure" if result.force_closure else "NOT force closure"
        ax.set_title(
            f"{result.n_fingers} fingers, mu = {result.mu:g}: {closure}\n"
            f"epsilon = {result.epsilon:.4g}, required friction = {result.required_friction:.3g}, "
            f"fitness = {result.fitness:.3g}",
            fontsize=9,
        )
    return ax


def convergence(result: Any, ax: Any = None, *, label: Optional[str] = None) -> Any:
    """Draw the GA's best and mean fitness per generation (the paper's Figure 6 curves).

    Parameters
    ----------
    result : GraspResult
    ax : matplotlib Axes, optional

    Returns
    -------
    matplotlib Axes

    Examples
    --------
    >>> import fcgrasp, fcgrasp.plot
    >>> r = fcgrasp.solve(fcgrasp.shapes.get("square"), seed=1)
    >>> ax = fcgrasp.plot.convergence(r)
    >>> [line.get_label() for line in ax.get_lines()]
    ['best', 'mean']
    """
    ax = _axes(ax)
    history = np.asarray(result.history)
    generations = np.arange(len(history))
    prefix = f"{label}: " if label else ""
    ax.plot(generations, history[:, 0], color="#2980b9", lw=1.8, label=f"{prefix}best")
    ax.plot(generations, history[:, 1], color="#95a5a6", lw=1.2, ls="--", label=f"{prefix}mean")
    ax.set_xlabel("generation")
    ax.set_ylabel(f"fitness ({result.objective})")
    ax.set_title(f"convergence: best {history[-1, 0]:.3g} after {len(history) - 1} generations", fontsize=9)
    ax.legend(fontsize=8)
    return ax


def nguyen(vertices: Any, construction: Any, ax: Any = None, *, title: bool = True) -> Any:
    """Draw Nguyen's construction: the polygon, the parallelograms ``Π12`` and
    ``Π34``, the points ``P12``, ``P34`` and the line between them, the sector ``C``
    (rays from ``P12``), and the back-projections onto the four contacts.

    Parameters
    ----------
    vertices : array-like (n, 2) or Polygon
        The polygon the construction was made on.
    construction : NguyenGrasp
        A result of :func:`fcgrasp.nguyen_grasp`; parts it did not reach are skipped.
    ax : matplotlib Axes, optional

    Returns
    -------
    matplotlib Axes

    Examples
    --------
    >>> import fcgrasp, fcgrasp.plot
    >>> square = [[0, 0], [1, 0], [1, 1], [0, 1]]
    >>> ax = fcgrasp.plot.nguyen(square, fcgrasp.nguyen_grasp(square, [0, 1, 2, 3]))
    >>> ax.figure.savefig("/tmp/nguyen_square.png")
    """
    from ._coerce import core_polygon

    ax = _axes(ax)
    vertices = np.asarray(core_polygon(vertices).vertices)
    closed = np.vstack([vertices, vertices[:1]])
    ax.fill(closed[:, 0], closed[:, 1], color="#dfe7f2", zorder=0)
    ax.plot(closed[:, 0], closed[:, 1], color="#34495e", lw=1.5, zorder=1, label="object")
    g = construction
    for name, color in (("parallelogram12", "#2980b9"), ("parallelogram34", "#8e44ad")):
        para = getattr(g, name)
        if para is not None:
            ring = np.vstack([para, para[:1]])
            ax.fill(ring[:, 0], ring[:, 1], color=color, alpha=0.12, zorder=1)
            ax.plot(ring[:, 0], ring[:, 1], color=color, lw=1, ls="--", zorder=1,
                    label="Π12" if name.endswith("12") else "Π34")
    if g.p12 is not None and g.p34 is not None:
        ax.plot(*np.stack([g.p12, g.p34]).T, color="#c0392b", lw=1.5, zorder=3, label="P12 P34")
        ax.scatter(*np.stack([g.p12, g.p34]).T, color="#c0392b", zorder=4, s=25)
        if g.sector_directions is not None:
            length = 0.5 * float(np.linalg.norm(g.p34 - g.p12))
            for k, d in enumerate(g.sector_directions):
                ax.plot(*np.stack([g.p12, g.p12 + length * d]).T, color="#e67e22", lw=1, zorder=2,
                        label="sector C" if k == 0 else None)
    if g.contacts is not None:
        for k, c in enumerate(g.contacts):
            origin = g.p12 if k < 2 else g.p34
            ax.plot(*np.stack([origin, c]).T, color="#7f8c8d", lw=0.8, ls=":", zorder=2,
                    label="back-projection" if k == 0 else None)
        ax.scatter(g.contacts[:, 0], g.contacts[:, 1], color="#27ae60", zorder=5, s=40, label="contacts")
    ax.set_aspect("equal")
    ax.legend(loc="best", fontsize="small")
    if title:
        e = g.edges.tolist()
        if g.ok:
            ax.set_title(f"Nguyen ({e[0]}, {e[1]} | {e[2]}, {e[3]}): depth {g.depth:.3g}, epsilon {g.epsilon:.3g}")
        else:
            ax.set_title(f"Nguyen ({e[0]}, {e[1]} | {e[2]}, {e[3]}): fails at step {g.failed_step}")
    return ax
