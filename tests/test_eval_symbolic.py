"""The symbolic executor, command by command, on the shipped and the hand-drawn worlds.

Poses are world metres; tolerances are a raster cell (2.5 cm) plus rounding.
"""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from nlnav_cli.control.contracts import RobotState
from nlnav_cli.eval.graph.symbolic import DictPlaces, expected_outcome
from nlnav_cli.sim.robots import robot_limits
from tests.graph_sessions import open_session

WORLDS = Path(__file__).parent / "worlds"
CROSS, TEE, ELL = (str(WORLDS / f"{n}.world") for n in ("cross", "tee", "ell"))
TOL_M = 0.03
HALF_LEN_M = robot_limits("waffle_pi").half_length_m


def _ok(world: str, start: str, queue: list, regions: tuple[str, ...], **kw: object):  # type: ignore[no-untyped-def]
    out = expected_outcome(world, start, queue, **kw)  # type: ignore[arg-type]
    assert out.status is RobotState.READY, out.failure
    assert out.regions == regions
    assert out.final_region == regions[-1]
    return out


def _fails(world: str, start: str, queue: list, key: str, **kw: object):  # type: ignore[no-untyped-def]
    out = expected_outcome(world, start, queue, **kw)  # type: ignore[arg-type]
    assert out.status is RobotState.ERROR and out.failure is not None
    assert out.failure.key == key
    return out


@pytest.mark.parametrize(
    "start, queue, regions",
    [
        ("start", [["count_left", 2]], ("entrance", "hall1", "B")),
        ("start", [["down_hall_turn", "left"]], ("entrance", "hall1", "B")),
        ("start", [["last_left", 1]], ("entrance", "hall1", "B")),
        ("start", [["pass_left", 1], ["count_left", 1]], ("entrance", "hall1", "B")),
        ("start", [["count_left", 1]], ("entrance", "hall1", "A")),
        ("start", [["count_right", 1]], ("entrance", "hall1", "hall2")),
        ("start", [["down_hall_turn", "right"]], ("entrance", "hall1", "hall2")),
        ("in_B", [["turn_around"], ["count_right", 2], ["count_left", 1]],
         ("B", "hall1", "hall2", "C")),
        ("in_C", [["turn_around"], ["count_right", 1], ["count_left", 1], ["count_left", 1],
                  ["go_down_hall"]], ("C", "hall2", "hall1", "entrance")),
        ("in_C", [["turn_around"], ["exit_room"], ["count_right", 1], ["count_left", 1],
                  ["count_left", 1], ["go_down_hall"]], ("C", "hall2", "hall1", "entrance")),
    ],
)  # fmt: skip
def test_the_thesis_paths_and_their_variants_on_the_house(start, queue, regions) -> None:  # type: ignore[no-untyped-def]
    _ok("house", start, queue, regions)


def test_entering_stops_past_the_frame_facing_in() -> None:
    out = _ok("house", "start", [["count_left", 2]], ("entrance", "hall1", "B"))
    # centred on the door (6.6 + 0.45), turned left, advanced wall 0.6 + 0.75 from x = 0.6
    assert out.pose.x_m == pytest.approx(0.6 - 1.35, abs=TOL_M)
    assert out.pose.y_m == pytest.approx(7.05, abs=TOL_M)
    assert out.pose.yaw_rad == pytest.approx(math.pi, abs=1e-9)


def test_counts_that_run_out_fail_at_the_end_with_the_controllers_message() -> None:
    out = _fails("house", "start", [["count_left", 3]], "robot.count_not_found")
    assert out.failure.fields == {"ordinal": "3rd", "noun": "opening", "side": "left"}
    assert out.pose.y_m == pytest.approx(7.7 - HALF_LEN_M - 0.22, abs=TOL_M)
    _fails("house", "start", [["last_left", 3]], "robot.last_not_found")
    out = _fails("house", "start", [["pass_left", 3]], "robot.pass_not_found")
    # B's far jamb (7.5) is past where the robot stops (7.4): it passed one, as physics says
    assert out.failure.fields["counted"] == 1 and out.failure.fields["wanted"] == 3
    _fails("house", "start", [["down_hall_turn", "left"], ["down_hall_turn", "left"]],
           "robot.no_turn_at_end")  # fmt: skip


