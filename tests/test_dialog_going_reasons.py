"""A going to a known place with a clause of when or why about someone else ("back to the
den before the cat wakes up"): the clause is set aside and the robot goes. A step word
said alone ("back", "left") is no shorter name of a known place ("back bedroom").
Sentences written for these tests, none from the eval corpora."""

from __future__ import annotations

import pytest

from nlnav_cli.dialog.places import aliases
from nlnav_cli.dialog.readers.goings.going import going_to, without_reasons
from nlnav_cli.dialog.session import Session
from nlnav_cli.dialog.words import default_words
from nlnav_cli.language.parser import parse
from nlnav_cli.language.text.lexicon import load_lexicon

LEX = load_lexicon()
WORDS = default_words()
KNOWN = ["start", "den", "back bedroom"]


def _resolve(name: str) -> str | None:
    return aliases.resolve(name, KNOWN, LEX.person_words, WORDS.aliases)


def _reasons(line: str) -> tuple[tuple[str, str], ...] | None:
    parsed = parse(line, known_places=KNOWN)
    found = without_reasons(
        line, parsed, LEX, WORDS.going, _resolve, lambda s: parse(s, known_places=KNOWN)
    )
    return None if found is None else tuple((c.name, str(c.arg)) for c in found.rcl)


@pytest.mark.parametrize(
    "line",
    [
        "quick, back to the den before the cat wakes up",
        "go back to the den while the kettle boils",  # read as one name
        "go to the den before the match starts",
    ],
)
def test_a_clause_of_when_or_why_is_set_aside(line: str) -> None:
    assert _reasons(line) == (("go_to_location", "den"),)


@pytest.mark.parametrize(
    "line",
    [
        "go to the den",  # read whole: nothing to set aside
        "back to the den before the second door on the left",  # a count, not a clause
    ],
)
def test_no_clause_of_someone_else_is_set_aside(line: str) -> None:
    assert _reasons(line) is None


def test_back_alone_is_no_name_of_the_back_bedroom() -> None:
    line = "Thanks, now off you go back to the front door where you began."
    assert going_to(line, LEX, WORDS.going, _resolve) == "start"


def test_going_back_with_a_reason_drives_there(house_chat: Session) -> None:
    house_chat.handle("this is the den")
    house_chat.handle("go up the hall and into the first door on the left")
    reply = house_chat.handle("right, now back to the den before the guests arrive")
    assert reply.question is None, reply.reply
    assert reply.truth["region"] == "entrance"
