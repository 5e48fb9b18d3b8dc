"""count_wide on real pybullet: the clinic's 2 m waiting-area opening, told from the doors.

The controller sees only the scan and odometry; regions are read from the simulator here.
"""

from __future__ import annotations

import json

import pytest

from nlnav_cli.rcl import parse_queue
from nlnav_cli.sim.faults import Faults
from nlnav_cli.sim.simulator import Simulator
from nlnav_cli.ui.rcl_cmd import run_queue

pytestmark = pytest.mark.slow

NOISY = Faults(lidar_noise_m=0.01, odom_noise=0.02)


def test_count_wide_enters_the_waiting_area_and_passes_the_doors_before_it() -> None:
    with Simulator("clinic", "start", seed=0, faults=NOISY) as sim:
        # from the entrance the opening is the first on the left
        out = run_queue(parse_queue(json.dumps([["count_wide_left", 1]])), sim, start="start")
        assert out.result.status == "Ready", out.result.message
        assert (out.final_region, list(out.regions), out.collisions) == (
            "waiting", ["hall", "waiting"], 0)  # fmt: skip
        # from the treatment room, back west: exam_2's and exam_1's 0.9 m doors come first
        queue = [["turn_right"], ["exit_room"], ["turn_right"], ["count_wide_right", 1]]
        out = run_queue(parse_queue(json.dumps(queue)), sim, start="in_treatment")
        assert out.result.status == "Ready", out.result.message
        assert (out.final_region, list(out.regions), out.collisions) == (
            "waiting", ["treatment", "hall", "waiting"], 0)  # fmt: skip
        # the x-ray room's 1.2 m door and the side corridor are no wide opening
        out = run_queue(parse_queue(json.dumps([["count_wide_right", 1]])), sim, start="start")
        assert out.result.message == "I could not find a 1st wide opening on the right."
        assert (out.final_region, out.collisions) == ("hall", 0)