def test_count_doors_and_halls_count_one_kind_and_today_every_opening_counts() -> None:
    _fails("house", "start", [["count_doors_right", 1]], "robot.count_not_found")
    _ok("house", "start", [["count_doors_right", 1]], ("entrance", "hall1", "hall2"), today=True)
    _ok("house", "start", [["count_doors_left", 2]], ("entrance", "hall1", "B"))
    _ok(CROSS, "start", [["count_halls_left", 1]], ("south", "middle", "west"))
    _ok(CROSS, "start", [["count_halls_right", 1]], ("south", "middle", "east"))
    _ok(CROSS, "start", [["count_doors_left", 1]], ("south", "r1"))
    _fails(CROSS, "start", [["count_doors_left", 2]], "robot.count_not_found")


def test_count_wide_counts_only_doorless_openings_wider_than_any_door() -> None:
    # the clinic's 2 m waiting-area opening, from the entrance and from two rooms, passing
    # the 0.9-1 m doors on that side; the 1.2 m x-ray door and the side corridor are no wide
    # opening on the right, nor the side corridor's T into the hall (a bench in its corner)
    _ok("clinic", "start", [["count_wide_left", 1]], ("hall", "waiting"))
    _ok("clinic", "in_lab", [["turn_around"], ["exit_room"], ["count_right", 1],
                             ["down_hall_turn", "left"], ["count_wide_right", 1]],
        ("lab", "side_hall", "hall", "waiting"))  # fmt: skip
    _ok("clinic", "in_treatment",
        [["turn_right"], ["exit_room"], ["turn_right"], ["count_wide_right", 1]],
        ("treatment", "hall", "waiting"))  # fmt: skip
    out = _fails("clinic", "start", [["count_wide_right", 1]], "robot.count_not_found")
    assert out.failure is not None
    assert out.failure.text() == "I could not find a 1st wide opening on the right."
    _fails("clinic", "in_lab", [["exit_room"], ["turn_right"], ["count_wide_left", 1]],
           "robot.count_not_found")  # fmt: skip
    _ok("apartment", "start", [["down_hall_turn", "right"], ["count_wide_left", 1]],
        ("hall", "living_room"))  # fmt: skip
    # a double door is a door: the ring's 1.6 m lobby door, the school's 1.4 m library door
    _fails("ring", "start", [["count_wide_right", 1]], "robot.count_not_found")
    _ok("ring", "start", [["count_doors_right", 1]], ("south_hall", "lobby"))
    _fails("school", "start", [["cross_junction"], ["count_wide_right", 1]],
           "robot.count_not_found")  # fmt: skip
    # a wide opening is a door to count_doors; today's controller counted every opening
    _ok("clinic", "start", [["count_doors_left", 1]], ("hall", "waiting"))
    _ok("clinic", "start", [["count_wide_right", 1]], ("hall", "toilet"), today=True)


def test_a_gap_that_ends_the_way_is_no_wide_opening() -> None:
    # a 1.8 m hall meets a crossing hall; straight across it a 1.25 m door into a classroom
    # (the way runs on through it). The classroom's inside, right of the door, is no
    # doorway cut in a side wall; nor is the 1.65 m gap, no wider than door_max_m + 0.05.
    text = """
name corner
space hall_west 0 0 1.8 8
space hall_north 0 8 8 9.8
space classroom 0.1 9.9 3.25 12.5
door 0.6 9.8 1.85 9.9
space den 1.9 2.0 5.0 5.0
door 1.8 2.5 1.9 4.15
pose start 0.9 0.5 90
"""
    from nlnav_cli.eval.graph.route_graph import RouteGraph
    from nlnav_cli.sim.world import parse_world

    w = parse_world(text, "corner")
    leg = RouteGraph(w).leg(0.9, 0.5, 1)
    kinds = [(o.region, o.kind) for o in leg.side("right")]
    assert kinds == [("den", "door"), ("hall_north", "hall"), ("classroom", "door")]
    out = expected_outcome(w, "start", [["count_wide_right", 1]])
    assert out.status is RobotState.ERROR and out.failure is not None
    assert out.failure.key == "robot.count_not_found"


