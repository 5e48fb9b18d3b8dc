"""A question about how something other than the robot goes is a remark: "How's the
week going? We are swamped here.", "how are the twins doing?". Its going is the week's or
the twins'; the robot is sent nowhere and asks nothing back (readers/talk/chat.py). A
question about the robot's own way ("how do you get to the den?") is not one. Sentences
written for these tests, none from the eval corpora."""

from __future__ import annotations

import pytest

from nlnav_cli.dialog.readers.talk.chat import is_remark
from nlnav_cli.dialog.session import Session
from nlnav_cli.dialog.words import default_words
from nlnav_cli.language.text.lexicon import load_lexicon

LEX = load_lexicon()
W = default_words()


@pytest.mark.parametrize(
    "line",
    [
        "How is your week going? We are swamped here.",
        "how are the twins doing?",
        "So how is the new job going?",
    ],
)
def test_a_question_after_something_else_is_a_remark(line: str) -> None:
    assert is_remark(line, LEX, W.naming, W.chat)


@pytest.mark.parametrize(
    "line",
    [
        "how do you go to the den?",  # the robot's own way, and a place
        "How is your week going",  # no question mark: not asked
        "how are the twins going left?",  # a side in it
    ],
)
def test_no_remark(line: str) -> None:
    assert not is_remark(line, LEX, W.naming, W.chat)


def test_the_robot_answers_without_asking(house_chat: Session) -> None:
    reply = house_chat.handle("How is your week going? We are swamped here.")
    assert reply.question is None
    assert not reply.rcl
