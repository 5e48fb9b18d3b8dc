"""Leaving a room ([exit_room]), passing openings on the other side ([pass_X, N]),
places named by an entrance noun, and a turn made at a counted opening: exact RCL."""

from __future__ import annotations

import pytest
from rcl_compare import kind_blind

from nlnav_cli.language.parser import parse
from nlnav_cli.rcl import queue_to_json


def rcl(text: str) -> list:
    return kind_blind(queue_to_json(parse(text).rcl))


@pytest.mark.parametrize(
    ("text", "want"),
    [
        ("leave the room", [["exit_room"]]),
        ("go out of the room", [["exit_room"]]),
        ("exit the room", [["exit_room"]]),
        ("get out of room B", [["exit_room"]]),
        ("walk out the door", [["exit_room"]]),
        ("go out the door", [["exit_room"]]),
        ("Go straight out of the room.", [["exit_room"]]),
        (
            "turn around, out, 2nd r, 1st l",
            [["turn_around"], ["exit_room"], ["count_right", 2], ["count_left", 1]],
        ),
        ("leave the room and turn right", [["exit_room"], ["turn_right"]]),
        ("exit the room to the right", [["exit_room"], ["turn_right"]]),
        ("exit to your left", [["exit_room"], ["turn_left"]]),
        ("take a right out of the room", [["exit_room"], ["count_right", 1]]),
        ("once you have left the room, turn right", [["exit_room"], ["turn_right"]]),
        (
            "turn around, leave the room and take the second right, then the first left",
            [["turn_around"], ["exit_room"], ["count_right", 2], ["count_left", 1]],
        ),
        (
            "go to the kitchen, then leave the room and turn left",
            [["go_to_location", "kitchen"], ["exit_room"], ["turn_left"]],
        ),
    ],
)
def test_leaving_the_room_is_exit_room(text: str, want: list) -> None:
    assert rcl(text) == want


@pytest.mark.parametrize(
    ("text", "want"),
    [
        ("the room on the left", [["count_left", 1]]),
        ("before you enter the room, turn left", [["count_left", 1]]),
        ("take the second left and go out the door", [["count_left", 2], ["go_down_hall"]]),
        ("don't leave the room", []),
    ],
)
def test_describing_a_room_or_leaving_later_is_not_exit_room(text: str, want: list) -> None:
    assert rcl(text) == want


@pytest.mark.parametrize(
    ("text", "want"),
    [
        (
            "go past the first door on the right, then enter the next door on the left",
            [["pass_right", 1], ["count_left", 1]],
        ),
        (
            "walk past two doors on your right and take the next left",
            [["pass_right", 2], ["count_left", 1]],
        ),
        ("go past the door on the left and turn right", [["pass_left", 1], ["count_right", 1]]),
        (
            "you'll pass a door on your right, ignore it and take the next left",
            [["pass_right", 1], ["count_left", 1]],
        ),
        ("ignore a left and then enter the next room on the left", [["count_left", 2]]),
        (
            "go past the first door on the left and the first door on the right, "
            "then take the next left",
            [["count_left", 2]],
        ),
        ("walk past two doors on your right and take the second left", [["count_left", 2]]),
    ],
)
def test_passing_the_other_side_first_is_pass(text: str, want: list) -> None:
    assert rcl(text) == want


@pytest.mark.parametrize(
    ("text", "want"),
    [
        ("go to the entrance", [["go_to_location", "entrance"]]),
        ("go back to the entrance", [["go_to_location", "entrance"]]),
        ("return to the entrance", [["go_to_location", "entrance"]]),
        ("go to the second entrance on the left", [["count_left", 2]]),
        ("go to the end of the hall", [["go_down_hall"]]),
        ("this is the hall", [["save_location", "hall"]]),
        ("this is the kitchen", [["save_location", "kitchen"]]),
        ("this is the entrance hall", [["save_location", "entrance hall"]]),
    ],
)
def test_entrance_and_hall_as_places(text: str, want: list) -> None:
    assert rcl(text) == want


@pytest.mark.parametrize(
    ("text", "want"),
    [
        ("turn right at the second right turn", [["count_right", 2]]),
        ("go forward and turn right on the second right", [["count_right", 2]]),
        ("turn left at the third left", [["count_left", 3]]),
        ("make a right at the third right", [["count_right", 3]]),
        ("hang a left at the 2nd door on the left", [["count_left", 2]]),
        ("turn left into the second left", [["count_left", 2]]),
        ("turn right 2nd right", [["turn_right"], ["count_right", 2]]),
        ("take the first right, no, the second right", [["count_right", 2]]),
        ("turn right, then take the second right", [["turn_right"], ["count_right", 2]]),
    ],
)
def test_a_turn_at_a_counted_opening_is_one_command(text: str, want: list) -> None:
    assert rcl(text) == want


