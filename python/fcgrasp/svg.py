"""Pictures of polygons and grasps without matplotlib: SVG for notebooks (``_repr_svg_``), PNG through matplotlib where installed (``_repr_png_``).

A picture is a :class:`Figure` of panels; each panel holds a few primitives
(polygons, lines, arrows, markers, labels) in data coordinates. The same figure is
written as SVG by this module alone and drawn by matplotlib for PNG, so both show
the same thing. :func:`register` gives a class both reprs in one line:

>>> import fcgrasp
>>> square = fcgrasp.Polygon([[0, 0], [1, 0], [1, 1], [0, 1]])
>>> square._repr_svg_().startswith("<svg")
True
>>> "<polygon" in fcgrasp.svg.svg(fcgrasp.analyze(square, [[0.5, 0], [0.5, 1]]))
True
"""

from __future__ import annotations

import html
import io as _io
import math
from dataclasses import dataclass, field
from typing import Any, Callable, Optional

import numpy as np

__all__ = ["Figure", "Panel", "svg", "png", "figure", "register", "draw_polygon", "draw_grasp", "draw_nguyen",
           "draw_convergence", "draw_generic"]

# The colours of fcgrasp.plot, so that the SVG and the matplotlib pictures agree.
OBJECT_FILL, OBJECT_STROKE = "#dfe7f2", "#34495e"
CONE, FORCE, CONTACT, CENTROID, FOCUS = "#e67e22", "#c0392b", "#2c3e50", "#27ae60", "#8e44ad"
BEST, MEAN, REGION = "#2980b9", "#95a5a6", "#16a085"


