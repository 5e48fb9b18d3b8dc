"""'Go to him' after a line names one person with a title ("I'm here to see Dr Osei. Can
you go to her?"): the errand is to that person, and the robot asks where they are.
Sentences written for these tests, none from the eval corpora."""

from __future__ import annotations

import pytest

from nlnav_cli.dialog.readers.goings.errands import errand_line
from nlnav_cli.dialog.session import Session
from nlnav_cli.dialog.words import default_words
from nlnav_cli.language.text.lexicon import load_lexicon

LEX = load_lexicon()
WORDS = default_words()


@pytest.mark.parametrize(
    ("line", "errand"),
    [
        ("I'm here to see Mrs Okonkwo. Could you go to her?", "take this to Mrs Okonkwo"),
        ("We booked a slot with Dr. Haas. Go to him please.", "take this to Dr Haas"),
    ],
)
def test_go_to_him_means_the_titled_person_named_before(line: str, errand: str) -> None:
    assert errand_line(line, LEX, WORDS.errands, WORDS.naming) == errand


@pytest.mark.parametrize(
    "line",
    [
        "Mr Ito and Mrs Sato are waiting. Go to her.",  # two people: which one?
        "Please go to him.",  # nobody named
    ],
)
def test_no_single_titled_person_is_no_errand(line: str) -> None:
    assert errand_line(line, LEX, WORDS.errands, WORDS.naming) is None


def test_going_to_the_person_named_asks_where_they_are(office_chat: Session) -> None:
    reply = office_chat.handle("Good morning. I'm here to see Mr Brandt. Could you go to him?")
    assert reply.question is not None and "Brandt" in reply.reply, reply.reply
    assert reply.truth["region"] == "corridor"
