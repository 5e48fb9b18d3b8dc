"""Failure classes of the 300-world campaign (issue 10), each pinned where it was fixed.

The fast tests read one scan of a generated world (the controller's own tests on it) or
ask the oracle; the ``slow`` ones run the queue on physics through the campaign's runner
and compare with the oracle.
"""

from __future__ import annotations

import functools

import pytest

from nlnav_cli.control.behaviours.doorway import find_doorway, in_hallway
from nlnav_cli.control.params import ControlParams
from nlnav_cli.control.sensing.geometry import base_points
from nlnav_cli.control.sensing.openings import DOOR, HALL, KindEvidence
from nlnav_cli.eval.graph import exits
from nlnav_cli.eval.graph.route_graph import graph_for
from nlnav_cli.eval.graph.symbolic import expected_outcome
from nlnav_cli.eval.physics.random_worlds import agrees, reaches, run_cases
from nlnav_cli.sim.faults import Faults
from nlnav_cli.sim.interfaces import Twist
from nlnav_cli.sim.simulator import Simulator
from nlnav_cli.sim.world import World, parse_world
from nlnav_cli.sim.worldgen import generate

P = ControlParams()


@functools.cache
def world(seed: int) -> World:
    return parse_world(generate(seed), f"random_{seed}.world")


def first_scan(seed: int, pose: str):  # type: ignore[no-untyped-def]
    sim = Simulator(world(seed), start=pose, seed=seed)
    try:
        for _ in range(3):
            sim.step(Twist(0.0, 0.0))
        return sim.scan(), sim.limits
    finally:
        sim.close()


@pytest.mark.parametrize(
    ("seed", "pose"),
    [
        (62, "in_lab_11"),  # 2.0 x 3.35 m: 10 degrees askew its doorway let a lane out
        (75, "in_meeting_10"),
        (285, "in_meeting_1"),  # 5.7 x 2.35 m: both end walls in sight, 5.7 m apart
    ],
)
def test_a_narrow_room_is_no_hallway_and_its_door_is_found(seed: int, pose: str) -> None:
    scan, limits = first_scan(seed, pose)
    assert not in_hallway(*base_points(scan, limits), P)
    assert find_doorway(scan, limits, P) is not None
    g = graph_for(world(seed))
    p = world(seed).poses[pose]
    assert not exits.in_hallway(g, p.x_m, p.y_m)  # the oracle reads it the same way


@pytest.mark.parametrize("seed", [0, 1, 2, 3])
def test_a_hallway_s_end_wall_in_sight_is_still_a_hallway(seed: int) -> None:
    # hall_end stands 0.6 m from the end wall; the other way runs on past the lidar's reach
    scan, limits = first_scan(seed, "hall_end")
    assert in_hallway(*base_points(scan, limits), P)


def test_a_side_hallway_with_rooms_seen_through_its_doors_is_a_hallway() -> None:
    # seed 163's ring corner: 620 hits on the jamb lines, 220 through doors near its mouth
    assert KindEvidence(room=220, hall=620).kind(1.8) is None
    assert KindEvidence(room=220, hall=620).final_kind(1.8) == HALL
    assert KindEvidence(room=30, hall=10).kind(1.0) == DOOR
    assert KindEvidence(room=30, hall=0).final_kind(1.0) == DOOR


def test_a_narrow_side_hallway_with_a_door_by_its_mouth_is_a_hallway_once_passed() -> None:
    # seed 141's ring corner: a 0.9 m hallway (a door's width) with a door 0.45 m into it
    # shows 106 hits behind the wall lines beside 210 on them; by width it was a door, and
    # go_down_hall stopped at the corner as at a junction
    assert KindEvidence(room=106, hall=210).kind(0.9) is None
    assert KindEvidence(room=106, hall=210).final_kind(0.9) == HALL
    assert KindEvidence(room=10, hall=12).final_kind(0.9) == DOOR  # too few to tell: by width


def test_the_oracle_enters_a_door_across_a_wide_hall_past_its_wall_line() -> None:
    # seed 173: out of lounge_13 into a 2.5 m hall the robot stands 1.85 m from the far
    # wall; an advance capped at 1.6 m left it in the hall
    o = expected_outcome(
        world(173), "in_lounge_13", [["exit_room"], ["turn_right"], ["down_hall_turn", "left"]]
    )
    assert o.final_region == "lab_9" and o.pose.y_m < 15.85 - 0.3