@dataclass
class Panel:
    """One drawing area: primitives in data coordinates, drawn to ``width`` x
    ``height`` pixels. ``equal``: one scale for x and y (geometry); otherwise each
    axis is stretched to fit (charts). ``view`` fixes the shown data rectangle
    ``(xmin, ymin, xmax, ymax)``; by default it is the primitives' bounding box plus
    a margin."""

    width: float = 320.0
    height: float = 320.0
    equal: bool = True
    title: str = ""
    view: Optional[tuple[float, float, float, float]] = None
    items: list[tuple[str, dict[str, Any]]] = field(default_factory=list)

    def polygon(self, points: Any, *, fill: str = "none", stroke: str = OBJECT_STROKE, width: float = 1.5,
                opacity: float = 1.0, dash: bool = False, label: str = "") -> None:
        """A closed polygon.

        Examples
        --------
        >>> from fcgrasp.svg import Figure, Panel
        >>> panel = Panel()
        >>> panel.polygon([[0, 0], [1, 0], [1, 1], [0, 1]], fill="#dfe7f2", label="square")
        >>> kind, item = panel.items[0]
        >>> kind, item["points"].shape, item["label"]
        ('polygon', (4, 2), 'square')
        >>> text = Figure([panel]).to_svg()
        >>> text.count("<polygon"), "<title>square</title>" in text
        (1, True)
        """
        self.items.append(("polygon", dict(points=_points(points), fill=fill, stroke=stroke, width=width,
                                           opacity=opacity, dash=dash, label=label)))

    def line(self, points: Any, *, stroke: str = OBJECT_STROKE, width: float = 1.2, dash: bool = False,
             label: str = "") -> None:
        """An open polyline.

        Examples
        --------
        >>> from fcgrasp.svg import Figure, Panel
        >>> panel = Panel()
        >>> panel.line([[0, 0], [1, 1], [2, 0]], dash=True)
        >>> panel.items[0][0], panel.items[0][1]["points"].shape
        ('line', (3, 2))
        >>> text = Figure([panel]).to_svg()
        >>> text.count("<polyline"), text.count('stroke-dasharray="4 3"'), "marker-end" in text
        (1, 1, False)
        """
        self.items.append(("line", dict(points=_points(points), stroke=stroke, width=width, dash=dash, label=label)))

    def arrow(self, start: Any, end: Any, *, stroke: str = FORCE, width: float = 1.8, label: str = "") -> None:
        """A segment with an arrow head at ``end``.

        Examples
        --------
        >>> from fcgrasp.svg import Figure, Panel
        >>> panel = Panel()
        >>> panel.arrow([0, 0], [1, 0])
        >>> panel.arrow([0, 0], [0, 1])
        >>> panel.items[0][1]["points"].tolist()
        [[0.0, 0.0], [1.0, 0.0]]
        >>> Figure([panel]).to_svg().count('marker-end="url(#fcgrasp-head)"')
        2
        """
        self.items.append(("arrow", dict(points=_points([start, end]), stroke=stroke, width=width, label=label)))

    def marker(self, point: Any, shape: str = "dot", *, color: str = CONTACT, size: float = 4.0,
               label: str = "") -> None:
        """A marker of ``size`` pixels: ``"dot"``, ``"plus"`` or ``"cross"``.

        Examples
        --------
        A dot is an SVG circle, a plus or a cross a path (one more path in the SVG is
        the arrow head's, defined once per figure):

        >>> from fcgrasp.svg import Figure, Panel
        >>> panel = Panel()
        >>> panel.marker([0, 0])
        >>> panel.marker([1, 1], "plus", size=6)
        >>> panel.marker([1, 0], "cross")
        >>> [item["shape"] for _, item in panel.items]
        ['dot', 'plus', 'cross']
        >>> text = Figure([panel]).to_svg()
        >>> text.count("<circle"), text.count("<path")
        (1, 3)
        """
        self.items.append(("marker", dict(points=_points([point]), shape=shape, color=color, size=size, label=label)))

    def text(self, point: Any, text: str, *, color: str = CONTACT, size: float = 10.0) -> None:
        """A label centred on ``point``.

        Examples
        --------
        >>> from fcgrasp.svg import Figure, Panel
        >>> panel = Panel()
        >>> panel.text([0.5, 0.5], "A & B")
        >>> text = Figure([panel]).to_svg()
        >>> "A &amp; B</text>" in text, text.count('text-anchor="middle"')
        (True, 1)
        """
        self.items.append(("text", dict(points=_points([point]), text=text, color=color, size=size)))

    def bounds(self) -> tuple[float, float, float, float]:
        """The data rectangle shown: ``view``, or the primitives' box with a margin.

        Examples
        --------
        The unit square with the margin of an ``equal`` panel, 6% of its span; a
        chart (``equal=False``) has none; ``view`` wins:

        >>> from fcgrasp.svg import Panel
        >>> square = [[0, 0], [1, 0], [1, 1], [0, 1]]
        >>> panel = Panel()
        >>> panel.polygon(square)
        >>> tuple(round(v, 6) for v in panel.bounds())
        (-0.06, -0.06, 1.06, 1.06)
        >>> chart = Panel(equal=False)
        >>> chart.polygon(square)
        >>> chart.bounds()
        (0.0, 0.0, 1.0, 1.0)
        >>> Panel(view=(0, 0, 2, 1)).bounds()
        (0, 0, 2, 1)
        """
        if self.view is not None:
            return self.view
        pts = [item["points"] for _, item in self.items]
        allp = np.vstack(pts) if pts else np.zeros((1, 2))
        allp = allp[np.all(np.isfinite(allp), axis=1)]
        if len(allp) == 0:
            allp = np.zeros((1, 2))
        lo, hi = allp.min(axis=0), allp.max(axis=0)
        span = float(np.max(hi - lo)) or 1.0
        pad = 0.06 * span if self.equal else 0.0
        return (float(lo[0] - pad), float(lo[1] - pad), float(hi[0] + pad), float(hi[1] + pad))

    def transform(self) -> Callable[[np.ndarray], np.ndarray]:
        """Data coordinates to pixels of this panel (y down), centred.

        Examples
        --------
        A 100 x 100 panel showing the unit square keeps 4 pixels each side, so the
        scale is 92 pixels per unit and y is flipped:

        >>> import numpy as np
        >>> from fcgrasp.svg import Panel
        >>> to_px = Panel(width=100, height=100, view=(0, 0, 1, 1)).transform()
        >>> to_px(np.array([[0, 0], [1, 1], [0.5, 0.5]])).tolist()
        [[4.0, 96.0], [96.0, 4.0], [50.0, 50.0]]
        """
        x0, y0, x1, y1 = self.bounds()
        w, h = max(x1 - x0, 1e-300), max(y1 - y0, 1e-300)
        inner_w, inner_h = self.width - 8.0, self.height - 8.0 - (16.0 if self.title else 0.0)
        top = 4.0 + (16.0 if self.title else 0.0)
        if self.equal:
            sx = sy = min(inner_w / w, inner_h / h)
        else:
            sx, sy = inner_w / w, inner_h / h
        ox = 4.0 + (inner_w - sx * w) / 2.0
        oy = top + (inner_h - sy * h) / 2.0

        def to_px(p: np.ndarray) -> np.ndarray:
            p = np.asarray(p, dtype=float)
            return np.column_stack([ox + (p[:, 0] - x0) * sx, oy + (y1 - p[:, 1]) * sy])

        to_px.scale = (sx, sy, ox, oy, x0, y1)  # type: ignore[attr-defined]
        return to_px


