"""A last sentence of only "go there" points back to the place the sentences before it
said (readers/goings/there.py): a known place is gone to, the start is the start, and a
name the robot does not know is asked about. Sentences written for these tests, none
from the eval corpora."""

from __future__ import annotations

from graph_sessions import rcl_pairs

from nlnav_cli.dialog.readers.goings.there import going_back_there
from nlnav_cli.dialog.words import default_words
from nlnav_cli.language.parser import parse
from nlnav_cli.language.text.lexicon import load_lexicon

LEX = load_lexicon()
GW = default_words().going
KNOWN = {"quiet room": "quiet room", "supply room": "supply room"}


def _there(text: str) -> str | None:
    return going_back_there(text, LEX, GW, KNOWN.get, lambda s: parse(s, known_places=list(KNOWN)))


def test_a_known_place_said_before() -> None:
    assert _there("The spare chairs are in the quiet room. Go there.") == "quiet room"
    assert _there("Mind you, the other one was the supply room. Head back there.") == (
        "supply room"
    )


def test_the_start_said_before() -> None:
    assert _there("The last parcel is for the porter, where you started. Go back there.") == "start"


def test_an_unknown_name_said_before() -> None:
    assert _there(
        "Hello! I am here for the exam, in the uh... the seminar room. Can you go there?"
    ) == ("seminar room")


def test_not_a_going_there() -> None:
    assert _there("Go there.") is None  # nothing said before it
    assert _there("Turn left at the quiet room. Go there.") is None  # the sentence drives
    assert _there("The spare chairs are in the quiet room. Wait there.") is None
    assert _there("The chairs are in the quiet room. Go there and turn left.") is None


def test_office_chat_goes_back_there(office_chat) -> None:
    office_chat.handle("go into the first door on your right")
    office_chat.handle("this is the supply room")
    office_chat.handle("leave, turn right, and go to the first door on your left")
    office_chat.handle("call this one the quiet room")
    office_chat.handle("go to the supply room")
    reply = office_chat.handle("Right, and the spare chairs are in the quiet room. Go there.")
    assert rcl_pairs(reply) == [("go_to_location", "quiet room")]
    assert reply.question is None
    assert office_chat.rig.truth()["region"] == "L2"


def test_office_chat_asks_where_an_unknown_there_is(office_chat) -> None:
    reply = office_chat.handle("Hi! We meet in the seminar room at noon. Could you go there?")
    assert rcl_pairs(reply) == [("go_to_location", "seminar room")]
    assert reply.question is not None
    reply = office_chat.handle("go along the corridor, it is the second door on the left")
    assert ("save_location", "seminar room") in rcl_pairs(reply)
