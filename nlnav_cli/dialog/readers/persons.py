"""People the robot is asked to find ("take this pen to Miguel": "Where is Miguel?").

A person is a go-to name the parser marked as one. The answer to "Where is Miguel?" may
be a place ("the kitchen", "he's in the room you started in"): the robot goes there if
it knows it, else asks the way, and Miguel is remembered at that place once it is there.
Naming a place after the person ("That's Tom's room") answers the question too.
"""

from __future__ import annotations

import re
from typing import TYPE_CHECKING, Any

from nlnav_cli.dialog.describe import describe_plan
from nlnav_cli.dialog.pending import AwaitingPlace, pending_place
from nlnav_cli.dialog.reply import Kind, Plan
from nlnav_cli.dialog.robot.driving import drive_plan, rcl_json
from nlnav_cli.dialog.wordsets import PersonWords
from nlnav_cli.language.clauses.blocks import symbolize
from nlnav_cli.language.text.lexicon import Lexicon
from nlnav_cli.language.text.nlp import analyse, real_words, stop_words
from nlnav_cli.language.text.normalize import normalize
from nlnav_cli.messages import say
from nlnav_cli.rcl import Command

if TYPE_CHECKING:
    from nlnav_cli.dialog.session import Session


_SENTENCE_END = re.compile(r"(?<=[.!?;])\s+")


def described(
    text: str, person: str, lex: Lexicon, pw: PersonWords, titles: frozenset[str]
) -> tuple[str, str] | None:
    """(where the person is, the rest of the line) when the line starts by saying where
    the person asked about is: "He's in the room right next door. Leave this room, ...",
    "Anna is in the first examination room. Leave by the door on your right, ..."."""
    first, *rest = _SENTENCE_END.split(text.strip(), maxsplit=1)
    words = list(normalize(first, lex, stop_words(), real_words()).words)
    while words and words[-1] in (".", "!", "?", ";"):
        words.pop()
    name = [w for w in person.lower().split() if w not in titles]
    k = 0
    while k < len(words) and words[k] in titles:
        k += 1
    if words[k : k + len(name)] == name:
        k += len(name)
    elif k < len(words) and words[k] in pw.subjects:
        k += 1
    else:
        return None
    while k < len(words) and words[k] in pw.links:
        k += 1
    if k >= len(words) or words[k] not in pw.at or k + 1 >= len(words):
        return None
    where = [w for w in words[k + 1 :] if w not in (",", ":")]
    while where and where[0] in ("the", "a", "an"):
        where = where[1:]
    return (" ".join(where), rest[0] if rest else "") if where else None


_COUNTED = frozenset({"SIDE", "ORD", "LAST", "NEXT", "CARD", "NUM", "MULT"})


def is_counted(where: str, lex: Lexicon) -> bool:
    """ "the third room on the left", "the last room": a place said the way a route says
    it, with a side or a count; "the back room", "the big hallway" are not."""
    words = normalize(where, lex, stop_words(), real_words()).words
    return any(s.cls in _COUNTED for s in symbolize(analyse(tuple(words)), lex))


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
