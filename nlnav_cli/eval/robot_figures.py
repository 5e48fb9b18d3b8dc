"""``nlnav robot``: the README's robot figures, each from this one command.

- ``cases``: the robot-issue cases (the three house paths, both ``down_hall_turn``s, office
  counts 1-7) per fault setting and seed; a case passes in the right region by the right
  path, Ready, with no collision (``count_left 7`` passes when it fails cleanly).
- ``turns``: the error of ``turn_left``/``turn_right`` (90 degrees) and ``turn_around``
  (180) against the true heading, worst and best, per odometry model.
- ``worlds``: one plausible RCL queue for each writer-kit task on the hand-drawn worlds
  (``worlds/tasks.jsonl``), no faults: does the robot reach the goal by the path?
- ``pose``: the pose estimate's error against the truth over the whole route of the three
  study paths in one mapping session, measured at every control step: the worst on the
  route, where it was, and the error at the end; with lidar noise 0 and 0.01.

The truth (true pose, regions) is read here, on the evaluation side, never by the controller.
"""

from __future__ import annotations

import argparse
import math
import multiprocessing as mp
import os
import sys
from dataclasses import dataclass
from typing import Any

from nlnav_cli.sim.faults import Faults

PARTS = ("cases", "turns", "pose", "worlds")
REAL_ODOMETRY = {"odom_noise": 0.02, "odom_bias": 0.02, "wheel_slip": 0.02}


@dataclass(frozen=True)
class Setting:
    label: str
    robot: str
    faults: Faults


SETTINGS: dict[str, Setting] = {
    "noise": Setting(
        "lidar noise 0.01, odometry noise 0.02",
        "waffle_pi",
        Faults(lidar_noise_m=0.01, odom_noise=0.02),
    ),
    "real": Setting(
        "lidar noise 0.01, real odometry (noise 0.02, bias 0.02, slip 0.02)",
        "waffle_pi",
        Faults(lidar_noise_m=0.01, **REAL_ODOMETRY),
    ),
    "all": Setting(
        "real odometry, lidar noise 0.02, dropout 0.05, clutter 6",
        "waffle_pi",
        Faults(lidar_noise_m=0.02, lidar_dropout=0.05, clutter=6, **REAL_ODOMETRY),
    ),
    "burger": Setting(
        "burger model, lidar noise 0.01, real odometry",
        "burger",
        Faults(lidar_noise_m=0.01, **REAL_ODOMETRY),
    ),
}

TURN_MODELS: dict[str, Faults] = {
    "no noise": Faults(),
    "lidar 0.01, odometry noise 0.02": Faults(lidar_noise_m=0.01, odom_noise=0.02),
    "lidar 0.01, real odometry": Faults(lidar_noise_m=0.01, **REAL_ODOMETRY),
}

# (world, start, queue, goal, path or None, failure key expected or None)
Case = tuple[str, str, list[list[Any]], str | None, tuple[str, ...] | None, str | None]


def cases() -> list[Case]:
    from nlnav_cli.eval.study import study_paths

    out: list[Case] = [
        (sp.world, sp.start, [c.to_json() for c in sp.rcl], sp.goal, sp.path, None)
        for sp in study_paths()
    ]
    out.append(
        ("house", "start", [["down_hall_turn", "left"]], "B", ("entrance", "hall1", "B"), None)
    )
    out.append(
        (
            "house",
            "start",
            [["down_hall_turn", "right"]],
            "hall2",
            ("entrance", "hall1", "hall2"),
            None,
        )
    )
    for k in range(1, 6):
        for side, room in (("left", "L"), ("right", "R")):
            out.append(
                (
                    "office",
                    "start",
                    [[f"count_{side}", k]],
                    f"{room}{k}",
                    ("corridor", f"{room}{k}"),
                    None,
                )
            )
    out.append(("office", "start", [["count_left", 6]], "north_hall", None, None))
    out.append(("office", "start", [["count_left", 7]], None, None, "robot.count_not_found"))
    return out


