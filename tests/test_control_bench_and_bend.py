"""Two places physics and the route graph disagreed on the development corpora (agree8).

A count that starts beside the clinic's bench (0.5 m, against the hall's north wall) took
the bench's face, 0.93 m off, for the wall line: the wall behind it (1.48 m off) was then
past the opening threshold (1.43 m), so everything from the bench to the hall's end read as
one long opening and the waiting area's 2 m opening was never counted ("no 1st wide
opening on the right"). ``SideCounter.prime`` starts the line from the hits on the straight
wall instead. And round_bend took any one open side at the end as the bend: a door at a
dead end, or a room's far end seen from inside the room; a bend's way on is a hallway.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from nlnav_cli.control.params import ControlParams
from nlnav_cli.control.sensing.geometry import base_points, side_distance
from nlnav_cli.control.sensing.openings import SideCounter, straight_wall
from nlnav_cli.eval.cases.judge import collapse
from nlnav_cli.eval.graph.symbolic import expected_outcome
from nlnav_cli.rcl import parse_queue
from nlnav_cli.sim.faults import Faults
from nlnav_cli.sim.interfaces import Pose2D
from nlnav_cli.sim.simulator import Simulator
from nlnav_cli.sim.world import load_world
from nlnav_cli.ui.rcl_cmd import run_queue

BESIDE_BENCH = Pose2D(7.73, 0.92, math.pi)  # where count_halls_left lands out of the side hall


def test_a_bench_against_the_wall_is_not_the_wall_line() -> None:
    p = ControlParams()
    with Simulator(load_world("clinic"), "start") as sim:
        sim.reset(BESIDE_BENCH)
        scan = sim.scan()
    bx, by = base_points(scan, sim.limits)
    side_m = side_distance(scan, "right", p.side_half_window_deg, 0.0)
    wall = straight_wall(bx, by, "right", p.far_side_m, one_way=True)
    assert abs(side_m - 0.93) < 0.03  # the bench's face
    assert wall is not None and abs(wall - 1.48) < 0.03  # the hall's north wall
    counter = SideCounter("right", p)
    counter.prime(0.0, 0.0, wall, bx, by)
    for i in range(4):  # the bench beside for the first sweeps, then the wall
        counter.update(0.05 * i, 0.0, side_m, bx, by)
    line = counter.wall_distance(0.2, 0.0)
    assert line is not None and abs(line - 1.48) < 0.03
    assert counter.threshold_m > wall + p.opening_depth_m - 0.01  # the wall behind is no opening
    # without it the bench's face is the line, and the wall behind is past the threshold
    bare = SideCounter("right", p)
    bare.update(0.0, 0.0, side_m, bx, by)
    bare.update(0.05, 0.0, side_m, bx, by)
    assert bare.threshold_m < wall


def test_prime_takes_only_hits_on_the_wall_line() -> None:
    p = ControlParams()
    ax = np.array([-1.0, -0.5, 0.0, 0.5, 1.0, 0.2, 3.0])
    ay = -np.array([1.2, 1.21, 1.19, 1.2, 1.2, 0.6, 1.2])  # a box at 0.6, a far hit at 3 m
    counter = SideCounter("right", p)
    counter.prime(0.0, 0.0, 1.2, ax, ay)
    assert counter.armed and len(counter._walls) == 5
    assert abs((counter.wall_distance(0.0, 0.0) or 0.0) - 1.2) < 0.02


def _physics(world: str, pose: Pose2D, queue: list[list[object]]):  # noqa: ANN202
    faults = Faults(lidar_noise_m=0.01, odom_noise=0.02)
    with Simulator(load_world(world), "start", seed=3, faults=faults) as sim:
        return run_queue(parse_queue(json.dumps(queue)), sim, start=pose)


@pytest.mark.slow
def test_from_beside_the_bench_the_first_wide_opening_is_the_waiting_area() -> None:
    queue: list[list[object]] = [["count_wide_right", 1]]
    out = _physics("clinic", BESIDE_BENCH, queue)
    assert out.result.status == "Ready", out.result.message
    assert out.final_region == "waiting" and out.collisions == 0
    oracle = expected_outcome("clinic", BESIDE_BENCH, queue)
    assert oracle.status == "Ready" and oracle.final_region == "waiting"
    assert tuple(oracle.regions) == tuple(collapse(out.regions))


@pytest.mark.slow
@pytest.mark.parametrize(
    ("world", "pose", "region"),
    [
        ("ring", Pose2D(11.75, 7.7, -math.pi / 2), "server"),  # just in by its door, facing in
        ("house", Pose2D(7.4, 6.0, -math.pi / 2), "hall2"),  # a dead end with C's door near it
    ],
)
def test_round_bend_where_the_one_way_on_is_no_hallway_says_it_does_not_bend(
    world: str, pose: Pose2D, region: str
) -> None:
    out = _physics(world, pose, [["round_bend"]])
    assert out.result.status == "Error"
    assert out.result.failure is not None and out.result.failure.key == "robot.no_bend"
    assert out.final_region == region and out.collisions == 0
    oracle = expected_outcome(world, pose, [["round_bend"]])
    assert oracle.status == "Error" and oracle.failure is not None
    assert oracle.failure.key == "robot.no_bend" and oracle.final_region == region
