"""What the robot will find inside the room it was sent to is no step. Our own sentences."""

from __future__ import annotations

import pytest

from tests.parsed_text import rcl_of


@pytest.mark.parametrize(
    "text",
    [
        "Take the second door on the left. Once you're in, the hallway is behind you.",
        "Second door on your left. Inside you'll be in a small room with the corridor behind you.",
        "Go into the second door on the left. You will be in a bright room, the window on "
        "your right.",
    ],
)
def test_the_room_seen_on_arrival_is_no_step(text: str) -> None:
    assert rcl_of(text) == [["count_doors_left", 2]]


def test_an_instruction_once_inside_is_a_step() -> None:
    text = "Take the second door on the left. Once inside, turn around."
    assert rcl_of(text) == [["count_doors_left", 2], ["turn_around"]]


def test_being_in_the_hallway_is_no_arrival() -> None:
    text = "Leave by the door. Once you're in the corridor, the second door on the left."
    assert rcl_of(text) == [["exit_room"], ["count_doors_left", 2]]


def test_a_name_said_once_inside_is_kept() -> None:
    text = "Take the second door on the left. Once inside, this is the den."
    assert rcl_of(text) == [["count_doors_left", 2], ["save_location", "den"]]
