"""The thesis's three study paths as RCL queues, run straight on the robot (no language).

The benchmark times them and the fault table counts their successes, so both use
exactly the queues of the robot issue, kept as data in ``data/study_paths.json``.
"""

from __future__ import annotations

import json
import time
from dataclasses import dataclass
from typing import Any

from nlnav_cli.eval.judge import collapse, verdict
from nlnav_cli.paths import DATA_DIR
from nlnav_cli.rcl import Command, command_from_json


@dataclass(frozen=True)
class StudyPath:
    name: str
    world: str
    start: str
    goal: str
    path: tuple[str, ...]
    rcl: tuple[Command, ...]


@dataclass(frozen=True)
class PathRun:
    name: str
    reason: str | None  # None when the robot reached the goal by the path, Ready, untouched
    sim_time_s: float
    wall_time_s: float
    cpu_time_s: float  # this process's CPU time: unlike wall time, not inflated by other load

    @property
    def ok(self) -> bool:
        return self.reason is None


def study_paths() -> tuple[StudyPath, ...]:
    with open(DATA_DIR / "study_paths.json", encoding="utf-8") as fh:
        raw = json.load(fh)
    return tuple(
        StudyPath(
            name=p["name"],
            world=p["world"],
            start=p["start"],
            goal=p["goal"],
            path=tuple(p["path"]),
            rcl=tuple(command_from_json(c) for c in p["rcl"]),
        )
        for p in raw["paths"]
    )


def run_path(
    sim: Any, study: StudyPath, *, tracker: Any = None, max_sim_s: float = 900.0
) -> PathRun:
    """Reset ``sim`` to the path's start, run its queue, judge it against the truth."""
    from nlnav_cli.control.executor import Executor

    sim.reset(study.start)
    t0 = sim.time_s()
    wall0 = time.perf_counter()
    cpu0 = time.process_time()
    executor = Executor(sim, tracker=tracker) if tracker is not None else Executor(sim)
    result = executor.run(study.rcl, should_stop=lambda: sim.time_s() - t0 > max_sim_s)
    wall_s = time.perf_counter() - wall0
    cpu_s = time.process_time() - cpu0
    reason = verdict(
        goal=study.goal,
        path=study.path,
        final_region=sim.region(),
        regions=collapse(sim.regions_visited()),
        ready=str(result.status) == "Ready" and not result.cancelled,
        failure_message=result.failure.text() if result.failure else "stopped: too long",
        collisions=int(sim.collisions),
    )
    return PathRun(study.name, reason, sim.time_s() - t0, wall_s, cpu_s)