def test_last_and_pass_in_the_office() -> None:
    _ok("office", "start", [["last_left", 1]], ("corridor", "L5"))
    _ok("office", "start", [["last_left", 2]], ("corridor", "L4"))
    _ok("office", "start", [["last_right", 1]], ("corridor", "R5"))
    _ok("office", "start", [["pass_left", 2], ["count_right", 1]], ("corridor", "R2"))
    _ok("office", "start", [["count_right", 5]], ("corridor", "R5"))
    _ok("office", "start", [["count_right", 6]], ("corridor", "north_hall"))
    _ok("office", "start", [["down_hall_turn", "left"]], ("corridor", "north_hall"))


def test_pass_stops_just_past_the_far_jamb() -> None:
    out = _ok("office", "start", [["pass_left", 1]], ("corridor",))
    assert out.pose.y_m == pytest.approx(3.45 + 0.15, abs=TOL_M)


def test_go_down_hall_follows_bends_up_to_a_junction_or_a_dead_end() -> None:
    out = _ok(ELL, "start", [["go_down_hall"]], ("hall",))
    assert (out.pose.x_m, out.pose.y_m) == pytest.approx((9.0 - HALF_LEN_M - 0.35, 7.5), abs=TOL_M)
    out = _ok(ELL, "start", [["go_down_hall"]], ("hall",), today=True)  # stops at the bend
    assert out.pose.y_m == pytest.approx(8.0 - HALF_LEN_M - 0.35, abs=TOL_M)
    out = _ok("house", "start", [["go_down_hall"]], ("entrance", "hall1"))  # a junction
    assert out.pose.y_m == pytest.approx(7.7 - HALF_LEN_M - 0.35, abs=TOL_M)
    _ok(TEE, "start", [["go_down_hall"]], ("stem", "bar"))  # a T
    _ok(CROSS, "start", [["go_down_hall"]], ("south", "middle", "north"))  # straight through


def test_cross_junction_goes_straight_over_into_the_way_opposite() -> None:
    out = _ok(CROSS, "start", [["cross_junction"]], ("south", "middle", "north"))
    assert out.pose.y_m == pytest.approx(7.4 + 0.45, abs=0.05)  # as the controller, INTO_M
    _ok("house", "in_B", [["exit_room"], ["cross_junction"]], ("B", "hall1", "hall2"))
    _fails(TEE, "start", [["cross_junction"]], "robot.no_junction")  # a wall opposite
    _fails(CROSS, "start", [["cross_junction"]], "robot.unknown_command", today=True)


IN_C_TO_HALL1 = [["turn_around"], ["exit_room"], ["count_right", 1], ["go_down_hall"]]
TO_EAST_LEG = [["down_hall_turn", "right"]]  # the apartment: up the hall, right at its bend


def test_cross_junction_goes_into_the_room_straight_ahead_where_the_hall_ends() -> None:
    """'The door dead ahead at the end of the hall': through it, enter_extra_m (0.75 m) past
    the wall line on the door's middle, facing in, as a count enters a room."""
    # round hall2 to hall1, standing where B's door is straight across: into B
    out = _ok("house", "in_C", [*IN_C_TO_HALL1, ["cross_junction"]], ("C", "hall2", "hall1", "B"))
    assert (out.pose.x_m, out.pose.y_m) == pytest.approx((0.0 - 0.75, 7.05), abs=TOL_M)
    assert out.pose.yaw_rad == pytest.approx(math.pi, abs=1e-9)
    # the master bedroom's door ends the east leg: from its end, or straight on from the bend
    for queue in ([*TO_EAST_LEG, ["go_down_hall"]], TO_EAST_LEG):
        out = _ok("apartment", "start", [*queue, ["cross_junction"]], ("hall", "master_bedroom"))
        assert (out.pose.x_m, out.pose.y_m) == pytest.approx((7.0 + 0.75, 5.45), abs=TOL_M)
    # out of the master bedroom the hall runs on from its door (no junction there) to the
    # L-bend, where the kitchen door is in the wall straight ahead (0.25 m off the hall's line)
    out = _ok("apartment", "in_master", [["exit_room"], ["cross_junction"]],
              ("master_bedroom", "hall", "kitchen"))  # fmt: skip
    assert (out.pose.x_m, out.pose.y_m) == pytest.approx((0.0 - 0.75, 5.2), abs=TOL_M)


