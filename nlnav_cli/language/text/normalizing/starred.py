"""A word typed again with a star to correct a slip: "turn lest *left", "turn tight. *right".

Texters fix a word they mistyped by sending it again behind an asterisk, the star touching
the word ("*left"; a star and a space is a bullet). The starred word replaces the word it
fixes, the nearest one before it that is spelt like it (a letter or two off); read as it
was typed, the slip stays ("lest") or is a word of its own ("tight"), and the fix is read
as a second step.
"""

from __future__ import annotations

import re
from difflib import SequenceMatcher

_FIX = re.compile(r"(?:(?<=\s)|(?<=^)|(?<=[.,;!?]))\*([^\W\d_]+)\b(?!\*)")  # "*left", not "*left*"
_WORD = re.compile(r"[^\W\d_]+")
_CLOSED = re.compile(r"\w\*")  # a star closing what one opened: emphasis, no fix
_REACH = 5  # words back: the slip is in the message just sent
_ALIKE = 0.6  # "lest"/"left" 0.75, "tight"/"right" 0.8, "left"/"right" 0.44


def starred_fixes(text: str) -> str:
    """The text with each starred fix put in place of the slip it fixes."""
    while (m := _FIX.search(text)) is not None:
        fix = m[1]
        line_end = text.find("\n", m.end()) % (len(text) + 1)
        words = list(_WORD.finditer(text, 0, m.start()))[-_REACH:]
        same = [w for w in words[-1:] if w[0].lower() == fix.lower()]  # "left *left": said
        slips = [w for w in reversed(words) if w[0].lower() != fix.lower() and _alike(w[0], fix)]
        slip = (same or slips or [None])[0]
        if slip is None or _CLOSED.search(text, m.end(), line_end):  # "*fwd to corner*"
            text = text[: m.start()] + fix + text[m.end() :]  # nothing it fixes: the word
            continue
            text = text[: m.start()] + fix + text[m.end() :]  # nothing it fixes: the word
            continue
        between = text[slip.end() : m.start()].rstrip(" .,;")  # "tight. *right": its stop
        text = text[: slip.start()] + fix + between + text[m.end() :]
    return text


def _alike(word: str, fix: str) -> bool:
    return SequenceMatcher(None, word.lower(), fix.lower()).ratio() >= _ALIKE
