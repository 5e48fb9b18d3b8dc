"""Piped mode: stdin is not a terminal. Each line is echoed as '> line', the reply follows in
plain text (or one JSON object per line with --json); lines run one after another."""

from __future__ import annotations

from collections.abc import Callable, Iterable
from typing import TextIO

from nlnav_cli.dialog.reply import Reply
from nlnav_cli.dialog.session import Session
from nlnav_cli.ui.render import json_line, plain_lines, visible

ExtraFn = Callable[[Session, Reply], list[str]]


def block_for(session: Session, line: str, reply: Reply, extra: ExtraFn | None = None) -> list[str]:
    """The echo and the reply lines for one input, as transcripts store them."""
    return [
        f"> {visible(line)}".rstrip(),
        *plain_lines(reply, extra(session, reply) if extra else None),
    ]


def run_lines(
    session: Session,
    lines: Iterable[str],
    out: TextIO,
    *,
    json_mode: bool = False,
    extra: ExtraFn | None = None,
    should_end: Callable[[], bool] = lambda: False,
) -> int:
    """Feed ``lines`` through the session; stops at :quit, at the end, or when asked to end."""
    for raw in lines:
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
