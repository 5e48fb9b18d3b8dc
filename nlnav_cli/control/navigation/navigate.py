"""PlannerNavigator: go_to_location on the robot's own map (control contracts' Navigator).

Plan with A* on the inflated grid, follow the path by pure pursuit within the
model's speed limits, stop short of anything the live scan sees in the way and
plan again around it, then turn to the saved heading. Every step goes through
the same RobotIO as the executor and feeds the tracker, so the map and the
pose estimate keep improving while the robot drives.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from nlnav_cli.control.contracts import Failure, StopFn, Tracker
from nlnav_cli.control.mapping.grid import OccupancyGrid
from nlnav_cli.control.motion.driver import Cancelled
from nlnav_cli.control.navigation.planner import PlanParams, plan_path
from nlnav_cli.sim.interfaces import Pose2D, RobotIO, Scan, Twist, wrap_angle


@dataclass(frozen=True)
class NavParams:
    lookahead_m: float = 0.30
    goal_tolerance_m: float = 0.04
    yaw_tolerance_rad: float = math.radians(2.0)
    speed_fraction: float = 0.85  # of the model's top speed
    turn_fraction: float = 0.6  # of the model's top turn rate
    turn_in_place_rad: float = math.radians(40.0)  # heading errors above this: rotate first
    heading_gain: float = 2.5
    stop_gap_m: float = 0.10  # stop when something is this close ahead of the bumper
    side_gap_m: float = 0.02  # ... or beside the body
    intrusion_m: float = 0.07  # a return this far inside the radius of the path ahead blocks it
    off_path_m: float = 0.30  # replan when this far from the path
    replan_every_s: float = 4.0
    max_blocked: int = 6  # blocked replans before giving up
    close_enough_m: float = 0.25  # blocked this near the goal: stop there instead
    time_per_m_s: float = 8.0  # timeout: base + this per metre of the first path
    base_timeout_s: float = 40.0
    final_turn_timeout_s: float = 10.0
    plan: PlanParams = field(default_factory=PlanParams)


class PlannerNavigator:
    """Drives to a saved pose; needs a tracker with a ``grid`` (MappingTracker)."""

    def __init__(self, params: NavParams | None = None) -> None:
        self.params = params or NavParams()
        self.last_path: list[tuple[float, float]] = []
        # Called after every control step while driving (the executor may set it to report
        # progress for the live line); None: nothing to call.
        self.on_step: Callable[[], None] | None = None

    def go_to(
        self,
        io: RobotIO,
        tracker: Tracker,
        goal: Pose2D,
        name: str,
        should_stop: StopFn,
        on_step: Callable[[], None] | None = None,
    ) -> Failure | None:
        grid: OccupancyGrid | None = getattr(tracker, "grid", None)
        if grid is None:
            return Failure("nav.not_available")
        hooks = [h for h in (on_step, self.on_step) if h is not None]

        def after_step() -> None:
            for hook in hooks:
                hook()

        run = _Run(io, tracker, grid, goal, self.params, after_step if hooks else None)
        outcome = run.drive(should_stop)
        self.last_path = run.path
        _halt(io, tracker, run)
        if outcome == "arrived":
            return None
        if outcome == "stopped":
            raise Cancelled  # the executor's own way of dropping the queue and going Ready
        return Failure(f"nav.{outcome}", {"name": name})


def _halt(io: RobotIO, tracker: Tracker, run: _Run) -> None:
    for _ in range(3):
        run.step(Twist())


class _Run:
    """One go_to: the path, the clock, and the step loop."""

    def __init__(
        self,
        io: RobotIO,
        tracker: Tracker,
        grid: OccupancyGrid,
        goal: Pose2D,
        p: NavParams,
        on_step: Callable[[], None] | None = None,
    ) -> None:
        self.io, self.tracker, self.grid, self.goal, self.p = io, tracker, grid, goal, p
        self.on_step = on_step
        lim = io.limits
        self.radius_m = lim.footprint_radius_m
        self.v_max = lim.max_linear_mps * p.speed_fraction
        self.w_max = lim.max_angular_radps * p.turn_fraction
        self.path: list[tuple[float, float]] = []
        self.index = 0
        self.last_stamp = -math.inf
        self.blocked_points = np.zeros((0, 2))

    def step(self, cmd: Twist) -> None:
        self.io.step(cmd)
        scan = self.io.scan()
        fresh = scan.stamp_s > self.last_stamp
        self.last_stamp = max(self.last_stamp, scan.stamp_s)
        self.tracker.observe(self.io.odometry(), scan if fresh else None)
        if self.on_step is not None:
            self.on_step()

    def plan(self) -> bool:
        pose = self.tracker.pose
        path = plan_path(
            self.grid,
            (pose.x_m, pose.y_m),
            (self.goal.x_m, self.goal.y_m),
            self.radius_m,
            self.p.plan,
            self.blocked_points,
        )
        if path is None:
            return False
        self.path, self.index = path, 0
        return True

    def drive(self, should_stop: StopFn) -> str:
        p = self.p
        if not self.plan():
            return "no_way"
        length = sum(math.dist(a, b) for a, b in zip(self.path, self.path[1:], strict=False))
        deadline = self.io.time_s() + p.base_timeout_s + p.time_per_m_s * length
        last_plan = self.io.time_s()
        blocked = 0
        while True:
            if should_stop():
                return "stopped"
            now = self.io.time_s()
            if now > deadline:
                return "unreachable"
            pose = self.tracker.pose
            to_goal = math.hypot(self.goal.x_m - pose.x_m, self.goal.y_m - pose.y_m)
            if to_goal < p.goal_tolerance_m:
                break
            off = self._advance(pose)
            if off > p.off_path_m or now - last_plan > p.replan_every_s:
                last_plan = now
                if not self.plan():
                    return "unreachable"
            v, w = self._pursuit(pose, to_goal)
            if v > 0 and self._obstructed(pose, self.io.scan()):
                if to_goal < p.close_enough_m:
                    break  # the place itself is tight against something: this is as near as is safe
                blocked += 1
                if blocked > p.max_blocked:
                    return "unreachable"
                self._remember_obstacle(pose, self.io.scan())
                for _ in range(10):  # stand still a moment so the map sees it
                    self.step(Twist())
                last_plan = self.io.time_s()
                if not self.plan():
                    return "unreachable"
                continue
            self.step(Twist(v, w))
        return self._final_turn(should_stop)

    def _advance(self, pose: Pose2D) -> float:
        """Move the path index to the closest point ahead; returns the distance to the path."""
        pts = np.asarray(self.path[self.index :])
        d = np.hypot(pts[:, 0] - pose.x_m, pts[:, 1] - pose.y_m)
        window = d[: max(1, int(1.0 / 0.05))]
        k = int(np.argmin(window))
        self.index += k
        return float(window[k])

    def _pursuit(self, pose: Pose2D, to_goal: float) -> tuple[float, float]:
        p = self.p
        target = self.path[-1]
        for pt in self.path[self.index :]:
            if math.hypot(pt[0] - pose.x_m, pt[1] - pose.y_m) >= p.lookahead_m:
                target = pt
                break
        err = wrap_angle(math.atan2(target[1] - pose.y_m, target[0] - pose.x_m) - pose.yaw_rad)
        if abs(err) > p.turn_in_place_rad:
            return 0.0, math.copysign(self.w_max, err)
        v = self.v_max * max(0.2, math.cos(err)) * min(1.0, 0.3 + to_goal / 0.5)
        w = max(-self.w_max, min(self.w_max, p.heading_gain * err))
        return v, w

    def _obstructed(self, pose: Pose2D, scan: Scan) -> bool:
        """Something the live scan sees on the next stretch of path, or right at the bumper.

        The path keeps the footprint radius from every wall in the map, so a return
        well inside that radius of the path ahead is something new in the way.
        """
        lim = self.io.limits
        pts = _scan_points(scan, lim.lidar_offset_x_m, lim.lidar_offset_y_m)
        bumper = (
            (pts[:, 0] > 0.0)
            & (pts[:, 0] < lim.half_length_m + self.p.stop_gap_m)
            & (np.abs(pts[:, 1]) < lim.half_width_m + self.p.side_gap_m)
        )
        if np.count_nonzero(bumper) >= 2:
            return True
        ahead = np.asarray(self.path[self.index : self.index + 16])
        if len(ahead):  # the ends may lie closer to walls than the radius (snapped start, goal)
            ends = np.asarray([self.path[0], self.path[-1]])
            d_end = np.hypot(
                ahead[:, None, 0] - ends[None, :, 0], ahead[:, None, 1] - ends[None, :, 1]
            )
            ahead = ahead[d_end.min(axis=1) > self.p.plan.snap_m]
        if len(ahead) == 0 or len(pts) == 0:
            return False
        near = pts[np.hypot(pts[:, 0], pts[:, 1]) < 1.2]
        world = _to_map(pose, near)
        d = np.hypot(world[:, None, 0] - ahead[None, :, 0], world[:, None, 1] - ahead[None, :, 1])
        return bool(np.count_nonzero(d.min(axis=1) < self.radius_m - self.p.intrusion_m) >= 3)

    def _remember_obstacle(self, pose: Pose2D, scan: Scan) -> None:
        lim = self.io.limits
        pts = _scan_points(scan, lim.lidar_offset_x_m, lim.lidar_offset_y_m)
        near = pts[np.hypot(pts[:, 0], pts[:, 1]) < 1.0]
        world = _to_map(pose, near)
        self.blocked_points = np.concatenate([self.blocked_points, world])

    def _final_turn(self, should_stop: StopFn) -> str:
        end = self.io.time_s() + self.p.final_turn_timeout_s
        while self.io.time_s() < end:
            if should_stop():
                return "stopped"
            err = wrap_angle(self.goal.yaw_rad - self.tracker.pose.yaw_rad)
            if abs(err) < self.p.yaw_tolerance_rad:
                return "arrived"
            w = max(-self.w_max, min(self.w_max, 3.0 * err))
            if abs(w) < 0.15:
                w = math.copysign(0.15, err)
            self.step(Twist(0.0, w))
        return "arrived"  # in place; the heading is close enough to be useful


def _to_map(pose: Pose2D, pts: np.ndarray) -> np.ndarray:
    c, s = math.cos(pose.yaw_rad), math.sin(pose.yaw_rad)
    x = pose.x_m + c * pts[:, 0] - s * pts[:, 1]
    y = pose.y_m + s * pts[:, 0] + c * pts[:, 1]
    return np.stack([x, y], axis=1)


def _scan_points(scan: Scan, off_x: float, off_y: float) -> np.ndarray:
    r = np.asarray(scan.ranges_m)
    ok = np.isfinite(r) & (r >= scan.range_min_m)
    a = scan.angles_rad()[ok]
    return np.stack([off_x + r[ok] * np.cos(a), off_y + r[ok] * np.sin(a)], axis=1)
