"""A place the robot does not know, said together with the way there.

A person who sends the robot somewhere new often gives the way in the same breath: "Could
you take these forms to the post room? Out of here, left, and it's the second door on
your right." or "Take the keys to the workshop, it's the third door on the left." The
robot need not ask where the place is: it drives the way and remembers the place at its
end. Two shapes are read here:

- the parser already read the way and the place's name at its end (steps, then
  save_location of the place); a reader that hears only "take this to the place" must not
  throw the way away (``keeps_way``);
- the go-to said first, in a sentence of its own, then the way in the sentences after it
  (``way_after_going``). The way must end somewhere (a door or an opening counted, a
  junction crossed): "go to the lab. wait there" gives no way, and the robot asks.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import replace

from nlnav_cli.dialog.readers.shape.places import PLACE_COMMANDS
from nlnav_cli.language.clauses.frame import Frame
from nlnav_cli.language.parse_result import ParseResult
from nlnav_cli.rcl import Command

_SENTENCE_END = re.compile(r"(?<=[.?!;])\s+")


def keeps_way(
    parsed: ParseResult, place: str, same: Callable[[str, str], bool], arrivals: frozenset[str]
) -> bool:
    """``parsed`` drives a way that ends at a place (a door counted, ...) and then saves
    ``place`` (or a name of it): the line gave the way there, so a reading of it as only a
    go-to of ``place`` loses nothing it needs. A step alone ("we're going for a walk" read
    as a move) is no way."""
    rcl = parsed.rcl
    saves = [k for k, c in enumerate(rcl) if c.name == "save_location" and same(str(c.arg), place)]
    if not saves or any(c.name == "go_to_location" for c in rcl):
        return False
    return any(c.name in arrivals for c in rcl[: saves[-1]])


def way_after_going(
    text: str,
    parsed: ParseResult,
    is_known: Callable[[str], bool],
    same: Callable[[str, str], bool],
    arrivals: frozenset[str],
    reparse: Callable[[str], ParseResult],
) -> tuple[ParseResult, str] | None:
    """The parse of the way, with the place saved at its end, for a line that first sends
    the robot to a place it does not know and then, in later sentences, says how to get
    there; else None."""
    rcl = parsed.rcl
    if len(rcl) < 2 or rcl[0].name != "go_to_location" or is_known(str(rcl[0].arg)):
        return None
    place = str(rcl[0].arg)
    if any(c.name == "go_to_location" for c in rcl[1:]):
        return None
    sentences = [s for s in _SENTENCE_END.split(text.strip()) if s]
    for k in range(1, len(sentences)):
        head = reparse(" ".join(sentences[:k]))
        if [c.name for c in head.rcl] != ["go_to_location"] or str(head.rcl[0].arg) != place:
            continue
        rest_text = " ".join(sentences[k:])
        way = reparse(rest_text)
        steps = tuple(c for c in way.rcl if c.name not in PLACE_COMMANDS)
        if not way.understood or way.unknown or not steps:
            return None
        names = [str(c.arg) for c in way.rcl if c.name in PLACE_COMMANDS]
        if not all(same(name, place) for name in names):
            return None  # another place said on the way: the parser's reading stands
        if not any(c.name in arrivals for c in steps):
            return None  # "Go to the lab. Wait there.": no way there said
        frame = Frame("save", destination=place, words=tuple(place.split()))
        saved = replace(
            way,
            rcl=(*steps, Command("save_location", place)),
            frames=(*way.frames, frame),
        )
        return saved, rest_text
    return None
