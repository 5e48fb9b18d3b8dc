"""Counting openings on one side (thesis 3.3, made robust), as a state machine over sweeps.

Per sweep it is given the side distance (median over beams around 90 degrees)
and the robot's place in the axis frame. The wall line is kept in the axis
frame (so steering around a box does not move it) as a high percentile of
recent wall distances: a box by the wall is nearer than the wall and rarely
fills the window, so it never becomes the baseline that makes the wall behind
it look like an opening. An opening counts once (then re-arms when the wall is
back) when the side is both 1.5x the baseline and ``opening_depth_m`` deeper,
for ``confirm_scans`` sweeps, and the gap along the wall is wide enough.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass

import numpy as np

from nlnav_cli.control.params import ControlParams


@dataclass(frozen=True)
class Opening:
    """An opening seen on the side: where it begins and ends along the axis (odometry frame)."""

    near_s: float
    far_s: float  # math.inf until the far jamb is seen
    wall_m: float  # distance from the robot to the side wall when it was found
    threshold_m: float  # side distances beyond this were open


def opening_span(
    ax: np.ndarray, ay: np.ndarray, side: str, threshold_m: float, x_probe_m: float = 0.0
) -> tuple[float, float]:
    """(near, far) x of the nearest points closer than the threshold behind and ahead of the probe.

    Anything on that side nearer than the threshold (a jamb, the end wall, a box)
    bounds the opening; -inf / inf when nothing bounds it in this sweep.
    """
    sign = 1.0 if side == "left" else -1.0
    lat = sign * ay
    sel = (lat > 0.05) & (lat < threshold_m)
    xs = ax[sel]
    behind = xs[xs <= x_probe_m]
    ahead = xs[xs > x_probe_m]
    near = float(np.max(behind)) if behind.size else -math.inf
    far = float(np.min(ahead)) if ahead.size else math.inf
    return near, far


class SideCounter:
    """Counts openings on ``side``; feed it every sweep with ``update``."""

    def __init__(self, side: str, params: ControlParams) -> None:
        self.side = side
        self.sign = 1.0 if side == "left" else -1.0
        self.p = params
        self._walls: deque[tuple[float, float, float]] = deque()  # (s, l, side distance)
        self.armed = False
        self._above = 0
        self._below = 0
        self._closed = 0  # sweeps in a row that the side has not been open
        self.openings: list[Opening] = []
        self.pending_far = False  # the last opening's far jamb is not seen yet
        self.threshold_m = math.inf

    def wall_distance(self, s: float, l_robot: float) -> float | None:
        """Distance from the robot to the side wall line (robust over the recent window).

        Samples are kept as (s, l, side distance) and re-expressed relative to the
        robot now, so a slow change of the axis estimate cannot shift the line.
        """
        if not self._walls:
            return None
        lines = sorted(self.sign * (li - l_robot) + d for _, li, d in self._walls)
        return max(0.05, float(lines[int(0.75 * (len(lines) - 1))]))

    def _threshold(self, wall_m: float) -> float:
        return max(self.p.opening_ratio * wall_m, wall_m + self.p.opening_depth_m)

    def _add_wall(self, s: float, side_m: float, l_robot: float) -> None:
        self._walls.append((s, l_robot, side_m))
        while self._walls and abs(s - self._walls[0][0]) > self.p.baseline_window_m:
            self._walls.popleft()

    def update(
        self, s: float, l_robot: float, side_m: float, ax: np.ndarray, ay: np.ndarray
    ) -> Opening | None:
        """Returns the opening when one is counted at this sweep."""
        p = self.p
        if self.pending_far:
            self._refine_far(s, ax, ay)
        wall = self.wall_distance(s, l_robot)
        if wall is None:
            if side_m < p.far_side_m:  # first wall seen: the baseline (thesis: initial_left)
                self._add_wall(s, side_m, l_robot)
                self.armed = True
            return None
        thr = self._threshold(wall)
        self.threshold_m = thr
        if not self.armed:
            back = min(p.rearm_ratio * wall, wall + 0.25)
            self._below = self._below + 1 if side_m < back else 0
            self._closed = self._closed + 1 if side_m <= thr else 0
            if self._below >= p.confirm_scans or self._closed >= p.confirm_scans + 3:
                self.armed = True
                self._above = 0
            if side_m < p.far_side_m and (self._below or self._closed > p.confirm_scans):
                self._add_wall(s, side_m, l_robot)
            return None
        if side_m <= thr:
            self._above = 0
            if side_m < p.far_side_m:
                self._add_wall(s, side_m, l_robot)
            return None
        self._above += 1
        if self._above < p.confirm_scans:
            return None
        near_x, far_x = opening_span(ax, ay, self.side, thr)
        near_x = max(near_x, -0.6) if math.isfinite(near_x) else -0.05 * p.confirm_scans
        if far_x - near_x < p.min_opening_m:  # a gap the robot cannot use
            self.armed = False
            self._below = 0
            return None
        self.armed = False
        self._below = 0
        op = Opening(s + near_x, s + far_x, wall, thr)
        self.openings.append(op)
        self.pending_far = not math.isfinite(far_x)
        return op

    def _refine_far(self, s: float, ax: np.ndarray, ay: np.ndarray) -> None:
        last = self.openings[-1]
        _, far_x = opening_span(ax, ay, self.side, last.threshold_m, last.near_s - s + 0.3)
        if math.isfinite(far_x):
            self.openings[-1] = Opening(last.near_s, s + far_x, last.wall_m, last.threshold_m)
            self.pending_far = False
