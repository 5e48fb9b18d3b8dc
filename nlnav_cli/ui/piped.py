"""Piped mode: stdin is not a terminal. Each line is echoed as '> line', the reply follows in
plain text (or one JSON object per line with --json); lines run one after another.

Input is read as bytes and each line decoded on its own (``byte_lines``): a bad byte
cannot stop the lines around it, whatever the locale says, and it is shown escaped
(``\\x9b``) rather than sent raw to a terminal. A line has a length cap, so a stream
with no newline (``/dev/zero``) cannot fill the memory.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass
from typing import BinaryIO, TextIO

from nlnav_cli.dialog.reply import Kind, Reply
from nlnav_cli.dialog.session import Session
from nlnav_cli.messages import say
from nlnav_cli.ui.render import json_line, plain_lines, visible

ExtraFn = Callable[[Session, Reply], list[str]]
MAX_LINE_BYTES = 16 * 1024  # far beyond any direction; the session reads only the start anyway
ECHO_BYTES = 200  # of a skipped line, the start shown in the echo


@dataclass(frozen=True)
class TooLong:
    """A line over ``MAX_LINE_BYTES``: skipped, with its start kept for the echo."""

    start: str
    size: int


def decode_line(raw: bytes) -> str:
    """One line as text: UTF-8, with each undecodable byte written as an escape ('\\x9b')."""
    return raw.decode("utf-8", errors="backslashreplace")


def byte_lines(stream: BinaryIO, max_bytes: int = MAX_LINE_BYTES) -> Iterator[str | TooLong]:
    """The stream's lines, decoded one by one; an over-long line becomes a TooLong."""
    while True:
        raw = stream.readline(max_bytes + 1)
        if not raw:
            return
        if len(raw) <= max_bytes or raw.endswith(b"\n"):
            yield decode_line(raw)
            continue
        start = decode_line(raw[:ECHO_BYTES])
        size = len(raw)
        while raw and not raw.endswith(b"\n"):  # skip to the end of the line, bounded memory
            raw = stream.readline(1 << 16)
            size += len(raw)
        yield TooLong(start, size)


def block_for(session: Session, line: str, reply: Reply, extra: ExtraFn | None = None) -> list[str]:
    """The echo and the reply lines for one input, as transcripts store them."""
    return [
        f"> {visible(line)}".rstrip(),
        *plain_lines(reply, extra(session, reply) if extra else None),
    ]


def run_lines(
    session: Session,
    lines: Iterable[str | TooLong],
    out: TextIO,
    *,
    json_mode: bool = False,
    extra: ExtraFn | None = None,
    should_end: Callable[[], bool] = lambda: False,
) -> int:
    """Feed ``lines`` through the session; stops at :quit, at the end, or when asked to end."""
    for raw in lines:
        if isinstance(raw, TooLong):
            line = raw.start
            text = say("files.line_too_long", limit=MAX_LINE_BYTES)
            reply = session.reply(line, Kind.INVALID, text)
        else:
            line = raw.rstrip("\r\n")
            reply = session.handle(line)
        if json_mode:
            out.write(json_line(reply) + "\n")
        else:
            out.write("\n".join(block_for(session, line, reply, extra)) + "\n")
        out.flush()
        if reply.quit or should_end():
            break
    return 0
