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
from nlnav_cli.language.clauses.blocks import Sym, symbolize
from nlnav_cli.language.names import place_name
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
    "Anna is in the first examination room. Leave by the door on your right, ...", "She is
    sitting in the puja room.", "The navigator is in the torpedo room." (the rest empty)."""
    first, rest = _first_sentence(text.strip(), titles)
    words = list(normalize(first, lex, stop_words(), real_words()).words)
    while words and words[-1] in (".", "!", "?", ";"):
        words.pop()
    words = _past_lead(words, lex, pw)  # "sorry, he's in the room next door"
    syms = list(symbolize(analyse(tuple(words)), lex)) if words else []
    k = _who(syms, person, lex, pw, titles)
    if k is None:
        return None
    while k < len(words) and words[k] in pw.links:
        k += 1
    k = _past_doing(syms, k, pw)
    if k >= len(words) or words[k] not in pw.at or k + 1 >= len(words):
        return None
    where = words[k + 1 :]
    cut = next((j for j, w in enumerate(where) if w in (",", ":")), None)
    if (
        cut is not None
        and _a_way(where[cut + 1 :], lex, _STEPS)
        and not _a_way(where[:cut], lex, _MOVES)  # "the back office" is said with no verb
    ):
        # "she's in the den, out the door and left": the way follows where she is
        said = " ".join(where[cut + 1 :])
        rest = f"{said}. {rest}" if rest.strip() else said
        where = where[:cut]
    where = [w for w in where if w not in (",", ":")]
    while where and where[0] == "the":
        where = where[1:]  # "in a meeting" keeps its article: no place's name
    return (" ".join(where), rest) if where else None


_STEPS = frozenset({"VERB", "SIDE", "DIR"})
_MOVES = frozenset({"VERB", "SIDE"})


def _a_way(words: list[str], lex: Lexicon, steps: frozenset[str]) -> bool:
    """Words that hold a step (a movement, a side, a direction): after a comma, the way
    there, not more of where the person is ("in the den, the one by the stairs"); before
    it, a place said by the way to it ("the room you get to if you go left")."""
    if not words:
        return False
    syms = symbolize(analyse(tuple(words)), lex)
    return any(s.cls in steps for s in syms)


def _past_lead(words: list[str], lex: Lexicon, pw: PersonWords) -> list[str]:
    """The sentence after its courtesy lead ("sorry,", "oh, right,"), when a subject that
    says a person follows it; else as it was."""
    k = 0
    while k < len(words) and (words[k] in pw.lead or words[k] in lex.courtesy_words):
        k += 1
    while k < len(words) and words[k] in (",", ":", "-"):
        k += 1
    return words[k:] if 0 < k < len(words) and words[k - 1] == "," else words


def says_a_person(text: str, lex: Lexicon, pw: PersonWords) -> bool:
    """ "she's in the last room", "sorry, he's down the hall": the answer speaks of the one
    asked about as a person, so "Where is ...?" was a question about a person."""
    words = list(normalize(text, lex, stop_words(), real_words()).words)
    words = _past_lead(words, lex, pw)
    return bool(words) and words[0] in pw.subjects and words[1:2] != ["said"]


def _first_sentence(text: str, titles: frozenset[str]) -> tuple[str, str]:
    """The first sentence and the rest; "Mrs. Abernathy is ..." does not end at "Mrs."."""
    for m in _SENTENCE_END.finditer(text):
        before = text[: m.start()].rstrip(".!?;").split()
        if not before or before[-1].lower() not in titles:
            return text[: m.start()], text[m.end() :]
    return text, ""


_OWNERS = frozenset({"the", "my", "our", "his", "her", "their", "your"})
_ROLE_MAX = 2  # "my mother in law", "the head nurse"


def _who(
    syms: list[Sym], person: str, lex: Lexicon, pw: PersonWords, titles: frozenset[str]
) -> int | None:
    """Where the subject ends when it is the person asked about: their name (after any
    title), "he"/"she", or who they are ("the navigator", "her ladyship", "my mum"), a
    noun or two that is no place's ("the kitchen is at the end" is no person)."""
    words = [s.text for s in syms]
    name = [w for w in person.lower().split() if w not in titles]
    k = 0
    while k < len(words) and words[k] in titles:
        k += 1
    if name and words[k : k + len(name)] == name:
        return k + len(name)
    if k < len(words) and words[k] in pw.subjects:
        return k + 1
    k = 1 if words[:1] and words[0] in _OWNERS else 0
    j = k
    places = lex.place_nouns | lex.goto_place_nouns | lex.personal_places | lex.furniture_nouns
    while j < len(syms) and j - k < _ROLE_MAX and syms[j].cls == "OTHER" and (
        syms[j].value in ("NOUN", "PROPN") and words[j] not in places
    ):
        j += 1
    return j if j > k and j < len(words) and words[j] in pw.links else None


_DOING_MAX = 3  # "is taking tea in", "is just sitting in"


def _past_doing(syms: list[Sym], k: int, pw: PersonWords) -> int:
    """Past what the person is doing there, up to "in"/"at": "is sitting in", "is taking
    tea in", "'s dahn in", "is up in". No step may be in it: a verb only as "-ing" after
    the link ("is waiting at"), a direction only right before "in"."""
    j = k
    while j < len(syms) and j - k < _DOING_MAX and syms[j].text not in pw.at:
        s = syms[j]
        nxt = syms[j + 1].text if j + 1 < len(syms) else ""
        doing = s.cls in ("OTHER", "FILL") or (s.cls == "VERB" and s.text.endswith("ing"))
        if not (doing or (s.cls == "DIR" and nxt in pw.at)):
            return k
        j += 1
    return j if j < len(syms) and syms[j].text in pw.at else k


_COUNTED = frozenset({"SIDE", "ORD", "LAST", "NEXT", "CARD", "NUM", "MULT"})


def is_counted(where: str, lex: Lexicon) -> bool:
    """ "the third room on the left", "the last room": a place said the way a route says
    it, with a side or a count; "the back room", "the big hallway" are not."""
    words = normalize(where, lex, stop_words(), real_words()).words
    return any(s.cls in _COUNTED for s in symbolize(analyse(tuple(words)), lex))


def a_place(where: str, lex: Lexicon) -> bool:
    """ "the puja room", "the break area": a place's name, not a route ("the third room on
    the left") nor a state ("in a bad mood" is said with no article of a place)."""
    words = normalize(where, lex, stop_words(), real_words()).words
    syms = list(symbolize(analyse(tuple(words)), lex)) if words else []
    return bool(syms) and not is_counted(where, lex) and place_name(syms, lex) is not None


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
    if any(set(person.split()) < set(_said(name)) for name in saved):  # "the boss's lair"
        return (*queue, Command("save_location", person))
    return queue


def _said(name: str) -> list[str]:
    """A name's words, an owner's "'s" apart ("boss's lair": "boss", "lair")."""
    return name.lower().replace("'s", " ").replace("'", " ").split()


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