def _run_cases(setting: str, seed: int) -> tuple[int, int, list[str]]:
    from nlnav_cli.control.executor import Executor
    from nlnav_cli.eval.cases.judge import collapse
    from nlnav_cli.rcl import command_from_json
    from nlnav_cli.sim.simulator import Simulator

    st = SETTINGS[setting]
    sims: dict[str, Simulator] = {}
    ok, failed = 0, []
    try:
        for world, start, queue, goal, path, fail_key in cases():
            if world not in sims:
                sims[world] = Simulator(world, start, robot=st.robot, seed=seed, faults=st.faults)
            sim = sims[world]
            sim.reset(start)
            result = Executor(sim).run([command_from_json(c) for c in queue])
            if fail_key is not None:
                good = result.failure is not None and result.failure.key == fail_key
            else:
                good = str(result.status) == "Ready" and sim.region() == goal
                good = good and (path is None or collapse(sim.regions_visited()) == path)
            good = good and sim.collisions == 0
            ok += good
            if not good:
                failed.append(f"{world} {start} {queue}: {result.message} ({sim.region()})")
    finally:
        for sim in sims.values():
            sim.close()
    return ok, len(cases()), failed


def _run_turns(model: str, seed: int) -> list[tuple[float, float]]:
    """(commanded degrees, true error in degrees) of three turns from the house start."""
    from nlnav_cli.control.executor import Executor
    from nlnav_cli.rcl import Command
    from nlnav_cli.sim.interfaces import wrap_angle
    from nlnav_cli.sim.simulator import Simulator

    out = []
    with Simulator("house", "start", seed=seed, faults=TURN_MODELS[model]) as sim:
        for name, deg in (("turn_left", 90.0), ("turn_right", -90.0), ("turn_around", 180.0)):
            sim.reset("start")
            y0 = sim.true_pose().yaw_rad
            Executor(sim).run([Command(name)])
            turned = wrap_angle(sim.true_pose().yaw_rad - y0)
            out.append((abs(deg), abs(math.degrees(wrap_angle(turned - math.radians(deg))))))
    return out


class _RouteRecorder:
    """A RobotIO over the simulator that measures the estimate's error before every step
    (the tracker has then seen everything up to the truth's current state)."""

    def __init__(self, sim: Any) -> None:
        self.sim = sim
        self.tracker: Any = None
        self.worst = (0.0, 0.0, "")  # metres, degrees, region
        self.worst_deg = 0.0
        self.limits = sim.limits
        self.control_period_s = sim.control_period_s

    def time_s(self) -> float:
        return self.sim.time_s()

    def scan(self) -> Any:
        return self.sim.scan()

    def odometry(self) -> Any:
        return self.sim.odometry()

    def step(self, cmd: Any) -> None:
        self.measure()
        self.sim.step(cmd)

    def measure(self) -> tuple[float, float]:
        e_m, e_deg = pose_error(self.tracker.pose, self.sim.true_pose(), self.sim.start_pose)
        if e_m > self.worst[0]:
            self.worst = (e_m, e_deg, self.sim.region() or "a door")
        self.worst_deg = max(self.worst_deg, e_deg)
        return e_m, e_deg


def pose_error(estimate: Any, true_world: Any, start_world: Any) -> tuple[float, float]:
    """(metres, degrees) between a map-frame estimate and the true pose (map = start frame)."""
    from nlnav_cli.control.mapping.slam import compose, inverse
    from nlnav_cli.sim.interfaces import wrap_angle

    t = compose(inverse(start_world), true_world)
    return (
        math.hypot(estimate.x_m - t.x_m, estimate.y_m - t.y_m),
        abs(math.degrees(wrap_angle(estimate.yaw_rad - t.yaw_rad))),
    )


def _run_pose(lidar_noise: float, seed: int) -> dict[str, Any]:
    from nlnav_cli.control.executor import Executor
    from nlnav_cli.control.mapping.slam import MappingTracker
    from nlnav_cli.control.navigation.navigate import PlannerNavigator
    from nlnav_cli.eval.study import study_paths
    from nlnav_cli.sim.simulator import Simulator

    faults = Faults(lidar_noise_m=lidar_noise, **REAL_ODOMETRY)
    with Simulator("house", "start", seed=seed, faults=faults) as sim:
        rec = _RouteRecorder(sim)
        rec.tracker = MappingTracker(sim.limits)
        ex = Executor(rec, tracker=rec.tracker, navigator=PlannerNavigator())
        reached = []
        odom_worst = 0.0
        for sp in study_paths():
            ex.run(sp.rcl)
            reached.append(sim.region() == sp.goal)
            o_m, _ = pose_error(sim.odometry().pose, sim.true_pose(), sim.start_pose)
            odom_worst = max(odom_worst, o_m)
        end_m, end_deg = rec.measure()
        return {
            "worst_m": rec.worst[0],
            "worst_where": rec.worst[2],
            "worst_deg": rec.worst_deg,
            "end_m": end_m,
            "end_deg": end_deg,
            "odom_m": odom_worst,
            "reached": all(reached),
        }


