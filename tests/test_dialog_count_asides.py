"""A sentence whose only route word is a count of something that is no opening ("First week
on the job.", "Third time lucky!", "Right, second task of the morning.") asks nothing: the
parser would ask which side the count is on, but no opening is counted (issue 14, classes
1 and 2). A count of "one" ("sorry, it's the first one.") restates the way that follows
and is set aside only where that way enters the same count. On the route-graph rig;
sentences written for these tests, none from the eval corpora."""

from __future__ import annotations

import pytest
from graph_sessions import open_session

from nlnav_cli.dialog.readers.talk.asides import without_count_asides
from nlnav_cli.dialog.words import default_words
from nlnav_cli.language.parser import parse
from nlnav_cli.language.text.lexicon import load_lexicon

LEX = load_lexicon()
NAMING = default_words().naming


def _rest(line: str) -> str | None:
    found = without_count_asides(line, parse(line), LEX, NAMING, parse)
    return None if found is None else found[1]


@pytest.mark.parametrize(
    ("line", "rest"),
    [
        (
            "First week on the job. Go up the hall and into the first door on the left.",
            "Go up the hall and into the first door on the left.",
        ),
        ("Third time lucky! Call this room the pantry.", "Call this room the pantry."),
        (
            "Oops, my mistake, it's the second one. Go up the hall, second door on the left.",
            "Go up the hall, second door on the left.",
        ),
    ],
)
def test_a_count_of_no_opening_is_set_aside(line: str, rest: str) -> None:
    assert _rest(line) == rest


@pytest.mark.parametrize(
    "line",
    [
        "Go up the hall. It's the second one.",  # the count the way needs: asked
        "Oops, it's the third one. Go up the hall, second door on the left.",  # not restated
        "Take the second. Then the first on the left.",  # a count of openings
    ],
)
def test_a_count_the_way_needs_is_kept(line: str) -> None:
    assert _rest(line) is None


def test_a_naming_after_a_count_aside_asks_nothing() -> None:
    with open_session("house", "start") as s:
        reply = s.handle("Right, second task of the morning! Call this spot the porch.")
        assert reply.question is None, reply.reply
        assert "porch" in s.kb.names()
        assert s.truth()["region"] == "entrance"
        assert not s.internal_errors
