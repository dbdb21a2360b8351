"""Pictures of grasps: the polygon with contacts, friction cones, forces, centroid and focus; GA convergence curves; the paper's Figure 6."""

from __future__ import annotations

import math
from typing import Any, Optional, Sequence

import numpy as np

__all__ = ["grasp", "convergence", "figure6", "nguyen", "antipodal"]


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


_LEGEND_ORDER = ("object", "friction cone", "equilibrium forces", "contacts", "centroid", "focus")


def _background(ax: Any, background: Any) -> bool:
    """Draw an image under the grasp; True when one was drawn."""
    if background is None:
        return False
    image = getattr(background, "image", background)
    image = np.asarray(image)
    if image.ndim not in (2, 3):
        raise ValueError(f"background must be an (h, w) or (h, w, 3|4) image, got shape {image.shape}")
    h, w = image.shape[:2]
    extent = getattr(background, "extent", (0.0, float(w), 0.0, float(h)))
    ax.imshow(image, cmap="gray", vmin=0, vmax=255, extent=extent, origin="upper", zorder=-1, interpolation="nearest")
    return True


def _finger_numbers(ax: Any, contacts: np.ndarray, normals: np.ndarray, rho: float, color: str) -> None:
    """Number the fingers just outside the boundary; fingers at (almost) the same
    point share one label, e.g. ``2,3``."""
    done: list[int] = []
    for k in range(len(contacts)):
        if k in done:
            continue
        group = [j for j in range(len(contacts)) if j not in done and np.linalg.norm(contacts[j] - contacts[k]) < 0.02 * rho]
        done.extend(group)
        where = contacts[k] - 0.11 * rho * normals[k]
        from matplotlib import patheffects

        ax.text(*where, ",".join(str(j) for j in group), ha="center", va="center", fontsize=8,
                color=color, zorder=7, path_effects=[patheffects.withStroke(linewidth=2.5, foreground="white")])



def _fitness(result: Any) -> float:
    """The run's fitness for a solve result; the paper's fitness for an analysis."""
    return result.fitness if hasattr(result, "history") else result.paper_fitness

