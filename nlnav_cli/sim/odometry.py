"""Wheel odometry: the pose integrated from the two wheel encoders, as the robot's firmware does."""

from __future__ import annotations

import math

import numpy as np

from nlnav_cli.sim.interfaces import Odometry, Pose2D, wrap_angle


class WheelOdometry:
    """Integrates wheel-angle increments (exact arcs) in the odometry frame, zero at start.

    With ``noise`` F > 0 each wheel's increment is scaled by (1 + N(0, F)), like slipping
    wheels or a mis-measured tyre.
    """

    def __init__(
        self, radius_m: float, separation_m: float, noise: float, rng: np.random.Generator
    ) -> None:
        self._r = radius_m
        self._b = separation_m
        self._noise = noise
        self._rng = rng
        self.reset(0.0, 0.0, 0.0)

    def reseed(self, rng: np.random.Generator) -> None:
        self._rng = rng

    def reset(self, left_rad: float, right_rad: float, stamp_s: float) -> None:
        self._last = (left_rad, right_rad)
        self._x = self._y = self._yaw = 0.0
        self._msg = Odometry(stamp_s, Pose2D(0.0, 0.0, 0.0), 0.0, 0.0)

    def update(self, left_rad: float, right_rad: float, stamp_s: float, dt_s: float) -> None:
        dl = left_rad - self._last[0]
        dr = right_rad - self._last[1]
        self._last = (left_rad, right_rad)
        if self._noise > 0.0:
            gl, gr = self._rng.normal(0.0, self._noise, size=2)
            dl *= 1.0 + gl
            dr *= 1.0 + gr
        sl, sr = dl * self._r, dr * self._r
        ds = 0.5 * (sl + sr)
        dth = (sr - sl) / self._b
        if abs(dth) < 1e-9:
            mx, my = ds * math.cos(self._yaw), ds * math.sin(self._yaw)
        else:
            rad = ds / dth
            mx = rad * (math.sin(self._yaw + dth) - math.sin(self._yaw))
            my = -rad * (math.cos(self._yaw + dth) - math.cos(self._yaw))
        self._x += mx
        self._y += my
        self._yaw = wrap_angle(self._yaw + dth)
        v = ds / dt_s if dt_s > 0 else 0.0
        w = dth / dt_s if dt_s > 0 else 0.0
        self._msg = Odometry(stamp_s, Pose2D(self._x, self._y, self._yaw), v, w)

    @property
    def message(self) -> Odometry:
        return self._msg
