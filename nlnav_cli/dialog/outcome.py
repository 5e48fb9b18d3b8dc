"""Wording the dialog's answers: not understood, partly understood, and how a run ended."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from nlnav_cli.control.contracts import Failure, RobotState, RunResult
from nlnav_cli.dialog.pending import AwaitingPlace
from nlnav_cli.dialog.places.kb import place_key
from nlnav_cli.dialog.words import opening_noun, quote_words
from nlnav_cli.messages import say
from nlnav_cli.rcl import Command

if TYPE_CHECKING:
    from nlnav_cli.dialog.session import Session


def _notes(parsed: Any) -> list[str]:
    """The parser's own explanations ("In 'turn' I don't know which side...")."""
    return [str(n) for n in getattr(parsed, "notes", ()) if str(n).strip()][:3]


def not_understood(session: Session, parsed: Any) -> dict[str, Any]:
    """'Sorry, I didn't understand 'moonwalk'. Could you say it another way?'"""
    words = quote_words(tuple(parsed.unknown), session.words)
    parts = [say("chat.sorry_words", words=words)] if words else []
    parts += _notes(parsed)
    question = say("chat.another_way")
    return {
        "reply": " ".join([*(parts or [say("chat.sorry_plain")]), question]),
        "question": question,
    }


def confirm(session: Session, parsed: Any, plan: str) -> dict[str, Any]:
    """'I understood: take the 2nd left. I didn't understand 'ignore'. Shall I go ahead?'"""
    parts = [say("chat.understood", plan=plan)]
    words = quote_words(tuple(parsed.unknown), session.words)
    if words:
        parts.append(say("chat.partly", words=words))
    parts += _notes(parsed)
    question = say("chat.ask_go_ahead")
    parts.append(question)
    return {"reply": " ".join(parts), "question": question, "plan": plan}


def preview(plan: str) -> dict[str, Any]:
    """Preview mode (--confirm): 'I understood: ... Shall I go ahead? ...' before moving."""
    question = say("chat.ask_go_ahead")
    text = f"{say('chat.understood', plan=plan)} {question} {say('chat.preview_choices')}"
    return {"reply": text, "question": question, "plan": plan}


def next_step(
    session: Session, said: dict[str, Any], rest: tuple[Command, ...], place: str | None
) -> dict[str, Any]:
    """After one ``:step``: the rest waits for yes, no, :step or new directions."""
    from nlnav_cli.dialog.describe import describe_plan
    from nlnav_cli.dialog.pending import AwaitingConfirm

    session.pending = AwaitingConfirm(rest, place)
    question = say("chat.ask_go_ahead")
    nxt = say("chat.step_next", plan=describe_plan(rest, session.words))
    text = " ".join([said["reply"], nxt, question, say("chat.preview_choices")])
    return {"reply": text, "question": question}


def _failure_text(session: Session, failure: Failure | None, text: str) -> str:
    """The failure in the catalogue's words, with place names said naturally ('the kitchen')
    and openings named as the person named them ('a 4th door')."""
    if failure is None:
        return say("chat.run_error", why="?")
    fields = dict(failure.fields)
    if isinstance(fields.get("name"), str) and failure.key.startswith("nav."):
        fields["name"] = session.place_phrase(fields["name"])
    if "noun" in fields:
        fields["noun"] = opening_noun(text, session.words, default=str(fields["noun"]))
    return say(failure.key, **fields)


def after_run(
    session: Session,
    queue: tuple[Command, ...],
    result: RunResult,
    place: str | None,
    text: str = "",
) -> dict[str, Any]:
    """Word the outcome and settle the pending question; ``text`` is what the person typed."""
    before = session.pending
    if result.cancelled:
        session.pending = AwaitingPlace(place) if place else None
        return {"reply": say("chat.stopped"), "question": None}
    if result.status is not RobotState.READY or result.failure is not None:
        session.pending = AwaitingPlace(place, lost=True) if place else None
        where = say("chat.where_next")
        why = _failure_text(session, result.failure, text)
        return {"reply": f"{why} {where}", "question": where}
    parts: list[str] = []
    answered = place is not None and place_key(place) in {place_key(n) for n in result.saved}
    for name in dict.fromkeys(result.saved):
        phrase = session.place_phrase(name)
        if place is not None and place_key(name) == place_key(place):
            parts.append(say("chat.remembered_answer", place=phrase))
        else:
            parts.append(say("chat.remembered", place=phrase))
    if queue and queue[-1].name == "go_to_location":
        parts.append(say("chat.arrived", place=session.place_phrase(str(queue[-1].arg))))
    session.pending = None if answered or place is None else AwaitingPlace(place)
    if not parts and queue and queue[-1].name == "stop":
        parts.append(say("robot.stopped"))
    question = None
    if place is not None and not answered and result.saved:
        # Another place was named while the question waited: that place is saved; ask
        # again, unless the robot was lost and naming where it is answered "Where should
        # I go from here?" (then it only says what it still does not know)
        asked = isinstance(before, AwaitingPlace) and place_key(before.place) == place_key(place)
        if not asked:  # the place here named first, then a place it does not know: ask now
            question, said = _first_question(session, place)
            parts.append(said)
        else:
            parts.append(say("chat.still_asking", place=session.place_phrase(place)))
            if not (isinstance(before, AwaitingPlace) and before.lost):
                question = say("chat.ask_how")
                parts.append(question)
    return {"reply": " ".join(parts) or say("chat.done"), "question": question}


def _first_question(session: Session, place: str) -> tuple[str, str]:
    """The question about a place not asked about before, and all that is said with it:
    "Where is Miguel?", or "I don't know where the study is. Can you tell me how ...?"."""
    if place in session.persons:
        q = say("chat.where_is_person", person=place.title())
        return q, q
    q = say("chat.ask_how")
    return q, f"{say('chat.unknown_place', place=session.place_phrase(place))} {q}"
