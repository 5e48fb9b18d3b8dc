"""Naming said with a lead that holds the talk, as spoken, or with an honorific; "where are
you" said as an order; a bare name is one clause. On the route-graph rig; sentences written
for these tests, none from the eval corpora."""

from __future__ import annotations

import pytest

from nlnav_cli.dialog.places.aliases import resolve
from nlnav_cli.dialog.readers.namings.naming import naming_of
from nlnav_cli.dialog.session import Session
from nlnav_cli.dialog.words import default_words, meta_of
from nlnav_cli.language.text.lexicon import load_lexicon

LEX = load_lexicon()
WORDS = default_words()


@pytest.mark.parametrize(
    ("line", "name"),
    [
        ("Hold on, I had the plan back to front. This one is the print room.", "print room"),
        ("By the way, this is the archive.", "archive"),
        ("Dat is de archive.", "archive"),  # the pointer as spoken
    ],
)
def test_a_naming_after_a_held_lead_names_the_place(line: str, name: str) -> None:
    named = naming_of(line, LEX, WORDS.naming)
    assert named is not None and named.names[0] == name


def test_a_held_lead_then_a_route_is_no_naming() -> None:
    assert naming_of("Hold on, go left and this is the archive.", LEX, WORDS.naming) is None


def test_a_name_said_again_with_an_honorific_is_the_same_place() -> None:
    known = ["start", "room of mr ito"]
    assert resolve("ito san room", known, LEX.person_words, WORDS.aliases) == "room of mr ito"


def test_a_title_before_a_kind_of_place_is_kept() -> None:
    assert resolve("dad room", ["start", "mum room"], LEX.person_words, WORDS.aliases) is None


def test_naming_the_place_asked_about_in_other_words_answers_the_question(
    office_chat: Session,
) -> None:
    office_chat.handle("Please go to the room of Mr. Ito.")
    office_chat.handle("It's the ninth door on the left.")  # fails: still asked
    reply = office_chat.handle("Thanks. This room is Ito-san room.")
    assert reply.question is None, reply.reply


def test_report_your_position_asks_where_the_robot_is() -> None:
    assert meta_of("Report your position, cadet!", WORDS) == "where"


def test_a_bare_name_on_arrival_is_one_clause(office_chat: Session) -> None:
    office_chat.handle("go into the first door on the right")
    office_chat.handle("this is the mail room")
    office_chat.handle("go to the start")
    office_chat.handle("go to the mail room")
    office_chat.handle("Blah, flob.")
    assert all("," not in n for n in office_chat.kb.names())
