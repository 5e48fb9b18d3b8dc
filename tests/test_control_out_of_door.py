"""Counting that starts facing out of a doorway, on real pybullet (issue 10, class 3).

Out of a door's frame the jambs beside are the first wall the counter sees, so "out, first
right" turns into the hallway running on; out of a doorless opening wider than a door the
jamb is read from the first sweep (``counting.jamb_beside``). "Out, the last on the left"
is along the hallway, not back into the room behind the doorway, and so is "out, to the end,
right". At a hallway's end the opening beside counts with the side wall behind only.
"""

from __future__ import annotations

import json

import pytest

from nlnav_cli.eval.graph.symbolic import expected_outcome
from nlnav_cli.rcl import parse_queue
from nlnav_cli.sim.faults import Faults
from nlnav_cli.sim.simulator import Simulator
from nlnav_cli.sim.world import load_world
from nlnav_cli.ui.rcl_cmd import run_queue

pytestmark = pytest.mark.slow

FAULTS = Faults(lidar_noise_m=0.01, odom_noise=0.02)


@pytest.mark.parametrize(
    ("world", "start", "queue", "x_range"),
    [
        # the living room's 2 m opening: the hall runs on both ways from it
        ("apartment", "in_living", [["exit_room"], ["count_right", 1]], (2.1, 2.7)),
        ("apartment", "in_living", [["exit_room"], ["last_left", 1]], (5.3, 5.9)),
        ("apartment", "in_living", [["exit_room"], ["down_hall_turn", "right"]], (2.1, 2.7)),
        # the clinic's x-ray door, from the frame's edge into a 2.4 m hall
        ("clinic", "in_xray", [["exit_room"], ["count_right", 1]], (16.7, 17.3)),
        # at the end of the apartment's hall, the bend's way is the first right
        ("apartment", "start", [["go_down_hall"], ["count_right", 1]], (1.6, 2.1)),
        # the study's door: the last on the left, the end's right, are the hall, not the study
        (
            "apartment",
            "in_study",
            [["turn_around"], ["exit_room"], ["down_hall_turn", "right"]],
            (6.4, 6.9),
        ),
        ("apartment", "in_study", [["turn_around"], ["exit_room"], ["last_left", 1]], (4.5, 5.1)),
    ],
)
def test_counting_out_of_a_doorway_turns_into_the_hallway(
    world: str, start: str, queue: list[list[object]], x_range: tuple[float, float]
) -> None:
    with Simulator(load_world(world), start, seed=2, faults=FAULTS) as sim:
        out = run_queue(parse_queue(json.dumps(queue)), sim, start=start)
    assert out.result.status == "Ready", out.result.message
    assert out.final_region == "hall" and out.collisions == 0
    assert x_range[0] < out.pose.x_m < x_range[1]
    oracle = expected_outcome(world, start, queue)
    assert oracle.status == "Ready" and oracle.final_region == "hall"
    assert abs(oracle.pose.x_m - out.pose.x_m) < 0.25
