"""A line read as sentences and clauses of symbols, the shape the dialog's readers judge
(namings/, goings/, people/, talk/): the parser's symbols, without its frames."""

from __future__ import annotations

from nlnav_cli.language.clauses.blocks import Sym, symbolize
from nlnav_cli.language.text.lexicon import Lexicon
from nlnav_cli.language.text.nlp import analyse, real_words, stop_words
from nlnav_cli.language.text.normalize import normalize, tokenize

_END = frozenset({".", "!", "?", ";"})


def sentences_of(syms: list[Sym]) -> list[tuple[list[Sym], str]]:
    """The sentences, each with the mark that ends it ("?" for a question)."""
    out: list[tuple[list[Sym], str]] = [([], "")]
    for s in syms:
        if s.cls == "SEP" and s.text in _END:
            out[-1] = (out[-1][0], s.text)
            out.append(([], ""))
        else:
            out[-1][0].append(s)
    return [(body, end) for body, end in out if body]


def split_clauses(sentence: list[Sym]) -> list[list[Sym]]:
    out: list[list[Sym]] = [[]]
    for s in sentence:
        if s.cls == "SEP":
            out.append([])
        else:
            out[-1].append(s)
    return [c for c in out if c]


def symbols_of(text: str, lex: Lexicon) -> list[Sym]:
    """The line's symbols, as the parser reads them (empty for a line of no words)."""
    words = normalize(text, lex, stop_words(), real_words()).words
    return list(symbolize(analyse(tuple(words)), lex)) if words else []


def clauses_of(text: str, lex: Lexicon) -> list[list[Sym]]:
    """Every clause of every sentence of ``text``, as symbols."""
    sentences = sentences_of(symbols_of(text, lex))
    return [c for body, _ in sentences for c in split_clauses(body)]


def typed_clauses_of(text: str, lex: Lexicon) -> list[list[Sym]]:
    """Every clause as ``clauses_of`` reads it, but a word the typo corrector turned into
    a step ("Thank you, young fellow." -> "follow", "Takk!" -> "take") is the word the
    person typed, a word the robot does not know. Readers that judge whether a line holds
    a route at all use it: a courtesy line is not a drive because a name looks like a verb."""
    sentences = sentences_of(typed_symbols_of(text, lex))
    return [c for body, _ in sentences for c in split_clauses(body)]


def typed_symbols_of(text: str, lex: Lexicon) -> list[Sym]:
    """The line's symbols as ``symbols_of`` reads them, one for one, but each word the typo
    corrector changed is the word typed, a word the robot does not know ("the otters are
    fed" is not "the meters are fed")."""
    normalized = normalize(text, lex, stop_words(), real_words())
    if not normalized.words:
        return []
    typed = set(tokenize(text.lower()))
    typed_as = {new: old for old, new in normalized.corrections if new not in typed}
    syms = []
    for s in symbolize(analyse(normalized.words), lex):
        if s.text in typed_as and s.cls != "SEP":
            s = Sym("OTHER", "X", typed_as[s.text], s.index)
        syms.append(s)
    return syms
