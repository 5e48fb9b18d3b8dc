""" "Right" opening a line as a lead ("Right, this is the den", "right mate, up the hall
...") is no turn; "Right, left, right." and "right at the end" are turns. A greeting
and a comma before a statement beside a naming. Sentences written for these tests, none
from the eval corpora."""

from __future__ import annotations

import pytest

from nlnav_cli.dialog.readers.shape.leads import without_first_lead, without_line_lead
from nlnav_cli.dialog.session import Session
from nlnav_cli.dialog.words import default_words
from nlnav_cli.language.parser import parse

GOING = default_words().going


@pytest.mark.parametrize(
    ("line", "rest"),
    [
        ("Right, pop into the first door on the left.", "pop into the first door on the left."),
        ("right pal, up the hall please", "up the hall please"),
        ("Right then. In you go.", "In you go."),
    ],
)
def test_a_lead_right_is_set_aside(line: str, rest: str) -> None:
    assert without_line_lead(line, GOING) == rest


@pytest.mark.parametrize(
    "line",
    [
        "Right, left, then right again.",
        "right at the end of the hall",
        "right, then the second left",
        "Right.",
    ],
)
def test_a_right_that_is_a_turn_stays(line: str) -> None:
    assert without_line_lead(line, GOING) == line


def test_the_lead_does_not_turn_the_robot(house_chat: Session) -> None:
    r = house_chat.handle("right pal, first door on your left up the hall")
    assert not any(c[0] == "count_right" for c in r.rcl)


def test_a_greeting_and_a_statement_beside_a_naming(house_chat: Session) -> None:
    r = house_chat.handle("Hello robot, I walk slowly so I'll come after you. This is my study.")
    assert [tuple(c) for c in r.rcl] == [("save_location", "study")]


def test_a_lead_after_a_greeting_is_set_aside_but_not_after_a_step() -> None:
    greeted = "Evening all! Right, in through the first door on the left."
    assert without_first_lead(greeted, GOING, parse) == (
        "Evening all! in through the first door on the left."
    )
    stepped = "Walk to the end. Right, then the second door."
    assert without_first_lead(stepped, GOING, parse) == stepped