@pytest.mark.parametrize(
    ("text", "want"),
    [
        (
            "go down the hallway until you get to the entrance",
            [["go_down_hall"]],
        ),
        (
            "take the first left and go down the hallway until you get to the entrance",
            [["count_left", 1], ["go_down_hall"]],
        ),
    ],
)
def test_an_entrance_after_a_route_is_where_the_hall_ends(text: str, want: list) -> None:
    assert rcl(text) == want


def test_a_saved_entrance_after_a_route_is_a_trip_there() -> None:
    got = parse("take the first left and go to the entrance", known_places=["entrance"])
    assert kind_blind(queue_to_json(got.rcl)) == [["count_left", 1], ["go_to_location", "entrance"]]


@pytest.mark.parametrize(
    ("text", "want"),
    [
        ("go past the first door on the right", [["pass_right", 1]]),
        ("go past two doors on the left and stop", [["pass_left", 2], ["stop"]]),
        (
            "walk past the first door on the right, then turn around",
            [["pass_right", 1], ["turn_around"]],
        ),
        ("take the second left, not the first", [["count_left", 2]]),
        ("go past the first door on the right and then go down the hall", [["go_down_hall"]]),
    ],
)
def test_a_pass_no_count_follows_is_driven_as_pass(text: str, want: list) -> None:
    assert rcl(text) == want


@pytest.mark.parametrize(
    ("text", "rcl"),
    [("walk on, pass two doors on the right, and the third one on the right, that's yours",
      [["count_right", 3]]),
     ("skip the first door on the left, and the second door on the left, just opposite the plant",
      [["count_doors_left", 2]]),
     ("pass the first door left, pass one on the right, now the second door left, go in",
      [["count_doors_left", 2]]),
     ("pass the first door on the left and the first on the right, then the next left",
      [["count_left", 2]])],
)  # fmt: skip
def test_a_list_of_passes_ends_at_the_one_right_after_them(text: str, rcl: list) -> None:
    """The item that counts to the opening right after those passed on its side, or one
    said with "now", is the one to take, not one more passed."""
    assert queue_to_json(parse(text).rcl) == rcl


@pytest.mark.parametrize(
    ("text", "want"),
    [("Down the hall. The first door on your left, skip. Take the next one on the left.",
      [["count_left", 2]]),
     ("First door on the right, enter you must. The door on the left, ignore you must.",
      [["count_right", 1]]),
     ("The second door on the left. The one on the right, mind it not.",
      [["count_left", 2]]),
     ("Pay no attention to the door on your left, take the one on the right.",
      [["pass_left", 1], ["count_right", 1]]),
     ("The door on your right, past the plant, go in.", [["count_right", 1]])],
)  # fmt: skip
def test_a_door_said_and_let_go_by_a_verb_alone_is_passed(text: str, want: list) -> None:
    assert rcl(text) == want


@pytest.mark.parametrize(
    ("text", "want"),
    [("Turn round, go back up the hall.", [["turn_around"], ["go_down_hall"]]),
     ("Turn around. Go back down the hall and take the first door on the left.",
      [["turn_around"], ["count_left", 1]]),
     ("Go back out, turn right.", [["exit_room"], ["turn_right"]]),
     ("Turn yourself about and go back out into the hall.", [["turn_around"], ["exit_room"]]),
     ("Go left, back towards the front door.", [["turn_left"]])],
)  # fmt: skip
def test_back_after_a_turn_around_is_that_turn_and_back_out_leaves(text: str, want: list) -> None:
    assert rcl(text) == want


@pytest.mark.parametrize(
    ("text", "want"),
    [("It's just behind you. Turn around, go back up a bit, first door on the left.",
      [["turn_around"], ["count_left", 1]]),  # one reversal, said three ways
     ("Turn around, and turn around again.", [["turn_around"], ["turn_around"]]),
     ("At the end the hall turns right. Go round, the door on your left.",
      [["down_hall_turn", "right"], ["count_left", 1]])],  # round the bend, no reversal
)  # fmt: skip
def test_a_reversal_said_again_is_one_and_going_round_a_bend_is_none(text: str, want: list) -> None:
    assert rcl(text) == want


@pytest.mark.parametrize("verb", ["quit", "depart", "vacate"])
def test_other_verbs_of_leaving_leave_the_room(verb: str) -> None:
    # a learner's "quit the room" (French "quitter") is leaving it
    got = queue_to_json(parse(f"{verb} the study and turn left").rcl)
    assert got == [["exit_room"], ["turn_left"]]
