"""What a robot's controller may see and do: the honest boundary.

The control layer imports this module and nothing else from ``nlnav_cli.sim``
(tests/test_boundaries.py enforces it). A controller reads the lidar scan and
wheel odometry and sends velocity commands; it never sees the world file, the
regions or the simulator's true pose.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from typing import Protocol

import numpy as np


@dataclass(frozen=True)
class Pose2D:
    x_m: float
    y_m: float
    yaw_rad: float  # counter-clockwise from +x, wrapped to (-pi, pi]


@dataclass(frozen=True)
class Twist:
    """A velocity command in the robot's base frame, like ROS's geometry_msgs/Twist."""

    linear_mps: float = 0.0  # forward
    angular_radps: float = 0.0  # counter-clockwise (left) positive


@dataclass(frozen=True, eq=False)
class Scan:
    """One LDS-01 sweep in the base_scan frame.

    Beam ``i`` points at ``angle_min_rad + i * angle_increment_rad``
    counter-clockwise from the robot's forward axis (index 0 forward, 90 left,
    180 behind, 270 right for the 360-beam lidar). A beam with no return holds
    ``math.inf``.
    """

    stamp_s: float
    ranges_m: np.ndarray  # shape (n_beams,), float64, read-only
    angle_min_rad: float = 0.0
    angle_increment_rad: float = math.radians(1.0)
    range_min_m: float = 0.12
    range_max_m: float = 3.5

    def angles_rad(self) -> np.ndarray:
        """Every beam's direction (read-only: one array shared by every sweep of a lidar)."""
        return beam_angles(len(self.ranges_m), self.angle_min_rad, self.angle_increment_rad)


@functools.lru_cache(maxsize=16)
def beam_angles(n_beams: int, angle_min_rad: float, angle_increment_rad: float) -> np.ndarray:
    """The beam directions of a sweep layout, computed once per layout: the controller asks
    for them several times a sweep."""
    angles = angle_min_rad + np.arange(n_beams) * angle_increment_rad
    angles.setflags(write=False)
    return angles


@dataclass(frozen=True)
class Odometry:
    """Pose integrated from the wheel encoders, in the odometry frame (zero at power-on)."""

    stamp_s: float
    pose: Pose2D
    linear_mps: float
    angular_radps: float


@dataclass(frozen=True)
class RobotLimits:
    """What the controller knows about its own body (from the robot's spec sheet)."""

    model: str
    wheel_radius_m: float
    wheel_separation_m: float
    max_linear_mps: float
    max_angular_radps: float
    footprint_radius_m: float  # circle around the base centre that contains the body
    half_length_m: float  # base centre to front bumper
    half_width_m: float  # base centre to the side of the body
    lidar_offset_x_m: float  # base_scan position ahead (+) or behind (-) the base centre
    lidar_offset_y_m: float = 0.0


class RobotIO(Protocol):
    """A robot as its controller sees it. The simulator implements it; so could a real robot."""

    @property
    def limits(self) -> RobotLimits: ...

    @property
    def control_period_s(self) -> float:
        """Simulated time that one ``step`` advances."""
        ...

    def time_s(self) -> float:
        """The robot's clock (simulated seconds since start)."""
        ...

    def scan(self) -> Scan:
        """The most recent complete lidar sweep (the lidar runs at 5 Hz)."""
        ...

    def odometry(self) -> Odometry: ...

    def step(self, cmd: Twist) -> None:
        """Hold ``cmd`` (clamped to the limits) for one control period and advance time."""
        ...


_FMOD = math.fmod
_PI = math.pi
_TWO_PI = 2.0 * math.pi


def wrap_angle(a_rad: float) -> float:
    """Wrap to (-pi, pi]. (The constants bound once: the controller and the odometry call
    this some 6 times a control step; the same operations on the same numbers.)"""
    w = _FMOD(a_rad + _PI, _TWO_PI)
    if w <= 0.0:
        w += _TWO_PI
    return w - _PI


class RobotPort:
    """The one robot object a controller holds: limits, clock, scan, odometry and step.

    It copies those six out of any ``RobotIO`` (the simulator, a pacing wrapper, a real
    robot's driver) and forwards nothing else: no ``__getattr__``, no ``__dict__``, so the
    simulator's truth API (true pose, regions, world) is not reachable through it by
    accident. The executor wraps whatever it is given in one.
    """

    __slots__ = ("_limits", "_period_s", "_time_s", "_scan", "_odometry", "_step")

    def __init__(self, io: RobotIO) -> None:
        self._limits = io.limits
        self._period_s = io.control_period_s
        self._time_s = io.time_s
        self._scan = io.scan
        self._odometry = io.odometry
        self._step = io.step

    @classmethod
    def of(cls, io: RobotIO) -> RobotPort:
        return io if isinstance(io, RobotPort) else cls(io)

    @property
    def limits(self) -> RobotLimits:
        return self._limits

    @property
    def control_period_s(self) -> float:
        return self._period_s

    def time_s(self) -> float:
        return self._time_s()

    def scan(self) -> Scan:
        return self._scan()

    def odometry(self) -> Odometry:
        return self._odometry()

    def step(self, cmd: Twist) -> None:
        self._step(cmd)
