"""A parse rewritten to say only what a dialog reader found the line to be: a naming, a
go-to of a known place, or chat. Nothing else in it is done or asked."""

from __future__ import annotations

from dataclasses import replace

from nlnav_cli.dialog.readers.namings.naming import Naming
from nlnav_cli.language.clauses.frame import Frame
from nlnav_cli.language.parse_result import ParseResult
from nlnav_cli.rcl import Command


def naming_parse(parsed: ParseResult, naming: Naming) -> ParseResult:
    """The parse of a naming line: its names saved, nothing else done or asked."""
    frames = tuple(Frame("save", destination=n, words=tuple(n.split())) for n in naming.names)
    return _only(parsed, frames, tuple(Command("save_location", n) for n in naming.names))


def going_parse(parsed: ParseResult, place: str) -> ParseResult:
    """The parse of a line that only sends the robot to a known place (readers/goings/going.py)."""
    frame = Frame("goto", destination=place, words=tuple(place.split()))
    return _only(parsed, (frame,), (Command("go_to_location", place),))


def chat_parse(parsed: ParseResult) -> ParseResult:
    """The parse of a line that is only chat ("That's plenty for today."): nothing to do."""
    return replace(_only(parsed, (), ()), small_talk=True)


def courtesy_parse(parsed: ParseResult) -> ParseResult:
    """The parse of a line of thanks that the parser read a step into ("Thank you, young
    fellow."): nothing to do, answered as thanks."""
    return replace(_only(parsed, (), ()), courtesy=True)


def _only(parsed: ParseResult, frames: tuple[Frame, ...], rcl: tuple[Command, ...]) -> ParseResult:
    """``parsed`` saying these frames and this queue and nothing else: no question, no aside."""
    return replace(
        parsed,
        frames=frames,
        rcl=rcl,
        understood=True,
        unknown=(),
        notes=(),
        courtesy=False,
        persons=(),
        landmarks=(),
        small_talk=False,
    )
