"""Short answers to the robot's own questions ("where is Miguel?" -> "the kitchen").

Not a route: the dialog layer asks for a place and needs the place named, or None
when the line says more than that (then it is parsed as directions).
"""

from __future__ import annotations

from nlnav_cli.language.blocks import symbolize
from nlnav_cli.language.lexicon import Lexicon, load_lexicon
from nlnav_cli.language.names import LEAD_FILLERS, place_name
from nlnav_cli.language.nlp import analyse, real_words, stop_words
from nlnav_cli.language.normalize import normalize
from nlnav_cli.language.roles import ROUTE_CLASSES

_SUBJECTS = frozenset({"he", "she", "they", "it", "him", "her", "them"})
_COPULA = frozenset({"is", "are", "was", "be", "should", "will", "probably", "usually"})
# The words skipped before the place: "she's inside the lab", "he is near the kitchen" (the
# robot goes to the place named). In the one-module parser a later ``_AT`` shadowed this
# set and only at/on/into/onto/in were skipped; "over" stays out ("over there" is no place).
_AT = frozenset({"at", "on", "into", "onto", "in", "inside", "by", "near"})


def place_answer(text: str, *, person: str = "", lexicon: Lexicon | None = None) -> str | None:
    """The place a short answer names: "the kitchen", "he's in the kitchen", "Miguel is at
    the reception" -> "kitchen" / "reception"; None when the line says more than a place."""
    lex = lexicon or load_lexicon()
    words = list(normalize(text, lex, stop_words(), real_words()).words)
    words = [w for w in words if w not in (".", "!", ",") and w not in LEAD_FILLERS]
    names = set(person.split()) | _SUBJECTS
    while words and (words[0] in names or words[0] in _COPULA or words[0] in _AT):
        words = words[1:]
    if not words or len(words) > 4:
        return None
    syms = symbolize(analyse(tuple(words)), lex)
    if any(s.cls in ROUTE_CLASSES or s.cls == "INDEF" for s in syms):
        return None
    return place_name(list(syms), lex, lex.place_nouns)