@dataclass
class Figure:
    """Panels side by side, with an optional caption line under them."""

    panels: list[Panel] = field(default_factory=list)
    caption: str = ""

    def to_svg(self) -> str:
        """The figure as a standalone SVG document (a string).

        Examples
        --------
        Panels side by side: the widths add up, the height is the tallest panel's
        plus 18 pixels for the caption:

        >>> from fcgrasp.svg import Figure, Panel
        >>> text = Figure([Panel(width=100, height=80), Panel(width=50, height=60)], caption="two").to_svg()
        >>> text.startswith('<svg xmlns="http://www.w3.org/2000/svg" width="150" height="98" ')
        True
        >>> text.endswith("</svg>")
        True
        >>> text.count('<g transform="translate('), ">two</text>" in text
        (2, True)
        """
        width = sum(p.width for p in self.panels)
        height = max((p.height for p in self.panels), default=0.0) + (18.0 if self.caption else 0.0)
        out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width:.0f}" height="{height:.0f}" '
               f'viewBox="0 0 {width:.0f} {height:.0f}" font-family="sans-serif">',
               '<defs><marker id="fcgrasp-head" viewBox="0 0 10 10" refX="9" refY="5" markerWidth="6" '
               'markerHeight="6" orient="auto-start-reverse"><path d="M0,0 L10,5 L0,10 z" '
               'fill="context-stroke"/></marker></defs>']
        left = 0.0
        for panel in self.panels:
            out.append(f'<g transform="translate({left:.1f},0)">')
            out.extend(_panel_svg(panel))
            out.append("</g>")
            left += panel.width
        if self.caption:
            out.append(f'<text x="{width / 2:.1f}" y="{height - 5:.1f}" font-size="11" text-anchor="middle" '
                       f'fill="{CONTACT}">{html.escape(self.caption)}</text>')
        out.append("</svg>")
        return "\n".join(out)

    def to_png(self, dpi: int = 100) -> Optional[bytes]:
        """The figure drawn by matplotlib as PNG bytes; None without matplotlib.

        Examples
        --------
        At ``dpi=100`` a 200 x 100 panel is a 200 x 100 pixel image (the width and
        height in the PNG header, bytes 16-24):

        >>> from fcgrasp.svg import Figure, Panel
        >>> panel = Panel(width=200, height=100)
        >>> panel.polygon([[0, 0], [2, 0], [2, 1], [0, 1]])
        >>> data = Figure([panel]).to_png(dpi=100)
        >>> data[:8] == bytes([137, 80, 78, 71, 13, 10, 26, 10])  # the PNG signature
        True
        >>> int.from_bytes(data[16:20], "big"), int.from_bytes(data[20:24], "big")
        (200, 100)
        """
        try:
            import matplotlib

            matplotlib.use("Agg", force=False)
            from matplotlib.figure import Figure as MplFigure
        except ImportError:
            return None
        width = sum(p.width for p in self.panels) / dpi
        height = (max((p.height for p in self.panels), default=0.0) + (18.0 if self.caption else 0.0)) / dpi
        fig = MplFigure(figsize=(max(width, 0.5), max(height, 0.5)), dpi=dpi)
        axes = fig.subplots(1, len(self.panels), squeeze=False,
                            gridspec_kw=dict(width_ratios=[p.width for p in self.panels]))[0]
        for ax, panel in zip(axes, self.panels):
            _panel_mpl(ax, panel)
        if self.caption:
            fig.text(0.5, 0.01, self.caption, ha="center", va="bottom", fontsize=8, color=CONTACT)
        fig.tight_layout(rect=(0, 0.06 if self.caption else 0, 1, 1))
        buffer = _io.BytesIO()
        fig.savefig(buffer, format="png", dpi=dpi)
        return buffer.getvalue()


def _points(points: Any) -> np.ndarray:
    return np.asarray(points, dtype=float).reshape(-1, 2)


def _fmt(points: np.ndarray) -> str:
    return " ".join(f"{x:.2f},{y:.2f}" for x, y in points)


