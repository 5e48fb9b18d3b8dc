"""Faults the simulator can inject: sensor noise, dropped beams, wheel slip, clutter, a blockage."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Faults:
    lidar_noise_m: float = 0.0  # Gaussian sigma added to every return, metres
    lidar_dropout: float = 0.0  # probability that a beam returns nothing
    odom_noise: float = 0.0  # wheel-encoder error, as a fraction (sigma) of each step
    odom_bias: float = 0.0  # per-run calibration: wheel radius and separation off by up to this
    wheel_slip: float = 0.0  # extra rotation the encoders count on turns, up to this fraction
    clutter: int = 0  # static boxes / person-sized cylinders placed by the seed along walls
    obstacle_xy: tuple[float, float] | None = None  # one cylinder that blocks a hallway

    def __post_init__(self) -> None:
        if not 0.0 <= self.lidar_noise_m <= 1.0:
            raise ValueError("lidar noise must be between 0 and 1 metre")
        if not 0.0 <= self.lidar_dropout < 1.0:
            raise ValueError("lidar dropout must be a probability below 1")
        if not 0.0 <= self.odom_noise <= 0.5:
            raise ValueError("odometry noise must be a fraction between 0 and 0.5")
        if not 0.0 <= self.odom_bias <= 0.1:
            raise ValueError("odometry bias must be a fraction between 0 and 0.1")
        if not 0.0 <= self.wheel_slip <= 0.2:
            raise ValueError("wheel slip must be a fraction between 0 and 0.2")
        if not 0 <= self.clutter <= 100:
            raise ValueError("clutter must be between 0 and 100 obstacles")
