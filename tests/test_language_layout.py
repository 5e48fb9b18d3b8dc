"""The language layer's folders stay small, and normalize's steps never reach back to it.

A folder past 15 modules is split into a subpackage by concept (as text/normalizing/ was
split out of normalize.py); a step that imported normalize, or the parser, would make the
order of the steps a cycle."""

from __future__ import annotations

import ast
from pathlib import Path

import nlnav_cli.language as language

ROOT = Path(language.__file__).parent


def test_no_language_package_is_over_the_module_threshold() -> None:
    packages = [ROOT, *(p for p in ROOT.rglob("*") if (p / "__init__.py").exists())]
    for package in packages:
        modules = [m for m in package.glob("*.py") if m.name != "__init__.py"]
        assert len(modules) < 15, package


def test_normalize_steps_do_not_import_normalize_or_the_parser() -> None:
    steps = sorted((ROOT / "text" / "normalizing").glob("*.py"))
    assert len(steps) > 2
    banned = {"nlnav_cli.language.text.normalize", "nlnav_cli.language.parser"}
    for step in steps:
        tree = ast.parse(step.read_text(encoding="utf-8"))
        used = {n.module for n in ast.walk(tree) if isinstance(n, ast.ImportFrom)}
        assert not used & banned, step.name
