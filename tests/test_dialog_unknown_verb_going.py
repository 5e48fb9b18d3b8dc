"""A verb of going the robot never heard, before a word of where to and a known place:
"sail for the den", "teleport to the start". With nothing else of a route in the line, a
person hears where to go (readers/goings/going.py, [going] goal_words). A question, a
second unknown word or a step keeps the parser's reading. Sentences written for these
tests, none from the eval corpora."""

from __future__ import annotations

import pytest
from graph_sessions import rcl_pairs

from nlnav_cli.dialog.readers.goings.going import going_to
from nlnav_cli.dialog.session import Session
from nlnav_cli.dialog.words import default_words
from nlnav_cli.language.text.lexicon import load_lexicon

LEX = load_lexicon()
GW = default_words().going
KNOWN = {"start": "start", "den": "den", "boiler room": "boiler room"}


@pytest.mark.parametrize(
    ("line", "place"),
    [
        ("Sail for the den.", "den"),
        ("now teleport to the start please", "start"),
        ("Zoom into the boiler room again!", "boiler room"),
    ],
)
def test_an_unheard_verb_goes_to_the_place(line: str, place: str) -> None:
    assert going_to(line, LEX, GW, KNOWN.get) == place


@pytest.mark.parametrize(
    "line",
    [
        "fancy a trip to the den?",  # asked
        "I cried at the den",  # a statement with a subject
        "sail for the den then left",  # a step beside it
        "sail for the kitchen",  # no known place
    ],
)
def test_no_going_is_heard(line: str) -> None:
    assert going_to(line, LEX, GW, KNOWN.get) is None


def test_the_robot_goes_back_with_the_unheard_verb(house_chat: Session) -> None:
    house_chat.handle("this is the den")
    house_chat.handle("go up the hall")
    reply = house_chat.handle("Warp to the den.")
    assert rcl_pairs(reply) == [("go_to_location", "den")]
    assert reply.question is None
