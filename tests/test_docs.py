"""The documentation site's generated reference: a page for every public name, and a build error for a public name without a docstring."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import pytest

import fcgrasp

HOOKS = Path(__file__).resolve().parent.parent / "docs" / "hooks.py"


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