def test_go_down_hall_stops_short_of_the_door_ahead_and_crossings_are_unchanged() -> None:
    out = _ok("apartment", "start", [*TO_EAST_LEG, ["go_down_hall"]], ("hall",))
    assert out.pose.x_m == pytest.approx(7.0 - HALF_LEN_M - 0.35, abs=TOL_M)  # it follows halls
    out = _ok("house", "in_C", IN_C_TO_HALL1, ("C", "hall2", "hall1"))
    assert out.pose.x_m > 0.3  # in hall1, short of B's door (x = 0)
    # a 4-way crossing: over it into the way opposite, and the counts go on from there
    out = _ok("school", "start", [["cross_junction"]], ("main_south", "cross_hall", "main_north"))
    assert 11.8 + HALF_LEN_M < out.pose.y_m < 13.2
    _ok("school", "start", [["cross_junction"], ["count_right", 1]],
        ("main_south", "cross_hall", "main_north", "library"))  # fmt: skip
    # from a room facing its door: out of it and across the hall into the way opposite
    _ok("house", "in_B", [["turn_around"], ["cross_junction"]], ("B", "hall1", "hall2"))
    # a room straight across the cross hall from the music room's door: into it
    _ok("school", "in_music", [["turn_around"], ["cross_junction"]],
        ("music", "cross_hall", "art_room"))  # fmt: skip


@pytest.mark.parametrize(
    "world, start, queue, regions",
    [
        # classroom_3's door is 0.4 m past the crossing's far corner: the robot stops beside it
        ("school", "start", [["cross_junction"], ["count_doors_left", 1]],
         ("main_south", "cross_hall", "main_north", "classroom_3")),
        ("school", "start", [["cross_junction"], ["count_left", 1]],
         ("main_south", "cross_hall", "main_north", "classroom_3")),
        ("school", "start", [["cross_junction"], ["count_doors_left", 2]],
         ("main_south", "cross_hall", "main_north", "classroom_4")),
        ("school", "start", [["cross_junction"], ["pass_left", 1], ["count_left", 1]],
         ("main_south", "cross_hall", "main_north", "classroom_4")),
        ("school", "start", [["cross_junction"], ["last_left", 1]],
         ("main_south", "cross_hall", "main_north", "classroom_4")),
        # no door close by: the same doors as before
        ("school", "start", [["cross_junction"], ["count_doors_right", 1]],
         ("main_south", "cross_hall", "main_north", "library")),
        ("clinic", "start", [["cross_junction"], ["count_doors_right", 1]], ("hall", "xray")),
        # exam_2's door opens across the side hall (its near jamb before the far corner): no
        ("clinic", "start", [["cross_junction"], ["count_doors_left", 1]], ("hall", "treatment")),
        ("house", "in_B", [["turn_around"], ["exit_room"], ["cross_junction"], ["round_bend"],
                           ["count_doors_left", 1]], ("B", "hall1", "hall2", "C")),
    ],
)  # fmt: skip
def test_a_count_after_a_crossing_counts_from_its_far_corner(world, start, queue, regions) -> None:  # type: ignore[no-untyped-def]
    """'Straight over the crossing, then the first door on your left': a door whose near jamb
    is past the crossing's far corner counts, even one the robot stops beside."""
    _ok(world, start, queue, regions)


