"""A known place given another name, wherever the robot is (issue 14, corrections): "The den
is going to be the music room now." The robot stays where it is, the place here is not
named, the new name reaches the old place, and the old name is kept (nothing taught is
lost). On the route-graph rig; sentences written for these tests, none from the eval
corpora."""

from __future__ import annotations

from collections.abc import Iterator

import pytest
from graph_sessions import open_session

from nlnav_cli.dialog.readers.namings.renaming import renamed_in
from nlnav_cli.dialog.session import Session
from nlnav_cli.dialog.words import default_words
from nlnav_cli.language.text.lexicon import load_lexicon

LEX = load_lexicon()
WORDS = default_words()
KNOWN = {"den": "den", "the den": "den", "pantry": "pantry"}


def _renamed(line: str) -> list[tuple[str, str]]:
    found, _ = renamed_in(line, LEX, WORDS.naming, WORDS.renaming, KNOWN.get)
    return found


@pytest.mark.parametrize(
    ("line", "found"),
    [
        ("The den is going to be the music room now.", [("den", "music room")]),
        ("ok so the pantry's the larder from now on", [("pantry", "larder")]),
        ("Rename the den to the snug.", [("den", "snug")]),
        ("The den will be called the games room.", [("den", "games room")]),
        (
            "Change of plan: the den is the library now, so call it the library instead.",
            [("den", "library")],
        ),
    ],
)
def test_a_known_place_given_a_new_name(line: str, found: list[tuple[str, str]]) -> None:
    assert _renamed(line) == found


@pytest.mark.parametrize(
    "line",
    [
        "The den is the first door on the left now.",  # a route, not a name
        "The den is next to the pantry.",  # where it is
        "The den is lovely.",  # no change said
        "This room is the music room now.",  # the place here: a naming, not a renaming
        "The attic is now the gym.",  # not a known place
    ],
)
def test_what_renames_nothing(line: str) -> None:
    assert _renamed(line) == []


@pytest.fixture
def two_rooms() -> Iterator[Session]:
    """At room A, named the study, with room B known as the den."""
    with open_session("house", "in_B") as s:
        s.handle("This room is the den.")
        s.handle("Leave, turn right, and go into the first door on your right.")
        s.handle("This is the study.")
        assert s.truth()["region"] == "A"
        yield s


def test_a_renaming_stays_and_the_new_name_reaches_the_old_place(two_rooms: Session) -> None:
    s = two_rooms
    reply = s.handle("Hmm, new idea. The den is going to be the music room now.")
    assert reply.question is None and not reply.rcl, reply.reply
    assert "music room" in reply.reply
    assert s.truth()["region"] == "A"
    assert s.handle("Go to the music room.").question is None
    assert s.truth()["region"] == "B"
    s.handle("Go to the study.")
    assert s.handle("Go to the den.").question is None  # the old name is kept
    assert s.truth()["region"] == "B"
    assert not s.internal_errors


def test_a_renaming_then_a_going_does_both(two_rooms: Session) -> None:
    s = two_rooms
    s.handle("Go to the den.")
    reply = s.handle("And the study is the office from now on. Go to the office.")
    assert reply.question is None, reply.reply
    assert s.truth()["region"] == "A"
    assert "office" in s.kb.names() and "study" in s.kb.names()
