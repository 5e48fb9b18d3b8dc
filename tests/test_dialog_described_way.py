"""An answer that first says where, as statements, then gives the way as orders (issue 14,
classes 2 and 11): "He's just along the hall: go out, turn right, first door on the right."
The description restates where the way ends; read with the way, the parser may merge them
("just along the hall" and "go out, turn right" as one walk to the hall's end). The way alone
is driven when it is understood in full and says which opening it ends in. On the
route-graph rig; sentences written for these tests, none from the eval corpora."""

from __future__ import annotations

import pytest
from graph_sessions import open_session

from nlnav_cli.dialog.readers.talk.asides import way_after_description
from nlnav_cli.dialog.words import default_words
from nlnav_cli.language.parser import parse
from nlnav_cli.language.text.lexicon import load_lexicon

LEX = load_lexicon()
NAMING = default_words().naming


def _way(text: str, subject: str = "") -> str | None:
    found = way_after_description(text, parse(text), subject, LEX, NAMING, parse)
    return None if found is None else found[1]


def _driven(text: str, subject: str = "") -> tuple[object, ...]:
    """The queue the answer drives: its way, or the line's own parse when that is the way."""
    found = way_after_description(text, parse(text), subject, LEX, NAMING, parse)
    return tuple((found[0] if found is not None else parse(text)).rcl)


@pytest.mark.parametrize(
    ("line", "way"),
    [
        (
            "She's just along the hall from you: go out the door, turn right, and it's the "
            "first door on your right.",
            "go out the door, turn right, and it's the first door on your right.",
        ),
        (
            "It's only a few steps up. Leave, turn left, second door on the right.",
            "Leave, turn left, second door on the right.",
        ),
        (
            "Nobody home in here. He says it's the next one up. Out you go, turn left, "
            "the next door on the left.",
            "Out you go, turn left, the next door on the left.",
        ),
        (
            "Ravi's a bit further up: leave the room, turn right, first door on your left.",
            "leave the room, turn right, first door on your left.",
        ),
    ],
)
def test_statements_before_the_way_are_set_aside(line: str, way: str) -> None:
    assert _driven(line, "ravi") == tuple(parse(way).rcl)


@pytest.mark.parametrize(
    "line",
    [
        "She's in the first room on the left.",  # no way follows: the description is it
        "Out. Right. First door right.",  # "Out." is an order, not a statement
        "It's the first door on the left. Go in there.",  # the way says no opening
        "You go up the hall: then it's the first door on the left.",  # "you go" is an order
        "The lab is up the hall. Go to the kitchen first and turn left.",  # a place said
    ],
)
def test_what_is_no_description_before_a_way(line: str) -> None:
    assert _way(line) is None


def test_the_way_after_where_a_person_is_reaches_them_and_remembers_them() -> None:
    with open_session("house", "in_B") as s:
        assert s.handle("Bring these keys to Ravi.").question is not None
        reply = s.handle(
            "He's just along the hall from you: go out the door, turn right, "
            "and it's the first door on your right."
        )
        assert reply.question is None, reply.reply
        assert s.truth()["region"] == "A"
        assert "ravi" in s.kb.names()
        # the question is answered: naming this room asks nothing more
        assert s.handle("This is the print room.").question is None
        assert not s.internal_errors


def test_a_description_with_no_question_waiting_leaves_the_way() -> None:
    with open_session("house", "in_B") as s:
        s.handle(
            "Hmm, nobody in here. It's the next room along. Out you go, turn right, "
            "first door on the right."
        )
        assert s.truth()["region"] == "A"
        assert not s.internal_errors
