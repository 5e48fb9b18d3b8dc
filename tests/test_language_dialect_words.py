"""Route words of regional Englishes and pidgins, read as the standard word (lexicon
``dialect_spellings``): northern English and Scots ("reyt", "gan", "tak", "neist", "nae"),
Caribbean "doh", Melanesian pidgin ("tanem raet", "doa", "kasem kona"); an elided
article typed apart from its noun ("t' corridor"); "een" that is "one" after a
determiner and "in" elsewhere; "wi nae door" as no door, "not door on left" a negation."""

from __future__ import annotations

import pytest
from parsed_text import rcl_of as _rcl
from parsed_text import words_of as _words


@pytest.mark.parametrize(
    ("text", "words"),
    [("gu up t' passage", "go up the passage"),
     ("the neist een on yer richt", "the next one on your right"),
     ("go een", "go in"),
     ("een o them", "one o them"),
     ("a wide gap wi nae door", "a wide gap wi no door"),
     ("not door on left", "not door on left"),
     ("do not turn", "do not turn"),
     ("tanem raet long kona", "turn right long corner")],
)  # fmt: skip
def test_dialect_words_are_read_as_the_standard_word(text: str, words: str) -> None:
    assert _words(text) == words


@pytest.mark.parametrize(
    ("text", "standard"),
    [("Gan alang t' corridor an' tak t' third door on thi reyt.",
      "Go along the corridor and take the third door on your right."),
     ("Ging doon the hall. Nae the first door on yer left, the neist een.",
      "Go down the hall. Not the first door on your left, the next one."),
     ("Gu to t' end, then reet, an it's t' first door on thi left. Nur t' one on t' reyt.",
      "Go to the end, then right, and it's the first door on your left. Not the one on the right."),
     ("Turn left at the end, first door pon yuh right. Doh go in de one on de left.",
      "Turn left at the end, first door on your right. Don't go in the one on the left."),
     ("Tanem raet. Go stret kasem kona, tanem lef.",
      "Turn right. Go straight to the corner, turn left."),
     ("Tek di second door pon yuh lef. Di one afta dat, no go deh.",
      "Take the second door on your left. The one after that, don't go there.")],
)  # fmt: skip
def test_directions_in_dialect_mean_what_the_standard_words_do(text: str, standard: str) -> None:
    assert _rcl(text) == _rcl(standard)
    assert _rcl(text)  # and they give a route


def test_the_dialect_route_is_the_one_said() -> None:
    text = "Gu to t' end, then reet, an it's t' first door on thi left. Nur t' one on t' reyt."
    assert _rcl(text) == [
        ["down_hall_turn", "right"],
        ["count_doors_left", 1],
    ]
