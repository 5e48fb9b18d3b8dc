"""The dialog readers' subpackages import one way: each may use shape/ (what every reader
judges) and its own modules, none another reader's subpackage, so no reader's change can
reach round a cycle into another. reparse.py, the rewriting of a parse for all of them,
may use namings/ for what a naming says."""

from __future__ import annotations

import ast
from pathlib import Path

import nlnav_cli.dialog.readers as readers

ROOT = Path(readers.__file__).parent
PREFIX = "nlnav_cli.dialog.readers."


def _reader_imports(path: Path) -> set[str]:
    """The reader subpackages (or top-level reader modules) a module imports."""
    tree = ast.parse(path.read_text())
    out: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.module and node.module.startswith(PREFIX):
            out.add(node.module[len(PREFIX) :].split(".")[0])
    return out


def test_subpackages_use_only_shape_and_themselves() -> None:
    packages = [p for p in ROOT.iterdir() if p.is_dir() and (p / "__init__.py").exists()]
    assert {p.name for p in packages} >= {"shape", "namings", "goings", "people", "talk"}
    for package in packages:
        allowed = {package.name} if package.name == "shape" else {package.name, "shape"}
        for module in package.glob("*.py"):
            used = _reader_imports(module)
            assert used <= allowed, f"{module.relative_to(ROOT)} imports {used - allowed}"


def test_reparse_uses_only_namings() -> None:
    assert _reader_imports(ROOT / "reparse.py") <= {"namings"}


def test_no_package_is_over_the_module_threshold() -> None:
    for package in [ROOT, *(p for p in ROOT.iterdir() if p.is_dir())]:
        modules = [m for m in package.glob("*.py") if m.name != "__init__.py"]
        assert len(modules) < 15, package
