"""Synthetic geometry for the mapping tests: walls as segments, an exact numpy ray caster.

It stands in for the lidar so the grid and the matcher can be tested fast and
against known truth, without pybullet.
"""

from __future__ import annotations

import math

import numpy as np

from nlnav_cli.sim.interfaces import Pose2D, Scan


def box_walls(x0: float, y0: float, x1: float, y1: float) -> list[tuple[float, ...]]:
    return [(x0, y0, x1, y0), (x1, y0, x1, y1), (x1, y1, x0, y1), (x0, y1, x0, y0)]


def room_with_features() -> np.ndarray:
    """A 6 x 4 m room with a pillar and a notch, so a scan fixes x, y and heading."""
    walls = box_walls(-1.0, -1.5, 5.0, 2.5)
    walls += box_walls(2.0, 0.6, 2.4, 1.0)  # pillar
    walls += [(3.5, -1.5, 3.5, -0.8), (3.5, -0.8, 4.0, -0.8)]  # notch
    return np.array(walls, dtype=np.float64)


def cast(
    walls: np.ndarray, sensor: Pose2D, n_beams: int = 360, range_max_m: float = 3.5
) -> np.ndarray:
    """Range of each beam (i degrees CCW from the sensor's forward) to the nearest wall, or inf."""
    a = sensor.yaw_rad + np.arange(n_beams) * (2 * math.pi / n_beams)
    dx, dy = np.cos(a)[:, None], np.sin(a)[:, None]
    x0, y0, x1, y1 = (walls[:, i][None, :] for i in range(4))
    ex, ey = x1 - x0, y1 - y0
    denom = dx * ey - dy * ex
    with np.errstate(divide="ignore", invalid="ignore"):
        qx, qy = x0 - sensor.x_m, y0 - sensor.y_m
        t = (qx * ey - qy * ex) / denom
        u = (qx * dy - qy * dx) / denom
    ok = (np.abs(denom) > 1e-12) & (t > 0) & (u >= 0) & (u <= 1)
    t = np.where(ok, t, np.inf).min(axis=1)
    return np.where(t < range_max_m, t, np.inf)


def make_scan(walls: np.ndarray, sensor: Pose2D, stamp_s: float = 0.0) -> Scan:
    r = cast(walls, sensor)
    r.setflags(write=False)
    return Scan(stamp_s=stamp_s, ranges_m=r)
