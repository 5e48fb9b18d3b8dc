"""``nlnav rcl``: run an RCL queue headless and report how it went.

A command-line front end, so it lives with the other front ends in ``ui``: it builds a
Simulator and hands the controller its RobotIO side only (the executor wraps it in a
``RobotPort``); ``run_queue`` is that wiring, reused by the robot tests.
"""

from __future__ import annotations

import argparse
import json
import signal
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from nlnav_cli.cli_common import add_fault_arguments, add_robot_arguments, faults_from_args
from nlnav_cli.control.contracts import RunResult
from nlnav_cli.control.executor import Executor
from nlnav_cli.control.params import ControlParams
from nlnav_cli.files import MAX_QUEUE_BYTES, read_text
from nlnav_cli.messages import say
from nlnav_cli.rcl import Command, RclError, parse_queue
from nlnav_cli.safe_text import clean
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
    should_stop: Callable[[], bool] | None = None,
) -> QueueOutcome:
    """Reset ``sim`` to ``start``, run ``queue`` with a fresh Executor, collect the truth."""
    sim.reset(start)
    t0 = time.perf_counter()
    sim_t0 = sim.time_s()
    ex = Executor(sim, params=params)
    result = ex.run(queue, should_stop=should_stop)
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
    p.add_argument(
        "--file",
        metavar="FILE",
        help="read the queue from FILE ('-': standard input) instead of the command line",
    )
    p.add_argument(
        "--max-sim-s",
        type=float,
        default=MAX_SIM_S,
        metavar="S",
        help=f"stop the queue after S simulated seconds (default {MAX_SIM_S:.0f})",
    )
    p.add_argument(
        "queue", nargs="?", help="a JSON list of commands, e.g. '[[\"count_left\", 2]]'"
    )
    p.epilog = (
        f"Bounds: at most {MAX_QUEUE_COMMANDS} commands per queue, {MAX_QUEUE_BYTES // 1024} KB "
        "per queue file, and --max-sim-s simulated seconds per queue. Ctrl-C stops the robot "
        "and reports what ran (exit 130)."
    )
    p.set_defaults(func=run)


# Bounds on one queue: a queue of 2,000 turns would run for minutes of wall time.
MAX_QUEUE_COMMANDS = 200
MAX_SIM_S = 900.0  # simulated seconds per queue, as nlnav eval's --max-sim-s


def _queue_text(args: argparse.Namespace) -> str:
    """The queue's JSON text from the argument, a file or stdin; raises RclError or OSError."""
    if args.file is None:
        if args.queue is None:
            raise RclError("give a queue, or --file FILE ('-' for standard input)")
        return str(args.queue)
    if args.queue is not None:
        raise RclError("give the queue or --file, not both")
    if args.file == "-":
        raw = sys.stdin.buffer.read(MAX_QUEUE_BYTES + 1)
        if len(raw) > MAX_QUEUE_BYTES:
            raise RclError(f"standard input holds more than {MAX_QUEUE_BYTES // 1024} KB")
        return raw.decode("utf-8", errors="replace")
    return read_text(args.file, max_bytes=MAX_QUEUE_BYTES)


def _err(text: object) -> None:
    print(clean(text, limit=500), file=sys.stderr)


def run(args: argparse.Namespace) -> int:
    try:
        return _run(args)
    except KeyboardInterrupt:  # before or after the robot drives: nothing to report
        _err(say("files.rcl_interrupted"))
        return 130


def _run(args: argparse.Namespace) -> int:
    if not args.max_sim_s > 0:
        _err(say("cli.bad_queue", why="--max-sim-s must be above 0"))
        return 2
    try:
        queue = parse_queue(_queue_text(args))
        if len(queue) > MAX_QUEUE_COMMANDS:
            raise RclError(say("files.queue_too_long", count=len(queue), limit=MAX_QUEUE_COMMANDS))
    except RclError as exc:
        _err(say("cli.bad_queue", why=exc))
        return 2
    except (OSError, UnicodeDecodeError) as exc:
        _err(say("cli.bad_queue", why=getattr(exc, "strerror", None) or exc))
        return 2
    try:
        faults: Faults = faults_from_args(args)
        sim = Simulator(args.world, args.start, robot=args.robot, seed=args.seed, faults=faults)
    except (WorldError, ValueError, OSError) as exc:
        _err(exc)
        return 2
    interrupted: list[bool] = []
    over_time: list[bool] = []
    began: list[float] = []  # simulated time when the queue began (the first check)

    def on_int(signum: int, frame: object) -> None:
        interrupted.append(True)  # the executor stops the robot and returns what ran

    def should_stop() -> bool:
        now = sim.time_s()
        began[:] = began or [now]
        if not over_time and now - began[0] > args.max_sim_s:
            over_time.append(True)
        return bool(interrupted or over_time)

    old = signal.signal(signal.SIGINT, on_int)
    try:
        out = run_queue(queue, sim, start=args.start, should_stop=should_stop)
    finally:
        signal.signal(signal.SIGINT, old)
        sim.close()
    if args.json:
        record = out.to_json()
        if interrupted or over_time:
            record["stopped_by"] = "interrupt" if interrupted else "max_sim_s"
        print(json.dumps(record))
    else:
        for line in out.lines():
            print(clean(line))  # a place name in save_location comes from the person
        print(
            f"status {out.result.status}; ended in {clean(out.final_region or 'no region')} "
            f"via {clean(', '.join(out.regions) or '-')}; collisions {out.collisions}; "
            f"{out.sim_time_s:.1f} s simulated in {out.wall_time_s:.1f} s"
        )
    if interrupted:
        _err(say("files.rcl_interrupted"))
        return 130
    if over_time:
        _err(say("files.rcl_time_cap", limit_s=args.max_sim_s))
        return 1
    return 0 if out.result.status == "Ready" else 1
