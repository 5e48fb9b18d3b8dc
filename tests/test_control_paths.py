"""The robot on real pybullet: the study paths, door counting, turns, blockages (issue 2 and 7).

Slow tests share one Simulator per world and fault setting (``reset`` between
cases), so the whole file stays well under a minute on two cores.
"""

from __future__ import annotations

import json
import math

import pytest
from numpy.testing import assert_allclose

from nlnav_cli.control.executor import Executor
from nlnav_cli.rcl import parse_queue
from nlnav_cli.sim.faults import Faults
from nlnav_cli.sim.interfaces import wrap_angle
from nlnav_cli.sim.simulator import Simulator
from nlnav_cli.ui.rcl_cmd import QueueOutcome, run_queue

pytestmark = pytest.mark.slow

NOISY = Faults(lidar_noise_m=0.01, odom_noise=0.02)

HOUSE_PATHS = {
    "path1": ("start", [["count_left", 2]], "B", ["entrance", "hall1", "B"]),
    "path2": (
        "in_B",
        [["turn_around"], ["count_right", 2], ["count_left", 1]],
        "C",
        ["B", "hall1", "hall2", "C"],
    ),
    "path3": (
        "in_C",
        [
            ["turn_around"],
            ["count_right", 1],
            ["count_left", 1],
            ["count_left", 1],
            ["go_down_hall"],
        ],
        "entrance",
        ["C", "hall2", "hall1", "entrance"],
    ),
    "end_left": ("start", [["down_hall_turn", "left"]], "B", ["entrance", "hall1", "B"]),
    "end_right": ("start", [["down_hall_turn", "right"]], "hall2", ["entrance", "hall1", "hall2"]),
}


def run(sim: Simulator, start: str, queue: list) -> QueueOutcome:
    return run_queue(parse_queue(json.dumps(queue)), sim, start=start)


def assert_reached(out: QueueOutcome, goal: str, path: list[str] | None = None) -> None:
    assert out.result.status == "Ready", out.result.message
    assert out.final_region == goal
    if path is not None:
        assert list(out.regions) == path
    assert out.collisions == 0


@pytest.fixture(scope="module")
def noisy_house() -> Simulator:
    sim = Simulator("house", "start", seed=0, faults=NOISY)
    yield sim
    sim.close()


@pytest.fixture(scope="module")
def noisy_office() -> Simulator:
    sim = Simulator("office", "start", seed=1, faults=NOISY)
    yield sim
    sim.close()


@pytest.mark.parametrize("seed", [1, 2, 3, 4, 5])
def test_house_paths_with_lidar_and_encoder_noise(seed: int) -> None:
    with Simulator("house", "start", seed=seed, faults=NOISY) as sim:
        for name, (start, queue, goal, path) in HOUSE_PATHS.items():
            out = run(sim, start, queue)
            assert out.result.status == "Ready", (name, out.result.message)
            assert (name, out.final_region, list(out.regions)) == (name, goal, path)
            assert (name, out.collisions) == (name, 0)


@pytest.mark.parametrize("k", [1, 2, 3, 4, 5])
def test_office_counts_doors_on_both_sides(noisy_office: Simulator, k: int) -> None:
    assert_reached(run(noisy_office, "start", [["count_left", k]]), f"L{k}", ["corridor", f"L{k}"])
    assert_reached(run(noisy_office, "start", [["count_right", k]]), f"R{k}", ["corridor", f"R{k}"])


def test_office_sixth_left_is_the_north_hall(noisy_office: Simulator) -> None:
    assert_reached(run(noisy_office, "start", [["count_left", 6]]), "north_hall")


def test_office_seventh_left_is_not_there(noisy_office: Simulator) -> None:
    out = run(noisy_office, "start", [["count_left", 7]])
    assert out.result.status == "Error"
    assert out.result.failure is not None and out.result.failure.key == "robot.count_not_found"
    assert out.result.message == "I could not find a 7th opening on the left."
    assert out.collisions == 0


@pytest.mark.parametrize(
    ("queue", "delta_deg", "tol_deg"),
    [
        ([["turn_left"]], 90.0, 3.0),
        ([["turn_right"]], -90.0, 3.0),
        ([["turn_around"]], 180.0, 4.0),
        ([["turn_left"], ["turn_left"], ["turn_right"]], 90.0, 3.0),
    ],
)
def test_turns_by_true_heading(noisy_house: Simulator, queue, delta_deg, tol_deg) -> None:
    out = run(noisy_house, "start", queue)
    assert out.result.status == "Ready"
    turned = math.degrees(wrap_angle(out.pose.yaw_rad - noisy_house.start_pose.yaw_rad))
    assert_allclose(
        abs(wrap_angle(math.radians(turned - delta_deg))), 0.0, atol=math.radians(tol_deg)
    )
    assert out.collisions == 0


