"""The queue runner on the real simulator: states, progress, stop, places, failures."""

from __future__ import annotations

import pytest
from memory_places import MemoryPlaces
from numpy.testing import assert_allclose

from nlnav_cli.control.contracts import Progress, RobotState
from nlnav_cli.control.executor import Executor
from nlnav_cli.rcl import Command
from nlnav_cli.sim.simulator import Simulator


@pytest.fixture(scope="module")
def sim() -> Simulator:
    s = Simulator("house", "start", seed=0)
    yield s
    s.close()


def test_progress_reports_states_and_the_count(sim: Simulator) -> None:
    sim.reset("start")
    seen: list[Progress] = []
    ex = Executor(sim)
    result = ex.run([Command("count_left", 2)], on_progress=seen.append)
    assert result.status == RobotState.READY and result.completed == 1
    assert ex.state == RobotState.READY and ex.current is None
    states = {p.state for p in seen}
    assert {RobotState.RUN, RobotState.TURN} <= states
    assert max(p.counted or 0 for p in seen) == 2
    assert all(p.target == 2 for p in seen if p.counted is not None)
    assert seen[-1].distance_m > 5.0
    times = [p.sim_time_s for p in seen]
    assert times == sorted(times)


def test_stop_drops_the_queue_and_halts(sim: Simulator) -> None:
    sim.reset("start")
    calls = [0]

    def should_stop() -> bool:
        calls[0] += 1
        return calls[0] > 60  # three seconds into the drive

    ex = Executor(sim)
    queue = [Command("go_down_hall"), Command("turn_left"), Command("move_forward")]
    result = ex.run(queue, should_stop=should_stop)
    assert result.cancelled and result.status == RobotState.READY
    assert result.completed == 0 and result.failure is None
    assert ex.state == RobotState.READY
    odom = sim.odometry()
    assert_allclose([odom.linear_mps, odom.angular_radps], [0.0, 0.0], atol=0.01)
    assert sim.collisions == 0


def test_save_location_stores_the_tracker_pose(sim: Simulator) -> None:
    sim.reset("start")
    places = MemoryPlaces()
    ex = Executor(sim, places=places)
    result = ex.run([Command("move_forward", 1.0), Command("save_location", "kitchen")])
    assert result.status == RobotState.READY and result.saved == ("kitchen",)
    assert places.poses["kitchen"] == ex.tracker.pose
    assert_allclose(places.poses["kitchen"].x_m, 1.0, atol=0.05)  # map frame: start pose at 0


def test_move_forward_goes_the_distance_asked(sim: Simulator) -> None:
    sim.reset("start")
    result = Executor(sim).run([Command("move_forward", 1.5)])
    assert result.status == RobotState.READY
    assert_allclose(sim.true_pose().y_m - sim.start_pose.y_m, 1.5, atol=0.05)


def test_go_to_without_a_navigator_says_it_is_not_available(sim: Simulator) -> None:
    sim.reset("start")
    ex = Executor(sim, places=MemoryPlaces())
    result = ex.run([Command("turn_left"), Command("go_to_location", "kitchen"), Command("stop")])
    assert result.status == RobotState.ERROR
    assert result.failed_index == 1 and result.completed == 1
    assert result.failure is not None and result.failure.key == "nav.not_available"
    assert ex.state == RobotState.ERROR and ex.failure == result.failure


def test_go_to_an_unknown_place_names_it(sim: Simulator) -> None:
    navigate = pytest.importorskip("nlnav_cli.control.navigation.navigate")
    sim.reset("start")
    ex = Executor(sim, places=MemoryPlaces(), navigator=navigate.PlannerNavigator())
    result = ex.run([Command("go_to_location", "kitchen")])
    assert result.status == RobotState.ERROR
    assert result.message == "I don't know where kitchen is."


def test_down_hall_turn_without_an_opening_says_so(sim: Simulator) -> None:
    sim.reset("in_C")  # C faces east; its east wall has no opening on either side
    result = Executor(sim).run([Command("down_hall_turn", "left")])
    assert result.status == RobotState.ERROR
    assert result.failure is not None and result.failure.key == "robot.no_turn_at_end"
    assert result.message == (
        "I reached the end of the hallway but there is no opening on the left."
    )
    assert sim.collisions == 0


def test_a_new_run_after_an_error_starts_clean(sim: Simulator) -> None:
    sim.reset("start")
    ex = Executor(sim)
    assert ex.run([Command("count_right", 3)]).status == RobotState.ERROR
    result = ex.run([Command("turn_around")])
    assert result.status == RobotState.READY and ex.failure is None
