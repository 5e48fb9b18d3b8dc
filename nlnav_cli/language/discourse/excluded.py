"""Doors counted without the wide opening ("the second door on the left, not counting the
big open waiting area") or past the one at the corner ("the door on your right halfway
down, not the one at the corner").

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
from nlnav_cli.rcl import SIDES, Command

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


def not_the_one_at_the_corner(
    frames: list[Frame], rcl: tuple[Command, ...], words: list[str]
) -> tuple[Command, ...]:
    """ "Turn left at the end; the door on your right halfway down, not the one at the
    corner": turned where the way ends (``down_hall_turn``, ``round_bend``), the door beside
    the corner is the first one the robot counts on the other side, so the door meant, said
    with no number, is the one after it. (Turned on the spot at the end, or into a hallway
    from along the way, the robot counts from past it.)"""
    end = len(rcl)
    while end and rcl[end - 1].name in ("save_location", "stop"):
        end -= 1  # "..., not the one at the corner. Great family room, A."
    if end < 2 or not _excludes_the_corner_one(words):
        return rcl
    last, before = rcl[end - 1], rcl[end - 2]
    counts = [f for f in frames if f.action == "count"]
    said_one = bool(counts) and (counts[-1].loose or counts[-1].relative)
    one = last.name.startswith("count_") and last.arg == 1 and "_halls_" not in last.name
    if said_one and one and before.name in ("down_hall_turn", "round_bend"):
        return (*rcl[: end - 1], Command(last.name, 2), *rcl[end:])
    return rcl


def _excludes_the_corner_one(words: list[str]) -> bool:
    for k, w in enumerate(words):
        if w not in _NOT:
            continue
        near = words[k + 1 : k + 8]
        if "." in near:
            near = near[: near.index(".")]
        if _CORNER & set(near) and {"one", "door", "room"} & set(near):
            return True
    return False


_CORNER = frozenset({"corner", "top"})
