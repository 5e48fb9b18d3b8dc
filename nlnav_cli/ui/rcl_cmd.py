"""``nlnav rcl``: run an RCL queue headless and report how it went.

A command-line front end, so it lives with the other front ends in ``ui``: it builds a
Simulator and hands the controller its RobotIO side only (the executor wraps it in a
``RobotPort``); ``run_queue`` is that wiring, reused by the robot tests.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from dataclasses import dataclass
from typing import Any

from nlnav_cli.cli_common import add_fault_arguments, add_robot_arguments, faults_from_args
from nlnav_cli.control.contracts import RunResult
from nlnav_cli.control.executor import Executor
from nlnav_cli.control.params import ControlParams
from nlnav_cli.messages import say
from nlnav_cli.rcl import Command, RclError, parse_queue
from nlnav_cli.sim.faults import Faults
from nlnav_cli.sim.interfaces import Pose2D
from nlnav_cli.sim.simulator import Simulator
from nlnav_cli.sim.world import WorldError


@dataclass(frozen=True)
class QueueOutcome:
    queue: tuple[Command, ...]
    result: RunResult
    final_region: str | None
    regions: tuple[str, ...]
    pose: Pose2D  # true pose, world frame
    odom_pose: Pose2D
    collisions: int
    sim_time_s: float
    wall_time_s: float

    def lines(self) -> list[str]:
        """One plain-text line per command: what became of it."""
        out = []
        for i, cmd in enumerate(self.queue):
            if i < self.result.completed:
                text = say("robot.done")
            elif i == self.result.failed_index and self.result.failure is not None:
                text = self.result.failure.text()
            elif self.result.cancelled and i == self.result.completed:
                text = say("robot.cancelled")
            else:
                text = say("robot.not_run")
            out.append(f"{cmd}: {text}")
        return out

    def to_json(self) -> dict[str, Any]:
        return {
            "status": str(self.result.status),
            "message": self.result.message,
            "final_region": self.final_region,
            "regions": list(self.regions),
            "pose": _pose_json(self.pose),
            "odom_pose": _pose_json(self.odom_pose),
            "collisions": self.collisions,
            "sim_time_s": round(self.sim_time_s, 3),
            "wall_time_s": round(self.wall_time_s, 3),
        }


def _pose_json(p: Pose2D) -> dict[str, float]:
    return {"x": round(p.x_m, 4), "y": round(p.y_m, 4), "yaw": round(p.yaw_rad, 5)}


def run_queue(
    queue: tuple[Command, ...],
    sim: Simulator,
    *,
    start: str | Pose2D = "start",
    params: ControlParams | None = None,
) -> QueueOutcome:
    """Reset ``sim`` to ``start``, run ``queue`` with a fresh Executor, collect the truth."""
    sim.reset(start)
    t0 = time.perf_counter()
    sim_t0 = sim.time_s()
    ex = Executor(sim, params=params)
    result = ex.run(queue)
    return QueueOutcome(
        queue=tuple(queue),
        result=result,
        final_region=sim.region(),
        regions=tuple(sim.regions_visited()),
        pose=sim.true_pose(),
        odom_pose=sim.odometry().pose,
        collisions=sim.collisions,
        sim_time_s=sim.time_s() - sim_t0,
        wall_time_s=time.perf_counter() - t0,
    )


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser(
        "rcl",
        help="run a Robot Control Language queue headless",
        description="Run an RCL queue such as '[[\"count_left\", 2]]' on the simulated robot.",
    )
    add_robot_arguments(p)
    add_fault_arguments(p)
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("queue", help="a JSON list of commands, e.g. '[[\"count_left\", 2]]'")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    try:
        queue = parse_queue(args.queue)
    except RclError as exc:
        print(say("cli.bad_queue", why=exc), file=sys.stderr)
        return 2
    try:
        faults: Faults = faults_from_args(args)
        sim = Simulator(args.world, args.start, robot=args.robot, seed=args.seed, faults=faults)
    except (WorldError, ValueError, OSError) as exc:
        print(str(exc), file=sys.stderr)
        return 2
    try:
        out = run_queue(queue, sim, start=args.start)
    finally:
        sim.close()
    if args.json:
        print(json.dumps(out.to_json()))
    else:
        for line in out.lines():
            print(line)
        print(
            f"status {out.result.status}; ended in {out.final_region or 'no region'} "
            f"via {', '.join(out.regions) or '-'}; collisions {out.collisions}; "
            f"{out.sim_time_s:.1f} s simulated in {out.wall_time_s:.1f} s"
        )
    return 0 if out.result.status == "Ready" else 1
