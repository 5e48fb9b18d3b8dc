"""MappingTracker: odometry corrected by matching scans to the map it builds as it drives.

The estimate is ``correction * odometry``: between keyframes the pose follows
the wheel odometry; at a keyframe (the robot moved or turned enough since the
last one) the new scan is matched to the map, the correction is updated, and
the scan is added to the map at the corrected pose. Doing the expensive work
only at keyframes keeps the whole simulation well above 30x real time.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass, field

import numpy as np

from nlnav_cli.control.mapping.grid import GridParams, OccupancyGrid, integrate_all
from nlnav_cli.control.mapping.scan_match import Field, MatchParams, likelihood_field, match_scan
from nlnav_cli.sim.interfaces import Odometry, Pose2D, RobotLimits, Scan, wrap_angle


def compose(a: Pose2D, b: Pose2D) -> Pose2D:
    """a * b: pose b given in frame a, expressed in a's parent frame."""
    c, s = math.cos(a.yaw_rad), math.sin(a.yaw_rad)
    x = a.x_m + c * b.x_m - s * b.y_m
    y = a.y_m + s * b.x_m + c * b.y_m
    return Pose2D(x, y, wrap_angle(a.yaw_rad + b.yaw_rad))


def inverse(a: Pose2D) -> Pose2D:
    c, s = math.cos(a.yaw_rad), math.sin(a.yaw_rad)
    return Pose2D(-c * a.x_m - s * a.y_m, s * a.x_m - c * a.y_m, wrap_angle(-a.yaw_rad))


@dataclass(frozen=True)
class SlamParams:
    keyframe_m: float = 0.20  # odometry travel that triggers a keyframe
    keyframe_rad: float = math.radians(10.0)
    keyframe_s: float = 3.0  # and at least this often while the robot stands still
    max_match_points: int = 100  # beams used for matching (evenly subsampled)
    trail_step_m: float = 0.05
    max_trail_points: int = 20_000  # bounds memory over a long session (1 km at 5 cm)
    match_window_m: float = 4.2  # half-width of the likelihood-field window
    field_reuse_m: float = 0.4  # the field is rebuilt when the robot is this far from its centre
    field_reuse_keyframes: int = 4  # ... or after this many keyframes
    grid: GridParams = field(default_factory=GridParams)
    # Matching uses its own finer grid: against 5 cm cells the matcher's heading picks up
    # a bias whenever the walls are not aligned with the cells, and the map bends.
    match_grid: GridParams = field(
        default_factory=lambda: GridParams(resolution_m=0.025, free_step_cells=2.0)
    )
    match: MatchParams = field(default_factory=lambda: MatchParams(field_radius_cells=6))


@dataclass(frozen=True)
class SlamStats:
    keyframes: int
    matched: int  # keyframes whose scan match was accepted
    last_score: float


