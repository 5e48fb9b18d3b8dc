"""The lexicon's phrase lists grouped by first word, built once per list.

Why: prefix and phrase tests ("take me to", "if you reach") run on every block of
every line, and trying each of a list's hundred-odd phrases at each word was a fifth
of a parse. Looking up the candidates by the word at hand gives the same answer (a
phrase can only match where its first word is), in the list's own order.
"""

from __future__ import annotations

from collections.abc import Iterable

from nlnav_cli.language.text.lexicon import Phrase

_INDEX: dict[int, tuple[object, dict[str, tuple[Phrase, ...]] | None]] = {}


def by_first_word(phrases: Iterable[Phrase]) -> dict[str, tuple[Phrase, ...]] | None:
    """``phrases`` grouped by first word, each group in list order; None for a list that is
    not a tuple (built per call anyway) or holds the empty phrase (it matches anywhere)."""
    if not isinstance(phrases, tuple):
        return None
    cached = _INDEX.get(id(phrases))
    if cached is not None and cached[0] is phrases:
        return cached[1]
    index: dict[str, list[Phrase]] | None = {}
    for p in phrases:
        if not p:
            index = None
            break
        index.setdefault(p[0], []).append(p)
    built = None if index is None else {k: tuple(v) for k, v in index.items()}
    _INDEX[id(phrases)] = (phrases, built)
    return built
