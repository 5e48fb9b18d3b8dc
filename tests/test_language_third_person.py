"""Directions told of the robot in the third person, and a learner's "make turn back". Our own
sentences."""

from __future__ import annotations

import pytest

from tests.parsed_text import rcl_of


@pytest.mark.parametrize(
    ("text", "rcl"),
    [
        (
            "The robot leaves the room and turns right.",
            [["exit_room"], ["turn_right"]],
        ),
        (
            "It should leave the room; then it turns right and takes the first door on the left.",
            [["exit_room"], ["turn_right"], ["count_doors_left", 1]],
        ),
        ("First it turns around. Then it exits.", [["turn_around"], ["exit_room"]]),
        (
            "She goes out of the room, then she turns left.",
            [["exit_room"], ["turn_left"]],
        ),
    ],
)
def test_the_robot_told_of_turns_itself(text: str, rcl: list) -> None:
    assert rcl_of(text) == rcl


@pytest.mark.parametrize(
    ("text", "rcl"),
    [
        # told to the robot, "it" is the hallway
        ("Follow the hall, it turns left, then take the first door.",
         [["down_hall_turn", "left"], ["count_doors_left", 1]]),
        # the robot told of, but the hallway named just before the pronoun
        ("The robot leaves the room. The corridor, it turns left, the robot follows.",
         [["exit_room"], ["down_hall_turn", "left"], ["go_down_hall"]]),
    ],
)  # fmt: skip
def test_the_hallway_as_subject_still_bends(text: str, rcl: list) -> None:
    assert rcl_of(text) == rcl


@pytest.mark.parametrize(
    "text",
    ["First you make turn back, then you go out of the door.", "Make a turn back and go out."],
)
def test_a_turn_back_made_is_a_turn_around(text: str) -> None:
    assert rcl_of(text) == [["turn_around"], ["exit_room"]]
