"""A line read as sentences and clauses of symbols, the shape the dialog's readers judge
(naming.py, going.py, errands.py, chat.py): the parser's symbols, without its frames."""

from __future__ import annotations

from nlnav_cli.language.clauses.blocks import Sym, symbolize
from nlnav_cli.language.text.lexicon import Lexicon
from nlnav_cli.language.text.nlp import analyse, real_words, stop_words
from nlnav_cli.language.text.normalize import normalize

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
