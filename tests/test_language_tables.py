"""Every table row and example of issue 3 (thesis Tables 3.2-3.8 and past them), exact RCL."""

from __future__ import annotations

import pytest
from rcl_compare import kind_blind

from nlnav_cli.language.parser import parse
from nlnav_cli.rcl import queue_to_json

CASES = [
    # Table 3.2: action and direction only
    ("move forward", [["move_forward"]]),
    ("stop", [["stop"]]),
    ("turn right", [["turn_right"]]),
    ("turn around", [["turn_around"]]),
    # Table 3.3: action, direction and count
    ("enter the third door on the right", [["count_right", 3]]),
    ("take a left", [["count_left", 1]]),
    # Table 3.4: action and destination
    ("go to the kitchen", [["go_to_location", "kitchen"]]),
    ("you have reached the kitchen", [["save_location", "kitchen"]]),
    ("you are now in the kitchen", [["save_location", "kitchen"]]),
    ("you have reached room 101", [["save_location", "room 101"]]),
    # Table 3.5
    ("go down the hallway", [["go_down_hall"]]),
    # Table 3.6: two frames, one command
    ("go down the hallway and turn right", [["down_hall_turn", "right"]]),
    # Table 3.7
    ("turn right at the end of the hallway", [["down_hall_turn", "right"]]),
    # Table 3.8: the count absorbs the drive
    ("go down the hallway and enter the fourth room on the left", [["count_left", 4]]),
    # thesis preprocessing
    ("take two rights", [["count_right", 1], ["count_right", 1]]),
    ("take a left and another left", [["count_left", 1], ["count_left", 1]]),
    # chapter 4's failed sentences
    ("go forward, ignore a left and then enter the next room on the left", [["count_left", 2]]),
    (
        "Turn around and take a right, then take a left and go forward, before you enter the "
        "room turn left and go down the hallway",
        [
            ["turn_around"],
            ["count_right", 1],
            ["count_left", 1],
            ["count_left", 1],
            ["go_down_hall"],
        ],
    ),
    # the study's path descriptions
    (
        "turn around and take the second right and then the first left",
        [["turn_around"], ["count_right", 2], ["count_left", 1]],
    ),
    (
        "turn around and take the first right, then the first left and first left again, "
        "and finally move down the hallway",
        [
            ["turn_around"],
            ["count_right", 1],
            ["count_left", 1],
            ["count_left", 1],
            ["go_down_hall"],
        ],
    ),
    (
        "take the first right, then the first left and first left again, then go down the hallway",
        [["count_right", 1], ["count_left", 1], ["count_left", 1], ["go_down_hall"]],
    ),
    # past the thesis
    ("turn back", [["turn_around"]]),
    ("go back", [["turn_around"]]),
    ("turn 180", [["turn_around"]]),
    ("do a u-turn", [["turn_around"]]),
    ("face the other way", [["turn_around"]]),
    ("go straight and take the 2nd right", [["count_right", 2]]),
    ("keep going until the end and turn left", [["down_hall_turn", "left"]]),
    ("it's the second door on your left", [["count_left", 2]]),
    ("please robot, take the second left", [["count_left", 2]]),
    (
        "ok so you'll want to turn around and then take the second right",
        [["turn_around"], ["count_right", 2]],
    ),
    ("this is the kitchen", [["save_location", "kitchen"]]),
    ("we're in the kitchen now", [["save_location", "kitchen"]]),
    ("remember this place as the lab", [["save_location", "lab"]]),
    ("take me to the kitchen", [["go_to_location", "kitchen"]]),
    ("head back to the kitchen", [["go_to_location", "kitchen"]]),
    ("return to the start", [["go_to_location", "start"]]),
    ("go back to where you started", [["go_to_location", "start"]]),
    ("the last door on the left", [["last_left", 1]]),
    ("the second to last room on the right", [["last_right", 2]]),
    (
        "go past the first door on the left and the first door on the right, "
        "then take the next left",
        [["count_left", 2]],
    ),
    ("it's the room at the end on the left", [["down_hall_turn", "left"]]),
    ("you'll pass a door on your left, ignore it, then take the next left", [["count_left", 2]]),
    ("the door after the first one on the left", [["count_left", 2]]),
    ("go to the end of the hallway", [["go_down_hall"]]),
    ("go forward 2 meters", [["move_forward", 2.0]]),
    ("go forward", [["move_forward"]]),
    ("go forward and turn left", [["count_left", 1]]),
    ("turn left and go down the hall", [["turn_left"], ["go_down_hall"]]),
    ("take the seccond rigth", [["count_right", 2]]),
    ("go down the hallwya", [["go_down_hall"]]),
    ("str8, 2nd r", [["count_right", 2]]),
    ("1st l", [["count_left", 1]]),
    ("L then R", [["count_left", 1], ["count_right", 1]]),
    ("go in front and enter in the second door of the left", [["count_left", 2]]),
    ("turn to the right side in the first door", [["count_right", 1]]),
    ("walk until the final of the corridor and turn left", [["down_hall_turn", "left"]]),
]


