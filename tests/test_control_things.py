"""pass_things_left/right: things by the wall counted from the scan, on the graph and on pybullet.

The spotter is fed hand-made sweeps (no physics); the route graph's mirror is checked on the
clinic's benches (north wall) and plants (south wall); one slow test drives it with noise
and compares the two.
"""

from __future__ import annotations

import json

import numpy as np
import pytest
from numpy.testing import assert_allclose

from nlnav_cli.control.behaviours.things import THING_MIN_DEPTH_M, ThingSpotter
from nlnav_cli.eval.cases.judge import collapse
from nlnav_cli.eval.graph.symbolic import expected_outcome
from nlnav_cli.rcl import parse_queue
from nlnav_cli.sim.faults import Faults
from nlnav_cli.sim.simulator import Simulator
from nlnav_cli.sim.world import load_world
from nlnav_cli.ui.rcl_cmd import run_queue

LANE_M = 0.2  # a robot's half width and the guard's margin, near enough


def wall_with_box(x0: float, x1: float, wall_m: float = 1.2, depth_m: float = 0.5):
    """Hits along a left wall ``wall_m`` off, with a box standing out ``depth_m`` from x0 to x1."""
    xs = np.arange(-1.0, 2.5, 0.05)
    lat = np.where((xs >= x0) & (xs <= x1), wall_m - depth_m, wall_m)
    return xs, lat


def test_a_box_standing_out_from_the_wall_is_one_thing() -> None:
    ax, ay = wall_with_box(0.5, 1.0)
    spot = ThingSpotter("left", LANE_M)
    spot.update(0.0, 1.2, ax, ay)
    assert len(spot.things) == 1
    assert_allclose([spot.things[0].near_s, spot.things[0].far_s], [0.5, 1.0], atol=0.051)


def test_the_same_thing_seen_again_from_farther_on_is_not_counted_twice() -> None:
    spot = ThingSpotter("left", LANE_M)
    ax, ay = wall_with_box(0.5, 0.8)
    spot.update(0.0, 1.2, ax, ay)
    ax, ay = wall_with_box(0.0, 0.5)  # 0.4 m on: its far part now in view
    spot.update(0.4, 1.2, ax, ay)
    assert len(spot.things) == 1
    assert_allclose(spot.things[0].far_s, 0.9, atol=0.051)


def test_a_thing_first_seen_in_two_parts_is_one_once_seen_whole() -> None:
    spot = ThingSpotter("left", LANE_M)
    xs = np.arange(-1.0, 2.5, 0.05)
    parts = np.where((xs >= 0.5) & (xs <= 0.7) | (xs >= 1.0) & (xs <= 1.2), 0.7, 1.2)
    spot.update(0.0, 1.2, xs, parts)  # the middle hidden: two parts 0.3 m apart
    assert len(spot.things) == 2
    ax, ay = wall_with_box(0.5, 1.2)
    spot.update(0.0, 1.2, ax, ay)
    assert len(spot.things) == 1
    assert_allclose([spot.things[0].near_s, spot.things[0].far_s], [0.5, 1.2], atol=0.051)


def test_two_things_apart_along_the_wall_are_two() -> None:
    xs = np.arange(-1.0, 2.5, 0.05)
    lat = np.where((xs >= 0.0) & (xs <= 0.4) | (xs >= 1.4) & (xs <= 1.8), 0.7, 1.2)
    spot = ThingSpotter("left", LANE_M)
    spot.update(0.0, 1.2, xs, lat)
    assert [round(t.near_s, 1) for t in spot.things] == [0.0, 1.4]


@pytest.mark.parametrize(
    ("depth_m", "things"),
    [(THING_MIN_DEPTH_M - 0.05, 0), (0.5, 1), (1.1, 0)],  # a jamb's bump; a bench; in the lane
)
def test_only_what_stands_out_from_the_wall_and_clear_of_the_lane_counts(
    depth_m: float, things: int
) -> None:
    ax, ay = wall_with_box(0.5, 1.0, depth_m=depth_m)
    spot = ThingSpotter("left", LANE_M)
    spot.update(0.0, 1.2, ax, ay)
    assert len(spot.things) == things


