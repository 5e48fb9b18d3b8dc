"""Words shouted at someone else in the room are not directions. Sentences are our own."""

from __future__ import annotations

import pytest

from nlnav_cli.language.text.shouted import without_shouting
from tests.parsed_text import rcl_of


@pytest.mark.parametrize(
    ("text", "rcl"),
    [
        (
            "go to the end - TOM STOP THAT RIGHT NOW - and turn left",
            [["down_hall_turn", "left"]],
        ),
        ("second door on the right - NO YOU CAN'T HAVE A BISCUIT", [["count_doors_right", 2]]),
    ],
)
def test_a_shouted_aside_is_no_step(text: str, rcl: list) -> None:
    assert rcl_of(text) == rcl


@pytest.mark.parametrize(
    "text",
    [
        "go left - NOT right - then the second door",  # emphasis: one or two capitals
        "GO TO THE END - THEN TURN LEFT - FIRST DOOR",  # all in capitals: nothing set apart
        "go up the hall - then take the first left",  # no capitals at all
    ],
)
def test_emphasis_and_all_capitals_stay(text: str) -> None:
    assert without_shouting(text) == text
