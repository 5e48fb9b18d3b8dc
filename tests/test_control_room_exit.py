"""exit_room from rooms the corpora start in that physics could not leave (issue 14 agreement).

The school's library is 5.1 x 8 m and its doors are 2.7 m off, beyond the waffle's lidar
reach at an angle: only the double door's near jamb shows (``doorway.lone_jamb``), so the
robot goes on toward it and looks again. The ring's meeting room holds a 1 m table: seen
5 degrees askew, its face read as a hallway's wall running on (``in_hallway``), and a chord
from its corner to the west door's jamb read as a wide opening. Each failed on dbabd34 with
"I can't see the way out of this room" (or left by the wrong way); the oracle leaves by
the nearest doorway.
"""

from __future__ import annotations

import json
import math

import pytest

from nlnav_cli.control.behaviours.doorway import WIDE_MAX_M, find_doorway, in_hallway, lone_jamb
from nlnav_cli.control.params import ControlParams
from nlnav_cli.control.sensing.geometry import base_points
from nlnav_cli.eval.cases.judge import collapse
from nlnav_cli.eval.graph.symbolic import expected_outcome
from nlnav_cli.rcl import parse_queue
from nlnav_cli.sim.faults import Faults
from nlnav_cli.sim.interfaces import Pose2D
from nlnav_cli.sim.simulator import Simulator
from nlnav_cli.sim.world import load_world
from nlnav_cli.ui.rcl_cmd import run_queue

YAWS = (0, 45, 90, 135, 180, 225, 270, 315)


@pytest.mark.parametrize("yaw", YAWS)
def test_the_meeting_room_with_its_table_is_no_hallway(yaw: int) -> None:
    with Simulator(load_world("ring"), "in_meeting") as sim:
        sim.reset(Pose2D(3.8, 3.3, math.radians(yaw)))
        bx, by = base_points(sim.scan(), sim.limits)
        assert not in_hallway(bx, by, ControlParams())


HALLS = [("ring", 7.0, 0.75), ("school", 0.9, 5.0), ("house", 0.6, 3.0), ("school", 0.9, 18.0)]


@pytest.mark.parametrize(("world", "x", "y"), HALLS)
def test_hallways_are_still_hallways(world: str, x: float, y: float) -> None:
    with Simulator(load_world(world), "start") as sim:
        for yaw in (0, 90, 200):
            sim.reset(Pose2D(x, y, math.radians(yaw)))
            bx, by = base_points(sim.scan(), sim.limits)
            assert in_hallway(bx, by, ControlParams())


def test_no_wide_opening_from_a_table_corner_to_a_jamb_across_the_room() -> None:
    with Simulator(load_world("ring"), "in_meeting") as sim:
        sim.reset(Pose2D(3.8, 3.3, math.radians(270)))
        wide = find_doorway(sim.scan(), sim.limits, ControlParams(), WIDE_MAX_M)
    assert wide is not None and wide.width_m < 1.1  # the south door, not a 2 m chord
    with Simulator(load_world("apartment"), "in_living") as sim:  # the 2 m opening still is
        wide = find_doorway(sim.scan(), sim.limits, ControlParams(), WIDE_MAX_M)
    assert wide is not None and 1.8 < wide.width_m < 2.2


@pytest.mark.parametrize("yaw", (0, 90, 180, 270))
def test_a_door_beyond_the_lidar_shows_its_near_jamb(yaw: int) -> None:
    """From the library's middle the double door's near jamb (1.9, 15.4) is the lone jamb."""
    with Simulator(load_world("school"), "in_library") as sim:
        sim.reset(Pose2D(4.6, 16.5, math.radians(yaw)))
        scan = sim.scan()
        assert find_doorway(scan, sim.limits, ControlParams()) is None
        jamb = lone_jamb(scan, sim.limits)
    assert jamb is not None
    c, s = math.cos(math.radians(yaw)), math.sin(math.radians(yaw))
    wx, wy = 4.6 + c * jamb[0] - s * jamb[1], 16.5 + s * jamb[0] + c * jamb[1]
    assert abs(wx - 1.9) < 0.1 and abs(wy - 15.4) < 0.1


def test_no_lone_jamb_in_a_room_whose_door_is_in_reach() -> None:
    with Simulator(load_world("house"), "in_B") as sim:
        assert lone_jamb(sim.scan(), sim.limits) is None


@pytest.mark.slow
@pytest.mark.parametrize(
    ("world", "start", "queue", "region"),
    [
        ("school", "in_library", [["turn_around"], ["exit_room"], ["count_right", 1],
                                  ["count_doors_left", 1]], "classroom_4"),
        ("ring", "in_meeting", [["turn_right"], ["exit_room"], ["down_hall_turn", "left"],
                                ["count_left", 1]], "storage"),
    ],
)  # fmt: skip
def test_out_of_the_room_as_the_oracle(
    world: str, start: str, queue: list[list[object]], region: str
) -> None:
    faults = Faults(lidar_noise_m=0.01, odom_noise=0.02)
    with Simulator(load_world(world), start, seed=3, faults=faults) as sim:
        out = run_queue(parse_queue(json.dumps(queue)), sim, start=start)
    assert out.result.status == "Ready", out.result.message
    assert out.final_region == region and out.collisions == 0
    oracle = expected_outcome(world, start, queue)
    assert oracle.status == "Ready" and oracle.final_region == region
    assert tuple(oracle.regions) == tuple(collapse(out.regions))
