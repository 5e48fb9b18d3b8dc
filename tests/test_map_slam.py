"""MappingTracker on a synthetic drive: scan matching keeps the pose close while odometry drifts."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from map_synth import make_scan, room_with_features

from nlnav_cli.control.mapping.slam import MappingTracker, compose, inverse
from nlnav_cli.sim.interfaces import Odometry, Pose2D, RobotLimits, Scan, wrap_angle

LIMITS = RobotLimits("waffle_pi", 0.033, 0.287, 0.26, 1.82, 0.255, 0.0765, 0.153, -0.064)
DT = 0.05


def _drive(seed: int, yaw_bias_rad: float) -> tuple[MappingTracker, Pose2D, Pose2D]:
    """A 55 s drive around the pillar; returns the tracker, the true and the odometry pose."""
    walls = room_with_features()
    rng = np.random.default_rng(seed)
    tracker = MappingTracker(LIMITS)
    true = Pose2D(0.0, 0.0, 0.0)
    odom = Pose2D(0.0, 0.0, 0.0)
    lidar = Pose2D(LIMITS.lidar_offset_x_m, 0.0, 0.0)
    plan = [(0.2, 0.0, 3.0), (0.0, 1.0, math.pi / 2), (0.2, 0.0, 1.5), (0.0, 1.0, math.pi / 2),
            (0.2, 0.0, 3.0), (0.0, -1.0, math.pi), (0.2, 0.0, 2.0)]  # fmt: skip
    t = 0.0
    steps = 0
    for v, w, amount in plan:
        duration = amount / 0.2 if w == 0 else amount / abs(w)
        for _ in range(int(round(duration / DT))):
            ds, dth = v * DT, w * DT
            true = compose(true, Pose2D(ds, 0.0, dth))
            ods = ds * (1 + rng.normal(0, 0.02))
            odth = dth * (1 + rng.normal(0, 0.02)) + yaw_bias_rad + rng.normal(0, 0.001)
            odom = compose(odom, Pose2D(ods, 0.0, odth))
            t += DT
            steps += 1
            scan = make_scan(walls, compose(true, lidar), stamp_s=t) if steps % 4 == 0 else None
            tracker.observe(Odometry(t, odom, v, w), scan)
    return tracker, true, odom


def _errors(est: Pose2D, true: Pose2D) -> tuple[float, float]:
    return (
        math.hypot(est.x_m - true.x_m, est.y_m - true.y_m),
        abs(math.degrees(wrap_angle(est.yaw_rad - true.yaw_rad))),
    )


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_scan_matching_beats_drifting_odometry(seed: int) -> None:
    tracker, true, odom = _drive(seed, yaw_bias_rad=math.radians(0.02))
    est_m, est_deg = _errors(tracker.pose, true)
    odo_m, odo_deg = _errors(odom, true)
    assert odo_m > 0.1 and odo_deg > 10.0  # the drive really drifts
    assert est_m < 0.10, (est_m, odo_m)
    assert est_deg < 1.5, (est_deg, odo_deg)
    stats = tracker.stats
    assert stats.matched >= 0.8 * stats.keyframes > 50


def test_pose_follows_odometry_exactly_before_any_scan() -> None:
    tracker = MappingTracker(LIMITS)
    p = Pose2D(0.3, -0.1, 0.2)
    tracker.observe(Odometry(0.1, p, 0.0, 0.0), None)
    np.testing.assert_allclose([tracker.pose.x_m, tracker.pose.y_m, tracker.pose.yaw_rad],
                               [0.3, -0.1, 0.2], atol=1e-12)  # fmt: skip
    assert tracker.trail[-1] == pytest.approx((0.3, -0.1))


def test_compose_and_inverse() -> None:
    a = Pose2D(1.0, 2.0, 0.7)
    b = Pose2D(-0.4, 0.3, -2.0)
    ident = compose(a, inverse(a))
    np.testing.assert_allclose([ident.x_m, ident.y_m, ident.yaw_rad], 0.0, atol=1e-12)
    back = compose(inverse(a), compose(a, b))
    np.testing.assert_allclose([back.x_m, back.y_m, back.yaw_rad], [b.x_m, b.y_m, b.yaw_rad],
                               atol=1e-12)  # fmt: skip


@settings(max_examples=30, deadline=None)
@given(
    st.lists(
        st.tuples(
            st.lists(
                st.one_of(
                    st.floats(-1.0, 10.0), st.just(math.inf), st.just(math.nan), st.just(0.0)
                ),
                min_size=12,
                max_size=12,
            ),
            st.floats(-0.3, 0.3),
            st.floats(-0.5, 0.5),
        ),
        min_size=1,
        max_size=6,
    )
)
def test_any_scans_keep_the_estimate_finite(steps: list[tuple[list[float], float, float]]) -> None:
    """Garbage ranges (negative, NaN, beyond range, none) never break the tracker or the map."""
    tracker = MappingTracker(LIMITS)
    odom = Pose2D(0.0, 0.0, 0.0)
    for i, (ranges, ds, dth) in enumerate(steps):
        odom = compose(odom, Pose2D(ds, 0.0, dth))
        r = np.repeat(np.array(ranges), 30)  # 360 beams in runs of 30
        r.setflags(write=False)
        tracker.observe(Odometry(0.2 * (i + 1), odom, 0.0, 0.0), Scan(0.2 * (i + 1), r))
        p = tracker.pose
        assert all(math.isfinite(v) for v in (p.x_m, p.y_m, p.yaw_rad))
    assert np.isfinite(tracker.grid.logodds).all()
