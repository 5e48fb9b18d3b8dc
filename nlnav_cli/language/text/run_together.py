"""Words typed without the spaces between them ("goupthehall", "thirddooronyourright").

Some people type a whole instruction as one string, or a phone drops the spaces. Such a
token is no word of the lexicon or the model, so without this it is asked about whole.
It is cut into the fewest, most familiar words by dynamic programming over its letters:
a lexicon or function word costs 1, another English word of the model more, and any
letter that fits no word makes the token no run of words at all (it stays as it was, for
the typo reader). Digits cut it too, with an ordinal's ending kept ("3rd").
"""

from __future__ import annotations

import re
from collections.abc import Callable

MIN_LETTERS = 6  # shorter unknown tokens are typos far more often than run-on words
SURE_LETTERS = 8  # below this, every word of the cut must be a known one ("nodoor")
MAX_LETTERS = 160  # a bound on the quadratic search; longer tokens are left alone
MAX_WORD = 20  # the longest word tried at one position
_KNOWN_COST = 1.0
_REAL_COST = 2.2  # more than two known words: "go up" over "goup"
_SHORT_FORM_COST = 2.1  # "dont" over "do nt", but "go in" over "goin"
MIN_REAL_LETTERS = 4  # shorter model strings are fragments and names' pieces ("rna", "su")
_SINGLE = frozenset({"a", "i"})
_PIECES = re.compile(r"\d+(?:st|nd|rd|th)?|[a-z]+")


def split_run_together(
    token: str,
    is_known: Callable[[str], bool],
    real: frozenset[str],
    is_short_form: Callable[[str], bool] = lambda w: False,
    is_route_word: Callable[[str], bool] | None = None,
    function_words: frozenset[str] = frozenset(),
) -> list[str] | None:
    """The words of ``token`` when it is several run together, else None.

    ``is_known`` says a word has a meaning in the lexicon (or is a function word);
    ``real`` is the model's vocabulary; ``is_short_form`` a contraction or abbreviation
    ("dont", "goin"), which costs more than two plain words ("go in"); a piece of two
    letters must be one of ``function_words`` ("at", "up", not "nd"). A cut is kept only
    when it gives two words or more, one of them a word of the route (``is_route_word``,
    by default ``is_known``) of three letters or more, so a name ("okafor": "ok a for")
    stays whole; a cut into two words needs both of the route, since the model's
    vocabulary lacks many plain words ("crossword", "forthwith")."""
    is_route_word = is_route_word or is_known
    if len(token) < MIN_LETTERS or len(token) > MAX_LETTERS or not token.isalnum():
        return None
    out: list[str] = []
    for piece in _PIECES.findall(token.lower()):
        if piece[0].isdigit():
            out.append(piece)
            continue
        words = _cut(piece, lambda w: _cost(w, is_known, real, is_short_form, function_words))
        if words is None:
            return None
        out.extend(words)
    if len(out) < 2 or not any(is_route_word(w) and len(w) > 2 for w in out):
        return None  # a route word, not only "ok", "a", "for" (a name: "Okafor")
    if len(token) < SURE_LETTERS and not all(is_known(w) or w[0].isdigit() for w in out):
        return None  # "hallwy" is a typo of one word, not "hall" and a fragment
    if len(out) == 2 and not all(is_route_word(w) for w in out):
        return None  # "turnleft", but "crossword", "forthwith": words the model lacks
    return out


def _cut(letters: str, cost_of: Callable[[str], float | None]) -> list[str] | None:
    if cost_of(letters) is not None:
        return [letters]
    n = len(letters)
    best: list[tuple[float, int] | None] = [None] * (n + 1)
    best[0] = (0.0, 0)
    for end in range(1, n + 1):
        for start in range(max(0, end - MAX_WORD), end):
            before = best[start]
            cost = None if before is None else cost_of(letters[start:end])
            if before is None or cost is None:
                continue
            total = before[0] + cost
            now = best[end]
            if now is None or total < now[0]:
                best[end] = (total, start)
    if best[n] is None:
        return None
    words: list[str] = []
    end = n
    while end > 0:
        start = best[end][1]  # type: ignore[index]
        words.append(letters[start:end])
        end = start
    return words[::-1]


def _cost(
    word: str,
    is_known: Callable[[str], bool],
    real: frozenset[str],
    is_short_form: Callable[[str], bool],
    function_words: frozenset[str],
) -> float | None:
    if len(word) == 1:
        return _KNOWN_COST if word in _SINGLE else None
    if len(word) == 2 and word not in function_words:
        return None  # "nd", "ok": a piece of a name or an ordinal, not a word said
    if is_known(word):
        return _KNOWN_COST
    if is_short_form(word):
        return _SHORT_FORM_COST
    if word in real and len(word) >= MIN_REAL_LETTERS:
        return _REAL_COST
    return None