def test_cross_junction_at_a_dead_end_without_a_door_still_fails() -> None:
    _fails(ELL, "start", [["go_down_hall"], ["cross_junction"]], "robot.no_junction")
    # hall1's north end: B's door is beside, not ahead, and hall2 turns off: no way across
    out = _fails("house", "start", [["cross_junction"]], "robot.no_junction")
    assert out.regions == ("entrance", "hall1")
    # a 2 m doorless opening is no doorway to go through (its jambs are not beside the robot)
    _fails("apartment", "in_living", [["turn_around"], ["cross_junction"]], "robot.no_junction")


def test_exit_room_stops_in_the_nearest_frame_facing_out() -> None:
    out = expected_outcome("house", "in_B", [["exit_room"]])
    # in the door frame, between regions; the verdict is the hall it faces, where the physics
    # robot's body already is
    assert out.ok and out.regions == ("B", "hall1") and out.final_region == "hall1"
    assert (out.pose.x_m, out.pose.y_m, out.pose.yaw_rad) == pytest.approx(
        (-0.05, 7.05, 0.0), abs=TOL_M
    )
    out = expected_outcome("house", "in_C", [["exit_room"]])
    assert out.regions == ("C", "hall2") and out.final_region == "hall2"
    out = expected_outcome(ELL, "in_study", [["exit_room"]])
    assert (out.pose.x_m, out.pose.y_m) == pytest.approx((-0.05, 4.9), abs=TOL_M)  # the nearer
    out = expected_outcome(ELL, "in_lounge", [["exit_room"]])  # a 2 m doorless opening
    assert out.ok and out.pose.x_m == pytest.approx(1.05, abs=TOL_M)
    _fails(ELL, "in_lounge", [["exit_room"]], "robot.no_exit", today=True)
    _fails("house", "start", [["exit_room"]], "robot.no_exit")  # a hallway, not a room
    twice = expected_outcome("house", "in_B", [["exit_room"], ["exit_room"]])
    assert twice.ok and twice.pose == out_pose_b()


def out_pose_b():  # type: ignore[no-untyped-def]
    return expected_outcome("house", "in_B", [["exit_room"]]).pose


def test_leaving_and_turning_walks_the_hall_beside_the_door() -> None:
    _ok(ELL, "in_study", [["exit_room"], ["turn_left"], ["go_down_hall"]], ("study", "hall"))
    _ok("house", "in_B", [["exit_room"], ["turn_right"], ["go_down_hall"]],
        ("B", "hall1", "entrance"))  # fmt: skip


def test_moves_and_turns() -> None:
    out = _ok(ELL, "start", [["move_forward", 2]], ("hall",))
    assert out.pose.y_m == pytest.approx(0.4 + 2.0, abs=TOL_M)
    out = _ok(ELL, "start", [["turn_around"], ["move_forward"]], ("hall",))
    assert out.pose.y_m == pytest.approx(HALF_LEN_M + 0.22, abs=TOL_M)  # stops at the wall
    out = _ok(
        "house", "start", [["turn_left"], ["turn_right"], ["turn_right"], ["stop"]], ("entrance",)
    )
    assert out.pose.yaw_rad == pytest.approx(0.0, abs=1e-9)


def test_save_and_go_to_a_place_by_the_graph() -> None:
    places = DictPlaces()
    queue = [["save_location", "home"], ["count_left", 2], ["save_location", "kitchen"],
             ["go_to_location", "home"], ["go_to_location", "kitchen"]]  # fmt: skip
    path = ("entrance", "hall1", "B", "hall1", "entrance", "hall1", "B")
    out = _ok("house", "start", queue, path, places=places)
    assert out.saved == ("home", "kitchen")
    assert (out.pose.x_m, out.pose.y_m) == pytest.approx((-0.75, 7.05), abs=TOL_M)
    home = places.lookup("HOME")
    assert home is not None and (home.x_m, home.y_m, home.yaw_rad) == (0.0, 0.0, 0.0)
    _fails("house", "start", [["go_to_location", "attic"]], "nav.unknown_place")


