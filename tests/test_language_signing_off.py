"""Words after the robot went in sign off: they are asked about only when the route goes
on after them. Our own sentences."""

from __future__ import annotations

import pytest

from nlnav_cli.language.parser import parse


@pytest.mark.parametrize(
    "text",
    [
        "Go down the hall and take the second door on the left. Make yourself cosy!",
        "Take the second door on the left. Thank you for choosing our robots today!",
        "Second door on the left, go in. Fetch me a sandwich while you're there.",
    ],
)
def test_words_after_going_in_ask_nothing(text: str) -> None:
    result = parse(text)
    assert result.understood and not result.unknown
    assert [c.to_json() for c in result.rcl] == [["count_doors_left", 2]]


def test_a_side_said_after_going_in_is_still_read() -> None:
    result = parse("Take the second door on the left. Then frobnicate right.")
    assert [c.to_json() for c in result.rcl] == [["count_doors_left", 2], ["count_right", 1]]


def test_an_unknown_verb_joined_to_the_step_is_still_asked() -> None:
    assert "moonwalk" in parse("Take the second door on the left and moonwalk.").unknown


@pytest.mark.parametrize(
    "text",
    [
        "Grab the kettle, then take the second door on the left.",
        "Take the second door on the left, then grab the kettle and turn right.",
    ],
)
def test_an_unknown_word_the_route_goes_on_after_is_still_asked(text: str) -> None:
    assert "grab" in parse(text).unknown
