"""A going to a person said by who they are and their name ("go and see my cousin Ana,
give her this"), and a carried thing that shares a word with a known place ("bring this
lead to ..." beside "the lead corner"): the robot asks where the person is
(readers/goings/errands.py, readers/goings/going.py). Sentences written for these tests,
none from the eval corpora."""

from __future__ import annotations

import pytest
from graph_sessions import rcl_pairs

from nlnav_cli.dialog.readers.goings.errands import errand_line
from nlnav_cli.dialog.words import default_words
from nlnav_cli.language.text.lexicon import load_lexicon

LEX = load_lexicon()
W = default_words()


@pytest.mark.parametrize(
    ("line", "person"),
    [
        ("Please go to my nephew Tomasz, hand him this parcel.", "Tomasz"),
        ("Now go and find my aunt Greta, give her these flowers.", "Greta"),
        ("go, and see my tutor Mr Achebe", "Mr Achebe"),
        ("pop over to my colleague, Ingrid", "Ingrid"),
    ],
)
def test_a_person_gone_to_by_who_they_are(line: str, person: str) -> None:
    said = errand_line(line, LEX, W.errands, W.naming)
    assert said is not None and said.lower() == f"take this to {person}".lower()


@pytest.mark.parametrize(
    "line",
    [
        "go to the pantry",  # a place, no one's name
        "go to the pantry, Tomasz",  # a place, then who is spoken to
        "go find the pantry",
        "go to my nephew Tomasz and turn left",  # a route beside it
    ],
)
def test_no_person_gone_to(line: str) -> None:
    assert errand_line(line, LEX, W.errands, W.naming) is None


def test_house_chat_asks_where_the_person_is(house_chat) -> None:
    reply = house_chat.handle("Morning. Please go to my nephew Tomasz, hand him this parcel.")
    assert rcl_pairs(reply) == [("go_to_location", "tomasz")]
    assert reply.question is not None


def test_a_thing_carried_is_no_known_place(house_chat) -> None:
    house_chat.handle("call it the hat stand")
    reply = house_chat.handle("Now bring this hat to my nephew, Tomasz.")
    assert rcl_pairs(reply) == [("go_to_location", "tomasz")]
    assert reply.question is not None
    reply = house_chat.handle("take me to the hat stand")  # still reached by its name
    assert ("go_to_location", "hat stand") in rcl_pairs(reply)
