"""The odometry error model (issue 10): per-step noise, a per-run calibration error drawn
from the seed, and slip on turns. Pure integration on synthetic wheel angles: fast."""

from __future__ import annotations

import math

import numpy as np
import pytest

from nlnav_cli.sim.faults import Faults
from nlnav_cli.sim.odometry import WheelOdometry

R, B = 0.033, 0.287


def odom(seed: int = 0, **kw: float) -> WheelOdometry:
    return WheelOdometry(R, B, kw.pop("noise", 0.0), np.random.default_rng(seed), **kw)


def spin(o: WheelOdometry, wheel_rad: float, steps: int = 200) -> float:
    """Turn in place: the right wheel forward, the left back, by ``wheel_rad`` in all."""
    for k in range(1, steps + 1):
        a = wheel_rad * k / steps
        o.update(-a, a, 0.05 * k, 0.05)
    return o.message.pose.yaw_rad


def straight(o: WheelOdometry, wheel_rad: float, steps: int = 200) -> tuple[float, float]:
    for k in range(1, steps + 1):
        a = wheel_rad * k / steps
        o.update(a, a, 0.05 * k, 0.05)
    p = o.message.pose
    return p.x_m, p.y_m


def test_without_faults_the_calibration_is_the_spec_sheet() -> None:
    o = odom()
    assert o.calibration == (R, R, B)
    quarter = (math.pi / 2) * (B / 2) / R  # wheel angle for a 90 degree spin
    assert spin(o, quarter) == pytest.approx(math.pi / 2, abs=1e-9)


def test_calibration_is_drawn_per_run_from_the_seed_within_the_bias() -> None:
    seen = set()
    for seed in range(200):
        r_l, r_r, b = odom(seed, bias=0.02).calibration
        assert abs((r_l + r_r) / 2 / R - 1) <= 0.02 + 1e-12
        assert abs(b / B - 1) <= 0.02 + 1e-12
        assert abs(r_r / r_l - 1) <= 0.0051
        seen.add(round(b, 6))
    assert len(seen) > 150
    assert odom(7, bias=0.02).calibration == odom(7, bias=0.02).calibration


def test_calibration_stays_over_episodes_and_changes_with_a_new_seed() -> None:
    o = odom(3, bias=0.02)
    first = o.calibration
    o.reset(0.0, 0.0, 0.0)
    assert o.calibration == first
    o.reseed(np.random.default_rng(4))
    o.reset(0.0, 0.0, 0.0)
    assert o.calibration != first


def test_a_biased_radius_scales_distance_and_unequal_wheels_curve() -> None:
    o = odom(5, bias=0.02)
    r_l, r_r, _ = o.calibration
    x, y = straight(o, 10.0 / R)  # the true wheels rolled 10 m
    assert x == pytest.approx(10.0 * (r_l + r_r) / 2 / R, rel=0.01)
    assert (y > 0) == (r_r > r_l)  # the larger wheel pushes the estimate to the other side


def test_slip_overcounts_turns_and_leaves_straight_driving_alone() -> None:
    quarter = (math.pi / 2) * (B / 2) / R
    over = [spin(odom(s, slip=0.02), quarter) / (math.pi / 2) - 1 for s in range(40)]
    assert min(over) > 0.005 and max(over) < 0.03
    x, y = straight(odom(1, slip=0.02), 1.0 / R)
    assert x == pytest.approx(1.0, abs=1e-9) and y == pytest.approx(0.0, abs=1e-12)


def test_the_faults_refuse_out_of_range_values() -> None:
    with pytest.raises(ValueError):
        Faults(odom_bias=0.5)
    with pytest.raises(ValueError):
        Faults(wheel_slip=-0.01)
