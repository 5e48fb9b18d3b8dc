"""How long, how far roughly, and the room next door: no count of doors. Our own sentences."""

from __future__ import annotations

import pytest

from nlnav_cli.language.parser import parse
from tests.parsed_text import rcl_of


@pytest.mark.parametrize(
    "text",
    [
        "Turn right and roll for about six seconds; the den is the first door on your left.",
        "turn right, like 10 sec, then the first door on your left",
        "Turn right, drive a few seconds, and take the first door on the left.",
        "Turn right and keep going a couple of minutes, then the first door on the left.",
    ],
)
def test_how_long_to_drive_counts_no_door(text: str) -> None:
    assert rcl_of(text) == [["turn_right"], ["count_doors_left", 1]]


def test_a_pause_of_the_speaker_is_no_stop() -> None:
    assert rcl_of("Wait a sec, go down the hall and take the second left.") == [["count_left", 2]]


def test_waiting_a_while_at_the_end_still_stops() -> None:
    assert rcl_of("Go in and wait a minute.")[-1] == ["stop"]


@pytest.mark.parametrize(
    "text",
    [
        "Take the first door on your right, four, five metres along.",
        "Take the first door on your right. You reach it within two, three metres.",
    ],
)
def test_a_range_said_with_a_comma_is_no_list(text: str) -> None:
    assert parse(text).understood
    assert rcl_of(text) == [["count_doors_right", 1]]


@pytest.mark.parametrize(
    "text",
    [
        "It's the room next door. Turn around, go out and turn left. First door on your left.",
        "The den is right next door to this room. Turn around, go out and turn left. First "
        "door on your left.",
    ],
)
def test_the_room_next_door_asks_for_no_side(text: str) -> None:
    result = parse(text)
    assert result.understood
    assert rcl_of(text) == [["turn_around"], ["exit_room"], ["turn_left"], ["count_doors_left", 1]]


@pytest.mark.parametrize(
    "text",
    [
        "Go up the hall. Next door on the right, go in.",
        "Pass the den; the very next door on your right.",
    ],
)
def test_next_door_with_a_side_is_a_count(text: str) -> None:
    assert rcl_of(text)[-1] == ["count_doors_right", 1]