def test_the_oracle_s_last_x_drives_on_when_nothing_shows_from_the_early_stop() -> None:
    # seed 88: from inside bedroom_6 the hall beyond its doorway does not show; on at the
    # end of the way the hall to the right is seen and taken (the controller's rule too)
    o = expected_outcome(world(88), "in_bedroom_6", [["turn_around"], ["last_right", 1]])
    assert o.failure is None and o.final_region == "hall_2"


def test_the_oracle_keeps_the_robot_s_line_with_a_wall_across_in_lookahead() -> None:
    # office_17 is 2.25 m across (a "corridor" by width) but the door wall is 1 m ahead:
    # the follower steers by the gap ahead, not between the side walls
    g = graph_for(world(157))
    v = g.floor.view(0).to_view(-1.1, 9.7)[1]
    assert g.line_for(-1.1, 9.7, 0) == pytest.approx(v)
    # in the hallway, far from any wall across, the line is still its middle
    hall_v = g.floor.view(1).to_view(0.5, 5.0)[1]
    assert g.line_for(0.5, 5.0, 1) == pytest.approx(hall_v - 0.4, abs=0.03)  # (x 0.9)


def test_the_oracle_counts_the_door_beside_a_hallway_s_end_with_the_end_wall_near() -> None:
    # seed 165: the end wall is 0.6 m behind, the door beside runs from 0.3 m behind
    o = expected_outcome(world(165), "hall_end", [["count_left", 2]])
    assert o.final_region == "meeting_5"


def test_the_oracle_stops_round_a_ring_where_it_began() -> None:
    w = world(163)
    o = expected_outcome(w, "start", [["go_down_hall"]])
    assert o.failure is not None and o.failure.key == "robot.too_long"
    start = w.poses["start"]
    assert (o.pose.x_m, o.pose.y_m) == pytest.approx((start.x_m, start.y_m))
    assert o.regions[-1] == o.regions[0] == "hall_south"


PHYSICS_CASES = (
    (48, "hall_end", [["count_doors_left", 1]]),  # a door straight across at the corner
    (97, "hall_end", [["down_hall_turn", "right"]]),  # no centring on the open side
    (157, "in_office_17", [["turn_around"], ["pass_left", 1], ["count_left", 1]]),
    (186, "start", [["pass_left", 1], ["count_left", 1]]),  # the far jamb of the door beside
    (126, "hall_end", [["go_down_hall"]]),  # a bend whose far wall has a door at the corner
    (62, "in_lab_11", [["exit_room"], ["turn_left"], ["down_hall_turn", "left"]]),
    (141, "start", [["go_down_hall"]]),  # a ring's 0.9 m corner with a door near its mouth
    (155, "hall_end", [["go_down_hall"]]),  # an L-bend with a 1.75 m gap into a room ahead
    (29, "in_bedroom_23", [["exit_room"], ["turn_right"], ["go_down_hall"]]),  # door 0.6 m
    (124, "in_store_6", [["turn_around"], ["last_right", 1]]),  # last_X from inside a room
    (242, "start", [["last_left", 1]]),  # a door across the T is no way past furniture
    (45, "start", [["count_wide_left", 1]]),  # a 2.75 m opening beside the start
    (173, "in_lounge_13", [["exit_room"], ["turn_right"], ["down_hall_turn", "left"]]),
    (188, "in_kitchen_6", [["turn_around"], ["down_hall_turn", "right"]]),  # no wall seen
)


@pytest.mark.slow
@pytest.mark.parametrize(("seed", "pose", "queue"), PHYSICS_CASES)
def test_physics_reaches_the_oracle_s_region(seed: int, pose: str, queue: list) -> None:
    (row,) = run_cases(seed, [(pose, queue)], Faults())
    assert reaches(row) and agrees(row), row


@pytest.mark.slow
def test_round_a_ring_go_down_hall_stops_where_it_began() -> None:
    (row,) = run_cases(163, [("start", [["go_down_hall"]])], Faults())
    assert row["message"] == "That took too long, so I stopped."
    assert reaches(row) and agrees(row), row
