"""The door beside the corner turned at, on real pybullet: physics agrees with the graph.

Apartment: out of the master bedroom, west down the hall to its end, where the end wall has
the kitchen door in it, flush with the side that opens (the hall turns left there). People
say "go straight down the hall to the end, turn left, and the first door on your right is
the kitchen": the robot stops at the end (not through that door) and turns, and the kitchen
door, abreast of the turn point, counts first. The graph's verdicts: test_eval_symbolic.py.
"""

from __future__ import annotations

import json

import pytest

from nlnav_cli.eval.symbolic import expected_outcome
from nlnav_cli.rcl import parse_queue
from nlnav_cli.sim.faults import Faults
from nlnav_cli.sim.simulator import Simulator
from nlnav_cli.ui.rcl_cmd import run_queue

pytestmark = pytest.mark.slow

NOISY = Faults(lidar_noise_m=0.01, odom_noise=0.02)


def test_apartment_to_the_end_left_and_the_first_door_on_the_right_is_the_kitchen() -> None:
    queue = [["exit_room"], ["down_hall_turn", "left"], ["count_doors_right", 1]]
    with Simulator("apartment", "in_master", seed=0, faults=NOISY) as sim:
        out = run_queue(parse_queue(json.dumps(queue)), sim, start="in_master")
    graph = expected_outcome("apartment", "in_master", queue)
    assert out.result.status == "Ready", out.result.message
    assert graph.ok, graph.failure
    assert out.final_region == graph.final_region == "kitchen"
    assert tuple(out.regions) == graph.regions == ("master_bedroom", "hall", "kitchen")
    assert out.collisions == 0
