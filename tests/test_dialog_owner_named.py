"""Whose a place is, said after it ("the room of my aunt, Mrs Okoro"), and who an errand's
"him" or "her" means when "too" follows it; a known place whose name is a kind of place
("the entrance") gone back to. Sentences written for these tests, none from the eval
corpora."""

from __future__ import annotations

from collections.abc import Iterator

import pytest
from graph_sessions import open_session, rcl_pairs

from nlnav_cli.dialog.readers.goings.errands import errand_line
from nlnav_cli.dialog.readers.people.owners import owner_after
from nlnav_cli.dialog.session import Session
from nlnav_cli.dialog.words import default_words
from nlnav_cli.language.text.lexicon import load_lexicon

LEX = load_lexicon()
WORDS = default_words()


@pytest.mark.parametrize(
    ("line", "place", "who"),
    [
        ("Go to the study of my uncle, Mr Baptiste.", "study of my uncle", "Mr Baptiste"),
        ("Take this to her office, Priya.", "her office", "Priya"),
        ("Go to the study of my uncle, please.", "study of my uncle", None),  # no name
        ("Go to the big study, Baptiste.", "big study", None),  # says nobody's place
    ],
)
def test_the_person_whose_place_it_is(line: str, place: str, who: str | None) -> None:
    assert owner_after(line, place.lower(), LEX.person_words) == who


def test_the_owner_is_found_where_the_place_is(house_chat: Session) -> None:
    assert house_chat.handle("Please go to the study of my uncle, Mr Baptiste.").question
    r = house_chat.handle("It's the second door on your left.")
    assert ("save_location", "study of my uncle") in rcl_pairs(r)
    house_chat.handle("turn around and go down the hall")
    r = house_chat.handle("Bring these slippers to Mr Baptiste.")
    assert r.question is None
    assert house_chat.truth()["region"] == "B"


@pytest.mark.parametrize(
    "line",
    [
        "Here's one more for Ines, take it to her too.",
        "Another one for Ines, bring it to her also.",
    ],
)
def test_her_too_is_the_person_named_before(line: str) -> None:
    assert errand_line(line, LEX, WORDS.errands, WORDS.naming) == "take this to Ines"


def test_a_known_place_named_by_its_kind_is_gone_back_to(house_chat: Session) -> None:
    house_chat.handle("this spot by the front door is the entrance")
    house_chat.handle("take the second door on the left")
    r = house_chat.handle("Super. Now scoot back to the entrance, I've got to get going.")
    assert rcl_pairs(r) == [("go_to_location", "entrance")]


@pytest.fixture
def office() -> Iterator[Session]:
    with open_session("office") as s:
        yield s


def test_a_person_in_a_known_place_said_with_a_number(office: Session) -> None:
    office.handle("go into the second door on the right")
    office.handle("This is meeting room two.")
    office.handle("leave the room and turn left")
    assert office.handle("Please take the tickets to Mrs Adeyemi.").question
    r = office.handle("She's in meeting room two.")
    assert r.question is None
    assert office.truth()["region"] == "R2"


def test_where_the_person_is_said_beside_thanks_answers(office: Session) -> None:
    assert office.handle("Please take the tickets to Mrs Adeyemi.").question
    r = office.handle("Cheers. She told me her office is the second door on the right.")
    assert r.question is None
    assert office.truth()["region"] == "R2"
    assert office.kb.lookup("adeyemi") is not None
