"""The landing after a turn into a short hallway, on real pybullet (issue 10).

After a count turns into a hallway, the robot advances to get past the frame; where that
hallway ends close by (in a door, or in a bend) the advance stops short of the end, from the
scan, and the oracle's landing does the same (tests/test_eval_symbolic.py pins that side).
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


def test_the_landing_stops_before_the_door_or_the_bend_ending_a_short_hallway() -> None:
    out_of_study = [["turn_around"], ["exit_room"], ["count_right", 1]]
    with Simulator(load_world("apartment"), "in_study", seed=3, faults=FAULTS) as sim:
        out = run_queue(parse_queue(json.dumps(out_of_study)), sim, start="in_study")
        assert out.result.status == "Ready" and out.final_region == "hall"
        assert 6.4 < out.pose.x_m < 6.75  # the master bedroom's door (x 7.0) still ahead
        q = parse_queue(json.dumps([*out_of_study, ["cross_junction"]]))
        out = run_queue(q, sim, start="in_study")
        assert out.result.status == "Ready", out.result.message
        assert out.regions == ("study", "hall", "master_bedroom") and out.collisions == 0
    out_of_kitchen = [["turn_around"], ["exit_room"], ["count_right", 1]]
    with Simulator(load_world("ring"), "in_kitchen", seed=3, faults=FAULTS) as sim:
        out = run_queue(parse_queue(json.dumps(out_of_kitchen)), sim, start="in_kitchen")
        assert out.result.status == "Ready" and out.final_region == "east_hall"
        assert out.pose.y_m > 1.5 + 0.2  # before the bend (its near side: y 1.5)
        q = parse_queue(json.dumps([*out_of_kitchen, ["round_bend"], ["count_right", 1]]))
        out = run_queue(q, sim, start="in_kitchen")
        assert out.result.status == "Ready", out.result.message
        assert out.regions == ("kitchen", "east_hall", "south_hall", "storage")
        assert out.collisions == 0


def test_the_door_spanning_the_corner_turned_at_the_end_counts_first() -> None:
    # apartment: out of the master bedroom, to the end, left; the kitchen door spans the
    # turn point on the right and the landing leaves the robot past it (corner_door)
    with Simulator(load_world("apartment"), "in_master", seed=3, faults=FAULTS) as sim:
        for n, goal in ((1, "kitchen"), (2, "bath")):
            queue = [["exit_room"], ["down_hall_turn", "left"], ["count_doors_right", n]]
            out = run_queue(parse_queue(json.dumps(queue)), sim, start="in_master")
            assert out.result.status == "Ready", out.result.message
            assert out.regions == ("master_bedroom", "hall", goal) and out.collisions == 0
            oracle = expected_outcome("apartment", "in_master", queue)
            assert oracle.final_region == out.final_region