def test_a_door_just_past_a_corner_counts_from_the_turn() -> None:
    """The advance after a turn (wall + 0.75 m) leaves the robot beside a door 0.4 m past
    the corner; a person counts it, so the contract counts from the turn (issue 10 class 1).
    Today's controller starts counting beside it and misses it."""
    corner = str(WORLDS / "corner.world")
    out = _ok(corner, "start", [["count_right", 1], ["count_left", 1]], ("hall", "den"))
    assert out.pose.x_m == pytest.approx(2.0, abs=TOL_M)  # back to the door's middle
    _fails(corner, "start", [["count_right", 1], ["count_left", 1]], "robot.count_not_found",
           today=True)  # fmt: skip


@pytest.mark.parametrize(
    ("world", "start", "queue", "region"),
    [
        ("house", "start", [["move_forward", 2.4], ["down_hall_turn", "left"], ["count_left", 1]],
         "B"),
        ("house", "start", [["last_left", 1], ["count_left", 1]], "B"),
        ("clinic", "start", [["down_hall_turn", "left"], ["last_left", 1]], "staff_room"),
        ("clinic", "start", [["count_right", 1], ["count_doors_right", 1]], "toilet"),
    ],
)  # fmt: skip
def test_a_count_after_turning_into_a_room_does_not_count_the_room_itself(
    world: str, start: str, queue: list[list[object]], region: str
) -> None:
    """Counting from the turn (above) is for a turn into a hallway. Into a room, the room
    widening past its own doorway is no opening, and the counter sees no hallway's wall:
    physics finds nothing to count there (the corpora's queues, on dbabd34), nor does the
    oracle now."""
    out = expected_outcome(world, start, queue)
    assert out.status is RobotState.ERROR and out.final_region == region
    assert out.failure is not None and out.failure.key in ("robot.count_not_found",
                                                           "robot.last_not_found")  # fmt: skip


@pytest.mark.parametrize("world", ["house", "office", CROSS, TEE, ELL])
def test_every_generated_queue_ends_on_free_floor_with_a_known_outcome(world: str) -> None:
    """The oracle's sample of queues (every command, both sides) never crashes, and every
    run ends Ready or with a catalogue failure, the robot on free floor."""
    from nlnav_cli.eval.graph.route_graph import graph_for
    from nlnav_cli.eval.physics.rcl_agreement import generated_cases
    from nlnav_cli.messages import say

    g = graph_for(world)
    cases = generated_cases(world)
    assert len(cases) >= 17
    for case in cases:
        for today in (False, True):
            out = expected_outcome(world, case["start"], case["queue"], today=today)
            assert out.status in (RobotState.READY, RobotState.ERROR)
            assert g.floor.is_free(out.pose.x_m, out.pose.y_m), case
            if out.failure is not None:
                assert say(out.failure.key, **out.failure.fields)


def test_turning_in_a_door_frame_faces_the_jamb_today() -> None:
    """Today's controller turns in the frame, and its guard then stops at the jamb."""
    _fails("house", "in_B", [["exit_room"], ["turn_left"], ["count_left", 1]], "robot.blocked",
           today=True)  # fmt: skip


def test_a_turn_at_the_end_into_a_side_open_from_the_start() -> None:
    # ring: out of the kitchen and right, the corner is so near that no wall is seen on the
    # right before it; physics turns there (open), and so does the oracle (issue 14 dev set)
    out = expected_outcome(
        "ring", "in_kitchen",
        [["turn_around"], ["exit_room"], ["count_right", 1], ["down_hall_turn", "right"],
         ["count_doors_right", 1]],
    )  # fmt: skip
    assert out.status is RobotState.READY and out.final_region == "storage"


