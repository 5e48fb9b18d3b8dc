"""A going to a known place said with why (issue 14, classes 9 and 11): "back to the den, I
left my glasses in there", "Take this to the den, she left her scarf on the left chair."
A clause about the speaker or someone else ("I", "we", "she", "they") that does not speak
to the robot says what happened, not what to do; "left" in it is no side. On the
route-graph rig; sentences written for these tests, none from the eval corpora."""

from __future__ import annotations

from collections.abc import Iterator

import pytest
from graph_sessions import open_session

from nlnav_cli.dialog.session import Session


@pytest.fixture
def den() -> Iterator[Session]:
    """At room B, with room A known as the den."""
    with open_session("house", "start") as s:
        s.handle("Go up the hall and into the first door on your left.")
        s.handle("This is the den.")
        s.handle("Leave, turn left, next door on the left.")
        assert s.truth()["region"] == "B"
        yield s


@pytest.mark.parametrize(
    "line",
    [
        "Back to the den, I left my glasses in there.",
        "Could you head back to the den? We left the radio on.",
        "Take this to the den please, she left her scarf on the left chair.",
        "Oh, they won't start without the projector. Go back to the den.",
    ],
)
def test_why_beside_a_going_to_a_known_place_is_not_a_step(den: Session, line: str) -> None:
    reply = den.handle(line)
    assert reply.rcl == (("go_to_location", "den"),), reply.reply
    assert den.truth()["region"] == "A"
    assert not den.internal_errors


def test_the_start_said_with_why_is_only_the_start(den: Session) -> None:
    reply = den.handle("Right. Go back to where you started, I left the torch on the floor.")
    assert reply.rcl == (("go_to_location", "start"),), reply.reply
    assert den.truth()["region"] == "entrance"


@pytest.mark.parametrize(
    "line",
    [
        "Go back to the den, then I want you to turn left.",  # said to the robot: a step
        "Go to the den and then take the first left.",  # no statement in it at all
    ],
)
def test_what_is_said_to_the_robot_stays_a_step(den: Session, line: str) -> None:
    reply = den.handle(line)
    assert len(reply.rcl) > 1, reply.rcl
