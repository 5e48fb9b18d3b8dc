"""The honest boundary: the controller sees only the sensor interfaces, never the world or truth."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

CONTROL = Path(__file__).resolve().parent.parent / "nlnav_cli" / "control"
FORBIDDEN_LAYERS = ("nlnav_cli.dialog", "nlnav_cli.ui", "nlnav_cli.eval", "nlnav_cli.language")
EXEMPT = {"rcl_cmd.py"}  # the top-level `nlnav rcl` command wires the simulator to the controller


def imported_modules(path: Path) -> list[str]:
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    names: list[str] = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names.extend(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:  # relative import inside nlnav_cli.control
                base = "nlnav_cli.control"
                mod = f"{base}.{node.module}" if node.module else base
                names.append(mod)
                names.extend(f"{mod}.{alias.name}" for alias in node.names if not node.module)
            else:
                names.append(node.module or "")
                names.extend(f"{node.module}.{alias.name}" for alias in node.names)
    return names


def violations(path: Path) -> list[str]:
    bad = []
    for name in imported_modules(path):
        in_sim = name == "nlnav_cli.sim" or name.startswith("nlnav_cli.sim.")
        interfaces = name == "nlnav_cli.sim.interfaces" or name.startswith(
            "nlnav_cli.sim.interfaces."
        )
        if in_sim and not interfaces:
            bad.append(name)
        if any(name == layer or name.startswith(layer + ".") for layer in FORBIDDEN_LAYERS):
            bad.append(name)
    return bad


CONTROL_FILES = sorted(p for p in CONTROL.rglob("*.py") if p.name not in EXEMPT)


@pytest.mark.parametrize("path", CONTROL_FILES, ids=lambda p: str(p.relative_to(CONTROL)))
def test_control_module_sees_only_the_sensor_interfaces(path: Path) -> None:
    assert violations(path) == []


def test_checker_catches_a_forbidden_import(tmp_path: Path) -> None:
    bad = tmp_path / "bad.py"
    bad.write_text(
        "from nlnav_cli.sim.simulator import Simulator\n"
        "import nlnav_cli.sim.world\n"
        "from nlnav_cli.sim import world\n"
        "from nlnav_cli.language.parser import parse\n"
        "from nlnav_cli.sim.interfaces import Scan\n"
    )
    found = violations(bad)
    assert "nlnav_cli.sim.simulator" in found
    assert "nlnav_cli.sim.world" in found
    assert "nlnav_cli.sim" in found  # `from nlnav_cli.sim import world` names the package
    assert "nlnav_cli.language.parser" in found
    assert not any(name.startswith("nlnav_cli.sim.interfaces") for name in found)


def test_there_are_control_modules_to_check() -> None:
    names = {p.name for p in CONTROL_FILES}
    assert {"executor.py", "counting.py", "turning.py"} <= names
