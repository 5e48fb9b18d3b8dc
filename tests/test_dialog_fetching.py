"""A thing to fetch said with where it is: a going to that place, asked about when the
robot does not know it (readers/goings/fetching.py); "left" of leaving a thing behind is
no turn. Sentences written for these tests, none from the eval corpora."""

from __future__ import annotations

import pytest
from graph_sessions import rcl_pairs

from nlnav_cli.dialog.readers.goings.fetching import fetch_line
from nlnav_cli.dialog.words import default_words
from nlnav_cli.language.text.lexicon import load_lexicon

LEX = load_lexicon()
W = default_words()


@pytest.mark.parametrize(
    ("line", "place"),
    [
        ("Oh dear, I left my purse in the conservatory. Could you fetch it?", "conservatory"),
        ("grab me my slippers theyre in the utility room", "utility room"),
        ("My notebook is in the back office, would you go and have a look?", "back office"),
        ("get my torch, it's on the shelf in the garage", "garage"),
    ],
)
def test_fetched_from_where_it_is(line: str, place: str) -> None:
    assert fetch_line(line, LEX, W.errands, W.naming) == f"go to the {place}"


@pytest.mark.parametrize(
    "line",
    [
        "I left my purse in the conservatory, then turn left",  # a route beside it
        "go in the conservatory and fetch it",  # a step into it, nothing said to be there
        "I left my purse in the third room on the right, fetch it",  # the way, no name
        "My notebook is in the garage.",  # nothing asked
    ],
)
def test_not_a_fetch(line: str) -> None:
    assert fetch_line(line, LEX, W.errands, W.naming) is None


def test_house_chat_asks_the_way_to_where_it_is(house_chat) -> None:
    reply = house_chat.handle("Oh dear, I left my purse in the conservatory. Could you fetch it?")
    assert rcl_pairs(reply) == [("go_to_location", "conservatory")]
    assert reply.question is not None
    reply = house_chat.handle("up the hall, it's the first door on the left")
    assert ("save_location", "conservatory") in rcl_pairs(reply)
    assert house_chat.rig.truth()["region"] == "A"
