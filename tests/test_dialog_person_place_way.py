"""Where a person is, then a comma and the way there ("he's in the print room, out the door
and left"): the place is where the person is, the rest is the way; when the way fails
and the person then names that place where the robot is, the person is remembered there
and the question is answered. Sentences written for these tests, none from the eval
corpora."""

from __future__ import annotations

import pytest
from graph_sessions import graph_session

from nlnav_cli.dialog.readers.people.persons import described
from nlnav_cli.dialog.session import Session
from nlnav_cli.dialog.words import default_words
from nlnav_cli.language.text.lexicon import load_lexicon

LEX = load_lexicon()
WORDS = default_words()


@pytest.mark.parametrize(
    ("line", "where"),
    [
        ("he's in the print room, go out and turn left", "print room"),
        ("She is in the back office, up the corridor, door on the right", "back office"),
    ],
)
def test_the_way_after_a_comma_is_no_part_of_where(line: str, where: str) -> None:
    found = described(line, "ravi", LEX, WORDS.persons, LEX.person_words)
    assert found is not None and found[0] == where, found
    assert found[1].strip()


@pytest.mark.parametrize(
    "line",
    [
        "she's in the den, the one by the stairs",  # more of where she is: no step
        "he's in the room you reach if you go left, the next door on the right",
    ],
)
def test_a_comma_without_a_way_after_it_or_with_a_route_before_it_keeps_where(
    line: str,
) -> None:
    found = described(line, "ravi", LEX, WORDS.persons, LEX.person_words)
    assert found is None or not found[1].strip(), found  # not split at the comma


def test_naming_the_place_a_person_was_said_to_be_in_answers_the_question(
    office_chat: Session,
) -> None:
    first = office_chat.handle("Could you bring this folder to Ravi?")
    assert first.question is not None
    lost = office_chat.handle(
        "he's in the print room, go up the corridor to the ninth door on the left"
    )
    assert lost.question is not None  # no ninth door: it asks where to go from here
    named = office_chat.handle("ok so this is the print room")
    assert named.question is None, named.reply
    assert {"print room", "ravi"} <= set(office_chat.kb.names())


def test_where_a_person_is_then_only_go_there_is_where_they_are() -> None:
    """ "He's in the room where you started, go back there": no way, only where he is;
    the robot goes there and remembers him there (directions, goings/there.py)."""
    s = graph_session("house")
    s.handle("leave the room")
    s.handle("take this kite to my nephew Ravi")
    reply = s.handle("Ravi is in the room where you started, go back there")
    assert [tuple(c) for c in reply.rcl] == [("go_to_location", "start"), ("save_location", "ravi")]
    assert "ravi" in s.kb.names()
    s.close()
