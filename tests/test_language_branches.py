"""A side corridor said and then turned into is taken where it opens; "handrail" a wall is
keeping to it. The sentences are our own."""

from __future__ import annotations

import pytest

from tests.parsed_text import rcl_of


@pytest.mark.parametrize(
    ("text", "rcl"),
    [
        (
            "walk on, you'll see a narrow passage on the left, turn left into it",
            [["count_halls_left", 1]],
        ),
        (
            "down the hall; then the little corridor, go right down it, and the second door "
            "on your right",
            [["count_halls_right", 1], ["count_doors_right", 2]],
        ),
        ("On the left, side corridor. Turn left.", [["count_halls_left", 1]]),
        # no word for a branch: the corridor said alone is the way to follow
        ("the corridor, turn left at the end", [["down_hall_turn", "left"]]),
    ],
)
def test_a_side_corridor_turned_into(text: str, rcl: list) -> None:
    assert rcl_of(text) == rcl


def test_handrailing_a_wall_keeps_to_that_side() -> None:
    assert rcl_of("handrail the right-hand wall and take the third door") == [
        ["count_doors_right", 3]
    ]


@pytest.mark.parametrize(
    ("text", "rcl"),
    [
        # out of a room, turning "down the hall" turns into the hall left into
        (
            "leave the study and turn left along the corridor; the third door on the right",
            [["exit_room"], ["turn_left"], ["count_doors_right", 3]],
        ),
        ("pop out of the room, then turn right down the hall", [["exit_room"], ["turn_right"]]),
        # a side hall named as such is still the side hall
        (
            "leave the study and take the side corridor on the left",
            [["exit_room"], ["count_halls_left", 1]],
        ),
    ],
)
def test_turning_down_the_hall_out_of_a_room(text: str, rcl: list) -> None:
    assert rcl_of(text) == rcl
