"""eval/'s subpackages layer one way: cases <- graph <- physics, and reporting reads cases only.

The route-graph oracle (graph/) must not lean on the physics runs it is checked against,
and what a case is (cases/) depends on neither; the command front ends at the top may use
them all. Lazy imports inside functions count too."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

EVAL = Path(__file__).resolve().parent.parent / "nlnav_cli" / "eval"
ALLOWED = {
    "cases": {"cases"},
    "graph": {"cases", "graph"},
    "reporting": {"cases", "reporting"},
    "physics": {"cases", "graph", "physics", "study"},  # study: the thesis's paths, at the top
}


def eval_imports(path: Path) -> set[str]:
    """The part of nlnav_cli.eval each import names: a subpackage or a top-level module."""
    out: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        names: list[str] = []
        if isinstance(node, ast.ImportFrom) and node.module:
            names = [node.module] if node.level == 0 else []
            if node.module == "nlnav_cli.eval":
                names = [f"nlnav_cli.eval.{a.name}" for a in node.names]
        elif isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        out |= {n.split(".")[2] for n in names if n.startswith("nlnav_cli.eval.")}
    return out


@pytest.mark.parametrize("package", sorted(ALLOWED))
def test_a_subpackage_imports_only_the_layers_below_it(package: str) -> None:
    files = sorted((EVAL / package).glob("*.py"))
    assert len(files) > 2
    bad = {f.name: eval_imports(f) - ALLOWED[package] for f in files}
    assert {k: v for k, v in bad.items() if v} == {}


def test_every_eval_module_is_in_a_subpackage_or_a_front_end() -> None:
    top = {p.stem for p in EVAL.glob("*.py")} - {"__init__"}
    assert top == {"eval_cmd", "dialog_cmd", "dialog_run", "parse_only_cmd", "bench_cmd",
                   "robot_figures", "study"}  # fmt: skip
    assert {p.name for p in EVAL.iterdir() if p.is_dir() and p.name != "__pycache__"} == set(
        ALLOWED
    )


def test_the_checker_sees_lazy_and_package_imports(tmp_path: Path) -> None:
    f = tmp_path / "m.py"
    f.write_text(
        "from nlnav_cli.eval.physics.runner import run_cases\n"
        "def g():\n    from nlnav_cli.eval import study\n"
        "from nlnav_cli.eval.cases.judge import verdict\n"
    )
    assert eval_imports(f) == {"physics", "study", "cases"}
