"""A naming with words that describe the place before its kind ("this cosy room is going
to be the snug"), led by a word of assent ("aye, ..."); thanks and sign-offs in other
languages. Sentences written for these tests, none from the eval corpora."""

from __future__ import annotations

import pytest

from nlnav_cli.dialog.readers.namings.naming import naming_of
from nlnav_cli.dialog.readers.talk.chat import is_thanks
from nlnav_cli.dialog.words import default_words
from nlnav_cli.language.text.lexicon import load_lexicon

LEX = load_lexicon()
WORDS = default_words()


def _names(line: str) -> tuple[str, ...] | None:
    found = naming_of(line, LEX, WORDS.naming)
    return None if found is None else found.names


@pytest.mark.parametrize(
    ("line", "name"),
    [
        ("this cosy room is going to be the snug", "snug"),
        ("Ooh, this lovely big room is the sun lounge", "sun lounge"),
        ("aye, this is the boot room", "boot room"),
        ("yeah this one's gonna be the nursery", "nursery"),
        ("Kindly be so good as to log this as the map room.", "map room"),
        ("so this is like the games room", "games room"),
        ("it's basically the boot room", "boot room"),
        ("yo this is my den dont touch my stuff", "den"),
        ("Would you be kind enough to remember this as the quiet study?", "quiet study"),
    ],
)
def test_a_naming_said_with_description_or_assent(line: str, name: str) -> None:
    names = _names(line)
    assert names is not None and names[0] == name


@pytest.mark.parametrize(
    "line",
    [
        "this is going to take a while",  # no name after "going to"
        "this lovely room, go left",  # a route in it
    ],
)
def test_no_naming_where_none_is_said(line: str) -> None:
    assert _names(line) is None


@pytest.mark.parametrize("line", ["Dziękuję!", "ok, prima", "Peace, robot.", "ciao ciao"])
def test_thanks_and_sign_offs_in_other_words(line: str) -> None:
    assert is_thanks(line, LEX, WORDS.chat, WORDS.naming)


def test_a_route_beside_a_sign_off_is_no_thanks() -> None:
    assert not is_thanks("later, turn left", LEX, WORDS.chat, WORDS.naming)


@pytest.mark.parametrize("line", ["Right. Standing by.", "Job done, cheers.", "ok, roger that"])
def test_a_sign_off_of_work_done_is_courtesy(line: str) -> None:
    assert is_thanks(line, LEX, WORDS.chat, WORDS.naming)