def grasp(
    result: Any,
    ax: Any = None,
    *,
    cone_length: Optional[float] = None,
    title: Any = True,
    legend: bool = True,
    background: Any = None,
    regions: Any = False,
    holes: Any = None,
) -> Any:
    """Draw a grasp: polygon, contacts, friction cones, equilibrium forces (arrows),
    centroid and focus, with a legend and the key numbers in the title.

    Parameters
    ----------
    result : GraspResult, GraspAnalysis or fcgrasp.io.ResultRecord
    ax : matplotlib Axes, optional
        Drawn into a new figure when omitted.
    cone_length : float, optional
        Length of the drawn friction-cone edges (default ``0.25 rho``).
    title : bool or str
        True: the key numbers; a string: that title; False: none.
    legend : bool
        Draw the legend (below the axes, clear of the object).
    background : ImageOutline or image array, optional
        An image drawn under the grasp, in the polygon's pixel coordinates (y up),
        e.g. the :class:`fcgrasp.ImageOutline` the polygon came from.
    regions : bool or ContactRegions
        True: draw the grasp's independent contact regions
        (:func:`fcgrasp.contact_regions`, uniform) as thick segments along the edges;
        or the :class:`fcgrasp.ContactRegions` to draw.
    holes : list of array-like (m, 2) or Polygon, optional
        The part's hole rings, drawn cut out of it; a :class:`fcgrasp.Polygon` gives
        its ``holes``. Default: the result's own ``holes``.

    Returns
    -------
    matplotlib Axes

    Examples
    --------
    >>> import fcgrasp, fcgrasp.plot
    >>> ring = fcgrasp.Polygon([[0, 0], [6, 0], [6, 6], [0, 6]], holes=[[[2, 2], [4, 2], [4, 4], [2, 4]]])
    >>> ax = fcgrasp.plot.grasp(fcgrasp.analyze(ring, [[3, 2], [4, 3], [2, 3.5]]))
    >>> r = fcgrasp.solve(fcgrasp.shapes.get("l_shape"), seed=1)
    >>> ax = fcgrasp.plot.grasp(r)
    >>> ax.figure.savefig("/tmp/l_shape_grasp.png")
    >>> ax = fcgrasp.plot.grasp(r, regions=True)
    """
    ax = _axes(ax)
    vertices = np.asarray(result.vertices)
    closed = np.vstack([vertices, vertices[:1]])
    rho = float(result.rho)
    length = 0.25 * rho if cone_length is None else float(cone_length)
    on_image = _background(ax, background)
    if on_image:
        ax.fill(closed[:, 0], closed[:, 1], color="#4fc3f7", alpha=0.25, zorder=0)
        ax.plot(closed[:, 0], closed[:, 1], color="#03a9f4", lw=1.8, zorder=1, label="object")
    else:
        ax.fill(closed[:, 0], closed[:, 1], color="#dfe7f2", zorder=0)
        ax.plot(closed[:, 0], closed[:, 1], color="#34495e", lw=1.5, zorder=1, label="object")
    if holes is None:
        holes = getattr(result, "holes", ())
    rings = getattr(holes, "holes", holes)
    for ring in rings:
        ring = np.asarray(ring, dtype=float)
        loop = np.vstack([ring, ring[:1]])
        if not on_image:
            ax.fill(loop[:, 0], loop[:, 1], color=ax.get_facecolor(), zorder=0.5)
        ax.plot(loop[:, 0], loop[:, 1], color="#03a9f4" if on_image else "#34495e", lw=1.5, zorder=1)
    contacts, normals = np.asarray(result.contacts), np.asarray(result.normals)
    half_angle = math.atan(result.mu)
    cone = "#ffb74d" if on_image else "#e67e22"
    for k, (p, n) in enumerate(zip(contacts, normals)):
        for sign in (1, -1):
            c, s = math.cos(sign * half_angle), math.sin(sign * half_angle)
            edge = np.array([c * n[0] - s * n[1], s * n[0] + c * n[1]])
            ax.plot(*np.stack([p, p + length * edge]).T, color=cone, lw=1.2, zorder=2,
                    label="friction cone" if k == 0 and sign == 1 else None)
    forces = np.asarray(result.forces)
    if np.all(np.isfinite(forces)):
        biggest = max(np.linalg.norm(forces, axis=1).max(), 1e-300)
        scale = 0.4 * rho / biggest
        for p, f in zip(contacts, forces):
            if np.linalg.norm(f) > 1e-9 * biggest:
                ax.annotate("", xy=p + scale * f, xytext=p,
                            arrowprops=dict(arrowstyle="-|>", color="#c0392b", lw=1.8), zorder=4)
        ax.plot([], [], color="#c0392b", lw=1.8, label="equilibrium forces")
    _finger_numbers(ax, contacts, normals, rho, "#2c3e50")
    ax.scatter(contacts[:, 0], contacts[:, 1], s=60, color="#2c3e50", edgecolor="white", linewidth=0.8,
               zorder=5, label="contacts")
    centroid = np.asarray(result.centroid)
    ax.scatter(*centroid, marker="+", s=140, linewidth=2, color="#27ae60", zorder=6, label="centroid")
    # Room around the object for the cones and arrows, whatever was drawn.
    lo, hi = vertices.min(axis=0), vertices.max(axis=0)
    pad = 0.12 * float(np.max(hi - lo))
    if result.focus is not None:
        focus = np.asarray(result.focus)
        visible = bool(np.all(focus >= lo - pad) and np.all(focus <= hi + pad))
        ax.scatter(*focus, marker="x", s=80, linewidth=2, color="#8e44ad", zorder=6,
                   label="focus" if visible else "focus (off the plot)")
    ax.set_aspect("equal")
    if on_image:
        h, w = np.asarray(getattr(background, "image", background)).shape[:2]
        ax.set_xlim(max(lo[0] - pad, 0), min(hi[0] + pad, w))
        ax.set_ylim(max(lo[1] - pad, 0), min(hi[1] + pad, h))
    else:
        ax.set_xlim(lo[0] - pad, hi[0] + pad)
        ax.set_ylim(lo[1] - pad, hi[1] + pad)
    if regions is not False and regions is not None:
        _draw_regions(ax, result, regions)
    if legend:
        handles, labels = ax.get_legend_handles_labels()
        order = sorted(range(len(labels)), key=lambda i: _LEGEND_ORDER.index(labels[i]) if labels[i] in _LEGEND_ORDER else 99)
        ax.legend([handles[i] for i in order], [labels[i] for i in order], loc="upper center",
                  bbox_to_anchor=(0.5, -0.07), ncol=3, fontsize=8, frameon=False)
    if isinstance(title, str):
        ax.set_title(title, fontsize=9)
    elif title:
        closure = "force closure" if result.force_closure else "NOT force closure"
        ax.set_title(
            f"{result.n_fingers} fingers, mu = {result.mu:g}: {closure}\n"
            f"epsilon = {result.epsilon:.4g}, required friction = {result.required_friction:.3g}, "
            f"fitness = {_fitness(result):.3g}",
            fontsize=9,
        )
    return ax


