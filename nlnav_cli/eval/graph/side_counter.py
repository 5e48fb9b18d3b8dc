"""The controller's SideCounter (``control/sensing/openings.py``) on a side-distance profile.

The route graph has no scans: it has, every 2.5 cm along a leg, the free distance
from the line to the side wall. This runs the counter's state machine on it,
once a lidar sweep (5 cm at cruise speed), with the controller's parameters, so
an opening the graph lists is one the robot would count, where it would count it.
"""

from __future__ import annotations

import math
from collections import deque

import numpy as np

from nlnav_cli.control.params import ControlParams
from nlnav_cli.eval.graph.floor import RES_M

LIDAR_RANGE_M = 3.5
SWEEP_M = 0.05  # distance driven between two lidar sweeps at cruise speed (0.26 m/s, 5 Hz)


def count_openings(
    u: np.ndarray, d: np.ndarray, u0: float, stop: float, p: ControlParams
) -> list[tuple[float, float, float, float]]:
    """The controller's SideCounter on a side-distance profile: (near, far, wall, confirmed at).

    Sampled once a sweep from u0 to ``stop``; the baseline is the 75th percentile of the
    wall distances of the last ``baseline_window_m``; an opening is counted on the second
    open sweep, then the counter re-arms when the wall is back.
    """
    step = max(int(round(SWEEP_M / RES_M)), 1)
    i0 = int(np.searchsorted(u, u0))
    i1 = int(np.searchsorted(u, stop))
    walls: deque[tuple[float, float]] = deque()
    armed, above, below, closed = False, 0, 0, 0
    out = []
    far_reach = LIDAR_RANGE_M - 1e-6

    def add(s: float, dist: float) -> None:
        walls.append((s, dist))
        while walls and s - walls[0][0] > p.baseline_window_m:
            walls.popleft()

    for i in range(i0, i1, step):
        s, side = float(u[i]), float(d[i]) if d[i] < far_reach else math.inf
        if not walls:
            if side < p.far_side_m:
                add(s, side)
                armed = True
            continue
        lines = sorted(w for _, w in walls)
        wall = max(0.05, lines[int(0.75 * (len(lines) - 1))])
        thr = max(p.opening_ratio * wall, wall + p.opening_depth_m)
        if not armed:
            back = min(p.rearm_ratio * wall, wall + 0.25)
            below = below + 1 if side < back else 0
            closed = closed + 1 if side <= thr else 0
            if below >= p.confirm_scans or closed >= p.confirm_scans + 3:
                armed, above = True, 0
            if side < p.far_side_m and (below or closed > p.confirm_scans):
                add(s, side)
            continue
        if side <= thr:
            above = 0
            if side < p.far_side_m:
                add(s, side)
            continue
        above += 1
        if above < p.confirm_scans:
            continue
        shut = d <= thr
        before = np.nonzero(shut[: i + 1])[0]
        near = float(u[before[-1]] + 0.5 * RES_M) if before.size else s - 0.6
        near = max(near, s - 0.6)
        after = np.nonzero(shut[i:])[0]
        far = float(u[i + after[0]] - 0.5 * RES_M) if after.size else float(u[-1] + 0.5 * RES_M)
        armed, below = False, 0
        if far - near < p.min_opening_m:
            continue
        out.append((near, far, wall, s))
    return out
