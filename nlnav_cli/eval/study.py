"""The thesis's three study paths as RCL queues, run straight on the robot (no language).

The benchmark times them and the fault table counts their successes, so both use
exactly the queues of the robot issue, kept as data in ``data/study_paths.json``.
"""

from __future__ import annotations

import json
import math
import time
from dataclasses import dataclass
from typing import Any

from nlnav_cli.eval.cases.judge import collapse, verdict
from nlnav_cli.paths import DATA_DIR
from nlnav_cli.rcl import Command, command_from_json
from nlnav_cli.sim.interfaces import wrap_angle


@dataclass(frozen=True)
class StudyPath:
    name: str
    world: str
    start: str
    goal: str
    path: tuple[str, ...]
    rcl: tuple[Command, ...]
    centre_line: tuple[tuple[float, float], ...] = ()  # corners of the shortest route

    def limit_s(self, end_xy: tuple[float, float], start_yaw_rad: float, limits: Any) -> float:
        """The physical limit: the centre-line route to ``end_xy`` at full speed, turning in
        place at the full rate at its start and at every corner."""
        pts = [*self.centre_line, end_xy]
        length = sum(math.dist(a, b) for a, b in zip(pts, pts[1:], strict=False))
        heading, turned = start_yaw_rad, 0.0
        for a, b in zip(pts, pts[1:], strict=False):
            if math.dist(a, b) < 0.05:
                continue
            leg = math.atan2(b[1] - a[1], b[0] - a[0])
            turned += abs(wrap_angle(leg - heading))
            heading = leg
        return length / limits.max_linear_mps + turned / limits.max_angular_radps


@dataclass(frozen=True)
class PathRun:
    name: str
    reason: str | None  # None when the robot reached the goal by the path, Ready, untouched
    sim_time_s: float
    wall_time_s: float
    cpu_time_s: float  # this process's CPU time: unlike wall time, not inflated by other load
    limit_s: float = math.nan  # the physical limit of the route (StudyPath.limit_s)

    @property
    def route_ratio(self) -> float:
        """Route time over its physical limit (1.0 = as fast as the robot can go)."""
        return self.sim_time_s / self.limit_s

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
            centre_line=tuple((float(x), float(y)) for x, y in p.get("centre_line", ())),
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
    limit = math.nan
    if study.centre_line:
        end = sim.true_pose()
        limit = study.limit_s((end.x_m, end.y_m), sim.start_pose.yaw_rad, sim.limits)
    return PathRun(study.name, reason, sim.time_s() - t0, wall_s, cpu_s, limit)
