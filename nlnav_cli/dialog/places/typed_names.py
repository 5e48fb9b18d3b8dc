"""A place's or a person's name as the person typed it, and as the parser hears it.

The parser reads a line through the typo corrector and the dialect table: a hyphen
splits a word ("the warm-up track" -> "warm up track"), "de" becomes "the" ("the
Cul-de-sac of Sighs" -> "cul the sac of sighs"), "'s" goes and "groom" may become
"room". Directions need that reading; a name does not. A name the person gives is kept
as typed (``as_typed``), and a name said again later is matched by how the parser
hears both (``heard``), so the place is found however the corrector reads its name.
"""

from __future__ import annotations

import re
import unicodedata
from collections.abc import Callable
from dataclasses import replace
from functools import lru_cache

from nlnav_cli.language.parse_result import ParseResult
from nlnav_cli.language.text.lexicon import load_lexicon
from nlnav_cli.language.text.nlp import real_words, stop_words
from nlnav_cli.language.text.normalize import normalize
from nlnav_cli.language.text.typos import osa_distance
from nlnav_cli.rcl import PLACE_COMMANDS, Command

_ARTICLES = frozenset({"the", "a", "an"})
# A typed word: letters and digits, with hyphens and apostrophes inside ("o'brien's")
_TYPED_WORD = re.compile(r"[^\W_]+(?:['\u2019\-][^\W_]+)*'?", re.UNICODE)
_MAX_SPAN = 8  # the longest name looked for, in typed words


@lru_cache(maxsize=4096)
def heard(name: str) -> tuple[str, ...]:
    """The words the parser hears for ``name`` said as a place is ("the ..."; alone,
    "den" would be the dialect "then"), without the article."""
    words = list(normalize(f"the {name}", load_lexicon(), stop_words(), real_words()).words)
    while len(words) > 1 and words[0] in _ARTICLES:
        words = words[1:]
    return tuple(w for w in words if any(ch.isalnum() for ch in w))


def _typed_words(line: str) -> list[str]:
    text = unicodedata.normalize("NFKC", line).replace("\u2019", "'").replace("\u2018", "'")
    return _TYPED_WORD.findall(text.lower())


def as_typed(name: str, line: str) -> str:
    """``name`` (a name the parser read in ``line``) as the person typed it: the shortest
    run of typed words the parser hears as ``name``, or ``name`` itself when none is, or
    when the typed words say nothing the parser's did not ("bride's room" for "bride
    room" is kept: the "'s" is the person's)."""
    want = heard(name)
    if not want:
        return name
    words = _typed_words(line)
    ends = [k for k, w in enumerate(words) if _may_end(w, want[-1])]  # few: cheap to try
    best: str | None = None
    for n in range(1, min(_MAX_SPAN, len(words)) + 1):
        for k in (e - n + 1 for e in ends if e - n + 1 >= 0):
            span = words[k : k + n]
            if span[0] in _ARTICLES:
                continue
            if heard(" ".join(span)) == want:
                best = " ".join(span).strip("'")
                break
        if best is not None:
            break
    if best is None or best == name.lower():
        return name
    return best


def _may_end(typed: str, last: str) -> bool:
    """A typed word the parser may hear as a name's last word: the same word, a slip
    away ("den" heard "then"), or its last piece after a hyphen or an owner's "'s"."""
    piece = typed.split("-")[-1].removesuffix("'s").strip("'")
    return osa_distance(piece, last, _SLIP) <= _SLIP


_SLIP = 2


def same_heard(name: str, known: list[str]) -> str | None:
    """The one known name the parser hears as it hears ``name``, else None. Only names
    the parser hears otherwise than typed are looked at, and only names of two words or
    more: a word alone heard another way ("groom" as "room") is too often another word."""
    want = heard(name)
    if len(want) < 2:
        return None
    hits = [k for k in known if heard(k) == want and heard(k) != tuple(k.lower().split())]
    return hits[0] if len(hits) == 1 else None


def names_as_typed(parsed: ParseResult, line: str, is_known: Callable[[str], bool]) -> ParseResult:
    """``parsed`` with each new name it saves or goes to (and each person it names) as
    the person typed it in ``line``; a known name is left to resolve as it is."""
    said: dict[str, str] = {}
    for c in parsed.rcl:
        arg = str(c.arg)
        if c.name in PLACE_COMMANDS and arg not in said and not is_known(arg):
            said[arg] = as_typed(arg, line)
    if all(k == v for k, v in said.items()):
        return parsed
    rcl = tuple(
        Command(c.name, said.get(str(c.arg), c.arg)) if c.name in PLACE_COMMANDS else c
        for c in parsed.rcl
    )
    persons = tuple(said.get(p, p) for p in parsed.persons)
    return replace(parsed, rcl=rcl, persons=persons)
