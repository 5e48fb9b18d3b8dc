"""Doors counted without the wide opening: "the second door on the left, not counting the
big open waiting area".

For the robot a wide doorless opening into a room is one of the doors it counts
(``count_doors_*``), and most people count it too. A person who says it is *not* to be
counted ("not counting the wide opening", "the big open place, don't count it", "the
second real door") means one more door than they say, since they mention it only when it
lies among the doors before theirs.
"""

from __future__ import annotations

from dataclasses import replace

from nlnav_cli.language.clauses.frame import Frame
from nlnav_cli.language.text.lexicon import Lexicon
from nlnav_cli.rcl import SIDES

_COUNTING = frozenset({"count", "counting", "counted", "counts"})
_NOT = frozenset({"not", "dont", "without", "no"})
_EXCLUDING = frozenset({"excluding", "ignoring", "skipping"})
_REAL = frozenset({"real", "actual", "proper", "normal", "true", "regular"})
_NEAR = 6  # words between the exclusion and the wide opening it is said of


def not_counting_the_wide(frames: list[Frame], words: list[str], lex: Lexicon) -> list[Frame]:
    """The last door counted by number on a side counts one more when the text leaves a
    wide opening out of the count."""
    if not _leaves_out_a_wide_opening(words, lex):
        return frames
    counted = [
        k
        for k, f in enumerate(frames)
        if f.action == "count"
        and f.kind == "door"
        and f.direction in SIDES
        and f.count
        and not f.relative
        and not f.loose
    ]
    if not counted:
        return frames
    out = list(frames)
    k = counted[-1]
    out[k] = replace(out[k], count=(out[k].count or 1) + 1)
    return out


def _leaves_out_a_wide_opening(words: list[str], lex: Lexicon) -> bool:
    wide = [k for k, w in enumerate(words) if w in lex.wide_words or w == "doorless"]
    if not wide:
        return False
    for k, w in enumerate(words):
        excluding = w in _EXCLUDING or (
            w in _COUNTING and bool(_NOT & set(words[max(0, k - 2) : k]))
        )
        if excluding and any(abs(j - k) <= _NEAR for j in wide):
            return True
        if w in _REAL and words[k + 1 : k + 2] and words[k + 1] in lex.door_nouns:
            return True  # "the second real door", with a wide opening said in the text
    return False
