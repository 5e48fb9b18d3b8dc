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
