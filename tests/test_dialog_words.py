"""The chat's own small vocabulary: yes/no answers, stop words, cleaning lines, naming places."""

from __future__ import annotations

import pytest

from nlnav_cli.dialog.describe import describe_command, describe_plan
from nlnav_cli.dialog.words import (
    Answer,
    answer_of,
    clean_line,
    default_words,
    is_stop,
    meta_of,
    opening_noun,
    place_phrase,
    quote_words,
)
from nlnav_cli.rcl import SPEC, Command

W = default_words()


@pytest.mark.parametrize(
    "line", ["yes", "Yes!", "yeah", "ok", "OK robot", "sure, go ahead", "yes please", "Go ahead."]
)
def test_yes(line: str) -> None:
    assert answer_of(line, W) is Answer.YES


@pytest.mark.parametrize(
    "line", ["no", "No.", "nope", "never mind", "cancel", "don't", "no thanks"]
)
def test_no(line: str) -> None:
    assert answer_of(line, W) is Answer.NO


@pytest.mark.parametrize(
    "line", ["", "take the second left", "yes take the second left", "right", "go left", "nothing"]
)
def test_not_an_answer(line: str) -> None:
    assert answer_of(line, W) is None


def test_meta_commands_said_in_words() -> None:
    assert meta_of("Where are you?", W) == "where"
    assert meta_of("thx. where r u now?", W) == "where"  # texting, after a thank-you
    assert meta_of("help", W) == "help" and meta_of("bye!", W) == "quit"
    assert meta_of("what places do you know", W) == "places"
    assert meta_of("exit the room", W) is None and meta_of("go to the help desk", W) is None
    assert meta_of("Where are you now, buddy?", W) == "where"  # a short aside around it
    assert meta_of("where you are now?", W) == "where"  # a learner's word order
    assert meta_of("where are you, go to the lab", W) is None  # directions are no aside
    assert meta_of("help, go left", W) is None  # only "where", which moves nothing


@pytest.mark.parametrize(
    "line",
    [
        "The fan is very loud now, somewhere round the corner. Where are you?",
        "OK. Just so I know we are on the right track: where are you now?",
        "Everything is quiet, no beeping from the left. Where are you exactly?",
    ],
)
def test_where_beside_statements_of_how_things_are(line: str) -> None:
    """A statement with its subject and link ("the fan is", "we are") and no verb, and a
    verbless clause after it, tell the robot nothing to do: the line asks where it is."""
    assert meta_of(line, W) == "where"


@pytest.mark.parametrize(
    "line",
    [
        "The fan is loud. Where are you? Go left at the corner.",  # an order after it
        "The lab is close, go round the corner. Where are you?",  # an order in the statement
    ],
)
def test_where_beside_an_order_is_not_only_where(line: str) -> None:
    assert meta_of(line, W) is None


def test_stop_words() -> None:
    assert is_stop("Stop!", W) and is_stop("please stop", W) and is_stop("halt", W)
    assert not is_stop("stop at the second door", W)


def test_clean_line_drops_control_and_zero_width_characters() -> None:
    assert clean_line("  take\tthe\u200b 2nd\x00 left\x1b[31m \n") == "take the 2nd left[31m"
    assert clean_line("\u2028\u00a0") == ""
    assert clean_line("go to the caf\u00e9 \U0001f600") == "go to the caf\u00e9 \U0001f600"


def test_place_phrases() -> None:
    assert place_phrase("kitchen", W) == "the kitchen"
    assert place_phrase("room 101", W) == "room 101"
    assert place_phrase("my office", W) == "my office"
    assert place_phrase("Bob's office", W) == "Bob's office"
    assert place_phrase("start", W) == "start"
    assert place_phrase("the lab", W) == "the lab"


def test_quoted_words_are_few_short_and_clean() -> None:
    assert quote_words(["moonwalk"], W) == "'moonwalk'"
    assert quote_words(["a", "b"], W) == "'a', 'b'"
    many = quote_words([f"w{i}" for i in range(10)], W)
    assert many == "'w0', 'w1', 'w2', 'w3', ..."
    assert quote_words(["x" * 500], W) == "'" + "x" * 30 + "...'"


@pytest.mark.parametrize(
    "cmd, text",
    [
        (Command("move_forward"), "move forward"),
        (Command("move_forward", 1.5), "move forward 1.5 m"),
        (Command("stop"), "stop"),
        (Command("turn_left"), "turn left"),
        (Command("turn_around"), "turn around"),
        (Command("count_left", 1), "take the first left"),
        (Command("count_left", 2), "take the 2nd left"),
        (Command("count_right", 3), "take the 3rd right"),
        (Command("last_left", 1), "take the last left"),
        (Command("last_right", 2), "take the 2nd to last right"),
        (Command("go_down_hall"), "go down the hallway"),
        (Command("down_hall_turn", "right"), "turn right at the end of the hallway"),
        (Command("save_location", "kitchen"), "remember this place as the kitchen"),
        (Command("save_location", "room 101"), "remember this place as room 101"),
        (Command("go_to_location", "kitchen"), "go to the kitchen"),
        (Command("pass_right", 1), "go past the first opening on the right"),
        (Command("pass_left", 2), "go past the 2nd opening on the left"),
        (Command("exit_room"), "leave the room"),
        (Command("count_wide_left", 1), "go into the wide opening on the left"),
        (Command("count_wide_right", 2), "go into the 2nd wide opening on the right"),
    ],
)
def test_describe_each_command(cmd: Command, text: str) -> None:
    assert describe_command(cmd, W) == text


SAMPLE_ARG = {None: None, "count": 2, "side": "left", "name": "kitchen", "distance": 1.0}


@pytest.mark.parametrize("name", sorted(SPEC))
def test_every_rcl_command_can_be_described(name: str) -> None:
    """A command the parser may emit must never crash the chat's 'I understood: ...'."""
    text = describe_command(Command(name, SAMPLE_ARG[SPEC[name]]), W)
    assert text and "_" not in text


def test_describe_a_study_path() -> None:
    queue = (Command("turn_around"), Command("count_right", 2), Command("count_left", 1))
    assert (
        describe_plan(queue, W) == "turn around, then take the 2nd right, then take the first left"
    )


@pytest.mark.parametrize(
    "text, noun",
    [
        ("enter the 4th door on the left", "door"),
        ("go down the hallway and enter the 9th door", "door"),
        ("go into the third room on the right", "room"),
        ("skip two doors and take the next one", "door"),
        ("take the 3rd corridor on the left", "corridor"),
        ("turn left at the 9th", "opening"),
    ],
)
def test_a_failed_count_names_the_opening_as_the_person_did(text: str, noun: str) -> None:
    assert opening_noun(text, W) == noun
