"""A RobotIO wrapper that can slow the simulation to a few times real time, so a person can
watch the robot in the interactive chat and stop it; piped mode and tests run at full speed."""

from __future__ import annotations

import time
from collections.abc import Callable

from nlnav_cli.sim.interfaces import Odometry, RobotIO, RobotLimits, Scan, Twist


class PacedIO:
    """Delegates the six RobotIO members to ``io`` and nothing else; ``pace()`` gives the
    wanted sim/real ratio, or None for full speed."""

    def __init__(self, io: RobotIO, pace: Callable[[], float | None]) -> None:
        self._io = io
        self._pace = pace
        self._anchor: tuple[float, float] | None = None  # (wall, sim) when pacing began

    @property
    def limits(self) -> RobotLimits:
        return self._io.limits

    @property
    def control_period_s(self) -> float:
        return self._io.control_period_s

    def time_s(self) -> float:
        return self._io.time_s()

    def scan(self) -> Scan:
        return self._io.scan()

    def odometry(self) -> Odometry:
        return self._io.odometry()

    def step(self, cmd: Twist) -> None:
        self._io.step(cmd)
        ratio = self._pace()
        if not ratio or ratio <= 0:
            self._anchor = None
            return
        now, sim = time.monotonic(), self._io.time_s()
        if self._anchor is None or now - self._anchor[0] > 1.0 + (sim - self._anchor[1]) / ratio:
            self._anchor = (now, sim)  # (re)start after an idle spell
            return
        ahead_s = self._anchor[0] + (sim - self._anchor[1]) / ratio - now
        if ahead_s > 0:
            time.sleep(ahead_s)
