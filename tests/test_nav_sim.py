"""The mapping layer on the real Simulator and Executor (slow): go_to_location, pose, map.

One session per world; each test drives a whole route, so there are few of them.
"""

from __future__ import annotations

import math

import pytest
from map_measure import map_coverage, pose_error

from nlnav_cli.control.executor import Executor
from nlnav_cli.control.navigate import PlannerNavigator
from nlnav_cli.control.slam import MappingTracker
from nlnav_cli.rcl import parse_queue
from nlnav_cli.sim.faults import Faults
from nlnav_cli.sim.interfaces import Pose2D
from nlnav_cli.sim.simulator import Simulator
from nlnav_cli.sim.world import load_world

pytestmark = pytest.mark.slow

PATH_1 = '[["count_left", 2]]'
PATH_2 = '[["turn_around"], ["count_right", 2], ["count_left", 1]]'
PATH_3 = (
    '[["turn_around"], ["count_right", 1], ["count_left", 1], ["count_left", 1], ["go_down_hall"]]'
)


class Places:
    """A PlaceBook in memory."""

    def __init__(self) -> None:
        self.poses: dict[str, Pose2D] = {}

    def lookup(self, name: str) -> Pose2D | None:
        return self.poses.get(name)

    def save(self, name: str, pose: Pose2D) -> None:
        self.poses[name] = pose


def _session(world: str, seed: int) -> tuple[Simulator, Executor, MappingTracker]:
    sim = Simulator(load_world(world), start="start", seed=seed, faults=Faults(odom_noise=0.02))
    tracker = MappingTracker(sim.limits)
    ex = Executor(sim, tracker=tracker, places=Places(), navigator=PlannerNavigator())
    return sim, ex, tracker


def _run(ex: Executor, queue: str) -> None:
    result = ex.run(parse_queue(queue))
    assert result.failure is None, result.message


def test_house_go_back_to_the_kitchen_then_an_unknown_place() -> None:
    sim, ex, _ = _session("house", seed=0)
    try:
        _run(ex, PATH_1)
        assert sim.region() == "B"
        _run(ex, '[["save_location", "kitchen"]]')
        saved = sim.true_pose()
        _run(ex, PATH_2)
        assert sim.region() == "C"
        _run(ex, '[["go_to_location", "kitchen"]]')
        now = sim.true_pose()
        assert sim.region() == "B"
        assert math.hypot(now.x_m - saved.x_m, now.y_m - saved.y_m) < 0.3
        assert abs(math.degrees(math.remainder(now.yaw_rad - saved.yaw_rad, math.tau))) < 10
        assert sim.collisions == 0
        result = ex.run(parse_queue('[["go_to_location", "entrance"]]'))
        assert result.failure is not None and result.failure.key == "nav.unknown_place"
        assert result.failure.text() == "I don't know where entrance is."
    finally:
        sim.close()


def test_office_back_to_a_room_after_driving_elsewhere() -> None:
    sim, ex, _ = _session("office", seed=1)
    try:
        _run(ex, '[["count_left", 2], ["save_location", "lab"]]')
        assert sim.region() == "L2"
        saved = sim.true_pose()
        _run(ex, '[["turn_around"], ["down_hall_turn", "left"], ["count_right", 2]]')
        assert sim.region() == "R4"
        _run(ex, '[["go_to_location", "lab"]]')
        now = sim.true_pose()
        assert sim.region() == "L2"
        assert math.hypot(now.x_m - saved.x_m, now.y_m - saved.y_m) < 0.3
        assert sim.collisions == 0
    finally:
        sim.close()


@pytest.mark.parametrize("seed", [1, 2])
def test_three_study_paths_pose_and_map(seed: int) -> None:
    sim, ex, tracker = _session("house", seed=seed)
    try:
        for queue, goal in [(PATH_1, "B"), (PATH_2, "C"), (PATH_3, "entrance")]:
            _run(ex, queue)
            assert sim.region() == goal
        est_m, est_deg = pose_error(tracker.pose, sim.true_pose(), sim.start_pose)
        odo_m, odo_deg = pose_error(sim.odometry().pose, sim.true_pose(), sim.start_pose)
        cov = map_coverage(tracker.grid, sim.world, sim.start_pose, sim.true_trail)
        print(f"\nseed {seed}: estimate {est_m:.3f} m {est_deg:.2f} deg; "
              f"odometry {odo_m:.3f} m {odo_deg:.2f} deg; coverage {cov}")  # fmt: skip
        assert est_m < 0.10 and est_deg < 2.0
        assert est_m < 0.5 * odo_m
        assert cov["seen"] > 0.9 and cov["near"] > 0.6
        assert cov["free_outside"] == 0
    finally:
        sim.close()
