"""A going to a known place said with how to go: a direction just before "to" ("back
down to the den"), "the front" said of where the robot started, a clause led by a
negation ("don't dawdle", "do not slow down"), a going said with pauses. None of it is a
step (readers/goings/going.py). Sentences written for these tests, none from the eval
corpora."""

from __future__ import annotations

import pytest
from graph_sessions import rcl_pairs

from nlnav_cli.dialog.readers.goings.going import going_to
from nlnav_cli.dialog.words import default_words
from nlnav_cli.language.text.lexicon import load_lexicon

LEX = load_lexicon()
GW = default_words().going
KNOWN = {"start": "start", "den": "den"}


@pytest.mark.parametrize(
    ("line", "place"),
    [
        ("ok, back over to the den now", "den"),
        ("and back up to the front where you started, lovely work today", "start"),
        ("Right away back to the den, and don't slow down!", "den"),
        ("back to where we began, never stop on the way", "start"),
        ("um... go back... to the den... please", "den"),
    ],
)
def test_a_going_said_with_how(line: str, place: str) -> None:
    assert going_to(line, LEX, GW, KNOWN.get) == place


@pytest.mark.parametrize(
    "line",
    [
        "go back down the hall to the den",  # the hall said: a way
        "back to the den, then turn left",  # a step after it
        "go to the front",  # "front" alone is no place
    ],
)
def test_not_only_a_going(line: str) -> None:
    assert going_to(line, LEX, GW, KNOWN.get) is None


def test_house_chat_goes_back_without_a_step(house_chat) -> None:
    house_chat.handle("go up the hall and into the first door on the left")
    reply = house_chat.handle("Now back to where you started, and don't dawdle!")
    assert rcl_pairs(reply) == [("go_to_location", "start")]
    assert house_chat.rig.truth()["region"] == "entrance"
