"""People the robot is asked to find ("take this pen to Miguel": "Where is Miguel?").

A person is a go-to name the parser marked as one. The answer to "Where is Miguel?" may
be a place ("the kitchen", "he's in the room you started in"): the robot goes there if
it knows it, else asks the way, and Miguel is remembered at that place once it is there.
Naming a place after the person ("That's Tom's room") answers the question too.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from nlnav_cli.dialog.describe import describe_plan
from nlnav_cli.dialog.driving import drive_plan, rcl_json
from nlnav_cli.dialog.pending import AwaitingPlace, pending_place
from nlnav_cli.dialog.reply import Kind, Plan
from nlnav_cli.messages import say
from nlnav_cli.rcl import Command

if TYPE_CHECKING:
    from nlnav_cli.dialog.session import Session


def person_asked(session: Session) -> str | None:
    """The person the pending question is about ("Where is Miguel?"), if it is one."""
    place = pending_place(session.pending)
    return place if place is not None and place in session.persons else None


def their_room(session: Session, queue: tuple[Command, ...]) -> tuple[Command, ...]:
    """ "That's Tom's room" while asking "Where is Tom?": naming a place after the person
    asked about says the person is there, so the question is answered too."""
    person = person_asked(session)
    saved = [str(c.arg) for c in queue if c.name == "save_location"]
    if person is None or person in saved:
        return queue
    if any(set(person.split()) < set(name.split()) for name in saved):
        return (*queue, Command("save_location", person))
    return queue


def person_is_at(
    session: Session, line: str, person: str, where: str, base: dict[str, Any]
) -> Plan:
    """ "The kitchen" after "Where is Miguel?": go there if it is known, else ask the way;
    either way Miguel is remembered at the kitchen once the robot is there."""
    if where in session.kb:
        queue = (Command("go_to_location", where), Command("save_location", person))
        session.pending = AwaitingPlace(person)
        base["rcl"] = rcl_json(queue)
        return drive_plan(session, line, queue, person, plan=describe_plan(queue, session.words))
    session.found_at.setdefault(where, []).append(person)
    session.pending = AwaitingPlace(where)
    q = say("chat.ask_how")
    msg = f"{say('chat.unknown_place', place=session.place_phrase(where))} {q}"
    return Plan(session.reply(line, Kind.ANSWER, msg, question=q, **base))
