"""Words shouted at someone else in the middle of the directions.

A parent typing with children about: "go left - NO PUT THAT DOWN - then the second
door". A run of capitals between dashes (or from a dash to the sentence's end), in text
otherwise typed in lower case, is said to someone in the room, not to the robot. One or
two capitals ("- NOT the first -", "go LEFT") are emphasis and stay; a text typed all in
capitals has nothing to set the run apart and stays whole.
"""

from __future__ import annotations

import re

_DASH = r"[-\u2013\u2014]+"
_CAPS_WORD = r"[A-Z][A-Z'!?,]*"
_SHOUT = re.compile(
    rf"(?:^|\s){_DASH}\s*((?:{_CAPS_WORD}\s+){{2,}}{_CAPS_WORD})\s*(?:{_DASH}(?=\s|$)|(?=[.!?]|$))"
)
_LOWER_SHARE = 0.6  # of the letters outside the shouting: the text is typed in lower case


def without_shouting(text: str) -> str:
    """The text with shouted asides taken out (a comma keeps the clauses either side apart)."""
    spans = list(_SHOUT.finditer(text))
    if not spans:
        return text
    rest = _SHOUT.sub(" ", text)
    letters = [c for c in rest if c.isalpha()]
    if not letters or sum(c.islower() for c in letters) < _LOWER_SHARE * len(letters):
        return text
    return _SHOUT.sub(" , ", text)