class MappingTracker:
    """A Tracker (control contracts) that builds an OccupancyGrid and corrects odometry."""

    def __init__(
        self,
        limits: RobotLimits,
        *,
        params: SlamParams | None = None,
        grid: OccupancyGrid | None = None,
    ) -> None:
        self.params = params or SlamParams()
        self.limits = limits
        self.grid = grid if grid is not None else OccupancyGrid(self.params.grid)
        self._match_grid = _finer(self.grid, self.params.match_grid)
        self._lidar = Pose2D(limits.lidar_offset_x_m, limits.lidar_offset_y_m, 0.0)
        self._correction = Pose2D(0.0, 0.0, 0.0)  # map <- odometry
        self._odom = Pose2D(0.0, 0.0, 0.0)
        self._pose = compose(self._correction, self._odom)
        self._history: deque[tuple[float, Pose2D]] = deque(maxlen=64)
        self._last_scan_stamp = -math.inf
        self._key_odom: Pose2D | None = None
        self._key_stamp = -math.inf
        self._keyframes = 0
        self._matched = 0
        self._last_score = 0.0
        self._field: Field | None = None
        self._field_age = 0
        self.trail: list[tuple[float, float]] = [(0.0, 0.0)]

    # -- Tracker protocol -------------------------------------------------------
    @property
    def pose(self) -> Pose2D:
        # correction * odometry, made by observe (the only place either changes), once a
        # control step: the driver reads it several times a step
        return self._pose

    def observe(self, odom: Odometry, scan: Scan | None) -> None:
        self._odom = odom.pose
        self._history.append((odom.stamp_s, odom.pose))
        if scan is not None and scan.stamp_s > self._last_scan_stamp:
            self._last_scan_stamp = scan.stamp_s
            self._on_scan(scan)
        self._pose = p = compose(self._correction, self._odom)
        tx, ty = self.trail[-1]
        if math.hypot(p.x_m - tx, p.y_m - ty) >= self.params.trail_step_m:
            self.trail.append((p.x_m, p.y_m))
            if len(self.trail) > self.params.max_trail_points:  # thin it; the shape stays
                del self.trail[1::2]

    @property
    def stats(self) -> SlamStats:
        return SlamStats(self._keyframes, self._matched, self._last_score)

    # -- internals --------------------------------------------------------------
    def _odom_at(self, stamp_s: float) -> Pose2D:
        """Odometry pose at a past instant, interpolated from the recent history."""
        hist = self._history
        if not hist or stamp_s >= hist[-1][0]:
            return self._odom
        if stamp_s <= hist[0][0]:
            return hist[0][1]
        items = list(hist)
        for (t0, p0), (t1, p1) in zip(items[-2::-1], items[:0:-1], strict=True):
            if t0 <= stamp_s <= t1:
                f = 0.0 if t1 <= t0 else (stamp_s - t0) / (t1 - t0)
                dyaw = wrap_angle(p1.yaw_rad - p0.yaw_rad)
                return Pose2D(
                    p0.x_m + f * (p1.x_m - p0.x_m),
                    p0.y_m + f * (p1.y_m - p0.y_m),
                    wrap_angle(p0.yaw_rad + f * dyaw),
                )
        return self._odom

    def _is_keyframe(self, odom: Pose2D, stamp_s: float) -> bool:
        k = self._key_odom
        if k is None:
            return True
        moved = math.hypot(odom.x_m - k.x_m, odom.y_m - k.y_m) >= self.params.keyframe_m
        turned = abs(wrap_angle(odom.yaw_rad - k.yaw_rad)) >= self.params.keyframe_rad
        return moved or turned or stamp_s - self._key_stamp >= self.params.keyframe_s

    def _on_scan(self, scan: Scan) -> None:
        odom = self._odom_at(scan.stamp_s)
        if not self._is_keyframe(odom, scan.stamp_s):
            return
        ranges = np.asarray(scan.ranges_m, dtype=np.float64)
        angles = scan.angles_rad()
        predicted = compose(self._correction, odom)
        if self._key_odom is not None or self._match_grid.occupied().any():  # a stored map too
            pts = self._match_points(ranges, angles, scan)
            result = match_scan(self._field_at(predicted), pts, predicted, self.params.match)
            self._last_score = result.score
            if result.accepted:
                self._matched += 1
                self._correction = compose(result.pose, inverse(odom))
                predicted = result.pose
        sensor = compose(predicted, self._lidar)
        integrate_all(
            (self.grid, self._match_grid), sensor, ranges, angles,
            range_min_m=scan.range_min_m, range_max_m=scan.range_max_m,
        )  # fmt: skip
        self._key_odom = odom
        self._key_stamp = scan.stamp_s
        self._keyframes += 1

    def _field_at(self, pose: Pose2D) -> Field:
        """The likelihood field around ``pose``, reused while the robot stays near its centre:
        cells added since then are at the frontier, which matching leaves out anyway."""
        p = self.params
        f = self._field
        if f is not None and self._field_age < p.field_reuse_keyframes:
            half = p.match_window_m
            cx, cy = f.x0_m + half, f.y0_m + half
            if math.hypot(pose.x_m - cx, pose.y_m - cy) < p.field_reuse_m:
                self._field_age += 1
                return f
        self._field = likelihood_field(self._match_grid, pose, p.match_window_m, p.match)
        self._field_age = 0
        return self._field

    def _match_points(self, ranges: np.ndarray, angles: np.ndarray, scan: Scan) -> np.ndarray:
        """Scan returns as (n, 2) points in the base frame, at most max_match_points of them."""
        ok = np.isfinite(ranges) & (ranges >= scan.range_min_m) & (ranges < scan.range_max_m)
        idx = np.flatnonzero(ok)
        m = self.params.max_match_points
        if len(idx) > m:
            idx = idx[np.linspace(0, len(idx) - 1, m).astype(np.int64)]
        r, a = ranges[idx], angles[idx]
        x = self._lidar.x_m + r * np.cos(a)
        y = self._lidar.y_m + r * np.sin(a)
        return np.stack([x, y], axis=1)


def _finer(grid: OccupancyGrid, params: GridParams) -> OccupancyGrid:
    """A matching grid at ``params``' resolution holding what ``grid`` knows already."""
    fine = OccupancyGrid(params)
    k = grid.resolution_m / params.resolution_m
    if not grid.occupied().any() or abs(k - round(k)) > 1e-9:
        return fine
    n = int(round(k))
    fine.logodds = np.repeat(np.repeat(grid.logodds, n, axis=0), n, axis=1)
    fine.origin_x_m, fine.origin_y_m = grid.origin_x_m, grid.origin_y_m
    return fine
