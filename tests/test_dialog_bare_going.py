"""A place said alone as where to go ("Greenhouse room. Now.") is gone to, or asked
about when the robot does not know it; said on arriving it names the place, unless a
word of hurry says it is the next errand (readers/goings/bare.py, namings/naming.py).
Sentences written for these tests, none from the eval corpora."""

from __future__ import annotations

import pytest
from graph_sessions import rcl_pairs

from nlnav_cli.dialog.readers.goings.bare import bare_going
from nlnav_cli.dialog.session import Session
from nlnav_cli.dialog.words import default_words
from nlnav_cli.language.text.lexicon import load_lexicon

LEX = load_lexicon()
W = default_words()


def _unknown(name: str) -> bool:
    return False


@pytest.mark.parametrize(
    ("line", "name"),
    [
        ("Greenhouse room. Now.", "greenhouse room"),
        ("the boot room, please", "boot room"),
        ("Ugh. My office. Quickly.", "office"),
    ],
)
def test_a_name_alone_is_where_to_go(line: str, name: str) -> None:
    assert bare_going(line, LEX, W.naming, _unknown) == name


@pytest.mark.parametrize(
    "line",
    ["now the greenhouse is cold", "the boot room?", "Boot room. Turn left.", "Mango."],
)
def test_a_clause_a_question_or_a_step_is_no_bare_going(line: str) -> None:
    assert bare_going(line, LEX, W.naming, _unknown) is None


def test_an_unknown_place_said_alone_is_asked_about(office_chat: Session) -> None:
    reply = office_chat.handle("Greenhouse room. Now.")
    assert rcl_pairs(reply) == [("go_to_location", "greenhouse room")]
    assert reply.question == "Can you tell me how to get there?"
    office_chat.handle("Up the corridor, second door on the left.")
    assert "greenhouse room" in office_chat.kb.names()


def test_a_known_place_said_alone_is_gone_to(office_chat: Session) -> None:
    office_chat.handle("up the corridor, second door on the left")
    office_chat.handle("this is the mail room")
    office_chat.handle("go back to where you started")
    reply = office_chat.handle("Mail room. Now.")  # on arriving, but hurried: the next errand
    assert rcl_pairs(reply) == [("go_to_location", "mail room")]
