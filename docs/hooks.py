"""mkdocs hooks of the documentation site: one reference page per name of ``fcgrasp.__all__`` (so a new public function gets a page without an edit), a build error for any public name or member without a docstring, and the benchmarks page from benches/README.md."""

from __future__ import annotations

import inspect
import re
from pathlib import Path

from mkdocs.exceptions import PluginError
from mkdocs.structure.files import File

ROOT = Path(__file__).resolve().parent.parent
#: Names of ``__all__`` documented together on one page, not one page each.
GROUPS = {"errors": ("FcgraspError", "InvalidPolygonError", "InvalidContactError", "InvalidArgumentError",
                     "InvalidImageError")}


def _undocumented(name: str, obj: object) -> list[str]:
    """``name`` and its public members (methods, properties) that lack a docstring."""
    missing = [] if (inspect.getdoc(obj) or "").strip() else [name]
    if inspect.isclass(obj):
        for member, value in vars(obj).items():
            if member.startswith("_") or not (callable(value) or isinstance(value, property)):
                continue
            if not (getattr(value, "__doc__", None) or "").strip():
                missing.append(f"{name}.{member}")
    return missing


def reference_pages() -> dict[str, str]:
    """Page path -> Markdown: one page per public name (modules, functions, result types)."""
    import fcgrasp

    grouped = {n for names in GROUPS.values() for n in names}
    missing: list[str] = []
    pages: dict[str, str] = {}
    for name in fcgrasp.__all__:
        if name.startswith("__"):
            continue
        obj = getattr(fcgrasp, name)
        missing += _undocumented(f"fcgrasp.{name}", obj)
        if name in grouped:
            continue
        kind = "module" if inspect.ismodule(obj) else "class" if inspect.isclass(obj) else "function"
        target = obj.__name__ if inspect.ismodule(obj) else f"{getattr(obj, '__module__', 'fcgrasp')}.{name}"
        body = f"# {name}\n\n::: {target}\n"
        if getattr(obj, "__module__", "").startswith("fcgrasp._core"):
            # A class of the compiled module: documented from the live object (its
            # docstrings come from the core's field table), not from the stub.
            body += "    options:\n      force_inspection: true\n"
        if kind == "class" and hasattr(obj, "_repr_svg_"):
            body += _picture(name)
        pages[f"reference/{name}.md"] = body
    for group, names in GROUPS.items():
        pages[f"reference/{group}.md"] = f"# {group}\n\n" + "".join(f"::: fcgrasp.{n}\n\n" for n in names)
    if missing:
        raise PluginError("public names without a docstring: " + ", ".join(missing))
    index = ["# API reference", "", "Every public name of `fcgrasp` (`fcgrasp.__all__`):", ""]
    index += [f"* [{Path(p).stem}]({Path(p).name})" for p in sorted(pages)]
    pages["reference/index.md"] = "\n".join(index) + "\n"
    return pages


def _picture(name: str) -> str:
    """What an instance shows in a notebook, for the result types with an example."""
    import fcgrasp

    square = [[0, 0], [1, 0], [1, 1], [0, 1]]
    examples = {
        "Polygon": lambda: fcgrasp.Polygon(fcgrasp.shapes.get("l_shape")),
        "GraspAnalysis": lambda: fcgrasp.analyze(square, [[0.5, 0], [1, 0.5], [0.25, 1]], mu=0.3),
        "GraspResult": lambda: fcgrasp.solve(fcgrasp.shapes.get("l_shape"), seed=1),
        "NguyenGrasp": lambda: fcgrasp.nguyen_grasp(square, [0, 1, 2, 3]),
    }
    if name not in examples:
        return ""
    return f"\n## In a notebook\n\nAn instance shows itself as a picture (`_repr_svg_`):\n\n{examples[name]()._repr_svg_()}\n"


def on_files(files, config):  # noqa: ANN001, ANN201 - mkdocs hook signature
    for path, content in reference_pages().items():
        files.append(File.generated(config, path, content=content))
    benches = (ROOT / "benches" / "README.md").read_text(encoding="utf-8")
    benches = re.sub(r"\]\(\.\./docs/([^)]*)\)", r"](\1)", benches)
    files.append(File.generated(config, "benchmarks.md", content=benches))
    return files


def on_page_markdown(markdown, page, config, files):  # noqa: ANN001, ANN201 - mkdocs hook signature
    return markdown.replace("](../benches/README.md", "](benchmarks.md")
