"""A route said twice: a long version and a short one marked as such.

Explainers give the route in full and then again in short ("... So: out, right, first
door on the left."), or lead with the short version ("TL;DR: end of the hall, left.
Details: ..."), or describe the place before a "So:" that gives the route. Read as one
text, the two versions become one route driven twice. This module finds the version a
marker announces as the summary (the marks are data: ``summary_marks``, ``long_marks``
and ``aside_marks`` in the lexicon) and splits it from the rest; ``prefers_summary``
decides which reading stands.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache

from nlnav_cli.rcl import Command

_SENTENCE_END = re.compile(r"[.!?\n]+(?=\s|$)")


@dataclass(frozen=True)
class Versions:
    """The text cut in two: the marked summary and everything else."""

    summary: str
    rest: str


@lru_cache(maxsize=8)
def _mark_pattern(marks: tuple[str, ...]) -> re.Pattern[str]:
    """A mark at a text or clause start, ended by a colon or dash; a mark of several words
    ("in short", "long story short") may also end in a comma ("so" alone may not: "so,
    turn left" is a plain connective)."""
    words = sorted(marks, key=len, reverse=True)
    multi = "|".join(re.escape(m) for m in words if " " in m or ";" in m)
    single = "|".join(re.escape(m) for m in words)
    parts = [rf"(?P<m>{single})\s*[:\u2014\u2013-]"]
    if multi:
        parts.append(rf"(?P<c>{multi})\s*,")
    return re.compile(rf"(?i)(?:^|(?<=[\s.;,!?(]))(?:{'|'.join(parts)})\s*")


def route_versions(
    text: str, summary_marks: tuple[str, ...], end_marks: tuple[str, ...]
) -> Versions | None:
    """The summary a mark announces, and the text without it; ``None`` without a mark.

    The summary runs from its mark to the next mark of any kind (``end_marks``: "Details:",
    "Edit:"); a summary that opens the text ("TL;DR: ...") runs to the end of its first
    sentence unless a mark ends it sooner, because the long version follows unmarked."""
    found = _mark_pattern(summary_marks).search(text)
    if found is None:
        return None
    start, body = found.start(), found.end()
    stop = len(text)
    later = _mark_pattern(tuple(summary_marks) + tuple(end_marks)).search(text, body)
    if later is not None:
        stop = later.start()
    if not text[:start].strip(" \t\n.,;:-"):  # the summary leads: one sentence long
        end = _SENTENCE_END.search(text, body, stop)
        if end is not None:
            stop = end.end()
    summary = text[body:stop].strip()
    rest = (text[:start] + " " + text[stop:]).strip()
    if not summary:
        return None
    return Versions(summary=summary, rest=rest)


def prefers_summary(
    summary: tuple[Command, ...], summary_ok: bool, rest: tuple[Command, ...], rest_ok: bool
) -> bool:
    """Whether the short version is the route to drive.

    The speaker wrote the short version to be the route, so it stands whenever it reads as
    one: understood, and either a route of two steps or more, or no shorter than the long
    reading. A lone step after a long route ("In short: right-hand door out, right, past two
    doors, ...", of which only one step was understood) restates only part of it, and then
    the whole text is read as before."""
    if not summary or not summary_ok:
        return False
    return len(summary) >= 2 or len(rest) <= 1 or not rest_ok