def _task(item: tuple[str, str, Any, int]) -> tuple[str, str, Any, int, Any]:
    part, key, arg, seed = item
    if part == "cases":
        return part, key, arg, seed, _run_cases(key, seed)
    if part == "turns":
        return part, key, arg, seed, _run_turns(key, seed)
    if part == "worlds":
        return part, key, arg, seed, _run_world_task(arg)
    return part, key, arg, seed, _run_pose(arg, seed)


def register(subparsers: Any) -> None:
    p = subparsers.add_parser(
        "robot", help="the README's robot figures: cases per fault setting, turns, pose error"
    )
    p.add_argument("parts", nargs="*", metavar="PART", help="cases, turns, pose, worlds (all)")
    p.add_argument("--seeds", type=int, default=5, help="seeds per setting (cases, pose)")
    p.add_argument("--turn-seeds", type=int, default=15, help="seeds for the turn errors")
    p.add_argument(
        "--settings", default=",".join(SETTINGS), help="comma-separated: " + ", ".join(SETTINGS)
    )
    p.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    parts = args.parts or list(PARTS)
    settings = [s for s in args.settings.split(",") if s]
    if any(p not in PARTS for p in parts) or any(s not in SETTINGS for s in settings):
        print(
            f"nlnav: parts are {', '.join(PARTS)}; settings {', '.join(SETTINGS)}", file=sys.stderr
        )
        return 2
    if min(args.seeds, args.turn_seeds, args.jobs) < 1:
        print("nlnav: --seeds, --turn-seeds and --jobs must be 1 or more", file=sys.stderr)
        return 2
    tasks: list[tuple[str, str, Any, int]] = []
    if "cases" in parts:
        tasks += [("cases", s, None, seed) for s in settings for seed in range(1, args.seeds + 1)]
    if "turns" in parts:
        tasks += [("turns", m, None, seed) for m in TURN_MODELS for seed in range(args.turn_seeds)]
    if "pose" in parts:
        tasks += [("pose", f"{n}", n, seed) for n in (0.0, 0.01) for seed in range(args.seeds)]
    if "worlds" in parts:
        tasks += [("worlds", t["world"], t, 0) for t in world_tasks()]
    results: list[tuple[str, str, Any, int, Any]] = []
    with mp.get_context("spawn").Pool(max(1, min(args.jobs, len(tasks)))) as pool:
        for done, res in enumerate(pool.imap_unordered(_task, tasks), 1):
            results.append(res)
            print(f"{done}/{len(tasks)} runs ({res[0]} {res[1]})", file=sys.stderr, flush=True)
            if res[0] == "cases":
                for why in res[4][2]:
                    print(f"failed [{res[1]} seed {res[3]}] {why}", file=sys.stderr, flush=True)
    results.sort(key=lambda r: (r[0], r[1], r[3]))
    out: list[str] = []
    if "cases" in parts:
        out += _cases_table(results, settings, args.seeds)
    if "turns" in parts:
        out += _turns_table(results, args.turn_seeds)
    if "pose" in parts:
        out += _pose_table(results, args.seeds)
    if "worlds" in parts:
        out += _worlds_table(results)
    sys.stdout.write("\n".join(out) + "\n")
    return 0


def _cases_table(results: list, settings: list[str], seeds: int) -> list[str]:
    lines = ["| setting | seeds | passed | worst seed | best seed |", "|---|---|---|---|---|"]
    for s in settings:
        per = [r[4] for r in results if r[0] == "cases" and r[1] == s]
        ok, n = sum(p[0] for p in per), sum(p[1] for p in per)
        worst, best = min(p[0] for p in per), max(p[0] for p in per)
        each = per[0][1]
        lines.append(
            f"| {SETTINGS[s].label} | 1-{seeds} | {ok}/{n} | {worst}/{each} | {best}/{each} |"
        )
    return [*lines, "", f"`nlnav robot cases --seeds {seeds}` ({len(cases())} cases a seed)", ""]


