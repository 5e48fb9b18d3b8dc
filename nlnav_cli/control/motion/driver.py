"""The one place where the controller touches the robot: step, sense, check stop and bounds.

Behaviours call ``Driver.step(twist)``; it forwards the command, feeds the
tracker, reports progress, raises ``Cancelled`` when the person says stop and
``CommandFailed`` when a command runs past its bound. Each new lidar sweep
becomes a ``View``: the hits and beams in the *axis frame* (x along the
hallway axis the driver keeps, y to the left), so behaviours reason about
walls square to the hallway even when the robot is a little askew.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from nlnav_cli.control.contracts import Failure, StopFn, Tracker
from nlnav_cli.control.params import ControlParams
from nlnav_cli.control.sensing.geometry import FAR_M, base_points, to_axis
from nlnav_cli.sim.interfaces import Odometry, Pose2D, RobotIO, Scan, Twist, wrap_angle


class Cancelled(Exception):
    """The person asked the robot to stop."""


class CommandFailed(Exception):
    """A behaviour could not finish; carries the reason for the dialog."""

    def __init__(self, failure: Failure) -> None:
        super().__init__(failure.key)
        self.failure = failure


@dataclass(frozen=True, eq=False)
class View:
    """One lidar sweep, interpreted at the odometry pose it was taken from."""

    scan: Scan
    pose: Pose2D  # odometry pose when the sweep arrived
    rel_yaw_rad: float  # heading minus axis
    bx: np.ndarray  # hits, base frame
    by: np.ndarray
    ax: np.ndarray  # hits, axis frame
    ay: np.ndarray
    s_m: float  # the robot's place along and across the axis at the sweep (see Driver.along)
    l_m: float

    # Per beam, made only when asked (one behaviour reads them, most sweeps nobody does).
    @functools.cached_property
    def beam_th(self) -> np.ndarray:
        """Every beam's direction in the axis frame."""
        return self.scan.angles_rad() + self.rel_yaw_rad

    @functools.cached_property
    def beam_r(self) -> np.ndarray:
        """Every beam's range, FAR_M for no return."""
        r = np.asarray(self.scan.ranges_m, dtype=float)
        return np.where(np.isfinite(r) & (r >= self.scan.range_min_m), r, FAR_M)


class Driver:
    def __init__(self, io: RobotIO, tracker: Tracker, params: ControlParams) -> None:
        self.io = io
        self.limits = io.limits
        self.tracker = tracker
        self.params = params
        self.odom: Odometry = io.odometry()
        self.axis_yaw_rad = self.odom.pose.yaw_rad  # the hallway direction, odometry frame
        self.anchor_yaw_rad = self.axis_yaw_rad  # the axis as the last turn left it
        self.travelled_m = 0.0
        self._s_m = 0.0  # integrated along/across the axis, so re-estimating the axis never jumps
        self._l_m = 0.0
        self.view: View | None = None
        self._stamp: float | None = None
        self._deadline_s = math.inf
        self.should_stop: StopFn = lambda: False
        self.on_view: Callable[[], None] = lambda: None
        self.counted: int | None = None  # for progress reports
        self.target: int | None = None

    # -- bounds -------------------------------------------------------------
    def begin_command(self) -> None:
        self._deadline_s = self.io.time_s() + self.params.max_command_s
        self.counted = self.target = None

    # -- stepping -------------------------------------------------------------
    def step(self, cmd: Twist) -> View | None:
        """Send one command; returns the new View when a fresh sweep arrived."""
        if self.should_stop():
            self.io.step(Twist())
            raise Cancelled
        if self.io.time_s() > self._deadline_s:
            self.io.step(Twist())
            raise CommandFailed(Failure("robot.too_long"))
        before = self.odom.pose
        self.io.step(cmd)
        self.odom = self.io.odometry()
        p = self.odom.pose
        dx, dy = p.x_m - before.x_m, p.y_m - before.y_m
        self.travelled_m += math.hypot(dx, dy)
        c, s = math.cos(self.axis_yaw_rad), math.sin(self.axis_yaw_rad)
        self._s_m += c * dx + s * dy
        self._l_m += -s * dx + c * dy
        scan = self.io.scan()
        fresh = scan.stamp_s != self._stamp
        self.tracker.observe(self.odom, scan if fresh else None)
        if not fresh:
            return None
        self._stamp = scan.stamp_s
        self.view = self._make_view(scan)
        self.on_view()
        return self.view

    def sense(self) -> View:
        """The current view without moving (used when a behaviour starts)."""
        scan = self.io.scan()
        if self.view is None or scan.stamp_s != self._stamp:
            self._stamp = scan.stamp_s
            self.view = self._make_view(scan)
        return self.view

    def halt(self, max_s: float = 1.5) -> None:
        """Command zero velocity until the wheels have stopped."""
        t_end = self.io.time_s() + max_s
        while self.io.time_s() < t_end:
            self.step(Twist())
            if abs(self.odom.linear_mps) < 0.005 and abs(self.odom.angular_radps) < 0.01:
                break

    def _make_view(self, scan: Scan) -> View:
        pose = self.odom.pose
        rel = wrap_angle(pose.yaw_rad - self.axis_yaw_rad)
        bx, by = base_points(scan, self.limits)
        ax, ay = to_axis(bx, by, rel)
        return View(scan, pose, rel, bx, by, ax, ay, self._s_m, self._l_m)

    # -- the axis frame ---------------------------------------------------------
    def along(self, view: View | None = None) -> tuple[float, float]:
        """(s, l): distance driven along and across the hallway axis (now, or at a sweep).

        Integrated step by step on the current axis, so local positions stay
        consistent when the axis estimate is refined far from the origin.
        """
        if view is not None:
            return view.s_m, view.l_m
        return self._s_m, self._l_m

    def rel_yaw(self) -> float:
        return wrap_angle(self.odom.pose.yaw_rad - self.axis_yaw_rad)

    def nudge_axis(self, wall_angle_rad: float, weight: float) -> None:
        """Move the axis toward a measured wall direction (angle in the axis frame)."""
        if abs(wall_angle_rad) < math.radians(8.0):
            axis = wrap_angle(self.axis_yaw_rad + weight * wall_angle_rad)
            off = wrap_angle(axis - self.anchor_yaw_rad)
            leash = self.params.axis_leash_rad
            self.axis_yaw_rad = wrap_angle(self.anchor_yaw_rad + max(-leash, min(leash, off)))

    def set_axis(self, yaw_rad: float) -> None:
        """A new hallway direction (after a turn): the axis and its anchor."""
        self.axis_yaw_rad = self.anchor_yaw_rad = wrap_angle(yaw_rad)