def _panel_svg(panel: Panel) -> list[str]:
    to_px = panel.transform()
    sx, sy, ox, oy, x0, y1 = to_px.scale  # type: ignore[attr-defined]
    out = [f'<rect width="{panel.width:.0f}" height="{panel.height:.0f}" fill="white"/>']
    if panel.title:
        out.append(f'<text x="{panel.width / 2:.1f}" y="14" font-size="11" text-anchor="middle" '
                   f'fill="{CONTACT}">{html.escape(panel.title)}</text>')
    x_min, y_min, x_max, y_max = panel.bounds()
    clip = np.array([[x_min, y_max], [x_max, y_min]])
    (cx0, cy0), (cx1, cy1) = to_px(clip)
    out.append(f'<svg x="{cx0:.2f}" y="{cy0:.2f}" width="{cx1 - cx0:.2f}" height="{cy1 - cy0:.2f}" '
               f'viewBox="{cx0:.2f} {cy0:.2f} {cx1 - cx0:.2f} {cy1 - cy0:.2f}" overflow="hidden">')
    for kind, item in panel.items:
        px = to_px(item["points"])
        if not np.all(np.isfinite(px)):
            continue
        title = f"<title>{html.escape(item['label'])}</title>" if item.get("label") else ""
        if kind == "polygon":
            dash = ' stroke-dasharray="4 3"' if item["dash"] else ""
            out.append(f'<polygon points="{_fmt(px)}" fill="{item["fill"]}" fill-opacity="{item["opacity"]:g}" '
                       f'stroke="{item["stroke"]}" stroke-width="{item["width"]:g}" stroke-linejoin="round"'
                       f'{dash}>{title}</polygon>')
        elif kind == "line":
            dash = ' stroke-dasharray="4 3"' if item["dash"] else ""
            out.append(f'<polyline points="{_fmt(px)}" fill="none" stroke="{item["stroke"]}" '
                       f'stroke-width="{item["width"]:g}"{dash}>{title}</polyline>')
        elif kind == "arrow":
            out.append(f'<polyline points="{_fmt(px)}" fill="none" stroke="{item["stroke"]}" '
                       f'stroke-width="{item["width"]:g}" marker-end="url(#fcgrasp-head)">{title}</polyline>')
        elif kind == "marker":
            (x, y), r, color = px[0], item["size"], item["color"]
            if item["shape"] == "dot":
                out.append(f'<circle cx="{x:.2f}" cy="{y:.2f}" r="{r:g}" fill="{color}" stroke="white" '
                           f'stroke-width="1">{title}</circle>')
            else:
                d = (f"M{x - r:.2f},{y:.2f}H{x + r:.2f}M{x:.2f},{y - r:.2f}V{y + r:.2f}" if item["shape"] == "plus"
                     else f"M{x - r:.2f},{y - r:.2f}L{x + r:.2f},{y + r:.2f}M{x - r:.2f},{y + r:.2f}L{x + r:.2f},{y - r:.2f}")
                out.append(f'<path d="{d}" stroke="{color}" stroke-width="2" fill="none">{title}</path>')
        elif kind == "text":
            (x, y) = px[0]
            out.append(f'<text x="{x:.2f}" y="{y + item["size"] * 0.35:.2f}" font-size="{item["size"]:g}" '
                       f'text-anchor="middle" fill="{item["color"]}" stroke="white" stroke-width="2.5" '
                       f'paint-order="stroke">{html.escape(item["text"])}</text>')
    out.append("</svg>")
    return out


def _panel_mpl(ax: Any, panel: Panel) -> None:
    from matplotlib.patches import Polygon as MplPolygon

    for kind, item in panel.items:
        p = item["points"]
        if not np.all(np.isfinite(p)):
            continue
        if kind == "polygon":
            ax.add_patch(MplPolygon(p, closed=True, facecolor="none" if item["fill"] == "none" else item["fill"],
                                    alpha=None, edgecolor=item["stroke"], lw=item["width"] * 0.75,
                                    ls="--" if item["dash"] else "-"))
            if item["fill"] != "none" and item["opacity"] < 1:
                ax.patches[-1].set_facecolor((*_rgb(item["fill"]), item["opacity"]))
        elif kind == "line":
            ax.plot(p[:, 0], p[:, 1], color=item["stroke"], lw=item["width"] * 0.75, ls="--" if item["dash"] else "-")
        elif kind == "arrow":
            ax.annotate("", xy=p[1], xytext=p[0], arrowprops=dict(arrowstyle="-|>", color=item["stroke"],
                                                                   lw=item["width"] * 0.75))
        elif kind == "marker":
            shape = {"dot": "o", "plus": "+", "cross": "x"}[item["shape"]]
            ax.plot(p[0, 0], p[0, 1], marker=shape, ms=item["size"] * 1.5, color=item["color"], mec="white"
                    if shape == "o" else item["color"], mew=0.8 if shape == "o" else 2, ls="none")
        elif kind == "text":
            ax.text(p[0, 0], p[0, 1], item["text"], ha="center", va="center", fontsize=item["size"] * 0.75,
                    color=item["color"])
    x0, y0, x1, y1 = panel.bounds()
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    if panel.equal:
        ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    if panel.title:
        ax.set_title(panel.title, fontsize=8)


def _rgb(color: str) -> tuple[float, float, float]:
    return (int(color[1:3], 16) / 255, int(color[3:5], 16) / 255, int(color[5:7], 16) / 255)


# ---------------------------------------------------------------------------------
# What each kind of result draws.


