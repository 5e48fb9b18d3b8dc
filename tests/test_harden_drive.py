"""Issue 11: move_forward says how far it really got; the parser never makes invalid RCL."""

from __future__ import annotations

import math

import pytest

from nlnav_cli.control.contracts import RobotState
from nlnav_cli.control.executor import Executor
from nlnav_cli.control.params import ControlParams
from nlnav_cli.language.parser import parse
from nlnav_cli.rcl import Command
from nlnav_cli.sim.interfaces import Pose2D
from nlnav_cli.sim.simulator import Simulator


@pytest.fixture(scope="module")
def sim() -> Simulator:
    s = Simulator("house", "start", seed=0)
    yield s
    s.close()


def test_a_wall_before_the_distance_is_a_failure_saying_how_far(sim: Simulator) -> None:
    sim.reset("start")  # hall1 runs north from y 0.6 to its end wall at y 7.7
    result = Executor(sim).run([Command("move_forward", 20.0), Command("turn_left")])
    assert result.status == RobotState.ERROR and result.failure is not None
    assert result.failure.key == "robot.stopped_short"
    driven = result.failure.fields["driven_m"]
    assert 6.5 < driven < 7.0  # 7.1 m to the wall, less the stop gap and half the body
    assert result.message == f"I stopped after {driven:.1f} m: there is a wall ahead."
    assert sim.collisions == 0


def test_the_drive_cap_is_said_not_hidden(sim: Simulator) -> None:
    sim.reset("start")
    params = ControlParams(max_forward_m=1.0)
    result = Executor(sim, params=params).run([Command("move_forward", 1e6)])
    assert result.status == RobotState.ERROR and result.failure is not None
    assert result.failure.key == "robot.stopped_at_cap"
    assert "I drive at most 1 m in one go." in result.message


def test_no_room_ahead_is_a_failure_not_done(sim: Simulator) -> None:
    sim.reset(Pose2D(0.6, 7.35, math.pi / 2))  # facing the end wall, bumper ~0.2 m from it
    for queue in ([Command("move_forward", 2.0)], [Command("move_forward")]):
        result = Executor(sim).run(queue)
        assert result.status == RobotState.ERROR, queue
        assert result.message == "I can't move forward: there is a wall right in front of me."


def test_the_distance_asked_is_still_done(sim: Simulator) -> None:
    sim.reset("start")
    result = Executor(sim).run([Command("move_forward", 2.0), Command("move_forward")])
    assert result.status == RobotState.READY and result.failure is None


@pytest.mark.parametrize(
    "text",
    [
        "go forward 0.0001 metres",
        "go forward 0.0004 meters",
        "go forward nan metres",
        "go forward inf metres",
        "go forward 100 metres",
    ],
)
def test_undrivable_distances_are_a_clear_question_not_invalid_rcl(text: str) -> None:
    got = parse(text)  # raised RclError for 0.0001 (it rounded to 0 m)
    assert got.rcl == () and not got.understood
    assert any("the distance is not one I can drive" in str(n) for n in got.notes)


def test_drivable_distances_still_parse() -> None:
    assert [c.to_json() for c in parse("go forward 0.5 metres").rcl] == [["move_forward", 0.5]]
    assert [c.to_json() for c in parse("go forward a metre").rcl] == [["move_forward"]]


def test_the_chat_words_the_short_drive_and_the_bad_distance() -> None:
    from nlnav_cli.dialog.session import Session

    s = Session("house", "start", seed=0, memory_only=True)
    try:
        got = s.handle("go forward 20 metres")
        assert got.reply.startswith("I stopped after 6.")
        assert "m: there is a wall ahead." in got.reply and got.status == "Error"
        tiny = s.handle("go forward 0.0001 metres")
        assert "the distance is not one I can drive" in tiny.reply
        assert "Something went wrong" not in tiny.reply
    finally:
        s.close()
