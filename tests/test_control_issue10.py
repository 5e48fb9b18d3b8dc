"""The controller on small worlds of its own (issue 10's failure classes), on real pybullet.

One Simulator per world, ``reset`` between cases; each case is one short queue.
"""

from __future__ import annotations

import json

import pytest
from control_worlds import CROSSING, DOORS_AND_HALLS, world

from nlnav_cli.control.rcl_cmd import QueueOutcome, run_queue
from nlnav_cli.rcl import parse_queue
from nlnav_cli.sim.faults import Faults
from nlnav_cli.sim.simulator import Simulator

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
