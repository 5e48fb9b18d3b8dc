"""exit_room and pass_left/right: the doorway finder on hand-built scans, the routes on pybullet.

The slow tests share one Simulator per world and fault setting (``reset``
between cases), like tests/test_control_paths.py.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from numpy.testing import assert_allclose
from test_control_geometry import LIMITS, cast, corridor

from nlnav_cli.control.behaviours.doorway import WIDE_MAX_M, find_doorway, in_door_frame, in_hallway
from nlnav_cli.control.contracts import Progress, RobotState
from nlnav_cli.control.executor import Executor
from nlnav_cli.control.params import ControlParams
from nlnav_cli.control.sensing.geometry import base_points
from nlnav_cli.messages import say
from nlnav_cli.rcl import parse_queue
from nlnav_cli.sim.faults import Faults
from nlnav_cli.sim.interfaces import Pose2D, Scan
from nlnav_cli.sim.simulator import Simulator
from nlnav_cli.ui.rcl_cmd import QueueOutcome, run_queue

P = ControlParams()
NOISY = Faults(lidar_noise_m=0.01, odom_noise=0.02)


# -- the doorway finder, no physics -------------------------------------------------------
def room(doors: list[tuple[str, float, float]]) -> list:
    """A 3 x 3 m room around the origin; doors as (wall 'e'/'n', from, to); a hall outside."""
    segs = [(-1.5, -1.5, -1.5, 1.5), (-1.5, -1.5, 1.5, -1.5)]
    east = [d for d in doors if d[0] == "e"]
    north = [d for d in doors if d[0] == "n"]
    cuts = [-1.5] + [v for _, a, b in sorted(east, key=lambda d: d[1]) for v in (a, b)] + [1.5]
    segs += [(1.5, cuts[i], 1.5, cuts[i + 1]) for i in range(0, len(cuts), 2)]
    cuts = [-1.5] + [v for _, a, b in sorted(north, key=lambda d: d[1]) for v in (a, b)] + [1.5]
    segs += [(cuts[i], 1.5, cuts[i + 1], 1.5) for i in range(0, len(cuts), 2)]
    segs += [(2.7, -3.0, 2.7, 3.0), (-3.0, 2.7, 3.0, 2.7)]  # hallway walls outside
    return segs


def test_a_doorway_behind_the_robot_is_found_with_its_jambs_and_normal() -> None:
    scan = cast(room([("e", 0.2, 1.1)]), yaw_rad=math.pi)  # facing west, door behind
    door = find_doorway(scan, LIMITS, P)
    assert door is not None
    # world (1.5, 0.65) seen facing west is (-1.5, -0.65) in the base frame; out is -x
    assert_allclose(door.centre, (-1.5, -0.65), atol=0.03)
    assert_allclose(door.width_m, 0.9, atol=0.05)
    assert_allclose(door.normal, (-1.0, 0.0), atol=0.02)
    assert not in_hallway(*base_points(scan, LIMITS), P)


def test_the_nearest_of_two_doorways_is_preferred() -> None:
    scan = cast(room([("e", -0.45, 0.45), ("n", -0.45, 0.45)]), x0=0.6, y0=-0.3)
    door = find_doorway(scan, LIMITS, P)
    assert door is not None
    assert_allclose(door.centre, (0.9, 0.3), atol=0.03)  # the east door, 0.95 m away


@pytest.mark.parametrize(("a", "b"), [(0.0, 0.4), (-1.1, 1.1)])
def test_gaps_too_narrow_or_too_wide_are_not_doorways(a: float, b: float) -> None:
    assert find_doorway(cast(room([("e", a, b)])), LIMITS, P) is None


def test_a_wide_doorless_opening_is_a_way_out_when_asked_for() -> None:
    # issue 10 class 3: 1.5-3 m openings; exit_room looks for them when no door is seen
    door = find_doorway(cast(room([("e", -1.1, 1.1)])), LIMITS, P, max_width_m=WIDE_MAX_M)
    assert door is not None
    assert_allclose(door.centre, (1.5, 0.0), atol=0.03)
    assert_allclose(door.width_m, 2.2, atol=0.1)  # the last wall hits, 1 degree apart


def test_a_door_by_the_room_s_corner_is_found() -> None:
    # class 4: the door's far jamb is 0.15 m from the corner; the wall turns there
    door = find_doorway(cast(room([("e", 0.45, 1.35)])), LIMITS, P)
    assert door is not None
    assert_allclose(door.centre, (1.5, 0.9), atol=0.03)


@pytest.mark.parametrize("y0", [0.9, 0.6, 0.3])
def test_a_couch_in_a_room_does_not_make_it_a_hallway(y0: float) -> None:
    # class 4: the couch's 0.8 m face and the wall across are straight and parallel,
    # but they do not run on past the robot both ways as a hallway's walls do
    couch = [(-0.4, -0.6, 0.4, -0.6), (-0.4, -0.6, -0.4, -1.5), (0.4, -0.6, 0.4, -1.5)]
    scan = cast(room([("e", 0.2, 1.1)]) + couch, y0=y0)
    assert not in_hallway(*base_points(scan, LIMITS), P)
    assert find_doorway(scan, LIMITS, P) is not None


def test_a_closed_room_has_no_doorway() -> None:
    assert find_doorway(cast(room([])), LIMITS, P) is None


def test_a_hallway_is_not_a_room_and_its_far_ends_are_not_doorways() -> None:
    scan = cast(corridor())
    assert in_hallway(*base_points(scan, LIMITS), P)
    askew = cast(corridor(), yaw_rad=math.radians(100.0))  # facing its wall, a little askew
    assert in_hallway(*base_points(askew, LIMITS), P)
    beside_door = cast(corridor(door_left=(-0.45, 0.45)))
    assert in_hallway(*base_points(beside_door, LIMITS), P)
    assert find_doorway(scan, LIMITS, P) is None


def test_standing_in_a_door_frame_is_told_from_a_hallway() -> None:
    # in the east door of the room (x 1.5-1.6), facing out: the wall is only a jamb beside
    frame = cast(
        room([("e", 0.2, 1.1)]) + [(1.6, 0.2, 1.6, -1.5), (1.6, 1.1, 1.6, 1.5)], x0=1.55, y0=0.65
    )
    assert in_door_frame(*base_points(frame, LIMITS))
    assert not in_door_frame(*base_points(cast(corridor()), LIMITS))
    assert not in_door_frame(*base_points(cast(room([("e", 0.2, 1.1)])), LIMITS))


def test_a_room_seen_from_its_corner_is_not_a_hallway() -> None:
    scan = cast(room([("e", 0.2, 1.1)]), x0=0.8, y0=1.0, yaw_rad=math.radians(145.0))
    assert not in_hallway(*base_points(scan, LIMITS), P)
    door = find_doorway(scan, LIMITS, P)
    assert door is not None
    yaw = math.radians(145.0)
    c, s = math.cos(yaw), math.sin(yaw)
    wx, wy = (
        0.8 + c * door.centre[0] - s * door.centre[1],
        1.0 + s * door.centre[0] + c * door.centre[1],
    )
    assert_allclose((wx, wy), (1.5, 0.65), atol=0.03)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_doorway_found_under_noise_and_dropout(seed: int) -> None:
    rng = np.random.default_rng(seed)
    clean = cast(room([("e", 0.2, 1.1)]), yaw_rad=math.pi)
    r = clean.ranges_m + rng.normal(0.0, 0.01, clean.ranges_m.size)
    r[rng.random(r.size) < 0.05] = math.inf
    door = find_doorway(Scan(stamp_s=0.0, ranges_m=r), LIMITS, P)
    assert door is not None
    assert_allclose(door.centre, (-1.5, -0.65), atol=0.06)


# -- on the simulator ---------------------------------------------------------------------


def run(sim: Simulator, start: str | Pose2D, queue: list) -> QueueOutcome:
    return run_queue(parse_queue(json.dumps(queue)), sim, start=start)


def assert_reached(out: QueueOutcome, goal: str, path: list[str]) -> None:
    assert out.result.status == "Ready", out.result.message
    assert (out.final_region, list(out.regions)) == (goal, path)
    assert out.collisions == 0


def assert_heading(out: QueueOutcome, yaw_deg: float, tol_deg: float) -> None:
    err = math.remainder(math.degrees(out.pose.yaw_rad) - yaw_deg, 360.0)
    assert_allclose(err, 0.0, atol=tol_deg)


@pytest.fixture(scope="module")
def house() -> Simulator:
    sim = Simulator("house", "in_B", seed=0)
    yield sim
    sim.close()


@pytest.fixture(scope="module")
def office() -> Simulator:
    sim = Simulator("office", "start", seed=0)
    yield sim
    sim.close()


@pytest.fixture(scope="module")
def noisy_house() -> Simulator:
    sim = Simulator("house", "in_B", seed=3, faults=NOISY)
    yield sim
    sim.close()


EXIT_ROUTES = {
    "B_to_C": ("in_B", [["exit_room"], ["count_right", 2], ["count_left", 1]], "C"),
    "C_to_entrance": (
        "in_C",
        [["exit_room"], ["count_right", 1], ["count_left", 1], ["count_left", 1], ["go_down_hall"]],
        "entrance",
    ),
    "B_said_twice": (
        "in_B",
        [["exit_room"], ["exit_room"], ["count_right", 2], ["count_left", 1]],
        "C",
    ),
    "B_facing_door": (
        "in_B",
        [["turn_around"], ["exit_room"], ["count_right", 2], ["count_left", 1]],
        "C",
    ),
}
PATHS = {"C": ["B", "hall1", "hall2", "C"], "entrance": ["C", "hall2", "hall1", "entrance"]}


@pytest.mark.slow
@pytest.mark.parametrize("name", list(EXIT_ROUTES))
def test_exit_room_then_counting_as_after_a_turn(house: Simulator, name: str) -> None:
    start, queue, goal = EXIT_ROUTES[name]
    assert_reached(run(house, start, queue), goal, PATHS[goal])


@pytest.mark.slow
@pytest.mark.parametrize(("start", "x_m", "yaw_deg"), [("in_B", -0.05, 0.0), ("in_C", 8.05, 180.0)])
def test_exit_room_stops_in_the_door_frame_facing_out(
    house: Simulator, start: str, x_m: float, yaw_deg: float
) -> None:
    out = run(house, start, [["exit_room"]])
    assert out.result.status == "Ready" and out.collisions == 0
    y_door = {"in_B": 7.05, "in_C": 3.45}[start]
    assert_allclose((out.pose.x_m, out.pose.y_m), (x_m, y_door), atol=0.12)  # the frame is 0.9 m
    assert_heading(out, yaw_deg, 4.0)


@pytest.mark.slow
def test_exit_room_after_entering_b_from_the_hallway(house: Simulator) -> None:
    # in B facing west, the door behind: out, then right twice (hall1 south, hall2's leg), left
    queue = [["count_left", 2], ["exit_room"], ["count_right", 2], ["count_left", 1]]
    assert_reached(
        run(house, "start", queue), "C", ["entrance", "hall1", "B", "hall1", "hall2", "C"]
    )


@pytest.mark.slow
def test_exit_room_in_a_hallway_fails_without_moving(house: Simulator) -> None:
    out = run(house, "start", [["exit_room"]])
    assert out.result.status == "Error"
    assert out.result.failure is not None and out.result.failure.key == "robot.no_exit"
    assert out.result.message == say("robot.no_exit")
    assert_allclose((out.pose.x_m, out.pose.y_m), (0.6, 0.6), atol=0.02)


@pytest.mark.slow
def test_exit_room_turns_in_state_turn(house: Simulator) -> None:
    house.reset("in_B")
    states: list[RobotState] = []

    def seen(p: Progress) -> None:
        states.append(p.state)

    result = Executor(house).run(parse_queue('[["exit_room"]]'), on_progress=seen)
    assert result.status == RobotState.READY
    assert RobotState.TURN in states and RobotState.RUN in states
    assert house.collisions == 0


@pytest.mark.slow
def test_office_out_of_l2_the_left_is_north(office: Simulator) -> None:
    out = run(office, "start", [["count_left", 2], ["exit_room"], ["count_left", 1]])
    assert_reached(out, "corridor", ["corridor", "L2", "corridor"])
    assert_heading(out, 90.0, 5.0)
    assert out.pose.y_m > 7.0  # went north of L2's door (y 6.05-6.95)


@pytest.mark.slow
def test_office_corridor_is_not_a_room(office: Simulator) -> None:
    out = run(office, "start", [["exit_room"]])
    assert out.result.failure is not None and out.result.failure.key == "robot.no_exit"


@pytest.mark.slow
@pytest.mark.parametrize(
    ("queue", "goal"),
    [
        ([["pass_right", 1], ["count_left", 1]], "L2"),
        ([["pass_left", 1], ["pass_right", 1], ["count_left", 1]], "L2"),
        ([["pass_right", 2], ["count_right", 1]], "R3"),
        ([["pass_left", 2], ["count_left", 1]], "L3"),
    ],
)
def test_office_pass_then_count(office: Simulator, queue: list, goal: str) -> None:
    assert_reached(run(office, "start", queue), goal, ["corridor", goal])


@pytest.mark.slow
def test_pass_right_stops_just_past_the_far_jamb(office: Simulator) -> None:
    out = run(office, "start", [["pass_right", 1]])
    assert out.result.status == "Ready" and out.collisions == 0
    # R1's door is y 4.05-4.95: the centre is past its far jamb, not yet at R2's (7.55)
    assert 4.95 < out.pose.y_m < 5.5
    assert_allclose(out.pose.x_m, 0.75, atol=0.15)
    assert_heading(out, 90.0, 4.0)


@pytest.mark.slow
def test_pass_more_openings_than_there_are(office: Simulator) -> None:
    out = run(office, "start", [["pass_left", 7]])
    assert out.result.status == "Error" and out.collisions == 0
    f = out.result.failure
    assert f is not None and f.key == "robot.pass_not_found"
    assert dict(f.fields) == {"counted": 5, "wanted": 7, "noun": "opening", "side": "left"}
    assert out.result.message == "I could only pass 5 of the 7 openings on the left."


@pytest.mark.slow
@pytest.mark.parametrize("name", ["B_to_C", "C_to_entrance"])
def test_exit_room_with_lidar_and_encoder_noise(noisy_house: Simulator, name: str) -> None:
    start, queue, goal = EXIT_ROUTES[name]
    assert_reached(run(noisy_house, start, queue), goal, PATHS[goal])


@pytest.mark.slow
def test_pass_with_lidar_and_encoder_noise(noisy_house: Simulator) -> None:
    # the house: pass A's door on the left, then the first right is hall2
    out = run(noisy_house, "start", [["pass_left", 1], ["count_right", 1]])
    assert_reached(out, "hall2", ["entrance", "hall1", "hall2"])


@pytest.mark.slow
def test_nlnav_rcl_runs_them(capsys) -> None:
    from nlnav_cli.cli import main

    code = main(["rcl", "--world", "office", "--json", '[["pass_right", 1], ["count_left", 1]]'])
    out = json.loads(capsys.readouterr().out)
    assert code == 0
    assert out["final_region"] == "L2"


@pytest.mark.slow
@pytest.mark.parametrize(
    ("x_m", "y_m", "yaw_deg", "door_y_m"),
    [
        (2.18, 12.25, -12.0, 11.5),  # R3, beside its door, nearly facing away: line up first
        (3.79, 5.39, 145.0, 4.5),  # R1, in the far corner, askew to the walls
    ],
)
def test_exit_room_from_askew_poses_in_office_rooms(
    office: Simulator, x_m: float, y_m: float, yaw_deg: float, door_y_m: float
) -> None:
    out = run(office, Pose2D(x_m, y_m, math.radians(yaw_deg)), [["exit_room"]])
    assert out.result.status == "Ready" and out.collisions == 0
    # the east wall's door frame is x 1.5-1.6, 0.9 m wide
    assert_allclose(out.pose.x_m, 1.55, atol=0.12)
    assert_allclose(out.pose.y_m, door_y_m, atol=0.15)
    assert_heading(out, 180.0, 5.0)


ODOM_ERRORS = Faults(lidar_noise_m=0.01, odom_noise=0.02, odom_bias=0.02, wheel_slip=0.02)


@pytest.mark.slow
@pytest.mark.parametrize("seed", [1, 5])
def test_exit_room_stages_square_to_a_door_beside_a_wall(seed: int) -> None:
    # apartment study: a 0.8 m door 0.2 m off the robot's line, the west wall 1.2 m away.
    # The stage drive aims a few degrees off that wall; a wall nudging the axis made it
    # drive parallel to the wall, 0.18 m off the door's middle, and stop against the jamb
    # still in the study (seeds 1 and 5 with these odometry errors)
    sim = Simulator("apartment", "in_study", seed=seed, faults=ODOM_ERRORS)
    try:
        out = run(sim, "in_study", [["turn_around"], ["exit_room"]])
    finally:
        sim.close()
    assert out.result.status == "Ready" and out.collisions == 0
    # the door's middle: the fault it guards left the robot 0.18 m off. Over seeds 1-8 the
    # robot ends 0.00-0.06 m off with 60 Hz physics (seed 1: 0.060) and 0.00-0.07 m with 40 Hz
    # (seed 1: 0.072), with these odometry errors.
    assert_allclose(out.pose.x_m, 6.0, atol=0.08)
    assert out.pose.y_m > 4.85  # in the frame, past the study's wall line (4.8-4.9)