def draw_polygon(panel: Panel, vertices: Any, holes: Any = ()) -> None:
    """The object: filled polygon with its outline, and its holes (filled with the
    background) with theirs.

    Examples
    --------
    >>> from fcgrasp.svg import Figure, Panel, draw_polygon
    >>> panel = Panel()
    >>> draw_polygon(panel, [[0, 0], [4, 0], [4, 4], [0, 4]], holes=[[[1, 1], [1, 3], [3, 3], [3, 1]]])
    >>> [(kind, item["label"], item["fill"]) for kind, item in panel.items]
    [('polygon', 'object', '#dfe7f2'), ('polygon', 'hole 0', '#ffffff')]
    >>> Figure([panel]).to_svg().count("<polygon")
    2
    """
    panel.polygon(vertices, fill=OBJECT_FILL, stroke=OBJECT_STROKE, label="object")
    for k, hole in enumerate(holes):
        panel.polygon(hole, fill="#ffffff", stroke=OBJECT_STROKE, label=f"hole {k}")


def _cone_edges(normal: np.ndarray, mu: float) -> list[np.ndarray]:
    half = math.atan(mu)
    out = []
    for sign in (1, -1):
        c, s = math.cos(sign * half), math.sin(sign * half)
        out.append(np.array([c * normal[0] - s * normal[1], s * normal[0] + c * normal[1]]))
    return out


def draw_grasp(panel: Panel, result: Any, *, numbers: bool = True) -> None:
    """Contacts (numbered from 1), friction cones (``0.25 rho`` long), equilibrium
    forces (arrows, the largest ``0.4 rho``), centroid (+) and focus (x), from the
    attributes ``contacts normals mu forces centroid focus rho`` that are present.

    Examples
    --------
    Two fingers pinching a square across: per contact a cone, a force arrow (the
    two forces are equal and opposite, so neither is zero), a dot and its number;
    then the centroid. Two opposite forces have no focus, so no cross:

    >>> import collections, fcgrasp
    >>> from fcgrasp.svg import Panel, draw_grasp
    >>> a = fcgrasp.analyze([[0, 0], [1, 0], [1, 1], [0, 1]], [[0.5, 0], [0.5, 1]], mu=0.3)
    >>> panel = Panel()
    >>> draw_grasp(panel, a)
    >>> sorted(collections.Counter(kind for kind, _ in panel.items).items())
    [('arrow', 2), ('line', 2), ('marker', 3), ('text', 2)]
    >>> [item["shape"] for kind, item in panel.items if kind == "marker"]
    ['dot', 'dot', 'plus']
    """
    contacts = _attr_array(result, "contacts")
    if contacts is None:
        return
    normals = _attr_array(result, "normals")
    rho = float(getattr(result, "rho", 0.0) or 0.0) or _span(contacts)
    mu = getattr(result, "mu", None)
    if normals is not None and mu is not None and np.isfinite(mu):
        for k, (p, n) in enumerate(zip(contacts, normals)):
            edges = _cone_edges(n, float(mu))
            panel.line([p + 0.25 * rho * edges[0], p, p + 0.25 * rho * edges[1]], stroke=CONE,
                       label=f"friction cone {k + 1} (mu = {float(mu):g})")
    forces = _attr_array(result, "forces")
    if forces is not None and len(forces) == len(contacts) and np.all(np.isfinite(forces)):
        biggest = max(float(np.linalg.norm(forces, axis=1).max()), 1e-300)
        for k, (p, f) in enumerate(zip(contacts, forces)):
            if np.linalg.norm(f) > 1e-9 * biggest:
                panel.arrow(p, p + 0.4 * rho / biggest * f, label=f"equilibrium force {k + 1}")
    for k, p in enumerate(contacts):
        panel.marker(p, "dot", color=CONTACT, label=f"contact {k + 1}: ({p[0]:.4g}, {p[1]:.4g})")
        if numbers and normals is not None:
            panel.text(p - 0.12 * rho * normals[k], str(k + 1))
    centroid = _attr_array(result, "centroid")
    if centroid is not None:
        panel.marker(centroid[0], "plus", color=CENTROID, size=6, label="centroid")
    focus = _attr_array(result, "focus")
    if focus is not None and np.all(np.isfinite(focus)):
        panel.marker(focus[0], "cross", color=FOCUS, size=5, label="focus")


