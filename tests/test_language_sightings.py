"""Openings described one by one with a verdict on each; a list of passes that goes on.
The sentences are our own."""

from __future__ import annotations

import pytest

from nlnav_cli.language.clauses.blocks import Sym
from nlnav_cli.language.discourse.sightings import rejects_mention
from tests.parsed_text import rcl_of, words_of


def _block(*words: str) -> list[Sym]:
    return [Sym("FILL", None, w, k) for k, w in enumerate(words)]


def test_refusals_of_the_opening_just_described() -> None:
    assert rejects_mention(_block("that", "is", "not", "ours"))
    assert rejects_mention(_block("not", "that", "one", "either"))
    assert rejects_mention(_block("that", "is", "the", "wrong", "room"))
    assert not rejects_mention(_block("that", "is", "the", "one"))
    assert not rejects_mention(_block("not", "the", "kitchen"))  # no pointing word: a name


def test_each_opening_described_and_refused_is_counted() -> None:
    text = (
        "Go up the corridor. On your right you'll see a wide opening - that's not it. "
        "Then a door - not that one either. Then a plant. Then another door - that's it!"
    )
    assert rcl_of(text)[-1] == ["count_doors_right", 3]  # wide openings are rooms too


def test_the_one_after_a_refused_door() -> None:
    text = (
        "You'll see a door on your right first, that's not ours, keep going. "
        "Then there's another door on your right. That's the one!"
    )
    assert rcl_of(text)[-1] == ["count_doors_right", 2]


def test_a_list_of_passes_goes_on_after_then() -> None:
    text = "On your right you pass a wide opening and then one door. Take the next door, right"
    assert rcl_of(text) == [["count_doors_right", 3]]


def test_left_after_on_is_a_side_not_leaving() -> None:
    assert rcl_of("up the hall first door on left thats it") == [["count_doors_left", 1]]
    assert rcl_of("once you have left the room, turn right") == [["exit_room"], ["turn_right"]]


def test_going_in_between_two_sayings_of_one_decision() -> None:
    text = "down the corridor, the third one on the right, go in there. yes, third."
    assert rcl_of(text) == [["count_right", 3]]


def test_a_thing_passed_does_not_break_a_list_of_passes() -> None:
    text = (
        "On your left you'll pass two doors and two plants, and on your right the side "
        "corridor. The door right after the second plant, on your left, is the office."
    )
    assert rcl_of(text) == [["count_doors_left", 3]]  # the corridor is passed, not taken


def test_straight_away_says_how_near_not_a_drive() -> None:
    assert rcl_of("the first door on your right, almost straight away") == [
        ["count_doors_right", 1]
    ]


def test_another_door_near_the_end_is_one_more_of_the_list() -> None:
    text = (
        "Go up the hall. There's a door on your right first, ignore it. Near the end of the "
        "hall there is another door on your right. That's the one."
    )
    assert rcl_of(text) == [["count_doors_right", 2]]


def test_a_door_at_the_end_is_still_the_turn_there() -> None:
    assert rcl_of("at the end there is a door on your left") == [["down_hall_turn", "left"]]


def test_it_is_a_describes_the_opening_just_chosen() -> None:
    assert rcl_of("take the first opening on the left, it's a wide gap just ahead") == [
        ["count_left", 1]
    ]


def test_a_place_clause_split_from_its_verb_is_no_order() -> None:
    text = "It's the next door on the right, across from where the small corridor goes off left."
    assert rcl_of(text) == [["count_doors_right", 1]]
    assert rcl_of("go down the hall, where it goes left, turn left") == [["down_hall_turn", "left"]]


def test_counting_asked_for_sets_the_side_and_kind() -> None:
    text = "Go up the hall and count the doors on your right: one, two - go in at two."
    assert rcl_of(text) == [["count_doors_right", 2]]
    assert rcl_of("count the doors on your right, the third one is mine") == [
        ["count_doors_right", 3]
    ]
    assert rcl_of("count the doors on your left, then go to room 3") == [
        ["go_to_location", "room 3"]
    ]


@pytest.mark.parametrize(
    ("text", "rcl"),
    [
        # doors counted aloud one by one: the one gone into, or the last counted
        ("drive on. right side door 1, door 2, door 3, door 4. go in door 4.", 4),
        ("roll up. on the left door 1, door 2. that's it.", 2),
    ],
)
def test_doors_counted_aloud_are_one_count(text: str, rcl: int) -> None:
    got = rcl_of(text)
    assert len(got) == 1 and got[0][0].startswith("count_doors_") and got[0][1] == rcl


def test_door_and_a_number_is_a_count_but_not_a_distance() -> None:
    assert words_of("take door 3 on the left") == "take door 3rd on the left"
    assert words_of("the door 2 m ahead") == "the door 2 meters ahead"
