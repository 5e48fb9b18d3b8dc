"""Issue 11: a long session's memory is bounded: both trails are thinned at a cap."""

from __future__ import annotations

import math

import pytest

from nlnav_cli.control.mapping.slam import MappingTracker, SlamParams
from nlnav_cli.sim.interfaces import Odometry, Pose2D, RobotLimits
from nlnav_cli.sim.simulator import MAX_TRAIL_POINTS, Simulator


def test_the_simulators_true_trail_is_capped_and_keeps_its_ends() -> None:
    with Simulator("house", "start", seed=0) as sim:
        first = sim.true_trail[0]
        for _ in range(MAX_TRAIL_POINTS + 500):  # one record per control period
            sim._record()
        trail = sim.true_trail
        assert MAX_TRAIL_POINTS // 2 <= len(trail) <= MAX_TRAIL_POINTS
        assert trail[0] == first


def test_the_trackers_trail_is_capped_and_keeps_its_shape() -> None:
    limits = RobotLimits("waffle_pi", 0.033, 0.287, 0.26, 1.82, 0.255, 0.0765, 0.153, -0.064)
    tracker = MappingTracker(limits, params=SlamParams(max_trail_points=100))
    for i in range(1, 1001):  # 50 m along a circle of 8 m radius, no scans
        a = i * 0.05 / 8.0
        pose = Pose2D(8.0 * math.sin(a), 8.0 - 8.0 * math.cos(a), a)
        tracker.observe(Odometry(0.1 * i, pose, 0.26, 0.0), None)
    assert 50 <= len(tracker.trail) <= 100
    assert tracker.trail[0] == (0.0, 0.0)
    assert tracker.trail[-1] == pytest.approx((pose.x_m, pose.y_m), abs=0.06)
    for x, y in tracker.trail:  # still on the circle
        assert math.hypot(x, y - 8.0) == pytest.approx(8.0, abs=1e-6)
