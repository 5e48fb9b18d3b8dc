"""Spelling: each word as the lexicon knows it, one word at a time, after the first rewrites.

Abbreviations and dialect words first, then a dropped "r", a typo against the lexicon or
the slot it stands in, and words typed without their spaces; every change is recorded.
"""

from __future__ import annotations

from nlnav_cli.language.text.lexicon import Lexicon
from nlnav_cli.language.text.normalizing.readings import DETERMINERS
from nlnav_cli.language.text.run_together import MIN_LETTERS, split_run_together
from nlnav_cli.language.text.typos import correct_word, r_less, slot_typo

_NO_NOUNS = DETERMINERS | {"then", "there", "them", "that", "before", "you", "yourself"}


_BEFORE_ONE = DETERMINERS | {"this", "that", "next", "last", "other", "each", "only"}


def spelled(
    words: list[str],
    lex: Lexicon,
    stop_words: frozenset[str],
    real_words: frozenset[str],
    protected: frozenset[str] = frozenset(),
) -> tuple[list[str], list[tuple[str, str]]]:
    """The words spelt as the lexicon knows them, and each (typed, read) change made. A
    word of a name the person taught (``protected``: "the groom's room", "the den") is
    theirs, never corrected."""
    corrections: list[tuple[str, str]] = []
    fixed: list[str] = []
    for k, w in enumerate(words):
        if w in protected:
            fixed.append(w)
            continue
        new = lex.abbreviations.get(w)
        if new is None and w in lex.dialect_ones and _takes_one(fixed[-1:], words[k + 1 :], lex):
            new = lex.dialect_ones[w]  # "the third een", "een o them"; "go een" is "in"
        if new is None and w in lex.dialect_spellings:
            new = lex.dialect_spellings[w]  # "den turn left", "the yin before"; "the den" is a room
            if fixed and fixed[-1] in DETERMINERS and new in _NO_NOUNS:
                new = None
        if new is None:
            new = r_less(w, lex, real_words)
            if new == w:
                new = correct_word(w, lex, stop_words, real_words)
            if new == w:
                two_back = fixed[-2] if len(fixed) > 1 else ""
                new = slot_typo(fixed[-1] if fixed else "", w, words[k + 1 : k + 2], lex, two_back)
            run = _run_together(w, lex, stop_words, real_words) if new == w else None
            if run is not None:  # "goupthehall": words typed without their spaces
                new = " ".join(lex.contractions.get(p, p) for p in run)
            if new != w:
                corrections.append((w, new))
        fixed.extend(new.split())
    return fixed, corrections


def _takes_one(before: list[str], after: list[str], lex: Lexicon) -> bool:
    """ "the next ...", "the third ...", "... of them": where the pronoun "one" stands."""
    if after[:1] in (["o"], ["of"]):
        return True
    return bool(before) and (before[0] in _BEFORE_ONE or before[0] in lex.ordinals)


def _run_together(
    w: str, lex: Lexicon, stop_words: frozenset[str], real_words: frozenset[str]
) -> list[str] | None:
    """ "goupthehall": the words of a token typed without its spaces (run_together)."""
    if len(w) < MIN_LETTERS or w in real_words or lex.known_word(w) or w in stop_words:
        return None
    # A lexicon word the model does not know ("fwd") is a short form, like "dont".
    return split_run_together(
        w,
        lambda p: p in stop_words or lex.known_word(p) and p in real_words,
        real_words,
        lambda p: p in lex.contractions or p in lex.abbreviations or lex.known_word(p),
        lambda p: lex.known_word(p) and p not in stop_words,
        stop_words,
    )