def test_the_door_at_the_corner_turned_on_the_spot_is_not_counted() -> None:
    # house: follow hall2 to its end, turn left on the spot; B's door is beside the robot
    # there, but it was ahead as the robot came: "the first door on your right" is A
    # (the executor keeps the same rule; issue 14 dev set, where people say so)
    q = [["turn_around"], ["exit_room"], ["count_right", 1], ["go_down_hall"], ["turn_left"]]
    out = expected_outcome("house", "in_C", [*q, ["count_doors_right", 1]])
    assert out.status is RobotState.READY and out.final_region == "A"


def test_the_landing_stops_before_a_door_ending_the_hallway_turned_into() -> None:
    # apartment: out of the study and right, the hall ends 1 m on in the master bedroom's
    # door; the advance after the turn stops in the hall with that door still ahead (it
    # used to drive on through it), so "the room at the end" is a crossing into it next
    q = [["turn_around"], ["exit_room"], ["count_right", 1]]
    out = _ok("apartment", "in_study", q, ("study", "hall"))
    door_x = 7.0  # the master bedroom's door plane
    assert out.pose.x_m <= door_x - HALF_LEN_M - 0.22 + TOL_M  # stop gap short of it
    assert out.pose.x_m > 6.4  # still past the study door's frame
    _ok("apartment", "in_study", [*q, ["cross_junction"]], ("study", "hall", "master_bedroom"))
    # a count that turns into a room still drives through the room's own door
    _ok("apartment", "start", [["down_hall_turn", "right"], ["count_right", 1]],
        ("hall", "study"))  # fmt: skip


def test_the_landing_stops_before_the_corner_ending_the_hallway_turned_into() -> None:
    # ring: out of the kitchen and right (south), the east hall bends right 1.15 m on; the
    # advance stops before the bend (it used to stand in the corner, where round_bend saw
    # no bend ahead): "turn right, round the corner, first door on the right" is storage
    q = [["turn_around"], ["exit_room"], ["count_right", 1]]
    out = _ok("ring", "in_kitchen", q, ("kitchen", "east_hall"))
    assert out.pose.y_m >= 1.5 + HALF_LEN_M + 0.22 - TOL_M  # the bend's near side is y 1.5
    out = _ok("ring", "in_kitchen", [*q, ["round_bend"], ["count_right", 1]],
              ("kitchen", "east_hall", "south_hall", "storage"))  # fmt: skip
    # a long hallway turned into has no corner close by: the advance is the usual one
    out = _ok("ring", "in_kitchen", [["turn_around"], ["exit_room"], ["count_left", 1]],
              ("kitchen", "east_hall"))  # fmt: skip
    assert out.pose.y_m == pytest.approx(2.65 + 1.2, abs=TOL_M)  # wall 0.45 + 0.75 on


@pytest.mark.parametrize(
    ("start", "queue", "regions"),
    [
        ("in_master", [["down_hall_turn", "left"], ["count_doors_right", 1]], "kitchen"),
        ("in_master", [["down_hall_turn", "left"], ["count_right", 1]], "kitchen"),
        ("in_master", [["down_hall_turn", "left"], ["count_doors_right", 2]], "bath"),
        ("in_master", [["down_hall_turn", "left"], ["save_location", "x"],
                       ["count_doors_right", 1]], "kitchen"),  # fmt: skip
        ("in_master", [["down_hall_turn", "left"], ["last_right", 2]], "kitchen"),
        ("in_master", [["down_hall_turn", "left"], ["count_left", 1]], "bedroom"),
        ("in_living", [["count_right", 1], ["down_hall_turn", "left"],
                       ["count_doors_right", 2]], "bath"),  # fmt: skip
    ],
)
def test_the_door_spanning_the_corner_turned_at_the_end_counts_first(start, queue, regions) -> None:  # type: ignore[no-untyped-def]
    # apartment: out of the room, to the end, left; the kitchen door (y 4.8-5.6) spans the
    # turn point (y 5.45) on the right, and the landing leaves the robot past it (y 4.15):
    # "the first door on your right (just after the corner)" is the kitchen, the bath next
    out = expected_outcome("apartment", start, [["exit_room"], *queue])
    assert out.status is RobotState.READY, out.failure
    assert out.final_region == regions


