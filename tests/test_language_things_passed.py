"""Things by the wall a route passes ("after the second bench, the next door on the right")
and a side said first for what you pass ("on your left you'll pass ..."). Our own sentences."""

from __future__ import annotations

import pytest

from nlnav_cli.language.parser import parse


def rcl(text: str) -> list[list[object]]:
    return [c.to_json() for c in parse(text).rcl]


@pytest.mark.parametrize(
    ("text", "queue"),
    [
        (
            "Walk down the corridor past the potted plant and take the first door on your left.",
            [["pass_things_left", 1], ["count_doors_left", 1]],
        ),
        (
            "After the second bench, the next door on the right is the one.",
            [["pass_things_right", 2], ["count_doors_right", 1]],
        ),
        (
            "Go by both sofas on your left, then into the next door on the left.",
            [["pass_things_left", 2], ["count_doors_left", 1]],
        ),
        (
            "Keep going. Go past a bench, then it's the door on your right just after it.",
            [["pass_things_right", 1], ["count_doors_right", 1]],
        ),
    ],
)
def test_a_count_after_a_thing_by_the_wall_counts_from_it(text: str, queue: list) -> None:
    assert rcl(text) == queue


def test_a_distance_said_before_the_thing_places_the_same_point() -> None:
    text = "About five metres along, past the cabinet, enter the door on your right."
    assert rcl(text) == [["pass_things_right", 1], ["count_doors_right", 1]]


def test_the_second_one_of_the_stretch_is_counted_from_where_it_began() -> None:
    text = "Pass the corridor on the left, then past the second locker, take the next right."
    assert rcl(text) == [["pass_things_right", 2], ["count_right", 1]]


@pytest.mark.parametrize(
    ("text", "queue"),
    [  # an ordinal from here: the thing only confirms it
        ("Take the third door on the left, just after the bench.", [["count_doors_left", 3]]),
        # how many benches is not said
        ("Past the benches, the next door on the right.", [["count_doors_right", 1]]),
        # not passed
        ("Don't go past the plant; the next door on the right.", [["count_doors_right", 1]]),
    ],
)
def test_a_thing_that_does_not_place_the_count_is_no_pass(text: str, queue: list) -> None:
    assert rcl(text) == queue


def test_a_thing_on_the_other_side_in_a_list_of_doors_is_no_pass() -> None:
    text = "On your left you pass one door, a plant on your right, then the next door on your left."
    assert rcl(text) == [["count_doors_left", 2]]


def test_going_into_the_door_chosen_is_no_count_after_a_thing() -> None:
    text = "The second door on your right, past the bench. Go in there."
    assert rcl(text) == [["count_doors_right", 2]]


@pytest.mark.parametrize(
    ("text", "queue"),
    [
        ("On your right you'll pass two doors, then take the third.", [["count_right", 3]]),
        (
            "Drive on. On the left we pass the lounge and a door, then the next door on the left.",
            [["count_doors_left", 3]],
        ),
    ],
)
def test_a_side_said_first_is_the_side_of_what_you_pass_not_a_turn(text: str, queue: list) -> None:
    assert rcl(text) == queue


def test_the_chat_says_what_it_passes() -> None:
    from nlnav_cli.dialog.describe import describe_plan
    from nlnav_cli.dialog.words import default_words

    result = parse("After the second bench, the next door on the right.")
    said = describe_plan(result.rcl, default_words())
    assert said.startswith("go past the 2nd thing by the wall on the right")
