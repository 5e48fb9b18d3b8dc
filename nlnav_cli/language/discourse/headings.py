"""Headings: "Leaving: turn around and go out. Hallway: turn left. Arrival: the door on the
right." A careful explainer names each part of the route before its colon.

A heading is a short block that opens a sentence and ends at a colon, with no side and no
opening of its own. It says which part of the route follows, never a step: "Hallway:" is
no drive down a hallway, "Leaving:" no second exit. "Left: the second door", "Door 2: yes"
or "Corner one: turn right" keep their words: a side, an opening or a place along the hall
before a colon is content. "End:" alone before a door picked by its count ("End: first door
on the right") labels the last part, as "Start:" and "Then:" label theirs.
"""

from __future__ import annotations

from nlnav_cli.language.clauses.blocks import Sym
from nlnav_cli.language.discourse.asides import SENTENCE_JOINS

_MAX_HEADING = 3  # words: "Step 3", "Final approach"; longer is a sentence before a colon
# a side, an opening, a way, or a place along the hall ("Corner one: turn right") said
_CONTENT = frozenset({"SIDE", "ENTR", "DIR", "BEND", "JUNC", "END"})


def is_heading(
    join: str, block: list[Sym], after: tuple[str, list[Sym]] | None, first: bool
) -> bool:
    """The block names the part of the route after its colon, and is no step of its own.

    ``after`` is the next block with its join."""
    opens = join in SENTENCE_JOINS or first
    if not opens or after is None or after[0] != ":" or not block or len(block) > _MAX_HEADING:
        return False
    if len(block) == 1 and block[0].cls == "END" and _names_a_door(after[1]):
        return True  # "Start: ... End: first door on the right": the last part, no hall's end
    return not any(s.cls in _CONTENT for s in block)


_COUNTS = frozenset({"ORD", "NEXT", "LAST", "CARD"})


def _names_a_door(block: list[Sym]) -> bool:
    """ "first door on the right", "the last room": a door picked by its count."""
    classes = {s.cls for s in block}
    return "ENTR" in classes and bool(classes & _COUNTS)