def draw_nguyen(panel: Panel, g: Any) -> None:
    """Nguyen's construction: the parallelograms, ``P12 P34``, the sector ``C`` and
    the back-projections onto the contacts, with each contact's edge as a short
    segment (the result does not carry the polygon).

    Examples
    --------
    On the square's four edges: the two parallelograms; a line for each of the 4
    contact edges, for ``P12 P34``, for the 2 rays of ``C`` and for the 4
    back-projections (11); and dots at ``P12``, ``P34`` and the 4 contacts (6):

    >>> import collections, fcgrasp
    >>> from fcgrasp.svg import Figure, Panel, draw_nguyen
    >>> g = fcgrasp.nguyen_grasp([[0, 0], [1, 0], [1, 1], [0, 1]], [0, 1, 2, 3])
    >>> panel = Panel()
    >>> draw_nguyen(panel, g)
    >>> sorted(collections.Counter(kind for kind, _ in panel.items).items())
    [('line', 11), ('marker', 6), ('polygon', 2)]
    >>> Figure([panel]).to_svg().count("<circle")
    6
    """
    for name, color in (("parallelogram12", BEST), ("parallelogram34", FOCUS)):
        para = getattr(g, name, None)
        if para is not None:
            panel.polygon(para, fill=color, stroke=color, width=1, opacity=0.12, dash=True,
                          label="Π12" if name.endswith("12") else "Π34")
    p12, p34 = getattr(g, "p12", None), getattr(g, "p34", None)
    contacts, normals = _attr_array(g, "contacts"), _attr_array(g, "normals")
    scale = _span(np.vstack([a for a in (contacts, _attr_array(g, "parallelogram12"),
                                         _attr_array(g, "parallelogram34")) if a is not None] or [np.zeros((1, 2))]))
    if contacts is not None and normals is not None:
        for c, n in zip(contacts, normals):
            tangent = np.array([-n[1], n[0]])
            panel.line([c - 0.2 * scale * tangent, c + 0.2 * scale * tangent], stroke=OBJECT_STROKE, width=2.5,
                       label="contact edge")
    if p12 is not None and p34 is not None:
        panel.line([p12, p34], stroke=FORCE, width=1.5, label="P12 P34")
        directions = getattr(g, "sector_directions", None)
        if directions is not None:
            length = 0.5 * float(np.linalg.norm(np.asarray(p34) - np.asarray(p12)))
            for d in np.asarray(directions):
                panel.line([p12, np.asarray(p12) + length * d], stroke=CONE, width=1, label="sector C")
        if contacts is not None:
            for k, c in enumerate(contacts):
                panel.line([p12 if k < 2 else p34, c], stroke=MEAN, width=1, dash=True, label="back-projection")
        panel.marker(p12, "dot", color=FORCE, size=3, label="P12")
        panel.marker(p34, "dot", color=FORCE, size=3, label="P34")
    if contacts is not None:
        for k, c in enumerate(contacts):
            panel.marker(c, "dot", color=CENTROID, label=f"contact {k + 1}")


def draw_convergence(panel: Panel, history: Any) -> None:
    """The GA's best (solid) and mean (dashed) fitness per generation, log scale
    from 1e-4 up (values below drawn at 1e-4).

    Examples
    --------
    Three generations with fitness up to 2: the frame, a grid line at each of the
    decades 1e-3 to 1e0 inside the chart's range (1e-4 to about 2.5), and the
    mean and best curves:

    >>> from fcgrasp.svg import Panel, draw_convergence
    >>> panel = Panel()
    >>> draw_convergence(panel, [[1.0, 2.0], [0.1, 1.0], [0.01, 0.5]])
    >>> [kind for kind, _ in panel.items]
    ['polygon', 'line', 'line', 'line', 'line', 'line', 'line']
    >>> panel.items[-1][1]["label"], panel.equal
    ('best fitness: 0.01 after 2 generations', False)

    An empty history draws nothing:

    >>> empty = Panel()
    >>> draw_convergence(empty, [])
    >>> empty.items
    []
    """
    h = np.asarray(history, dtype=float)
    if h.ndim != 2 or len(h) == 0:
        return
    g = np.arange(len(h), dtype=float)
    top = float(np.nanmax(h[np.isfinite(h)])) if np.any(np.isfinite(h)) else 1.0
    lo, hi = -4.0, math.log10(max(top, 1e-3)) + 0.1
    y = (np.log10(np.clip(np.where(np.isfinite(h), h, top), 1e-4, None)) - lo) / (hi - lo)
    x = g / max(len(h) - 1, 1)
    panel.view = (-0.02, -0.04, 1.02, 1.04)
    panel.equal = False
    panel.polygon([[0, 0], [1, 0], [1, 1], [0, 1]], stroke="#cfd6dd", width=1)
    for decade in range(-3, math.ceil(hi)):
        yy = (decade - lo) / (hi - lo)
        if 0 < yy < 1:
            panel.line([[0, yy], [1, yy]], stroke="#eceff2", width=1, label=f"fitness 1e{decade}")
    panel.line(np.column_stack([x, y[:, 1]]), stroke=MEAN, width=1.2, dash=True, label="mean fitness")
    panel.line(np.column_stack([x, y[:, 0]]), stroke=BEST, width=1.8,
               label=f"best fitness: {h[-1, 0]:.3g} after {len(h) - 1} generations")


