"""Text clean-up before any parsing: the same words however they were typed.

Steps, in order: cap the length (the model's time grows with it), Unicode
NFKC, turn arrows and pictures that stand for words into them (``symbols``), drop
control/format/zero-width characters and other symbols such as emoji,
lowercase, split into word/number/punctuation tokens, expand contractions,
apply the lexicon's phrase rewrites, spell out texting abbreviations, correct
typos against the lexicon, then rewrite again (abbreviations can complete a
phrase). The result is a tuple of tokens; spaCy sees exactly these tokens.

This module is the order of the steps; the steps live by concept in ``normalizing``:
``tokens`` (characters, tokens, rewrites), ``numbers_said``, ``readings`` (a word read by
its neighbours), ``spelling`` (the typo loop) and ``negation`` ("no" and "not").
"""

from __future__ import annotations

from dataclasses import dataclass

from nlnav_cli.language.text.clock import clock_positions
from nlnav_cli.language.text.lexicon import Lexicon
from nlnav_cli.language.text.normalizing.bends import bends_stopped_short_of
from nlnav_cli.language.text.normalizing.brackets import sides_in_brackets
from nlnav_cli.language.text.normalizing.checked import pauses_in_phrases, sides_checked
from nlnav_cli.language.text.normalizing.layout import laid_out_text, list_marks
from nlnav_cli.language.text.normalizing.negation import (
    choices_asked,
    no_before_a_noun,
    no_before_a_verb,
    no_door_said_apart,
    tag_questions,
)
from nlnav_cli.language.text.normalizing.numbers_said import (
    durations,
    numbers_said,
    part_of_the_way,
    ranges_said,
)
from nlnav_cli.language.text.normalizing.readings import (
    an_for_and,
    demonstratives,
    gerund_asked_for,
    next_door_as_near,
    open_as_a_noun,
    right_to_begin,
    titles,
    verbs_as_nouns,
    your_side,
)
from nlnav_cli.language.text.normalizing.spelling import spelled
from nlnav_cli.language.text.normalizing.starred import starred_fixes
from nlnav_cli.language.text.normalizing.stretched import unstretched
from nlnav_cli.language.text.normalizing.tokens import (
    SENTENCE_ENDS,
    apply_rewrites,
    clean_characters,
    tokenize,
)
from nlnav_cli.language.text.symbols import symbols_to_words

# Read from here by the dialog and discourse layers, as before the steps moved out.
__all__ = [
    "SENTENCE_ENDS",
    "Normalized",
    "apply_rewrites",
    "clean_characters",
    "normalize",
    "tokenize",
]


@dataclass(frozen=True)
class Normalized:
    """The cleaned token stream; ``truncated`` says the input was cut at ``max_chars``."""

    words: tuple[str, ...]
    truncated: bool
    corrections: tuple[tuple[str, str], ...]

    @property
    def text(self) -> str:
        return " ".join(self.words)


def normalize(
    text: str,
    lex: Lexicon,
    stop_words: frozenset[str],
    real_words: frozenset[str] = frozenset(),
    protected: frozenset[str] = frozenset(),
) -> Normalized:
    truncated = len(text) > lex.max_chars
    text = symbols_to_words(text[: lex.max_chars], lex.symbol_words)
    text = clean_characters(laid_out_text(starred_fixes(text)))
    words: list[str] = []
    for w in list_marks(tokenize(text), lex.unit_words):
        if w == "'" and words and words[-1] + w in lex.abbreviations:
            words[-1] += w  # "an'": "and"; "goin'" and "'ere" just lose the mark
            continue
        if w == "'" and words and words[-1] + w in lex.elided_articles:
            words[-1] = "the"  # "t' corridor": the elided article typed apart from its noun
            continue
        w = w.strip("'")
        if not w:
            continue
        article = next((a for a in lex.elided_articles if w.startswith(a)), "")
        if article and w[len(article) :].isalpha() and len(w) > len(article) + 1:
            words.append("the")  # "t'end", "th'corner": the article, elided
            w = w[len(article) :]
        if w == "its" and words and words[-1] in lex.owner_before:
            words.append("the")  # "on its right", "through its door": its own, no "it is"
            continue
        words.extend(lex.contractions.get(w, w).split())
    words = [w[:-2] if w.endswith("'s") and len(w) > 2 else w for w in words]
    words = [unstretched(w, lambda p: _known(p, lex, stop_words, real_words)) for w in words]
    words = right_to_begin(choices_asked(an_for_and(pauses_in_phrases(words, lex))))
    words = clock_positions(numbers_said(durations(ranges_said(words, lex), lex), lex), lex)
    words = demonstratives(next_door_as_near(words), lex)
    words = titles(words, lex)
    words = verbs_as_nouns(apply_rewrites(words, lex.rewrites), lex)
    fixed, corrections = spelled(words, lex, stop_words, real_words, protected)
    words = your_side(tag_questions(fixed))
    words = no_before_a_noun(no_before_a_verb(words, lex), lex)
    words = no_door_said_apart(words, lex)
    words = open_as_a_noun(words, lex, stop_words)
    words = sides_in_brackets(sides_checked(words, lex), lex)
    words = apply_rewrites(words, lex.rewrites)
    words = part_of_the_way(bends_stopped_short_of(words, lex.path_nouns), lex.path_nouns)
    words = gerund_asked_for(words, lex)
    return Normalized(tuple(words), truncated, tuple(corrections))


def _known(word: str, lex: Lexicon, stop_words: frozenset[str], real_words: frozenset[str]) -> bool:
    """A word a stretched one may stand for: English, a stop word, or the lexicon's."""
    known = word in real_words or word in stop_words
    return known or lex.known_word(word) or word in lex.abbreviations
