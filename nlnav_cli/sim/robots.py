"""The Turtlebot3 models: spec-sheet figures and the URDF written for each.

The wheel axle is the base centre (base_footprint); the body and the lidar sit
behind it as on the real robots, so the figures below match the URDFs in
``nlnav_cli/data/urdf/``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

from nlnav_cli.paths import DATA_DIR
from nlnav_cli.sim.interfaces import RobotLimits


@dataclass(frozen=True)
class RobotSpec:
    model: str
    wheel_radius_m: float
    wheel_separation_m: float
    max_linear_mps: float
    max_angular_radps: float
    body_length_m: float  # footprint including wheels, front to back
    body_width_m: float  # footprint including wheels, side to side
    body_centre_x_m: float  # footprint centre relative to the axle (negative: behind)
    scan_x_m: float  # base_scan relative to base_footprint
    scan_z_m: float
    wheel_max_torque_nm: float  # Dynamixel stall torque at the wheel
    wheel_accel_radps2: float  # wheel speed ramp of the motor controller

    def limits(self) -> RobotLimits:
        front = self.body_centre_x_m + self.body_length_m / 2
        back = self.body_centre_x_m - self.body_length_m / 2
        half_w = self.body_width_m / 2
        return RobotLimits(
            model=self.model,
            wheel_radius_m=self.wheel_radius_m,
            wheel_separation_m=self.wheel_separation_m,
            max_linear_mps=self.max_linear_mps,
            max_angular_radps=self.max_angular_radps,
            footprint_radius_m=math.hypot(max(front, -back), half_w),
            half_length_m=front,
            half_width_m=half_w,
            lidar_offset_x_m=self.scan_x_m,
        )

    @property
    def urdf_path(self) -> Path:
        return DATA_DIR / "urdf" / f"{self.model}.urdf"


# 2.5 m/s^2 at the rim (the Turtlebot3 navigation stack's acc_lim_x): full speed in ~0.1 s.
ACCEL_RADPS2 = 2.5 / 0.033

SPECS: dict[str, RobotSpec] = {
    "waffle_pi": RobotSpec(
        model="waffle_pi",
        wheel_radius_m=0.033,
        wheel_separation_m=0.287,
        max_linear_mps=0.26,
        max_angular_radps=1.82,
        body_length_m=0.281,
        body_width_m=0.306,
        body_centre_x_m=-0.064,
        scan_x_m=-0.064,
        scan_z_m=0.122,
        wheel_max_torque_nm=1.5,
        wheel_accel_radps2=ACCEL_RADPS2,
    ),
    "burger": RobotSpec(
        model="burger",
        wheel_radius_m=0.033,
        wheel_separation_m=0.160,
        max_linear_mps=0.22,
        max_angular_radps=2.84,
        body_length_m=0.138,
        body_width_m=0.178,
        body_centre_x_m=-0.032,
        scan_x_m=-0.032,
        scan_z_m=0.172,
        wheel_max_torque_nm=1.0,
        wheel_accel_radps2=ACCEL_RADPS2,
    ),
}


def robot_spec(model: str) -> RobotSpec:
    try:
        return SPECS[model]
    except KeyError:
        raise ValueError(
            f"unknown robot model '{model}'; choose one of {', '.join(SPECS)}"
        ) from None


def robot_limits(model: str) -> RobotLimits:
    return robot_spec(model).limits()