def test_the_other_side_and_no_wall_line_see_nothing() -> None:
    ax, ay = wall_with_box(0.5, 1.0)
    right = ThingSpotter("right", LANE_M)
    right.update(0.0, 1.2, ax, ay)
    unknown = ThingSpotter("left", LANE_M)
    unknown.update(0.0, None, ax, ay)
    assert right.things == [] and unknown.things == []


# -- the route graph ------------------------------------------------------------------
@pytest.mark.parametrize(
    ("start", "queue", "goal"),
    [
        ("start", [["pass_things_right", 1], ["count_doors_right", 1]], "pharmacy"),
        ("start", [["pass_things_right", 2], ["count_doors_right", 1]], "xray"),
        ("start", [["pass_things_left", 1], ["count_doors_left", 1]], "exam_2"),
        ("start", [["pass_things_left", 2], ["count_doors_left", 1]], "treatment"),
        ("in_xray", [["exit_room"], ["turn_left"], ["pass_things_right", 2],
                     ["count_doors_right", 1]], "exam_1"),
    ],
)  # fmt: skip
def test_on_the_graph_a_count_after_the_things_counts_from_them(
    start: str, queue: list, goal: str
) -> None:
    out = expected_outcome("clinic", start, queue)
    assert out.ok and out.final_region == goal


def test_on_the_graph_the_robot_stops_just_past_the_thing() -> None:
    out = expected_outcome("clinic", "start", [["pass_things_right", 1]])  # the plant at x 4.8
    assert out.ok and out.final_region == "hall"
    assert_allclose(out.pose.x_m, 4.8 + 0.2 + 0.15, atol=0.01)


def test_fewer_things_than_asked_is_said() -> None:
    out = expected_outcome("clinic", "start", [["pass_things_right", 3]])
    assert out.failure is not None and out.failure.key == "robot.things_not_found"
    assert out.failure.fields == {"counted": 2, "wanted": 3, "side": "right"}
    none = expected_outcome("office", "start", [["pass_things_left", 1]])  # no furniture
    assert none.failure is not None and none.failure.key == "robot.things_not_found"


def test_a_thing_the_turn_landed_beside_is_still_to_pass() -> None:
    # out of the side corridor and left: the landing stops abreast of the bench at x 8.0
    turn = [["turn_around"], ["exit_room"], ["turn_right"], ["down_hall_turn", "left"]]
    out = expected_outcome("clinic", "in_lab", [*turn, ["pass_things_right", 1],
                                                 ["count_wide_right", 1]])  # fmt: skip
    assert out.ok and out.final_region == "waiting"


def test_a_thing_in_the_lane_stops_the_robot_before_it() -> None:
    # turned on the spot at the side corridor's top, the robot's line runs into the bench
    queue = [["turn_around"], ["exit_room"], ["turn_right"], ["go_down_hall"], ["turn_right"],
             ["pass_things_right", 1]]  # fmt: skip
    out = expected_outcome("clinic", "in_lab", queue)
    assert out.failure is not None and out.failure.key == "robot.things_not_found"
    assert out.pose.x_m < 11.6 - 0.25  # short of the bench's face


@pytest.mark.slow
def test_on_pybullet_past_both_benches_the_next_door_is_exam_1() -> None:
    queue: list[list[object]] = [
        ["exit_room"], ["turn_left"], ["pass_things_right", 2], ["count_doors_right", 1]
    ]  # fmt: skip
    faults = Faults(lidar_noise_m=0.01, odom_noise=0.02)
    with Simulator(load_world("clinic"), "start", seed=5, faults=faults) as sim:
        out = run_queue(parse_queue(json.dumps(queue)), sim, start="in_xray")
    assert out.result.status == "Ready", out.result.message
    assert out.final_region == "exam_1" and out.collisions == 0
    oracle = expected_outcome("clinic", "in_xray", queue)
    assert tuple(oracle.regions) == tuple(collapse(out.regions))