def draw_generic(panel: Panel, obj: Any) -> None:
    """What any result with the usual attributes shows: its polygon (``vertices``),
    ``regions`` (a sequence of (m, 2) boundary pieces, drawn thick), and its grasp
    (``contacts``, ``normals``, ``mu``, ``forces``, ``centroid``, ``focus``) or, for
    a sequence of grasps (``contacts`` of shape (B, k, 2)), each grasp's contacts
    joined by a line.

    Examples
    --------
    Any object with those attributes: the polygon, one region (a line), and two
    grasps of two contacts (a line and two dots each):

    >>> import collections
    >>> from types import SimpleNamespace
    >>> from fcgrasp.svg import Figure, Panel, draw_generic
    >>> grasps = SimpleNamespace(vertices=[[0, 0], [1, 0], [1, 1], [0, 1]], regions=[[[0.25, 0], [0.75, 0]]],
    ...                          contacts=[[[0.5, 0], [0.5, 1]], [[0, 0.5], [1, 0.5]]])
    >>> panel = Panel()
    >>> draw_generic(panel, grasps)
    >>> sorted(collections.Counter(kind for kind, _ in panel.items).items())
    [('line', 3), ('marker', 4), ('polygon', 1)]
    >>> Figure([panel]).to_svg().count("<circle")
    4
    """
    vertices = _attr_array(obj, "vertices")
    if vertices is not None:
        draw_polygon(panel, vertices)
    for piece in getattr(obj, "regions", None) or []:
        panel.line(piece, stroke=REGION, width=4, label="contact region")
    contacts = getattr(obj, "contacts", None)
    if contacts is not None and np.ndim(contacts) == 3:
        for grasp in np.asarray(contacts, dtype=float)[:50]:
            panel.line(grasp, stroke=FORCE, width=0.8, label="grasp")
            for p in grasp:
                panel.marker(p, "dot", color=CONTACT, size=2.5)
    else:
        draw_grasp(panel, obj)


# ---------------------------------------------------------------------------------
# Which figure a result makes.


def _polygon_figure(p: Any) -> Figure:
    holes = list(getattr(p, "holes", ()))
    with_holes = f", {len(holes)} hole{'s' if len(holes) > 1 else ''}" if holes else ""
    panel = Panel(title=f"{p.n_edges} edges{with_holes}, area {p.area:.4g}")
    draw_polygon(panel, p.vertices, holes)
    panel.marker(p.centroid, "plus", color=CENTROID, size=6, label="centroid")
    return Figure([panel])


def _verdict(r: Any) -> str:
    closure = "force closure" if r.force_closure else "not force closure"
    return (f"{r.n_fingers} fingers, mu = {r.mu:g}: {closure}; epsilon {r.epsilon:.3g}, "
            f"required friction {r.required_friction:.3g}")


def _analysis_figure(a: Any) -> Figure:
    panel = Panel()
    draw_polygon(panel, a.vertices, a.holes)
    draw_grasp(panel, a)
    return Figure([panel], caption=_verdict(a))


def _result_figure(r: Any) -> Figure:
    grasp = Panel(title=f"objective {r.objective!r}, fitness {r.fitness:.3g}")
    draw_polygon(grasp, r.vertices, r.holes)
    draw_grasp(grasp, r)
    chart = Panel(width=240, height=320, title="convergence (best, mean; log)")
    draw_convergence(chart, r.history)
    return Figure([grasp, chart], caption=_verdict(r))


def _nguyen_figure(g: Any) -> Figure:
    e = [int(x) for x in g.edges]
    if g.ok:
        title = f"Nguyen ({e[0]}, {e[1]} | {e[2]}, {e[3]}): depth {g.depth:.3g}"
    else:
        title = f"Nguyen ({e[0]}, {e[1]} | {e[2]}, {e[3]}): fails at step {g.failed_step}"
    panel = Panel(title=title)
    draw_nguyen(panel, g)
    return Figure([panel], caption="force closure (mu = 0)" if g.ok else str(g.reason)[:90])


def _regions_figure(r: Any) -> Figure:
    panel = Panel()
    draw_polygon(panel, r.vertices, r.holes)
    for low, high in np.asarray(r.ends, dtype=float):
        if np.all(np.isfinite([low, high])):
            panel.line([low, high], stroke=REGION, width=4, label="contact region")
    for k, c in enumerate(np.asarray(r.contacts, dtype=float)):
        panel.marker(c, "dot", color=CONTACT, label=f"contact {k}")
    state = f"radius {r.radius:.3g}" + (" (whole edges)" if r.saturated else "")
    return Figure([panel], caption=f"{r.n_fingers} fingers, mu = {r.mu:g}: " + (
        state if r.force_closure else "not force closure: no regions"))


