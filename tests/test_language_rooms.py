"""One room at a time: a choice said after a door entered, with no way out between, is
the same decision point. The sentences are our own."""

from __future__ import annotations

import pytest

from nlnav_cli.language.clauses.frame import Frame
from nlnav_cli.language.discourse.rooms import one_room_at_a_time
from tests.parsed_text import rcl_of


@pytest.mark.parametrize(
    ("text", "rcl"),
    [
        # the door said, then the way into it: one door
        (
            "the larder is the third door on the left. go up about four metres and turn "
            "left into it.",
            [["count_doors_left", 3]],
        ),
        ("the toilet is just on your left. turn left and go in", [["count_left", 1]]),
        # the goal's door said first, the way to it after: the door ends the way
        (
            "The lounge is the wide opening on the left past the corner. So go to the end, "
            "turn right and go into it.",
            [["down_hall_turn", "right"], ["count_wide_left", 1]],
        ),
        # the way names the door again: it is said once, where the way reaches it
        (
            "The study is the first door on the right once you're round the bend; go to the "
            "end, follow it round to the left, and take the first door on the right.",
            [["down_hall_turn", "left"], ["count_doors_right", 1]],
        ),
    ],
)
def test_a_door_and_the_way_into_it_are_one_decision(text: str, rcl: list) -> None:
    assert rcl_of(text) == rcl


@pytest.mark.parametrize(
    ("text", "rcl"),
    [
        # leaving the room first makes the next door a new decision
        (
            "take the first door on the left, come back out and take the second door on the right",
            [["count_doors_left", 1], ["count_doors_right", 2]],
        ),
        # a choice on the other side is left as said (the robot reports it cannot)
        (
            "enter the second door on the right and then turn left",
            [["count_doors_right", 2], ["count_left", 1]],
        ),
        # two hallways in a row are two decisions: no room was entered
        ("take the first right, then the first right again", None),
    ],
)
def test_what_is_not_the_same_door_stays(text: str, rcl: list | None) -> None:
    got = rcl_of(text)
    if rcl is None:
        assert len(got) == 2
    else:
        assert got == rcl


def _door(side: str, n: int, words: str) -> Frame:
    return Frame("count", side, n, kind="door", words=tuple(words.split()))


def test_a_way_that_ends_before_any_opening_ends_at_the_door() -> None:
    frames = [
        _door("left", 1, "the pantry is the first door on the left"),
        Frame("down_hall", "down", destination="end", words=("go", "to", "the", "end")),
        Frame("turn", "right", words=("turn", "right")),
    ]
    got = one_room_at_a_time(frames, [0, 1, 1])
    assert [f.action for f in got] == ["note", "down_hall", "turn", "count"]
    assert got[-1] == frames[0]


def test_a_drive_alone_after_the_door_says_where_it_is() -> None:
    frames = [
        _door("right", 2, "the second door on the right"),
        Frame("down_hall", "down", destination="end", words=("near", "the", "end")),
    ]
    got = one_room_at_a_time(frames, [0, 0])
    assert [f.action for f in got] == ["count", "note"]


def test_leaving_the_room_starts_a_new_decision() -> None:
    frames = [
        _door("right", 1, "the first door on the right"),
        Frame("exit", words=("go", "out")),
        Frame("turn", "right", words=("turn", "right")),
    ]
    assert one_room_at_a_time(frames, [0, 1, 1]) == frames


@pytest.mark.parametrize(
    ("text", "rcl"),
    [
        # the crossing as where the robot gets to, then a turn: a turn at the crossing
        (
            "drive on. cross, go left. the door on the right.",
            [["count_halls_left", 1], ["count_doors_right", 1]],
        ),
        ("go up until the hall crosses another. turn right.", [["count_halls_right", 1]]),
        # through the crossing: the turn comes after it
        ("go straight over the crossroads, then left", [["cross_junction"], ["count_left", 1]]),
    ],
)
def test_a_turn_said_after_reaching_a_crossing_is_taken_there(text: str, rcl: list) -> None:
    assert rcl_of(text) == rcl


@pytest.mark.parametrize(
    ("text", "rcl"),
    [
        # the side to watch is where the door described next is, not a turn
        (
            "Roll on. Keep looking at the left side. There is a door. Go in.",
            [["count_doors_left", 1]],  # the door described next, on the side watched
        ),
        (
            "go along and watch your right: there's a wide opening, that's the lounge",
            [["count_wide_right", 1], ["save_location", "lounge"]],
        ),
    ],
)
def test_a_side_to_watch_places_the_opening_described_next(text: str, rcl: list) -> None:
    assert rcl_of(text) == rcl


@pytest.mark.parametrize(
    ("text", "rcl"),
    [
        # a door said with no number, then counted: the count says which one
        (
            "walk on a bit. a door on the left, count three. third door left, in you go",
            [["count_doors_left", 3]],
        ),
        (
            "there's a doorway on your right. the second doorway on the right is ours, go in",
            [["count_doors_right", 2]],
        ),
        # a door given its name is the one meant, whatever is counted after it
        (
            "go to the end of the hall. there, a door on the left, that is the pantry. second "
            "door on the left.",
            [["down_hall_turn", "left"], ["save_location", "pantry"]],
        ),
    ],
)
def test_a_door_said_then_counted_is_the_counted_door(text: str, rcl: list) -> None:
    assert rcl_of(text) == rcl
