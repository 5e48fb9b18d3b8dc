"""What ``parse`` returns besides the queue: the result type and its side fields.

Whether a line was only courtesy or small talk, which go-to destinations are people,
and the notes that say why a frame could not be completed. Kept apart from the
per-block loop (``block_loop``) so that loop reads as the pipeline it is.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Any

from nlnav_cli.language.clauses.blocks import Sym
from nlnav_cli.language.clauses.frame import Frame
from nlnav_cli.language.discourse.roles import ROUTE_CLASSES
from nlnav_cli.language.text.lexicon import Lexicon
from nlnav_cli.language.text.nlp import Tok, stop_words
from nlnav_cli.messages import ordinal, say
from nlnav_cli.rcl import Command, queue_to_json


@dataclass(frozen=True)
class ParseResult:
    """What a sentence meant: its frames, the queue, and what could not be used."""

    text: str
    normalized: str
    frames: tuple[Frame, ...]
    rcl: tuple[Command, ...]
    understood: bool
    unknown: tuple[str, ...]
    notes: tuple[str, ...] = ()
    courtesy: bool = False  # only thanks, greetings, sign-offs: nothing to do, nothing to ask
    persons: tuple[str, ...] = ()  # go-to destinations that are people ("Where is Miguel?")
    landmarks: tuple[str, ...] = ()  # unknown landmarks the route does not need: said back
    small_talk: bool = False  # "how is your day going?": a question with nothing of a route

    def to_json(self) -> dict[str, Any]:
        return {
            "text": self.text,
            "normalized": self.normalized,
            "frames": [f.to_json() for f in self.frames],
            "rcl": queue_to_json(self.rcl),
            "understood": self.understood,
            "unknown": list(self.unknown),
            "notes": list(self.notes),
            "courtesy": self.courtesy,
            "persons": list(self.persons),
            "landmarks": list(self.landmarks),
            "small_talk": self.small_talk,
        }


_ROUTE_CLASSES = frozenset({"SIDE", "ORD", "NEXT", "LAST", "ENTR", "PATH", "END", "JUNC"})
_ROUTE_CLASSES |= {"BEND", "UNIT", "CARD", "START"}


# Words that make a sentence a step: a movement, a side, a count, an end, a distance.
_STEP_CLASSES = frozenset({"VERB", "SIDE", "DIR", "ORD", "NEXT", "LAST", "END", "UNIT", "NUM"})
_STEP_CLASSES |= {"BADNUM", "PAST", "REPEAT", "MULT", "CARD"}
_AUXILIARIES = frozenset({"is", "are", "am", "was", "were", "do", "does", "did", "have", "has"})
_AUXILIARIES |= {"can", "could", "will", "would", "shall", "should", "may", "might"}
_SUBJECTS = frozenset({"i", "we", "you", "your", "he", "she", "they", "it", "that", "this"})
_SUBJECTS |= {"there", "everything", "all", "nothing"}
# After an auxiliary, who or what is asked about ("is the kettle on", "did you see it"); "do a
# little dance" is an order, not a question.
_ASKED_OF = frozenset({"you", "u", "it", "the", "this", "that", "there", "he", "she", "we", "i"})
_ASKED_OF |= {"they", "everything", "anyone", "everyone", "my", "your"}
_INTERJECTIONS = frozenset({"oh", "ah", "well", "so", "please", "and", "but", "hmm", "um"})
_DISCOURSE = frozenset({"never", "mind", "nevermind", "anyway", "whatever", "no", "matter"})


def _sentences(syms: tuple[Sym, ...]) -> list[tuple[list[Sym], str]]:
    out: list[tuple[list[Sym], str]] = [([], "")]
    for s in syms:
        if s.cls == "SEP" and s.text in (".", "!", "?"):
            out[-1] = (out[-1][0], s.text)
            out.append(([], ""))
        elif s.cls != "SEP":
            out[-1][0].append(s)
    return [(words, end) for words, end in out if words]


def _is_chat(syms: tuple[Sym, ...], lex: Lexicon) -> bool:
    """ "All quiet in there?", "is the kettle on", "Have you found it? Never mind, you
    cannot see.", "That's all for now.": no word of a step anywhere, and every sentence
    asks something (a question mark, or an auxiliary or question word first) or says
    something of someone (a subject first). Nothing to do, nothing worth asking about."""
    if any(s.cls in _STEP_CLASSES for s in syms):
        return False
    sentences = _sentences(syms)
    asked = False
    for words, end in sentences:
        said = [s.text for s in words if s.text not in lex.courtesy_words]
        said = [w for w in said if w not in lex.affirmations]
        while said and said[0] in _INTERJECTIONS:
            said = said[1:]  # "oh, you cannot see", "well, it is late"
        if not said or set(said) <= _DISCOURSE:
            continue  # "never mind", "anyway"
        inverted = said[0] in _AUXILIARIES and said[1:2] and said[1] in _ASKED_OF
        question = end == "?" or inverted or said[0] in lex.small_talk_openers
        if not (question or said[0] in _SUBJECTS):
            return False
        asked = asked or question or len(said) > 1
    return asked


def is_small_talk(syms: tuple[Sym, ...], frames: list[Frame], lex: Lexicon) -> bool:
    """One question opened by a word of small talk ("how", "what", "who") with no side,
    opening, hallway, number or place in it, after any greeting ("hi there, how's your day
    going?"): asked of the robot, not a route. Or a line of chat with no step in it."""
    if any(
        f.action in ("goto", "save") or f.destination and f.action != "down_hall" for f in frames
    ):
        return False  # "how do I get to the kitchen?", "what is this room? the lab"
    if _is_chat(syms, lex):
        return True
    pieces: list[list[Sym]] = [[]]
    for s in syms:
        if s.cls == "SEP" and s.text == ",":
            pieces.append([])
        else:
            pieces[-1].append(s)
    while len(pieces) > 1 and all(
        s.text in lex.courtesy_words or s.cls == "FILL" or s.text == "again" for s in pieces[0]
    ):
        pieces = pieces[1:]  # "hi there, ...", "oh hello, ...", "hello again, ..."
    syms = tuple(s for piece in pieces for s in piece)
    words = [s for s in syms if s.cls != "SEP" and s.text not in lex.courtesy_words]
    ends = [s.text for s in syms if s.cls == "SEP"]
    if not words or words[0].text not in lex.small_talk_openers or ends[-1:] != ["?"]:
        return False
    if sum(1 for t in ends if t in (".", "!", "?")) > 1:
        return False  # "what now? go to the kitchen": more than the question
    return not any(s.cls in _ROUTE_CLASSES for s in syms)


def all_courtesy(syms: tuple[Sym, ...], toks: tuple[Tok, ...], lex: Lexicon) -> bool:
    """ "Thank you very much.", "cheers pal", "thanks, sweetheart": nothing to do and
    nothing to ask; a word the lexicon does not know is allowed only as a vocative noun."""
    stops = stop_words()
    if any(s.cls in ROUTE_CLASSES for s in syms) or not any(
        s.text in lex.courtesy_words
        for s in syms  # "thanks", not "do a little dance"
    ):
        return False
    return all(
        s.cls != "OTHER"
        or s.text in stops
        or s.text in lex.courtesy_words  # "thank you love": tagged a verb, said as a vocative
        or toks[s.index].pos in ("NOUN", "PROPN", "INTJ")
        for s in syms
    )


def all_confirming(
    blocks: list[tuple[str, list[Sym]]], toks: tuple[Tok, ...], lex: Lexicon
) -> bool:
    """ "Great, that's the one.", "Perfect, that is exactly the room.": a whole message
    that only says the robot got there is an acknowledgement, like thanks; "that is the
    kitchen" names the place instead (a naming, not this)."""
    confirmed = False
    for _, block in blocks:
        words = [s.text for s in block if s.text not in lex.affirmations and s.cls != "SEP"]
        if not words:
            continue
        if tuple(words) in lex.confirm_phrases:
            confirmed = True
        elif not all_courtesy(tuple(block), toks, lex):
            return False
    return confirmed


def persons_named(
    frames: list[Frame], text: str, known: frozenset[str], lex: Lexicon | None = None
) -> tuple[str, ...]:
    """Go-to destinations that are people: said as one ("my husband Frank") or written
    with a capital and no article ("take this pen to Miguel", "to Tom Reyes": a first
    and last name, each with its capital, when the last is no noun of a place)."""
    out = []
    for f in frames:
        name = f.destination
        if f.action != "goto" or not name or name in known or name == "start":
            continue
        capital = any(
            m.start() > 0 and not re.search(r"[.!?]\s*$", text[: m.start()])
            for m in re.finditer(rf"\b{re.escape(name.title())}\b", text)
        )  # capitalised, and not only because it starts a sentence
        article = re.search(rf"\bthe {re.escape(name)}\b", text, re.IGNORECASE) is not None
        named = " " not in name or (lex is not None and _full_name(name, lex))
        if f.kind == "person" or (capital and named and not article):
            out.append(name)
    return tuple(dict.fromkeys(out))


def _full_name(name: str, lex: Lexicon) -> bool:
    """ "tom reyes", "amara singh": two or three words, none a noun of a place or a number,
    so "Conference Room B" and "Kitchen Annex" written with capitals stay places."""
    words = name.split()
    places = lex.entrance_nouns | lex.path_nouns | lex.place_nouns | lex.goto_place_nouns
    places = places | lex.personal_places | lex.furniture_nouns
    return len(words) <= 3 and all(
        w not in places and w.isalpha() and len(w) > 1 and w not in lex.cardinals
        for w in words
    )


def problem_note(f: Frame) -> str:
    words = " ".join(f.words)
    if f.problem == "too_many":
        return say("parse.too_many", words=words)
    if f.problem == "missing_side":
        n = f.count if f.count and f.count > 0 else None
        which = f"the {ordinal(n)} one" if n else "it"
        return say("parse.missing_side", words=words, which=which)
    if f.problem == "bad_distance":
        return say("parse.bad_distance", words=words)
    return say("parse.bad_count", words=words)
