"""A route said twice, and bearings on a clock face: the sentences are our own."""

from __future__ import annotations

import pytest

from nlnav_cli.language.discourse.summary import prefers_summary, route_versions
from nlnav_cli.language.text.lexicon import load_lexicon
from nlnav_cli.rcl import Command
from tests.parsed_text import rcl_of, words_of

LEX = load_lexicon()


def _versions(text: str):
    return route_versions(text, LEX.summary_marks, LEX.end_marks)


def test_a_summary_at_the_end_is_cut_from_the_long_version() -> None:
    got = _versions("Leave the study and go left to the stairs. In short: out, left.")
    assert got is not None
    assert got.summary == "out, left."
    assert got.rest == "Leave the study and go left to the stairs."


def test_a_leading_summary_runs_to_its_first_sentence_end() -> None:
    got = _versions("TL;DR: second door on the left. You go up the hall and pass one door.")
    assert got is not None
    assert got.summary == "second door on the left."
    assert got.rest == "You go up the hall and pass one door."


def test_a_details_mark_ends_the_summary() -> None:
    got = _versions("Short version: left at the end. Details: go all the way up, then left.")
    assert got is not None
    assert got.summary == "left at the end."
    assert got.rest.startswith("Details:")


@pytest.mark.parametrize(
    "text",
    [
        "so, turn left at the end",  # a connective, not a mark
        "go to the end so you can see the door",
        "turn left, then the short corridor on the right",
    ],
)
def test_no_mark_no_versions(text: str) -> None:
    assert _versions(text) is None


def test_the_summary_stands_when_it_reads_as_a_route() -> None:
    left, right = Command("turn_left"), Command("count_doors_right", 1)
    assert prefers_summary((left, right), True, (left,), True)
    assert prefers_summary((right,), True, (right,), True)
    assert not prefers_summary((right,), True, (left, left, right), True)  # only part of it
    assert not prefers_summary((left, right), False, (left,), True)  # not understood


def test_a_description_then_so_drives_the_route_once() -> None:
    text = (
        "The bathroom is the small room near the top of the hall, on the left side. "
        "So: go up the hall and take the second door on the left."
    )
    assert rcl_of(text) == [["count_doors_left", 2]]


def test_the_route_then_its_summary_is_driven_once() -> None:
    text = (
        "Turn around and leave the room, then turn right and go to the end of the hall. "
        "In short: around, out, right, to the end."
    )
    got = rcl_of(text)
    assert got.count(["turn_around"]) == 1
    assert got[-1] == ["go_down_hall"]


def test_an_edit_is_not_an_exit() -> None:
    assert words_of("Edit: the other one").split()[0] == "edit"


@pytest.mark.parametrize(
    ("text", "words"),
    [
        ("turn to 3 o'clock", "turn right"),
        ("turn to 9 o'clock", "turn left"),
        ("turn to 6 o'clock", "turn around"),
        ("the door at 9 o'clock", "the door on the left"),
        ("take the opening at your 2 o clock", "take the opening on the right"),
        ("drive at 12 o'clock", "drive straight"),  # "straight ahead" is said "straight"
        ("the hall turns to 9 oclock there", "the hall turns left there"),
        ("then at the next corner to 3 o'clock again", "then at the next corner right again"),
    ],
)
def test_clock_bearings_are_sides(text: str, words: str) -> None:
    assert words_of(text) == words


def test_clock_bearings_drive_a_route() -> None:
    text = "Turn to 6 o'clock and leave. Then take the second door at 3 o'clock."
    assert rcl_of(text) == [["turn_around"], ["exit_room"], ["count_doors_right", 2]]


def test_a_number_without_a_clock_is_a_count() -> None:
    assert words_of("turn right at 9") == "turn right at 9"


def test_a_time_is_no_bearing() -> None:
    assert words_of("the 10 o'clock meeting is starting") == "the 10 o'clock meeting is starting"


def test_a_turn_to_the_bends_own_side_follows_the_bend() -> None:
    text = "Go to the end, it turns left there, you turn left too. Then the first door, right."
    assert rcl_of(text) == [["down_hall_turn", "left"], ["count_doors_right", 1]]


def test_a_turn_after_a_bend_followed_somewhere_is_a_new_turn() -> None:
    text = "follow the hall round the left bend to the end, then turn left"
    assert rcl_of(text) == [["down_hall_turn", "left"], ["count_left", 1]]
    text = "follow it round the right bend to its end. turn right."
    assert rcl_of(text) == [["down_hall_turn", "right"], ["count_right", 1]]
