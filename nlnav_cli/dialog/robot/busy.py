"""Lines typed while the robot drives, answered from the front end's own thread.

stop (or "no", "wait") stops the robot; quit stops it and leaves; read-only
meta-commands (:where, :places, :map, :help) answer from a snapshot, never
touching the simulator; other meta-commands are refused with a reason; new
directions are queued (the front end runs them in turn, and drops them when the
run stops or fails).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from nlnav_cli.dialog import meta
from nlnav_cli.dialog.reply import Kind, Plan, Reply
from nlnav_cli.dialog.words import Answer, answer_of, clean_line, is_stop
from nlnav_cli.messages import say

if TYPE_CHECKING:
    from nlnav_cli.dialog.session import Session


def during_run(session: Session, line: str) -> Reply:
    text = clean_line(line)
    name = session.meta_name(line)
    words = session.words
    if is_stop(text, words) or (name is None and answer_of(text, words) is Answer.NO):
        session.stop()
        return session.reply(line, Kind.BUSY, say("chat.stopping"))
    if name == "quit":
        session.stop()
        return session.reply(line, Kind.BUSY, say("chat.bye"), quit=True)
    if name in meta.READ_ONLY:
        body = text[1:] if text.startswith(":") else name
        answer = meta.run_meta(session, line, body)
        return answer.reply if isinstance(answer, Plan) else answer
    if name is not None:
        return session.reply(line, Kind.BUSY, say("chat.busy_meta", name=name[:30]))
    if not text:
        return session.reply(line, Kind.BUSY, say("chat.busy"))
    return session.reply(line, Kind.BUSY, say("chat.queued"), queued=True)