def test_blocked_hallway_stops_short_with_a_reason() -> None:
    with Simulator("house", "start", seed=0, faults=Faults(obstacle_xy=(0.6, 4.0))) as sim:
        for queue in ([["count_left", 2]], [["go_down_hall"]], [["move_forward", 5.0]]):
            out = run(sim, "start", queue)
            assert out.result.status == "Error", queue
            assert out.result.message == "Something is blocking the way ahead."
            assert out.collisions == 0
            # the cylinder (0.4 m across) is at y 4.0: the bumper stays clear of its face
            assert 3.3 < out.pose.y_m < 3.8 - 0.0765 + 0.05


def test_counting_under_heavy_faults() -> None:
    faults = Faults(lidar_noise_m=0.02, lidar_dropout=0.05, odom_noise=0.02, clutter=6)
    with Simulator("house", "start", seed=3, faults=faults) as sim:
        for name in ("path1", "path2", "path3"):
            start, queue, goal, path = HOUSE_PATHS[name]
            assert_reached(run(sim, start, queue), goal, path)


def test_burger_runs_the_study_paths() -> None:
    with Simulator("house", "start", robot="burger", seed=0, faults=NOISY) as sim:
        for name in ("path1", "path2", "path3"):
            start, queue, goal, path = HOUSE_PATHS[name]
            assert_reached(run(sim, start, queue), goal, path)


def test_last_doors_are_counted_from_the_end() -> None:
    with Simulator("office", "start", seed=0) as sim:
        assert_reached(run(sim, "start", [["last_left", 1]]), "L5", ["corridor", "L5"])
        assert_reached(run(sim, "start", [["last_right", 2]]), "R4", ["corridor", "R4"])
        out = run(sim, "start", [["last_left", 7]])
        assert out.result.failure is not None and out.result.failure.key == "robot.last_not_found"
        assert out.result.message.startswith("There is no 7th opening from the end on the left")
        assert out.collisions == 0


def test_a_doorway_across_the_hallway_is_its_end(noisy_house: Simulator) -> None:
    # heading west along hall2, B's door is straight ahead: "the end, then left" is hall1
    queue = [["turn_around"], ["count_right", 1], ["count_left", 1], ["down_hall_turn", "left"]]
    assert_reached(run(noisy_house, "in_C", queue), "hall1", ["C", "hall2", "hall1"])
    out = run(noisy_house, "in_C", [*queue[:3], ["go_down_hall"]])
    assert_reached(out, "hall1", ["C", "hall2", "hall1"])
    assert 0.2 < out.pose.x_m < 0.7  # stopped in hall1, short of B's door (x = 0)


def test_executor_keeps_the_robot_still_when_the_queue_is_empty(noisy_house: Simulator) -> None:
    noisy_house.reset("start")
    ex = Executor(noisy_house)
    result = ex.run(())
    assert result.status == "Ready" and result.completed == 0


def test_the_three_paths_in_one_session() -> None:
    """One executor for the whole session, as the chat uses it: each path starts where
    the last one ended (a little inside the room, not at the named pose)."""
    with Simulator("house", "start", seed=2, faults=NOISY) as sim:
        ex = Executor(sim)
        for name, goal in (("path1", "B"), ("path2", "C"), ("path3", "entrance")):
            _, queue, _, _ = HOUSE_PATHS[name]
            result = ex.run(parse_queue(json.dumps(queue)))
            assert (name, str(result.status), sim.region()) == (name, "Ready", goal)
        assert sim.regions_visited() == [
            "entrance",
            "hall1",
            "B",
            "hall1",
            "hall2",
            "C",
            "hall2",
            "hall1",
            "entrance",
        ]
        assert sim.collisions == 0


NARROW_WORLD = """\
# a 1.2 m hallway with 0.8 m doors, one of them close to a corner
name narrow
space hall 0 0 1.2 9
space W1 -3.1 1.5 -0.1 4.5
space W2 -3.1 5.0 -0.1 8.9
space E1 1.3 2.5 4.3 5.5
door -0.1 2.6 0 3.4
door -0.1 7.9 0 8.7
door 1.2 4.0 1.3 4.8
pose start 0.6 0.5 90
"""


@pytest.mark.parametrize("robot", ["waffle_pi", "burger"])
def test_through_0_8_m_doors_without_touching(tmp_path, robot: str) -> None:
    world = tmp_path / "narrow.world"
    world.write_text(NARROW_WORLD)
    with Simulator(world, "start", robot=robot, seed=1, faults=NOISY) as sim:
        for queue, goal in (
            ([["count_left", 1]], "W1"),
            ([["count_left", 2]], "W2"),
            ([["count_right", 1]], "E1"),
            ([["last_left", 1]], "W2"),
        ):
            assert_reached(run(sim, "start", queue), goal, ["hall", goal])
