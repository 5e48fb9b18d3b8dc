"""A line read as sentences and clauses of symbols, the shape the dialog's readers judge
(namings/, goings/, people/, talk/): the parser's symbols, without its frames."""

from __future__ import annotations

import re

from nlnav_cli.language.clauses.blocks import Sym, symbolize
from nlnav_cli.language.text.lexicon import Lexicon
from nlnav_cli.language.text.nlp import analyse, real_words, stop_words
from nlnav_cli.language.text.normalize import normalize, tokenize
from nlnav_cli.language.text.typos import osa_distance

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


_TYPED = re.compile(r"[^\W_]+(?:'[^\W_]+)*")


def name_symbols_of(text: str, lex: Lexicon) -> list[Sym]:
    """The line's symbols, one for one, but each word the corrector or the dialect table
    read as another word ("groom" -> "room", "den" -> "then", "de" -> "the") or split
    out of a word typed with a hyphen ("warm-up": no "up" to drive) is the word typed,
    a noun. The naming reader reads a name in these when the corrected symbols hold none:
    "the groom's room" is no "room room"."""
    syms = symbols_of(text, lex)
    low = text.lower().replace("\u2019", "'")
    typed = [w[:-2] if w.endswith("'s") else w for w in _TYPED.findall(low.replace("-", " "))]
    pieces = {p for w in _HYPHENATED.findall(low) for p in w.split("-")}
    at = [k for k, s in enumerate(syms) if s.cls != "SEP" or s.text.isalpha()]
    said = [syms[k].text for k in at]
    out = list(syms)
    pairs = _aligned(typed, said) if typed != said else [(i, i) for i in range(len(said))]
    for i, j in pairs:
        sym = syms[at[j]]
        if _misread(typed[i], said[j], lex) or (said[j] in pieces and sym.cls in _STEP_PIECES):
            out[at[j]] = Sym("OTHER", "NOUN", typed[i], sym.index)
    return out


_ARTICLES = frozenset({"the", "a", "an"})
_SLIP_MAX = 2  # letters: "groom" read as "room", "den" as "then", "de" as "the"


def _misread(typed: str, said: str, lex: Lexicon) -> bool:
    """A word typed that the corrector or the dialect table read as another word a slip
    away. A contraction or an abbreviation ("dont", "ok") is the words it stands for, not
    a misreading, and a word read as an article is one ("Dat is de archive")."""
    if typed == said or "'" in typed or said in _ARTICLES:
        return False
    if typed in lex.contractions or typed in lex.abbreviations:  # "ok" is "okay"
        return False
    return osa_distance(typed, said, _SLIP_MAX) <= _SLIP_MAX


_ALIGN_MAX = 120  # words: a longer line is left as read (no name is that far in)


def _aligned(typed: list[str], said: list[str]) -> list[tuple[int, int]]:
    """The typed and the read words paired one for one where an edit alignment (fewest
    words inserted, dropped or changed) pairs them; a word changed is paired too."""
    n, m = len(typed), len(said)
    if n > _ALIGN_MAX or m > _ALIGN_MAX:
        return []
    cost = [[0] * (m + 1) for _ in range(n + 1)]
    for i in range(n + 1):
        cost[i][0] = i
    for j in range(m + 1):
        cost[0][j] = j
    for i in range(1, n + 1):
        for j in range(1, m + 1):
            sub = cost[i - 1][j - 1] + (typed[i - 1] != said[j - 1])
            cost[i][j] = min(sub, cost[i - 1][j] + 1, cost[i][j - 1] + 1)
    pairs: list[tuple[int, int]] = []
    i, j = n, m
    while i and j:
        if cost[i][j] == cost[i - 1][j - 1] + (typed[i - 1] != said[j - 1]):
            pairs.append((i - 1, j - 1))
            i, j = i - 1, j - 1
        elif cost[i][j] == cost[i - 1][j] + 1:
            i -= 1
        else:
            j -= 1
    return pairs[::-1]


_HYPHENATED = re.compile(r"[^\W\d_]+(?:-[^\W\d_]+)+")
# Symbols that say a step, which a piece of a hyphenated word never does in a name
_STEP_PIECES = frozenset({"DIR", "SIDE", "END", "NEXT", "LAST", "PAST", "UNIT", "VERB", "JUNC"})
