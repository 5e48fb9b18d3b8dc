"""The mapping layer on the real Simulator and Executor (slow): go_to_location, pose, map.

One session per world; each test drives a whole route, so there are few of them.
"""

from __future__ import annotations

import math
from collections.abc import Iterator

import numpy as np
import pytest
from map_measure import map_coverage, pose_error
from memory_places import MemoryPlaces

from nlnav_cli.control.contracts import Progress
from nlnav_cli.control.executor import Executor
from nlnav_cli.control.mapping.slam import MappingTracker
from nlnav_cli.control.navigation.navigate import NavParams, PlannerNavigator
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


def _session(
    world: str, seed: int, start: str | Pose2D = "start"
) -> tuple[Simulator, Executor, MappingTracker]:
    sim = Simulator(load_world(world), start=start, seed=seed, faults=Faults(odom_noise=0.02))
    tracker = MappingTracker(sim.limits)
    ex = Executor(sim, tracker=tracker, places=MemoryPlaces(), navigator=PlannerNavigator())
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
        # out of L2 and left up the corridor: R2's door, just past the turn, is the first
        # right (issue 10, class 1: a door right after a turn is counted), R3 the second
        _run(ex, '[["turn_around"], ["down_hall_turn", "left"], ["count_right", 2]]')
        assert sim.region() == "R3"
        _run(ex, '[["go_to_location", "lab"]]')
        now = sim.true_pose()
        assert sim.region() == "L2"
        assert math.hypot(now.x_m - saved.x_m, now.y_m - saved.y_m) < 0.3
        assert sim.collisions == 0
    finally:
        sim.close()


TILTED = Pose2D(0.57, 0.63, math.radians(88.0))  # walls not along the grid's cells


@pytest.mark.parametrize(("seed", "start"), [(1, "start"), (2, "start"), (1, TILTED)])
def test_three_study_paths_pose_and_map(seed: int, start: str | Pose2D) -> None:
    sim, ex, tracker = _session("house", seed=seed, start=start)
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


@pytest.fixture(scope="module")
def house_sim() -> Iterator[Simulator]:
    sim = Simulator(load_world("house"), start="start", seed=3, faults=Faults(odom_noise=0.02))
    yield sim
    sim.close()


def _fresh(sim: Simulator, navigator: PlannerNavigator) -> tuple[Executor, MemoryPlaces]:
    sim.reset("start")
    places = MemoryPlaces()
    tracker = MappingTracker(sim.limits)
    return Executor(sim, tracker=tracker, places=places, navigator=navigator), places


def test_a_place_beyond_the_known_map_has_no_way(house_sim: Simulator) -> None:
    ex, places = _fresh(house_sim, PlannerNavigator())
    places.save("garden", Pose2D(3.0, -6.0, 0.0))  # outside anything the lidar has seen
    result = ex.run(parse_queue('[["go_to_location", "garden"]]'))
    assert result.failure is not None and result.failure.key == "nav.no_way"
    assert result.failure.text() == "I know where garden is but I don't know a way there from here."
    assert house_sim.time_s() < 1.0  # it did not wander off looking


def test_too_slow_is_unreachable_and_stop_is_a_cancel(house_sim: Simulator) -> None:
    slow = PlannerNavigator(NavParams(base_timeout_s=1.0, time_per_m_s=0.0))
    ex, places = _fresh(house_sim, slow)
    places.save("door", Pose2D(1.5, 0.0, 0.0))  # 1.5 m up the hall, in view from the start
    result = ex.run(parse_queue('[["go_to_location", "door"]]'))
    assert result.failure is not None and result.failure.key == "nav.unreachable"
    assert result.failure.text() == "I couldn't reach door."
    ex, places = _fresh(house_sim, PlannerNavigator())
    places.save("door", Pose2D(1.5, 0.0, 0.0))
    calls = [0]

    def stop_soon() -> bool:
        calls[0] += 1
        return calls[0] > 20

    result = ex.run(parse_queue('[["go_to_location", "door"]]'), should_stop=stop_soon)
    assert result.cancelled and result.failure is None
    assert house_sim.collisions == 0
    nav = PlannerNavigator()
    steps = [0]
    nav.on_step = lambda: steps.__setitem__(0, steps[0] + 1)
    ex, places = _fresh(house_sim, nav)
    places.save("door", Pose2D(1.5, 0.0, math.pi / 2))
    t0 = house_sim.time_s()
    progress: list[Progress] = []
    result = ex.run(parse_queue('[["go_to_location", "door"]]'), on_progress=progress.append)
    assert result.failure is None
    assert steps[0] == round((house_sim.time_s() - t0) / house_sim.control_period_s)
    # the executor's live line keeps moving while the navigator drives
    assert len(progress) > steps[0] // 2
    assert progress[-1].sim_time_s > progress[0].sim_time_s + 2.0
    est = ex.tracker.pose
    np.testing.assert_allclose([est.x_m, est.y_m], [1.5, 0.0], atol=0.07)
    assert abs(math.degrees(est.yaw_rad) - 90.0) < 3.0


@pytest.mark.parametrize(("obstacle_x", "arrives"), [(0.25, True), (0.6, False)])
def test_an_obstacle_missing_from_the_stored_map(
    house_sim: Simulator, obstacle_x: float, arrives: bool
) -> None:
    """Yesterday's map, today a cylinder in hall1: beside the wall the robot plans around
    it; in the middle it blocks the hall, and the robot says so and stops short of it."""
    ex, places = _fresh(house_sim, PlannerNavigator())
    _run(ex, PATH_1)
    _run(ex, '[["save_location", "kitchen"]]')
    saved = house_sim.true_pose()
    grid = ex.tracker.grid  # type: ignore[attr-defined]
    faults = Faults(odom_noise=0.02, obstacle_xy=(obstacle_x, 4.0))
    with Simulator(load_world("house"), start="start", seed=4, faults=faults) as sim:
        tracker = MappingTracker(sim.limits, grid=grid)
        ex2 = Executor(sim, tracker=tracker, places=places, navigator=PlannerNavigator())
        result = ex2.run(parse_queue('[["go_to_location", "kitchen"]]'))
        now = sim.true_pose()
        assert sim.collisions == 0
        if arrives:
            assert result.failure is None and sim.region() == "B"
            assert math.hypot(now.x_m - saved.x_m, now.y_m - saved.y_m) < 0.3
        else:
            assert result.failure is not None and result.failure.key == "nav.unreachable"
            assert now.y_m < 4.0 - 0.2 - sim.limits.half_length_m


def test_a_place_tight_against_a_wall(house_sim: Simulator) -> None:
    """Saved 12 cm from the entrance's back wall, facing it: the robot stops as near as its
    bumper allows, without touching, and counts that as arrived."""
    ex, places = _fresh(house_sim, PlannerNavigator())
    places.save("corner", Pose2D(-0.48, 0.0, math.pi))  # map frame: behind the start
    result = ex.run(parse_queue('[["go_to_location", "corner"]]'))
    assert result.failure is None, result.message
    now = house_sim.true_pose()
    assert house_sim.collisions == 0
    assert 0.0 < now.y_m - house_sim.limits.half_length_m < 0.12  # bumper near the wall at y 0
    assert abs(now.x_m - 0.6) < 0.08
