"""Wheel odometry: the pose integrated from the two wheel encoders, as the robot's firmware does.

Three errors, as on a real Turtlebot3 (issue 10), each off unless its fault is set:

- per-step encoder noise (``noise``): each wheel's increment scaled by (1 + N(0, F));
  white, so it mostly averages out;
- a systematic calibration error per run (``bias`` B), drawn from the seed: the firmware's
  wheel radius is off by U(-B, B), its wheel separation by U(-B, B), and the two wheels
  differ by U(-B/4, B/4) (unequal tyres make a straight drive curve). The firmware drives
  the wheels with the same wrong values (``calibration``), so its odometry agrees with what
  it commanded while the true motion differs;
- wheel slip on turns (``slip`` S): the tyres scrub, so the encoders count more rotation
  than the body made: the differential part of each increment is over-counted by a per-run
  k in U(S/2, S) plus N(0, k/2), in proportion to how much of the step is turning.
"""

from __future__ import annotations

import math

import numpy as np

from nlnav_cli.sim.interfaces import Odometry, Pose2D, wrap_angle


class WheelOdometry:
    """Integrates wheel-angle increments (exact arcs) in the odometry frame, zero at start."""

    def __init__(
        self,
        radius_m: float,
        separation_m: float,
        noise: float,
        rng: np.random.Generator,
        *,
        bias: float = 0.0,
        slip: float = 0.0,
    ) -> None:
        self._r = radius_m
        self._b = separation_m
        self._noise = noise
        self._bias = bias
        self._slip = slip
        self._rng = rng
        self._pending = True  # draw this run's calibration at the next reset
        self.calibration = (radius_m, radius_m, separation_m)  # left r, right r, separation
        self._slip_k = 0.0
        self.reset(0.0, 0.0, 0.0)

    def reseed(self, rng: np.random.Generator) -> None:
        """A new run: a new noise stream and, at the next reset, a new calibration."""
        self._rng = rng
        self._pending = True

    def _draw_calibration(self) -> None:
        # Drawn only when the fault is on, so runs without it keep their random streams.
        self._pending = False
        r, b = self._r, self._b
        if self._bias > 0.0:
            e_r, e_b, e_d = self._rng.uniform(-1.0, 1.0, size=3) * self._bias
            e_d /= 4.0
            self.calibration = (r * (1 + e_r - e_d / 2), r * (1 + e_r + e_d / 2), b * (1 + e_b))
        else:
            self.calibration = (r, r, b)
        self._slip_k = float(self._rng.uniform(0.5, 1.0)) * self._slip if self._slip > 0 else 0.0

    def reset(self, left_rad: float, right_rad: float, stamp_s: float) -> None:
        """A new episode: odometry back to zero (the calibration stays until ``reseed``)."""
        if self._pending:
            self._draw_calibration()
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
        if self._slip_k > 0.0:
            mean, half = 0.5 * (dl + dr), 0.5 * (dr - dl)
            turning = abs(half) / (abs(mean) + abs(half)) if half else 0.0
            if turning > 0.0:
                k = self._slip_k + float(self._rng.normal(0.0, self._slip_k / 2))
                half *= 1.0 + k * turning
                dl, dr = mean - half, mean + half
        r_l, r_r, b = self.calibration
        sl, sr = dl * r_l, dr * r_r
        ds = 0.5 * (sl + sr)
        dth = (sr - sl) / b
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
