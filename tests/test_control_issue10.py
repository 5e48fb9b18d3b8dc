"""The controller on small worlds of its own (issue 10's failure classes), on real pybullet.

One Simulator per world, ``reset`` between cases; each case is one short queue.
"""

from __future__ import annotations

import json

import pytest
from control_worlds import (
    BENCH,
    CROSSING,
    CROSSING_DOORS,
    DOORS_AND_HALLS,
    L_BEND,
    NARROW,
    WIDE,
    world,
)

from nlnav_cli.eval.graph.symbolic import expected_outcome
from nlnav_cli.rcl import parse_queue
from nlnav_cli.sim.faults import Faults
from nlnav_cli.sim.simulator import Simulator
from nlnav_cli.ui.rcl_cmd import QueueOutcome, run_queue

pytestmark = pytest.mark.slow

NOISY = Faults(lidar_noise_m=0.01, odom_noise=0.02)


def run(sim: Simulator, queue: list, start: str = "start") -> QueueOutcome:
    return run_queue(parse_queue(json.dumps(queue)), sim, start=start)


def assert_reached(out: QueueOutcome, path: list[str]) -> None:
    assert out.result.status == "Ready", out.result.message
    assert (out.final_region, list(out.regions)) == (path[-1], path)
    assert out.collisions == 0


@pytest.fixture(scope="module")
def doors_and_halls() -> Simulator:
    sim = Simulator(world(DOORS_AND_HALLS), "start", seed=0, faults=NOISY)
    yield sim
    sim.close()


@pytest.fixture(scope="module")
def crossing() -> Simulator:
    sim = Simulator(world(CROSSING), "start", seed=0)
    yield sim
    sim.close()


@pytest.mark.parametrize(
    ("queue", "goal"),
    [
        ([["count_doors_right", 3]], "R3"),  # the side corridor between R1 and R2 is no door
        ([["count_right", 3]], "R2"),  # the thesis's plain count: every opening
        ([["count_halls_right", 1]], "side"),
    ],
)
def test_doors_and_hallways_are_counted_apart(
    doors_and_halls: Simulator, queue: list, goal: str
) -> None:
    assert_reached(run(doors_and_halls, queue), ["hall", goal])


def test_no_hallway_of_that_kind_fails_with_its_noun(doors_and_halls: Simulator) -> None:
    out = run(doors_and_halls, [["count_halls_left", 1]])
    assert out.result.failure is not None and out.result.failure.key == "robot.count_not_found"
    assert out.result.message == "I could not find a 1st hallway on the left."
    assert out.collisions == 0


@pytest.mark.parametrize(("side", "goal"), [("right", "east"), ("left", "west")])
def test_turning_at_a_crossing(crossing: Simulator, side: str, goal: str) -> None:
    assert_reached(run(crossing, [[f"count_halls_{side}", 1]]), ["south", "junction", goal])


# -- class 5: bends; class 6: junctions --------------------------------------------------
@pytest.fixture(scope="module")
def l_bend() -> Simulator:
    sim = Simulator(world(L_BEND), "start", seed=0, faults=NOISY)
    yield sim
    sim.close()


@pytest.mark.parametrize("first", [["count_right", 1], ["down_hall_turn", "right"]])
def test_a_door_beside_the_robot_after_a_turn_is_the_first(l_bend: Simulator, first: list) -> None:
    # class 1: round the bend the robot stands beside N's door: "then the first left" is N
    assert_reached(run(l_bend, [first, ["count_left", 1]]), ["hall", "N"])


def test_go_down_hall_follows_an_l_bend_to_the_dead_end(l_bend: Simulator) -> None:
    out = run(l_bend, [["go_down_hall"]])
    assert_reached(out, ["hall"])
    assert out.pose.x_m > 7.2 and 4.8 < out.pose.y_m < 6.0  # at the east leg's end (x 8)


def test_round_bend_turns_the_one_way_the_hall_goes_on(l_bend: Simulator) -> None:
    # "follow the hall round the bend, then the first door on the left": no side said
    out = run(l_bend, [["round_bend"], ["count_left", 1]])
    assert_reached(out, ["hall", "N"])


def test_round_bend_where_the_hall_does_not_bend_says_so(crossing: Simulator) -> None:
    # the straight goes on over the crossing to a dead end: no bend to follow there
    out = run(crossing, [["round_bend"]])
    assert out.result.failure is not None and out.result.failure.key == "robot.no_bend"
    assert out.collisions == 0