def _turns_table(results: list, seeds: int) -> list[str]:
    lines = [
        "| odometry | 90° worst | 90° best | 180° worst | 180° best |",
        "|---|---|---|---|---|",
    ]
    for model in TURN_MODELS:
        errs = [e for r in results if r[0] == "turns" and r[1] == model for e in r[4]]
        q = [e for d, e in errs if d == 90.0]
        h = [e for d, e in errs if d == 180.0]
        lines.append(f"| {model} | {max(q):.2f}° | {min(q):.2f}° | {max(h):.2f}° | {min(h):.2f}° |")
    note = f"`nlnav robot turns --turn-seeds {seeds}`: {2 * seeds} turns of 90° and {seeds} of 180°"
    return [*lines, "", note + " per row, from the house start, against the true heading.", ""]


def _pose_table(results: list, seeds: int) -> list[str]:
    lines = [
        "| lidar noise | worst on the route, worst seed | best seed | heading, worst | "
        "at the end, worst | raw odometry at path ends, worst | all paths reached |",
        "|---|---|---|---|---|---|---|",
    ]
    for noise in ("0.0", "0.01"):
        per = [r[4] for r in results if r[0] == "pose" and r[1] == noise]
        w = max(per, key=lambda p: p["worst_m"])
        b = min(per, key=lambda p: p["worst_m"])
        reached = sum(p["reached"] for p in per)
        lines.append(
            f"| {noise} | {w['worst_m']:.3f} m (in {w['worst_where']}) | {b['worst_m']:.3f} m | "
            f"{max(p['worst_deg'] for p in per):.2f}° | "
            f"{max(p['end_m'] for p in per):.3f} m | {max(p['odom_m'] for p in per):.2f} m | "
            f"{reached}/{len(per)} |"
        )
    note = (
        f"`nlnav robot pose --seeds {seeds}`: the three study paths in one mapping session "
        "per seed, real odometry (noise 0.02, bias 0.02, slip 0.02), the error measured at "
        "every control step."
    )
    return [*lines, "", note, ""]


def world_tasks() -> list[dict[str, Any]]:
    import json

    from nlnav_cli.paths import worlds_dir

    with open(worlds_dir() / "tasks.jsonl", encoding="utf-8") as fh:
        return [json.loads(line) for line in fh if line.strip()]


def _run_world_task(task: dict[str, Any]) -> tuple[bool, str]:
    from nlnav_cli.control.executor import Executor
    from nlnav_cli.eval.cases.judge import collapse
    from nlnav_cli.rcl import RclError, command_from_json
    from nlnav_cli.sim.simulator import Simulator

    try:
        queue = [command_from_json(c) for c in task["rcl"]]
    except RclError as exc:
        return False, f"not RCL yet: {exc}"
    with Simulator(task["world"], task["start"]) as sim:
        result = Executor(sim).run(queue)
        regions = collapse(sim.regions_visited())
        good = str(result.status) == "Ready" and sim.region() == task["goal"]
        good = good and list(regions) == task["path"] and sim.collisions == 0
        return good, f"{result.message} (ended in {sim.region()}, via {', '.join(regions)})"


def _worlds_table(results: list) -> list[str]:
    lines = ["| world | tasks reached | failed (task: what happened) |", "|---|---|---|"]
    for world in dict.fromkeys(r[1] for r in results if r[0] == "worlds"):
        per = sorted((r for r in results if r[0] == "worlds" and r[1] == world),
                     key=lambda r: r[2]["task"])  # fmt: skip
        ok = sum(r[4][0] for r in per)
        bad = "; ".join(f"{r[2]['task']}: {r[4][1]}" for r in per if not r[4][0])
        lines.append(f"| {world} | {ok}/{len(per)} | {bad or '-'} |")
    return [*lines, "", "`nlnav robot worlds`: one RCL queue per task of `worlds/tasks.jsonl`.", ""]
