"""A name for the place here said before a going: both are kept, whatever reads the line.

"This is my kitchen. Now bring the spoon to the dining room.": the parser reads a save
and a going; the errand reader then reads the line as only the going (it is an errand),
and the kitchen would be lost; the naming reader reads it as only a name, and the errand
would be lost. A person hears both: the name is for where the robot stands now, said
first, and the going comes after it.
"""

from __future__ import annotations

from dataclasses import replace

from nlnav_cli.language.parse_result import ParseResult
from nlnav_cli.rcl import Command


def names_said_first(parsed: ParseResult) -> tuple[Command, ...]:
    """The saves that lead the parse's queue, before anything is driven or gone to."""
    out: list[Command] = []
    for c in parsed.rcl:
        if c.name != "save_location":
            break
        out.append(c)
    return tuple(out) if len(out) < len(parsed.rcl) else ()


def with_names_kept(as_read: ParseResult, parsed: ParseResult) -> ParseResult:
    """``parsed`` (a reader's rewriting of ``as_read``) with the names ``as_read`` said
    first put back before its queue, when the reader dropped them and still goes."""
    first = names_said_first(as_read)
    if not first or parsed is as_read or not parsed.rcl:
        return parsed
    if all(c.name == "save_location" for c in parsed.rcl):
        return _with_goings_kept(as_read, parsed)  # a naming reader read only the names
    if parsed.rcl[0].name != "go_to_location":
        return parsed  # only a going is read after a name ("...; now back to the den")
    return replace(parsed, rcl=(*first, *parsed.rcl))


def _with_goings_kept(as_read: ParseResult, named: ParseResult) -> ParseResult:
    """A naming's saves and then the goings ``as_read`` says after its names, when those
    are all it says ("this is the den. now take the mug to the attic")."""
    first = names_said_first(as_read)
    after = as_read.rcl[len(first) :]
    if not after or any(c.name != "go_to_location" for c in after):
        return named
    names = {str(c.arg) for c in named.rcl}
    goings = tuple(c for c in after if str(c.arg) not in names)
    return replace(named, rcl=(*named.rcl, *goings)) if goings else named
