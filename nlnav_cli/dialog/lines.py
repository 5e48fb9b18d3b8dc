"""What one line is before it is read as directions: empty, too long, a meta-command, or
a yes/no answer to the question the robot is waiting on."""

from __future__ import annotations

from typing import TYPE_CHECKING

from nlnav_cli.dialog import meta
from nlnav_cli.dialog.directions import directions
from nlnav_cli.dialog.pending import AwaitingConfirm, AwaitingPlace
from nlnav_cli.dialog.reply import Kind, Plan, Reply
from nlnav_cli.dialog.robot.driving import drive_plan
from nlnav_cli.dialog.words import Answer, answer_of, clean_line
from nlnav_cli.messages import say

if TYPE_CHECKING:
    from nlnav_cli.dialog.session import Session


def plan_line(session: Session, line: str) -> Plan:
    """The plan for one line, whatever it is."""
    text = clean_line(line)
    words = session.words
    if not text:
        return Plan(_empty(session, line))
    if len(text) > words.max_line_chars:
        msg = say("chat.too_long", length=len(text), limit=words.max_line_chars)
        return Plan(session.reply(line, Kind.INVALID, msg, question=msg))
    name, body = session.meta_parts(text)
    if name is not None:
        session.arrived = False
        return _as_plan(meta.run_meta(session, line, body))
    pending = session.pending
    answer = answer_of(text, words)
    if isinstance(pending, AwaitingConfirm) and answer is not None:
        session.pending = AwaitingPlace(pending.place) if pending.place else None
        if answer is Answer.YES:
            return drive_plan(session, line, pending.queue, pending.place, kind=Kind.ANSWER)
        msg = f"{say('chat.not_going')} {say('chat.where_next')}"
        return Plan(session.reply(line, Kind.ANSWER, msg, question=say("chat.where_next")))
    if isinstance(pending, AwaitingPlace) and answer is Answer.NO:
        session.pending = None
        msg = say("chat.dropped_question", place=session.place_phrase(pending.place))
        return Plan(session.reply(line, Kind.ANSWER, msg))
    if isinstance(pending, AwaitingPlace) and answer is Answer.YES:
        q = say("chat.ask_how")
        return Plan(session.reply(line, Kind.ANSWER, q, question=q))
    if isinstance(pending, AwaitingConfirm):
        session.pending = AwaitingPlace(pending.place) if pending.place else None
    return directions(session, line, text)


def _empty(session: Session, line: str) -> Reply:
    pending = session.pending
    if isinstance(pending, AwaitingConfirm):
        q = say("chat.ask_go_ahead")
        return session.reply(line, Kind.EMPTY, f"{say('chat.answer_yes_no')} {q}", question=q)
    if isinstance(pending, AwaitingPlace):
        q = say("chat.ask_how")
        place = session.place_phrase(pending.place)
        return session.reply(
            line, Kind.EMPTY, f"{say('chat.still_asking', place=place)} {q}", question=q
        )
    return session.reply(line, Kind.EMPTY, say("chat.empty"))


def _as_plan(result: Reply | Plan) -> Plan:
    return result if isinstance(result, Plan) else Plan(result)