def _antipodal_figure(grasps: Any, top: int = 20) -> Figure:
    panel = Panel(title=f"{len(grasps)} antipodal regions, mu = {grasps.mu:g}")
    for i, region in enumerate(list(grasps)[:top]):
        a, b = np.asarray(region.contacts, dtype=float)
        panel.line([a, b], stroke=FORCE if i else BEST, width=1.8 if i == 0 else 0.8, label=f"region {i}")
        for p in (a, b):
            panel.marker(p, "dot", color=CONTACT, size=2.5)
    return Figure([panel], caption=f"the best grasp of each of the top {min(top, len(grasps))} regions")


def _generic_figure(obj: Any) -> Figure:
    panel = Panel(title=type(obj).__name__)
    draw_generic(panel, obj)
    return Figure([panel])


_FIGURES: dict[type, Callable[[Any], Figure]] = {}


def figure(obj: Any) -> Figure:
    """The :class:`Figure` of a polygon or result (see :func:`register`).

    Examples
    --------
    A polygon is one panel titled with its edges and area; a solve result adds
    the convergence chart beside the grasp:

    >>> import fcgrasp
    >>> square = fcgrasp.Polygon([[0, 0], [1, 0], [1, 1], [0, 1]])
    >>> f = fcgrasp.svg.figure(square)
    >>> len(f.panels), f.panels[0].title
    (1, '4 edges, area 1')
    >>> r = fcgrasp.solve(square, seed=1, generations=5)
    >>> [p.title for p in fcgrasp.svg.figure(r).panels][1]
    'convergence (best, mean; log)'
    """
    for cls in type(obj).__mro__:
        if cls in _FIGURES:
            return _FIGURES[cls](obj)
    return _generic_figure(obj)


def svg(obj: Any) -> str:
    """The SVG picture of a polygon or result (what Jupyter shows).

    Examples
    --------
    >>> import fcgrasp
    >>> r = fcgrasp.solve(fcgrasp.shapes.get("square"), seed=1, generations=5)
    >>> text = fcgrasp.svg.svg(r)
    >>> text.count("<circle") == r.n_fingers
    True
    """
    return figure(obj).to_svg()


def png(obj: Any) -> Optional[bytes]:
    """The same picture as PNG bytes drawn by matplotlib, or None without it.

    Examples
    --------
    >>> import fcgrasp
    >>> fcgrasp.svg.png(fcgrasp.Polygon([[0, 0], [1, 0], [0, 1]]))[:4]
    b'\\x89PNG'
    """
    return figure(obj).to_png()


def register(cls: type, make: Optional[Callable[[Any], Figure]] = None) -> type:
    """Give ``cls`` the notebook reprs ``_repr_svg_`` and ``_repr_png_``.

    ``make(obj)`` returns the :class:`Figure`; without it the figure is
    :func:`draw_generic`'s (polygon, regions, grasp or grasps from the usual
    attribute names), so a new result type needs one line:
    ``fcgrasp.svg.register(ContactRegions)``.

    Examples
    --------
    >>> import fcgrasp
    >>> class Pair:
    ...     vertices = [[0, 0], [2, 0], [2, 1], [0, 1]]
    ...     contacts = [[1, 0], [1, 1]]
    >>> _ = fcgrasp.svg.register(Pair)
    >>> Pair()._repr_svg_().count("<circle")
    2
    """
    _FIGURES[cls] = make or _generic_figure

    def _repr_svg_(self: Any) -> str:
        return svg(self)

    def _repr_png_(self: Any) -> Optional[bytes]:
        return png(self)

    _repr_svg_.__doc__ = "The picture as SVG (Jupyter's rich display; no matplotlib needed)."
    _repr_png_.__doc__ = "The picture as PNG through matplotlib, or None without matplotlib."
    cls._repr_svg_ = _repr_svg_  # type: ignore[attr-defined]
    cls._repr_png_ = _repr_png_  # type: ignore[attr-defined]
    return cls


def _attr_array(obj: Any, name: str) -> Optional[np.ndarray]:
    value = getattr(obj, name, None)
    if value is None:
        return None
    try:
        return np.asarray(value, dtype=float).reshape(-1, 2)
    except (TypeError, ValueError):
        return None


def _span(points: np.ndarray) -> float:
    points = points[np.all(np.isfinite(points), axis=1)]
    if len(points) == 0:
        return 1.0
    return float(np.max(points.max(axis=0) - points.min(axis=0))) or 1.0


def _register_builtin() -> None:
    from .antipodal import AntipodalGrasps
    from .geometry import Polygon
    from .nguyen import NguyenGrasp
    from .quality import GraspAnalysis
    from .regions import ContactRegions
    from .synth import GraspResult

    for cls, make in ((Polygon, _polygon_figure), (GraspAnalysis, _analysis_figure),
                      (GraspResult, _result_figure), (NguyenGrasp, _nguyen_figure),
                      (ContactRegions, _regions_figure), (AntipodalGrasps, _antipodal_figure)):
        register(cls, make)


_register_builtin()
