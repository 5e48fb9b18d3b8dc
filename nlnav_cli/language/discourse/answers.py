"""Short answers to the robot's own questions ("where is Miguel?" -> "the kitchen").

Not a route: the dialog layer asks for a place and needs the place named, or None
when the line says more than that (then it is parsed as directions).
"""

from __future__ import annotations

from nlnav_cli.language.clauses.blocks import symbolize
from nlnav_cli.language.discourse.roles import ROUTE_CLASSES
from nlnav_cli.language.names import LEAD_FILLERS, place_name
from nlnav_cli.language.text.lexicon import Lexicon, load_lexicon
from nlnav_cli.language.text.nlp import analyse, real_words, stop_words
from nlnav_cli.language.text.normalize import normalize

_SUBJECTS = frozenset({"he", "she", "they", "it", "him", "her", "them"})
_COPULA = frozenset({"is", "are", "was", "be", "should", "will", "probably", "usually"})
# The words skipped before the place: "she's inside the lab", "he is near the kitchen" (the
# robot goes to the place named). In the one-module parser a later ``_AT`` shadowed this
# set and only at/on/into/onto/in were skipped; "over" stays out ("over there" is no place).
_AT = frozenset({"at", "on", "into", "onto", "in", "inside", "by", "near"})


_OWNERS = frozenset({"my", "our", "his", "her", "their", "oh", "ah", "well"})
_STARTED = frozenset({"start", "started", "starting", "began", "begun", "begin"})
# What may stand around "where you started" in an answer that names the start and no more:
# a kind of place, a relative clause's words, "back".
_AROUND_START = frozenset({"the", "a", "room", "place", "spot", "one", "back", "to", "where"})
_AROUND_START |= {"you", "u", "we", "in", "from", "at", "that", "which", "did", "have", "it", "is"}


def _said_start(words: list[str]) -> bool:
    """The rest of an answer is only "the room where you started" in some wording."""
    return bool(_STARTED & set(words)) and all(w in _STARTED or w in _AROUND_START for w in words)


def place_answer(text: str, *, person: str = "", lexicon: Lexicon | None = None) -> str | None:
    """The place a short answer names: "the kitchen", "he's in the kitchen", "Miguel is at
    the reception" -> "kitchen" / "reception"; None when the line says more than a place."""
    lex = lexicon or load_lexicon()
    words = list(normalize(text, lex, stop_words(), real_words()).words)
    words = [w for w in words if w not in (".", "!", ",") and w not in LEAD_FILLERS]
    names = set(person.split()) | _SUBJECTS | _OWNERS
    while words and (
        words[0] in names
        or words[0] in _COPULA
        or words[0] in _AT
        or words[0] in lex.affirmations
        or words[0] in lex.courtesy_words
    ):
        words = words[1:]
    if _said_start(words):
        return "start"  # "it's the room you started in", "she's back where you started"
    if not words or len(words) > 4:
        return None
    syms = symbolize(analyse(tuple(words)), lex)
    if any(s.cls in ROUTE_CLASSES or s.cls == "INDEF" for s in syms):
        return None
    return place_name(list(syms), lex, lex.place_nouns)
