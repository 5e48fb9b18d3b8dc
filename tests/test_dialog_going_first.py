"""An ordinal after the known place gone to, closing its clause, says when, not which
door: "back to the den first, I forgot my phone" goes to the den (readers/goings/
going.py). A count before what it counts ("the den first door") stays a count.
Sentences written for these tests, none from the eval corpora."""

from __future__ import annotations

import pytest
from graph_sessions import rcl_pairs

from nlnav_cli.dialog.readers.goings.going import going_to
from nlnav_cli.dialog.session import Session
from nlnav_cli.dialog.words import default_words
from nlnav_cli.language.text.lexicon import load_lexicon

LEX = load_lexicon()
GW = default_words().going
KNOWN = {"start": "start", "den": "den"}


@pytest.mark.parametrize(
    "line",
    [
        "back to the den first, I forgot my phone",
        "Go to the den first.",
        "now back to the den first, the kettle is on",
    ],
)
def test_first_after_the_place_says_when(line: str) -> None:
    assert going_to(line, LEX, GW, KNOWN.get) == "den"


@pytest.mark.parametrize(
    "line",
    ["go to the den first door on the left", "back to the den first then left"],
)
def test_a_count_or_a_step_stays(line: str) -> None:
    assert going_to(line, LEX, GW, KNOWN.get) is None


def test_the_robot_goes_there_first(house_chat: Session) -> None:
    house_chat.handle("this is the den")
    house_chat.handle("go up the hall")
    reply = house_chat.handle("Actually, back to the den first, we left the lamp on.")
    assert rcl_pairs(reply) == [("go_to_location", "den")]
    assert reply.question is None