@pytest.mark.parametrize(("text", "rcl"), CASES, ids=[c[0][:50] for c in CASES])
def test_issue_examples(text: str, rcl: list) -> None:
    result = parse(text)
    assert kind_blind(queue_to_json(result.rcl)) == kind_blind(rcl)
    assert result.understood
    assert result.unknown == ()


def test_known_place_name_is_lowercase_and_keeps_numbers() -> None:
    assert kind_blind(queue_to_json(parse("This is Room 101").rcl)) == [
        ["save_location", "room 101"]
    ]


def test_go_to_the_end_is_not_a_place() -> None:
    assert kind_blind(queue_to_json(parse("go to the end of the hall").rcl)) == [["go_down_hall"]]
    assert kind_blind(queue_to_json(parse("go to the second door on the left").rcl)) == [
        ["count_left", 2]
    ]


def test_enter_a_known_room_is_a_go_to() -> None:
    got = parse("enter room b", known_places=["room b"])
    assert kind_blind(queue_to_json(got.rcl)) == [["go_to_location", "room b"]]


def test_not_understood_names_the_word() -> None:
    got = parse("moonwalk")
    assert not got.understood
    assert got.rcl == ()
    assert got.unknown == ("moonwalk",)


def test_partly_understood_lists_the_rest() -> None:
    got = parse("go forward and moonwalk")
    assert kind_blind(queue_to_json(got.rcl)) == [["move_forward"]]
    assert got.unknown == ("moonwalk",)


def test_fillers_and_politeness_are_never_unknown() -> None:
    got = parse("hey robot, ok so could you please just take the second left now? thanks!")
    assert kind_blind(queue_to_json(got.rcl)) == [["count_left", 2]]
    assert got.unknown == ()


@pytest.mark.parametrize(
    "text",
    [
        "the 1000th door on the left",
        "take the -1 door on the left",
        "take the zeroth left",
        "go 0.5 rooms",
        "take the 0th right",
    ],
)
def test_impossible_counts_are_not_understood(text: str) -> None:
    got = parse(text)
    assert not got.understood
    assert got.rcl == ()
    assert got.notes  # says why


def test_frame_with_missing_side_is_reported_not_dropped() -> None:
    got = parse("take the second door")
    assert not got.understood
    assert [f.action for f in got.frames] == ["count"]
    assert got.frames[0].problem == "missing_side"
    assert "2nd" in got.notes[0]


def test_a_missing_side_is_asked_about_not_its_words() -> None:
    # "door" and "pass" were understood; only the side is missing, so only it is asked
    for text in ("take the second door", "pass the first door and take the second"):
        got = parse(text)
        assert got.unknown == () and any("which side" in n for n in got.notes)
    assert parse("flibber the door").unknown == ("flibber",)  # a word not known is still said


def test_json_has_the_issue_fields() -> None:
    data = parse("take the second left").to_json()
    assert set(data) >= {"text", "normalized", "frames", "rcl", "understood", "unknown"}
    assert data["rcl"] == [["count_left", 2]]
    frame = data["frames"][0]
    assert {k: frame[k] for k in ("action", "direction", "count", "destination")} == {
        "action": "count",
        "direction": "left",
        "count": 2,
        "destination": None,
    }
    assert frame["words"] == ["take", "the", "second", "left"]