def test_what_spans_the_corner_turned_at_counts_only_if_it_is_a_door_beyond_it() -> None:
    # the side turned to holds the way the robot came (not counted): the study, not the hall
    _ok("apartment", "start", [["down_hall_turn", "right"], ["count_right", 1]], ("hall", "study"))
    # the kitchen door is behind the corner there, on the side turned to: the living room
    _ok("apartment", "start", [["down_hall_turn", "right"], ["count_doors_left", 1]],
        ("hall", "living_room"))  # fmt: skip
    # the door beside the robot after the landing still counts (issue 10 class 1): R2
    _ok("office", "start", [["count_left", 2], ["turn_around"], ["down_hall_turn", "left"],
        ["count_right", 1]], ("corridor", "L2", "corridor", "R2"))  # fmt: skip


@pytest.mark.parametrize(
    "world, queue, regions",
    [
        ("office", [["go_down_hall"], ["stop"], ["count_halls_right", 1], ["go_down_hall"]],
         ("corridor", "north_hall")),
        ("school", [["go_down_hall"], ["stop"], ["count_right", 1], ["count_doors_left", 1]],
         ("main_south", "cross_hall", "main_north", "north_hall", "classroom_6")),
    ],
)  # fmt: skip
def test_at_a_ts_end_the_hall_across_beside_counts_first(world, queue, regions) -> None:  # type: ignore[no-untyped-def]
    """go_down_hall stops in the hall across a T (another region); the counter's straight
    wall runs on behind along the hall it came up, so the arm beside counts first (physics
    did so on rounds 7 and 8; the oracle looked back only within the region it stood in)."""
    _ok(world, "start", queue, regions)


def test_move_forward_steers_into_the_door_in_the_wall_ahead() -> None:
    """The follower centres on the free gap ahead that holds its line: a door in the wall
    across (apartment: the bath's 0.8 m door, the robot 0.21 m from its edge; physics
    ends in the bath, round 8). A line that misses the door stops at the wall."""
    _ok("apartment", "start", [["move_forward", 1.0], ["turn_left"], ["move_forward"]],
        ("hall", "bath"))  # fmt: skip
    out = _ok("apartment", "start", [["move_forward", 0.4], ["turn_left"], ["move_forward"]],
              ("hall",))  # fmt: skip
    assert out.pose.x_m > 0.0  # short of the wall, in the hall


def test_down_hall_turn_from_the_end_takes_the_door_just_before_it() -> None:
    """Stopped at the side corridor's end by go_down_hall, the turn reads the scan up to a
    metre back (``counting.end_opening``): the storage door ends 0.4 m before the end wall
    (physics enters it, round 8); the leg from where the robot stands has no openings."""
    q = [["count_halls_right", 1], ["go_down_hall"], ["down_hall_turn", "right"]]
    _ok("clinic", "start", q, ("hall", "side_hall", "storage"))


def test_go_down_hall_into_a_room_stops_at_a_free_standing_table() -> None:
    """The floor raster has walls only; the guard stops at furniture in the lane, and a
    surface under 0.9 m across standing free is an obstacle (``hall.obstacle_ahead``):
    physics says robot.blocked at the apartment's kitchen table (dev set, round 4)."""
    out = _fails("apartment", "start", [["count_doors_left", 2], ["go_down_hall"]],
                 "robot.blocked")  # fmt: skip
    assert out.final_region == "kitchen"
    assert abs(out.pose.x_m - (-2.7 + HALF_LEN_M + 0.35)) < TOL_M  # end_gap_m short of its face
    # a hallway's bench against the wall is beside the lane, not in it
    _ok("clinic", "start", [["go_down_hall"]], ("hall",))


def test_the_dialog_rig_says_the_hall_after_leaving_a_room() -> None:
    """A dialog turn that only leaves a room is judged where the oracle's verdict is: the
    hall the door frame faces, not "outside every region"."""
    with open_session("house", "in_C") as s:
        s.handle("turn around and leave the room")
        assert s.truth()["region"] == "hall2"
