"""The documentation site's generated reference: a page for every public name, a build error for a public name without a docstring, and the guides' code that runs."""

from __future__ import annotations

import importlib.util
import re
from pathlib import Path

import pytest

import fcgrasp

HOOKS = Path(__file__).resolve().parent.parent / "docs" / "hooks.py"
SPEED_GUIDE = HOOKS.parent / "speed.md"


def _hooks():
    pytest.importorskip("mkdocs")
    spec = importlib.util.spec_from_file_location("docs_hooks", HOOKS)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_every_public_name_has_a_reference_page():
    hooks = _hooks()
    pages = hooks.reference_pages()
    documented = "".join(pages.values())
    for name in fcgrasp.__all__:
        if not name.startswith("__"):
            assert f"fcgrasp.{name}" in documented or f".{name}\n" in documented, name


def test_a_public_function_without_a_docstring_fails_the_build(monkeypatch):
    from mkdocs.exceptions import PluginError

    hooks = _hooks()

    def new_function(x):
        return x

    class NewResult:
        """A result."""

        @property
        def field(self):
            return 1

    monkeypatch.setattr(fcgrasp, "new_function", new_function, raising=False)
    monkeypatch.setattr(fcgrasp, "NewResult", NewResult, raising=False)
    monkeypatch.setattr(fcgrasp, "__all__", [*fcgrasp.__all__, "new_function", "NewResult"])
    with pytest.raises(PluginError, match=r"fcgrasp\.new_function, fcgrasp\.NewResult\.field"):
        hooks.reference_pages()


def test_the_speed_guides_code_runs_and_its_checks_hold():
    # The guide's blocks run in order in one namespace, as a reader would paste them;
    # each asserts what the text around it says (same verdicts by every path, the
    # same result on one thread or two, a seed that repeats a run of solve_many).
    blocks = re.findall(r"```python\n(.*?)```", SPEED_GUIDE.read_text(encoding="utf-8"), re.S)
    assert len(blocks) >= 5
    namespace: dict = {}
    for block in blocks:
        exec(compile(block, str(SPEED_GUIDE), "exec"), namespace)
    assert namespace["closed"].shape == (10_000,) and 0 < namespace["closed"].mean() < 1
