"""Faults the simulator can inject: sensor noise, dropped beams, wheel slip, clutter, a blockage."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Faults:
    lidar_noise_m: float = 0.0  # Gaussian sigma added to every return, metres
    lidar_dropout: float = 0.0  # probability that a beam returns nothing
    odom_noise: float = 0.0  # wheel-encoder error, as a fraction (sigma) of each step
    clutter: int = 0  # static boxes / person-sized cylinders placed by the seed along walls
    obstacle_xy: tuple[float, float] | None = None  # one cylinder that blocks a hallway

    def __post_init__(self) -> None:
        if not 0.0 <= self.lidar_noise_m <= 1.0:
            raise ValueError("lidar noise must be between 0 and 1 metre")
        if not 0.0 <= self.lidar_dropout < 1.0:
            raise ValueError("lidar dropout must be a probability below 1")
        if not 0.0 <= self.odom_noise <= 0.5:
            raise ValueError("odometry noise must be a fraction between 0 and 0.5")
        if not 0 <= self.clutter <= 100:
            raise ValueError("clutter must be between 0 and 100 obstacles")
