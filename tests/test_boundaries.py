"""The honest boundary: the controller sees only the sensor interfaces, never the world or truth."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

CONTROL = Path(__file__).resolve().parent.parent / "nlnav_cli" / "control"
FORBIDDEN_LAYERS = ("nlnav_cli.dialog", "nlnav_cli.ui", "nlnav_cli.eval", "nlnav_cli.language")
EXEMPT: set[str] = set()  # no exceptions: `nlnav rcl` (the wiring) lives in nlnav_cli/ui/


def module_name(path: Path) -> str:
    """The dotted name of a file in the checkout (a file elsewhere is named by its stem)."""
    if not path.is_relative_to(CONTROL.parent.parent):
        return path.stem
    parts = path.relative_to(CONTROL.parent.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def imported_modules(path: Path) -> list[str]:
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    names: list[str] = []
    package = module_name(path).split(".")
    if path.name != "__init__.py":
        package = package[:-1]
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names.extend(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:  # relative import inside nlnav_cli.control
                base = ".".join(package[: len(package) - node.level + 1])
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
        "from nlnav_cli.eval.graph.route_graph import graph_for\n"
        "from nlnav_cli.sim.interfaces import Scan\n"
    )
    found = violations(bad)
    assert "nlnav_cli.sim.simulator" in found
    assert "nlnav_cli.sim.world" in found
    assert "nlnav_cli.sim" in found  # `from nlnav_cli.sim import world` names the package
    assert "nlnav_cli.language.parser" in found
    assert "nlnav_cli.eval.graph.route_graph" in found  # the oracle's world knowledge
    assert not any(name.startswith("nlnav_cli.sim.interfaces") for name in found)


def test_there_are_control_modules_to_check() -> None:
    names = {p.name for p in CONTROL_FILES}
    assert {"executor.py", "counting.py", "turning.py"} <= names


# The control layer's own order: a module imports control modules of its own package or of a
# lower rank only. Sensing reads one sweep; mapping tracks the pose and the grid; motion
# drives on both; navigation and the behaviours are built on motion; the executor runs it all.
RANK = {
    "contracts": 0,
    "params": 0,
    "sensing": 1,
    "mapping": 1,
    "motion": 2,
    "navigation": 3,
    "behaviours": 3,
    "executor": 4,
}


def control_unit(module: str) -> str | None:
    """The top-level module or subpackage of nlnav_cli.control that `module` lies in."""
    parts = module.split(".")
    if parts[:2] != ["nlnav_cli", "control"] or len(parts) < 3:
        return None
    return parts[2]


def control_imports(path: Path) -> set[str]:
    """The control modules (files) that `path` imports."""
    found = set()
    for name in imported_modules(path):
        parts = name.split(".")
        while parts and not ((CONTROL.parent.parent / Path(*parts)).with_suffix(".py").is_file()):
            parts = parts[:-1]
        if parts and control_unit(".".join(parts)) is not None:
            found.add(".".join(parts))
    return found


def upward_imports(graph: dict[str, set[str]]) -> list[str]:
    """Imports that go to another unit of the same or a higher rank."""
    bad = []
    for module, targets in sorted(graph.items()):
        own = control_unit(module)
        for name in sorted(targets):
            unit = control_unit(name)
            if own is not None and unit != own and RANK[unit] >= RANK[own]:
                bad.append(f"{module} -> {name}")
    return bad


def find_cycle(graph: dict[str, set[str]]) -> list[str] | None:
    done: set[str] = set()

    def visit(node: str, trail: list[str]) -> list[str] | None:
        if node in trail:
            return [*trail, node]
        if node in done:
            return None
        for nxt in sorted(graph.get(node, ())):
            if cycle := visit(nxt, [*trail, node]):
                return cycle
        done.add(node)
        return None

    for node in sorted(graph):
        if cycle := visit(node, []):
            return cycle
    return None


CONTROL_GRAPH = {module_name(p): control_imports(p) for p in CONTROL_FILES}


def test_every_control_unit_has_a_rank() -> None:
    units = {control_unit(m) for m in CONTROL_GRAPH} - {None}
    assert units == set(RANK)


def test_control_imports_flow_down_the_layers() -> None:
    assert upward_imports(CONTROL_GRAPH) == []


def test_no_import_cycle_inside_control() -> None:
    assert find_cycle(CONTROL_GRAPH) is None


def test_the_layer_checks_catch_a_cycle_and_an_upward_import() -> None:
    c = "nlnav_cli.control."
    assert c + "sensing.geometry" in CONTROL_GRAPH[c + "motion.driver"]  # the graph is read
    bad = {c + "sensing.geometry": {c + "motion.driver"}, c + "motion.driver": set()}
    assert upward_imports(bad) == [f"{c}sensing.geometry -> {c}motion.driver"]
    loop = {c + "motion.a": {c + "motion.b"}, c + "motion.b": {c + "motion.a"}}
    assert upward_imports(loop) == []
    assert find_cycle(loop) == [c + "motion.a", c + "motion.b", c + "motion.a"]


def test_no_command_line_front_end_lives_in_control() -> None:
    """Front ends (argparse, printing) wire the simulator to the controller: they live in ui."""
    for path in CONTROL_FILES:
        names = imported_modules(path)
        assert "argparse" not in names, path.name
        assert not path.name.endswith("_cmd.py"), path.name


RUNTIME = {"limits", "control_period_s", "time_s", "scan", "odometry", "step"}


def test_the_robot_port_exposes_only_the_runtime_interface() -> None:
    from nlnav_cli.control.executor import Executor
    from nlnav_cli.sim.interfaces import RobotPort
    from nlnav_cli.sim.simulator import Simulator

    with Simulator("house", "start") as sim:
        ex = Executor(sim)
        port = ex.io
        assert isinstance(port, RobotPort)
        assert {n for n in dir(port) if not n.startswith("_")} == RUNTIME | {"of"}
        for truth in ("true_pose", "region", "world", "regions_visited", "collisions", "reset"):
            with pytest.raises(AttributeError):
                getattr(port, truth)
        with pytest.raises(AttributeError):
            port.world = sim.world  # type: ignore[attr-defined]  # no __dict__ to smuggle in
        assert not hasattr(port, "__dict__") and not hasattr(RobotPort, "__getattr__")


def test_pacing_forwards_nothing_beyond_the_interface() -> None:
    from nlnav_cli.dialog.robot.pacing import PacedIO

    assert not hasattr(PacedIO, "__getattr__")
    public = {n for n in vars(PacedIO) if not n.startswith("_")}
    assert public <= RUNTIME | {"pace"}


class StrictIO:
    """A test proxy that forwards the six runtime members and logs every call; any other
    attribute is an AttributeError, so a controller that reached past the boundary fails."""

    __slots__ = ("_io", "calls")

    def __init__(self, io: object) -> None:
        self._io = io
        self.calls: dict[str, int] = {}

    def _log(self, name: str) -> None:
        self.calls[name] = self.calls.get(name, 0) + 1

    @property
    def limits(self):  # type: ignore[no-untyped-def]
        self._log("limits")
        return self._io.limits  # type: ignore[attr-defined]

    @property
    def control_period_s(self) -> float:
        self._log("control_period_s")
        return self._io.control_period_s  # type: ignore[attr-defined]

    def time_s(self) -> float:
        self._log("time_s")
        return self._io.time_s()  # type: ignore[attr-defined]

    def scan(self):  # type: ignore[no-untyped-def]
        self._log("scan")
        return self._io.scan()  # type: ignore[attr-defined]

    def odometry(self):  # type: ignore[no-untyped-def]
        self._log("odometry")
        return self._io.odometry()  # type: ignore[attr-defined]

    def step(self, cmd) -> None:  # type: ignore[no-untyped-def]
        self._log("step")
        self._io.step(cmd)  # type: ignore[attr-defined]


@pytest.mark.slow
def test_study_paths_through_a_strict_proxy_give_identical_results() -> None:
    """Study path 3, once on the simulator and once through StrictIO, with the new odometry
    errors on: the same trail, bit for bit, and the proxy saw only the interface. Path 3
    runs every command kind of the three paths (turn_around, count_right, count_left,
    go_down_hall) and half their driving; paths 1 and 2 run the same behaviours."""
    from nlnav_cli.control.executor import Executor
    from nlnav_cli.eval.study import study_paths
    from nlnav_cli.sim.faults import Faults
    from nlnav_cli.sim.simulator import Simulator

    faults = Faults(lidar_noise_m=0.01, odom_noise=0.02, odom_bias=0.02, wheel_slip=0.02)
    trails = []
    proxies = []
    for strict in (False, True):
        with Simulator("house", "start", seed=3, faults=faults) as sim:
            got = []
            for sp in study_paths()[2:]:
                sim.reset(sp.start)
                io = StrictIO(sim) if strict else sim
                result = Executor(io).run(sp.rcl)
                got.append((str(result.status), sim.region(), sim.true_trail, sim.odometry()))
                if strict:
                    proxies.append(io)
            trails.append(got)
    assert trails[0] == trails[1]
    assert [t[1] for t in trails[0]] == [sp.goal for sp in study_paths()[2:]] == ["entrance"]
    for proxy in proxies:
        assert set(proxy.calls) <= RUNTIME and proxy.calls["step"] > 100
