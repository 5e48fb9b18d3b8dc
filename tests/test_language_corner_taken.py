"""The corner just taken, and a door described, named and then gone into. Our own sentences."""

from __future__ import annotations

import pytest

from tests.parsed_text import rcl_of


@pytest.mark.parametrize(
    ("text", "rcl"),
    [
        # "after the turn" is after the corner just gone round: it passes no opening
        (
            "Drive on until the hallway turns left. After the turn, the first door on your right.",
            [["down_hall_turn", "left"], ["count_doors_right", 1]],
        ),
        (
            "go to the end and round the bend to the left, past the corner, then the second right",
            [["down_hall_turn", "left"], ["count_right", 2]],
        ),
    ],
)
def test_the_corner_just_taken_passes_nothing(text: str, rcl: list) -> None:
    assert rcl_of(text) == rcl


def test_a_door_at_the_corner_is_still_passed() -> None:
    text = (
        "go to the end and turn left. skip the door at the corner, then the next door on the right"
    )
    assert rcl_of(text) == [["down_hall_turn", "left"], ["count_doors_right", 2]]


def test_a_door_described_named_and_gone_into_is_where_the_name_goes() -> None:
    text = "Drive along. Soon there is a door on your left. That is the pantry, go in there."
    assert rcl_of(text) == [["count_doors_left", 1], ["save_location", "pantry"]]


def test_a_turn_into_a_door_said_with_one_is_the_way_in() -> None:
    text = "Door on your left, the second one. Turn left and go in."
    assert rcl_of(text) == [["count_left", 2]]
