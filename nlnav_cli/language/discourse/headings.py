"""Headings: "Leaving: turn around and go out. Hallway: turn left. Arrival: the door on the
right." A careful explainer names each part of the route before its colon.

A heading is a short block that opens a sentence and ends at a colon, with no side and no
opening of its own. It says which part of the route follows, never a step: "Hallway:" is
no drive down a hallway, "Leaving:" no second exit. "Left: the second door", "Door 2: yes"
or "Corner one: turn right" keep their words: a side, an opening or a place along the hall
before a colon is content.
"""

from __future__ import annotations

from nlnav_cli.language.clauses.blocks import Sym
from nlnav_cli.language.discourse.asides import SENTENCE_JOINS

_MAX_HEADING = 3  # words: "Step 3", "Final approach"; longer is a sentence before a colon
# a side, an opening, a way, or a place along the hall ("Corner one: turn right") said
_CONTENT = frozenset({"SIDE", "ENTR", "DIR", "BEND", "JUNC", "END"})


def is_heading(join: str, block: list[Sym], next_join: str | None, first: bool) -> bool:
    """The block names the part of the route after its colon, and is no step of its own."""
    opens = join in SENTENCE_JOINS or first
    if not opens or next_join != ":" or not block or len(block) > _MAX_HEADING:
        return False
    return not any(s.cls in _CONTENT for s in block)
