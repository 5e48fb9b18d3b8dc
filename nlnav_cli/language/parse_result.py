"""What ``parse`` returns besides the queue: the result type and its side fields.

Whether a line was only courtesy or small talk, which go-to destinations are people,
and the notes that say why a frame could not be completed. Kept apart from the
per-block loop in ``parser`` so that loop reads as the pipeline it is.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Any

from nlnav_cli.language.blocks import Sym
from nlnav_cli.language.frame import Frame
from nlnav_cli.language.lexicon import Lexicon
from nlnav_cli.language.nlp import Tok, stop_words
from nlnav_cli.language.roles import ROUTE_CLASSES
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


def is_small_talk(syms: tuple[Sym, ...], frames: list[Frame], lex: Lexicon) -> bool:
    """One question opened by a word of small talk ("how", "what", "who") with no side,
    opening, hallway, number or place in it: asked of the robot, not a route."""
    words = [s for s in syms if s.cls != "SEP" and s.text not in lex.courtesy_words]
    ends = [s.text for s in syms if s.cls == "SEP"]
    if not words or words[0].text not in lex.small_talk_openers or ends[-1:] != ["?"]:
        return False
    if sum(1 for t in ends if t in (".", "!", "?")) > 1:
        return False  # "what now? go to the kitchen": more than the question
    if any(f.action in ("goto", "save") or f.destination for f in frames):
        return False  # "how do I get to the kitchen?", "what is this room? the lab"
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


def persons_named(frames: list[Frame], text: str, known: frozenset[str]) -> tuple[str, ...]:
    """Go-to destinations that are people: said as one ("my husband Frank") or written
    with a capital and no article ("take this pen to Miguel")."""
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
        if f.kind == "person" or (capital and " " not in name and not article):
            out.append(name)
    return tuple(dict.fromkeys(out))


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
