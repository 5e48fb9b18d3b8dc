"""cross_junction into the room straight ahead, on real pybullet: physics agrees with the graph.

"Follow the hall to the end; the door straight ahead is the room": the hallway ends (a dead
end, an L-bend) in a doorway, or the robot stands at its end facing one. One Simulator per
world, ``reset`` between queues; the graph's verdicts are pinned in test_eval_symbolic.py.
"""

from __future__ import annotations

import json

import pytest

from nlnav_cli.eval.graph.symbolic import expected_outcome
from nlnav_cli.rcl import parse_queue
from nlnav_cli.sim.faults import Faults
from nlnav_cli.sim.simulator import Simulator
from nlnav_cli.ui.rcl_cmd import QueueOutcome, run_queue

pytestmark = pytest.mark.slow

NOISY = Faults(lidar_noise_m=0.01, odom_noise=0.02)


def run_both(sim: Simulator, world: str, start: str, queue: list) -> QueueOutcome:
    """Physics, checked against the graph: same state, region and path."""
    out = run_queue(parse_queue(json.dumps(queue)), sim, start=start)
    graph = expected_outcome(world, start, queue)
    assert out.result.status == "Ready", out.result.message
    assert graph.ok, graph.failure
    assert (out.final_region, tuple(out.regions)) == (graph.final_region, graph.regions)
    assert out.collisions == 0
    return out


def test_apartment_the_door_at_the_dead_end_and_the_door_ahead_at_the_bend() -> None:
    with Simulator("apartment", "start", seed=0, faults=NOISY) as sim:
        # the master bedroom's door ends the east leg: straight on from the bend, into the room
        out = run_both(sim, "apartment", "start", [["down_hall_turn", "right"], ["cross_junction"]])
        assert out.final_region == "master_bedroom"
        assert 7.0 + 0.5 < out.pose.x_m < 7.0 + 0.9  # about 0.75 m past the wall line, facing in
        assert abs(out.pose.y_m - 5.45) < 0.15 and abs(out.pose.yaw_rad) < 0.15
        # out of that door the hall runs on (no junction), to the kitchen door at the L-bend
        out = run_both(sim, "apartment", "in_master", [["exit_room"], ["cross_junction"]])
        assert out.final_region == "kitchen" and -0.9 < out.pose.x_m < -0.5


def test_house_from_the_end_of_hall2_into_b_and_from_b_across_hall1() -> None:
    with Simulator("house", "start", seed=0, faults=NOISY) as sim:
        queue = [["turn_around"], ["exit_room"], ["count_right", 1], ["go_down_hall"]]
        out = run_both(sim, "house", "in_C", [*queue, ["cross_junction"]])
        assert out.final_region == "B" and -0.95 < out.pose.x_m < -0.55
        # the crossing from a room as before: its own door is the way out, hall2 is opposite
        out = run_both(sim, "house", "in_B", [["turn_around"], ["cross_junction"]])
        assert out.final_region == "hall2"