def test_cross_junction_where_the_way_only_turns_fails(l_bend: Simulator) -> None:
    out = run(l_bend, [["cross_junction"]])
    assert out.result.failure is not None and out.result.failure.key == "robot.no_way_across"
    assert out.collisions == 0


def test_cross_junction_goes_straight_over_a_crossing(crossing: Simulator) -> None:
    out = run(crossing, [["cross_junction"]])
    assert_reached(out, ["south", "junction", "north"])
    assert out.pose.y_m < 6.2  # stopped just beyond the crossing, not at the hall's end


def test_cross_junction_passes_doors_and_crosses_the_side_corridor(
    doors_and_halls: Simulator,
) -> None:
    out = run(doors_and_halls, [["cross_junction"]])
    assert_reached(out, ["hall"])
    assert 6.2 < out.pose.y_m < 7.2  # the side corridor is y 5.0-6.2; R2's door begins at 7.4


def test_house_bends_a_door_at_the_end_is_no_bend() -> None:
    with Simulator("house", "start", seed=0, faults=NOISY) as sim:
        out = run(sim, [["go_down_hall"]])  # hall1's end has B's door and hall2: stop there
        assert_reached(out, ["entrance", "hall1"])
        assert out.pose.y_m > 6.9
        # along hall2 east its end is an L-bend: round it and down the south leg to its end
        out = run(sim, [["turn_around"], ["pass_right", 1], ["go_down_hall"]], start="in_B")
        assert_reached(out, ["B", "hall1", "hall2"])
        assert out.pose.y_m < 3.0 and out.pose.x_m > 6.8


# -- class 7: a narrow hall outside the room ------------------------------------------------
@pytest.fixture(scope="module")
def narrow() -> Simulator:
    sim = Simulator(world(NARROW), "start", seed=0, faults=NOISY)
    yield sim
    sim.close()


@pytest.mark.parametrize(("turn", "y_sign"), [("turn_left", 1.0), ("turn_right", -1.0)])
def test_leaving_into_a_narrow_hall_then_turning(narrow: Simulator, turn: str, y_sign: float):
    out = run(narrow, [["exit_room"], [turn], ["go_down_hall"]])
    assert_reached(out, ["R", "hall"])
    assert y_sign * (out.pose.y_m - 1.45) > 3.5  # went all the way down the 1.0 m hall


def test_out_of_the_room_and_across_into_the_corridor_opposite(narrow: Simulator) -> None:
    out = run(narrow, [["exit_room"], ["cross_junction"]], start="facing_away")
    assert_reached(out, ["R", "hall", "corr"])


# -- class 3: a wide doorless opening; class 4: a bench in the hall --------------------------
@pytest.fixture(scope="module")
def wide() -> Simulator:
    sim = Simulator(world(WIDE), "start", seed=0, faults=NOISY)
    yield sim
    sim.close()


def test_out_through_a_wide_opening_and_the_next_left(wide: Simulator) -> None:
    # R is left through its 2 m opening; then north, the first left is S (not R again)
    out = run(wide, [["exit_room"], ["turn_left"], ["count_left", 1]], start="in_R")
    assert_reached(out, ["R", "hall", "S"])


def test_a_wide_opening_counts_once(wide: Simulator) -> None:
    assert_reached(run(wide, [["count_left", 2]]), ["hall", "S"])


@pytest.fixture(scope="module")
def bench() -> Simulator:
    sim = Simulator(world(BENCH), "start", seed=0, faults=NOISY)
    yield sim
    sim.close()


@pytest.mark.parametrize(("n", "goal"), [(1, "L2"), (2, "L1")])
def test_last_doors_past_a_bench(bench: Simulator, n: int, goal: str) -> None:
    # L2 is past the bench: the bench is not the hallway's end; L1 is walked back to
    assert_reached(run(bench, [["last_left", n]]), ["hall", goal])


def test_over_the_crossing_then_the_first_door_is_the_one_right_after_it() -> None:
    """The door 0.2 m past the far corner is beside the robot when cross_junction stops, with
    too little wall behind to read; the count after the crossing counts it (so does the graph),
    and one 1.8 m on is counted as before."""
    w = world(CROSSING_DOORS)
    with Simulator(w, "start", seed=0, faults=NOISY) as sim:
        for side, room in (("left", "NW"), ("right", "NE")):
            queue = [["cross_junction"], [f"count_{side}", 1]]
            out = run(sim, queue)
            assert_reached(out, ["south", "junction", "north", room])
            graph = expected_outcome(w, "start", queue)
            assert graph.ok and (graph.final_region, list(graph.regions)) == (
                out.final_region,
                list(out.regions),
            )
