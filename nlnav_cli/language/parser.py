"""English directions to frames and an RCL queue: the language layer's one entry point.

Pipeline: normalise (``normalize``), tag with spaCy (``nlp``), give each token
its lexicon role and split into command blocks (``blocks``), one or two
frames per block (``frames``), and the route rules that turn frames into RCL
(``to_rcl``). ``parse`` never raises: any text gives a ``ParseResult``, with
``understood`` false and the words it could not use in ``unknown`` when it
cannot act on them.

This module is the entry points; the per-block loop is ``block_loop`` and the passes over
the whole route, its RCL and what is left to ask are ``whole_route``. What the loop asks
of each block lives by concept in ``corrections`` (a fix or contrast of the decision
before), ``restating`` (the same step said again), ``asides`` (no step: where, a name, a
description, words worth a question) and ``parse_result`` (the result and its side
fields). ``place_answer`` (``answers``) is re-exported here for the dialog layer.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import replace

from nlnav_cli.language.block_loop import read_blocks
from nlnav_cli.language.clauses.blocks import symbolize
from nlnav_cli.language.discourse.answers import place_answer
from nlnav_cli.language.discourse.asides import SENTENCE_JOINS
from nlnav_cli.language.discourse.roles import (
    drop_arrival_views,
    drop_goal_descriptions,
    drop_guards,
)
from nlnav_cli.language.discourse.summary import prefers_summary, route_versions
from nlnav_cli.language.parse_result import ParseResult
from nlnav_cli.language.text.lexicon import Lexicon, load_lexicon
from nlnav_cli.language.text.nlp import Tok, analyse, real_words, stop_words
from nlnav_cli.language.text.normalize import normalize
from nlnav_cli.language.whole_route import whole_route

__all__ = ["SENTENCE_JOINS", "ParseResult", "parse", "parse_many", "parse_tokens", "place_answer"]


def parse(
    text: str, *, known_places: Iterable[str] = (), lexicon: Lexicon | None = None
) -> ParseResult:
    """Parse one line of directions. Never raises; bounded by the lexicon's ``max_chars``."""
    lex = lexicon or load_lexicon()
    text = text if isinstance(text, str) else str(text)
    known = frozenset(p.lower() for p in known_places)
    twice = route_versions(text, lex.summary_marks, lex.end_marks)
    if twice is not None:  # "... So: out, right, first door on the left."
        short = _parse_text(twice.summary, lex, known)
        rest = _parse_text(twice.rest, lex, known)
        if prefers_summary(short.rcl, short.understood, rest.rcl, rest.understood):
            return replace(short, text=text)
    return _parse_text(text, lex, known)


def _parse_text(text: str, lex: Lexicon, known: frozenset[str]) -> ParseResult:
    norm = normalize(text, lex, stop_words(), real_words(), names_taught(known, lex))
    return parse_tokens(text, analyse(norm.words), lex, known, norm.truncated)


def parse_many(
    texts: Iterable[str],
    *,
    known_places: Iterable[str] = (),
    lexicon: Lexicon | None = None,
    batch_size: int = 256,
) -> list[ParseResult]:
    """``parse`` for many lines at once: one batched spaCy pass (``nlp.pipe``), then the
    same per-sentence code. Same results as calling ``parse`` on each, several times faster.
    A line that says its route twice ("... In short: ...") is parsed on its own by ``parse``."""
    from spacy.tokens import Doc

    from nlnav_cli.language.text.nlp import get_nlp

    lex = lexicon or load_lexicon()
    known = frozenset(p.lower() for p in known_places)
    raw = [t if isinstance(t, str) else str(t) for t in texts]
    twice = [route_versions(t, lex.summary_marks, lex.end_marks) is not None for t in raw]
    norms = [
        None if two else normalize(t, lex, stop_words(), real_words(), names_taught(known, lex))
        for t, two in zip(raw, twice, strict=True)
    ]
    nlp = get_nlp()
    docs = (Doc(nlp.vocab, words=list(n.words)) for n in norms if n is not None and n.words)
    tagged = iter(nlp.pipe(docs, batch_size=batch_size))
    out = []
    for text, norm in zip(raw, norms, strict=True):
        if norm is None:
            out.append(parse(text, known_places=known, lexicon=lex))
            continue
        doc = next(tagged) if norm.words else ()
        toks = tuple(Tok(t.text, t.lemma_.lower(), t.pos_, t.dep_, t.head.i) for t in doc)
        out.append(parse_tokens(text, toks, lex, known, norm.truncated))
    return out


def parse_tokens(
    text: str,
    toks: tuple[Tok, ...],
    lex: Lexicon,
    known: frozenset[str] = frozenset(),
    truncated: bool = False,
) -> ParseResult:
    """The part after the model, on plain tokens (tests build these by hand)."""
    all_syms = symbolize(toks, lex)
    syms = drop_arrival_views(drop_guards(all_syms, lex), lex)
    syms = drop_goal_descriptions(syms, toks, lex)
    read = read_blocks(syms, toks, lex, known)
    return whole_route(text, toks, all_syms, read, lex, known, truncated)


def names_taught(known: frozenset[str], lex: Lexicon) -> frozenset[str]:
    """The words of the places the person taught that the lexicon has no meaning for:
    kept as typed, so "the groom's room" is not read as "the room room"."""
    words = {w for name in known for w in name.replace("'s", "").split()}
    return frozenset(w for w in words if len(w) > 2 and not lex.known_word(w))
