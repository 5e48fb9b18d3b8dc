"""A question about where the robot is, said inside a longer question ("could you let me
know where you are just now?"): answered as :where; a question with a step in it is not.
Sentences written for these tests, none from the eval corpora."""

from __future__ import annotations

import pytest

from nlnav_cli.dialog.words import default_words, meta_of

WORDS = default_words()


@pytest.mark.parametrize(
    "line",
    [
        "Could you let me know where you are just now?",
        "Sorry to bother you, but can you say where you are at this moment?",
    ],
)
def test_where_asked_inside_a_question(line: str) -> None:
    assert meta_of(line, WORDS) == "where"


@pytest.mark.parametrize(
    "line",
    [
        "Could you let me know where you are, then turn left?",
        "Can you tell me where you are in the second room?",
        "I know where you are.",  # no question
    ],
)
def test_no_where_beside_a_step_or_without_a_question(line: str) -> None:
    assert meta_of(line, WORDS) is None
