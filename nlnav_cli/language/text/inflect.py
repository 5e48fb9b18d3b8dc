"""The inflected forms of a verb, so a lexicon phrase written once in the base form
("go out of", "turn round", "walk past") is also found as people type it: "going out of
the kitchen", "turning round", "I walked past the lab".

English verb morphology is regular enough for the few dozen verbs that start a lexicon
phrase; the irregular past forms are data (lexicon.json, ``irregular_past``)."""

from __future__ import annotations

from collections.abc import Mapping

_VOWELS = frozenset("aeiou")


def _doubles(verb: str) -> bool:
    """ "step" -> "stepping", "get" -> "getting": a short vowel before one final consonant."""
    return (
        len(verb) >= 3
        and verb[-1] not in _VOWELS | {"w", "x", "y"}
        and verb[-2] in _VOWELS
        and verb[-3] not in _VOWELS
        and sum(ch in _VOWELS for ch in verb) == 1
    )


def verb_forms(verb: str, irregular_past: Mapping[str, tuple[str, ...]]) -> frozenset[str]:
    """The -ing and past forms of ``verb``. Not the third person: "the hall turns round
    the corner" has a subject and describes the hall, it is no "turn round"."""
    stem = verb + verb[-1] if _doubles(verb) else verb
    if verb.endswith("e") and not verb.endswith("ee"):
        ing, past = verb[:-1] + "ing", verb + "d"
    elif verb.endswith("y") and verb[-2:-1] not in _VOWELS:
        ing, past = verb + "ing", verb[:-1] + "ied"
    else:
        ing, past = stem + "ing", stem + "ed"
    return frozenset({ing, *irregular_past.get(verb, (past,))}) - {verb}