def convergence(result: Any, ax: Any = None, *, label: Optional[str] = None, title: Any = True) -> Any:
    """Draw the GA's best and mean fitness per generation (the paper's Figure 6 curves).

    The y axis is logarithmic down to 1e-4 and linear below it (``symlog``), so that
    the best fitness, which falls to near 0, stays visible under the population mean.

    Parameters
    ----------
    result : GraspResult or fcgrasp.io.ResultRecord
    ax : matplotlib Axes, optional
    label : str, optional
        Prefix of the curves' legend labels.
    title : bool or str
        True: the final best fitness; a string: that title; False: none.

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
    history = np.asarray(result.history, dtype=float)
    generations = np.arange(len(history))
    prefix = f"{label}: " if label else ""
    ax.plot(generations, history[:, 0], color="#2980b9", lw=1.8, label=f"{prefix}best")
    ax.plot(generations, history[:, 1], color="#95a5a6", lw=1.2, ls="--", label=f"{prefix}mean")
    finite = history[np.isfinite(history)]
    if finite.size and finite.min() >= 0:
        ax.set_yscale("symlog", linthresh=1e-4, linscale=0.5)
        ax.set_ylim(0, max(2.0 * finite.max(), 1e-3))
    ax.set_xlim(0, max(len(history) - 1, 1))
    ax.grid(True, which="major", color="#e5e8ec", lw=0.6)
    ax.set_xlabel("generation")
    ax.set_ylabel(f"fitness ({result.objective}, lower is better)")
    if isinstance(title, str):
        ax.set_title(title, fontsize=9)
    elif title:
        ax.set_title(f"convergence: best {history[-1, 0]:.3g} after {len(history) - 1} generations", fontsize=9)
    ax.legend(fontsize=8, loc="upper right")
    return ax


def figure6(results: Sequence[Any], names: Optional[Sequence[str]] = None) -> Any:
    """The paper's Figure 6 for several shapes: for shape ``i``, panel (a), (c), ...
    shows the GA's convergence and panel (b), (d), ... the optimal grasp points.

    Shapes are columns: convergence on top, the grasp below, one legend for all.

    Parameters
    ----------
    results : sequence of GraspResult (or ResultRecord)
    names : sequence of str, optional
        Shape names for the panel titles.

    Returns
    -------
    matplotlib Figure

    Examples
    --------
    >>> import fcgrasp, fcgrasp.plot
    >>> g = fcgrasp.shapes.gallery()
    >>> rs = fcgrasp.solve_many([g["square"], g["pentagon"]], seed=1, generations=20)
    >>> fig = fcgrasp.plot.figure6(rs, ["square", "pentagon"])
    >>> len(fig.axes)
    4
    """
    plt = _pyplot()
    n = len(results)
    if n == 0:
        raise ValueError("figure6 needs at least one result")
    names = list(names) if names is not None else [f"shape {i + 1}" for i in range(n)]
    if len(names) != n:
        raise ValueError(f"{len(names)} names for {n} results")
    fig, axes = plt.subplots(2, n, figsize=(3.7 * n, 8.2), squeeze=False,
                             gridspec_kw=dict(height_ratios=[1, 1.25]))
    letters = "abcdefghijklmnopqrstuvwxyz"
    for i, (result, name) in enumerate(zip(results, names)):
        top, bottom = axes[0, i], axes[1, i]
        convergence(result, ax=top, title=f"({letters[(2 * i) % 26]}) {name}: convergence")
        if i:
            top.set_ylabel("")
        top.legend(fontsize=7, loc="upper right")
        closure = "force closure" if result.force_closure else "not force closure"
        grasp(result, ax=bottom, legend=False,
              title=f"({letters[(2 * i + 1) % 26]}) {name}: grasp\nF = {result.fitness:.2g}, "
                    f"eps = {result.epsilon:.3f}, {closure}")
        bottom.tick_params(labelsize=7)
        top.tick_params(labelsize=7)
    handles, labels = [], []
    for ax in axes[1]:
        for h, lab in zip(*ax.get_legend_handles_labels()):
            if lab not in labels:
                handles.append(h)
                labels.append(lab)
    order = sorted(range(len(labels)), key=lambda i: _LEGEND_ORDER.index(labels[i]) if labels[i] in _LEGEND_ORDER else 99)
    fig.legend([handles[i] for i in order], [labels[i] for i in order], loc="lower center",
               ncol=len(labels), fontsize=9, frameon=False)
    mu = results[0].mu
    fig.suptitle(
        f"Force-closure grasps found by the genetic algorithm: {results[0].n_fingers} fingers, mu = {mu:g}, "
        f"{len(np.asarray(results[0].history)) - 1} generations",
        fontsize=11,
    )
    fig.tight_layout(rect=(0, 0.04, 1, 0.97))
    return fig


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


def grasps(
    results: Sequence[Any],
    ax: Any = None,
    *,
    background: Any = None,
    names: Optional[Sequence[str]] = None,
    holes: Optional[Sequence[Any]] = None,
) -> Any:
    """Draw several grasps (e.g. one per part of a photo) on one picture, each as
    :func:`grasp` draws it, with its name next to its centroid.

    Parameters
    ----------
    results : sequence of GraspResult, GraspAnalysis or fcgrasp.io.ResultRecord
    ax : matplotlib Axes, optional
    background : ImageOutline or image array, optional
        The picture under every grasp (see :func:`grasp`); the axes show all of it.
    names : sequence of str, optional
        A label per grasp (default ``part 0``, ``part 1``, ...).
    holes : sequence, optional
        Per grasp, its part's hole rings (or its :class:`fcgrasp.Polygon`), as
        :func:`grasp` takes them.

    Returns
    -------
    matplotlib Axes

    Examples
    --------
    >>> import fcgrasp, fcgrasp.plot
    >>> square = fcgrasp.shapes.get("square")
    >>> rs = [fcgrasp.solve(square, seed=1), fcgrasp.solve(square + [3.0, 0.0], seed=2)]
    >>> ax = fcgrasp.plot.grasps(rs)
    >>> len(ax.texts) >= 2
    True
    """
    ax = _axes(ax)
    results = list(results)
    if not results:
        raise ValueError("grasps needs at least one result")
    names = [f"part {i}" for i in range(len(results))] if names is None else list(names)
    if len(names) != len(results):
        raise ValueError(f"{len(names)} names for {len(results)} results")
    for i, result in enumerate(results):
        grasp(result, ax=ax, title=False, legend=False, background=background if i == 0 else None,
              holes=None if holes is None else holes[i])
        c = np.asarray(result.centroid)
        ax.annotate(names[i], xy=c, xytext=(6, 6), textcoords="offset points", fontsize=8, color="#1b5e20", zorder=7)
    points = np.vstack([np.asarray(r.vertices) for r in results])
    lo, hi = points.min(axis=0), points.max(axis=0)
    pad = 0.08 * float(np.max(hi - lo))
    if background is not None:
        h, w = np.asarray(getattr(background, "image", background)).shape[:2]
        ax.set_xlim(0, w)
        ax.set_ylim(0, h)
    else:
        ax.set_xlim(lo[0] - pad, hi[0] + pad)
        ax.set_ylim(lo[1] - pad, hi[1] + pad)
    closures = sum(bool(r.force_closure) for r in results)
    ax.set_title(f"{len(results)} parts, {closures} grasped with force closure", fontsize=9)
    return ax


def _draw_regions(ax: Any, result: Any, regions: Any) -> None:
    """The independent contact regions as thick segments along the edges."""
    if regions is True:
        from .regions import contact_regions

        regions = contact_regions(np.asarray(result.vertices), np.asarray(result.contacts), mu=float(result.mu))
    ends = np.asarray(regions.ends)
    for i, (a, b) in enumerate(ends):
        if np.all(np.isfinite([a, b])):
            ax.plot([a[0], b[0]], [a[1], b[1]], color="#27ae60", linewidth=6, alpha=0.7, solid_capstyle="butt",
                    zorder=4, label="contact regions" if i == 0 else None)


def antipodal(vertices: Any, grasps: Any, top: int = 10, ax: Any = None, *, title: bool = True) -> Any:
    """Draw the part with the best grasp of each of the ``top`` best regions of
    :func:`fcgrasp.antipodal_grasps` as a jaw line: the segment ``ab`` with a short
    jaw across it at each contact (the pad's width when ``jaw_width > 0``),
    numbered by rank; the best is drawn boldest.

    Parameters
    ----------
    vertices : array-like (n, 2) or Polygon
        The part the regions were computed on.
    grasps : AntipodalGrasps
    top : int
        How many regions to draw (the best first).
    ax : matplotlib Axes, optional

    Returns
    -------
    matplotlib Axes

    Examples
    --------
    >>> import fcgrasp, fcgrasp.plot
    >>> part = [[0, 0], [3, 0], [3, 1], [1, 1], [1, 2], [0, 2]]
    >>> ax = fcgrasp.plot.antipodal(part, fcgrasp.antipodal_grasps(part), top=5)
    >>> ax.figure.savefig("/tmp/antipodal_l.png")
    """
    from ._coerce import core_polygon

    ax = _axes(ax)
    polygon = core_polygon(vertices)
    vertices = np.asarray(polygon.vertices)
    closed = np.vstack([vertices, vertices[:1]])
    ax.fill(closed[:, 0], closed[:, 1], color="#dfe7f2", zorder=0)
    ax.plot(closed[:, 0], closed[:, 1], color="#34495e", lw=1.5, zorder=1, label="object")
    size = float(np.ptp(vertices, axis=0).max())
    half = max(0.5 * float(grasps.jaw_width), 0.04 * size)
    regions = list(grasps)[: max(int(top), 0)]
    colors = ("#c0392b", "#2980b9", "#27ae60", "#8e44ad", "#e67e22", "#16a085", "#d35400", "#2c3e50")
    for rank, region in reversed(list(enumerate(regions))):
        a, b = np.asarray(region.contacts)
        u = (b - a) / max(float(np.linalg.norm(b - a)), 1e-300)
        across = np.array([-u[1], u[0]]) * half
        color = colors[rank % len(colors)]
        width = 2.5 if rank == 0 else 1.2
        edges = tuple(int(e) for e in region.edges)
        label = f"{rank + 1}: edges {edges}, {region.direction}, angle {np.degrees(region.angle):.1f}°"
        ax.plot(*np.stack([a, b]).T, color=color, lw=width, ls="-" if region.direction == "close" else "--",
                zorder=3 + (rank == 0), label=label)
        for p in (a, b):
            ax.plot(*np.stack([p - across, p + across]).T, color=color, lw=width + 1.5, zorder=4,
                    solid_capstyle="butt")
        ax.annotate(str(rank + 1), 0.5 * (a + b), color=color, fontsize="small", ha="center", va="bottom")
    ax.set_aspect("equal")
    ax.legend(loc="best", fontsize="x-small")
    if title:
        limits = "" if grasps.max_opening is None else f", max opening {grasps.max_opening:g}"
        ax.set_title(f"{len(grasps)} antipodal regions, mu = {grasps.mu:g}{limits}; best {len(regions)}")
    return ax
