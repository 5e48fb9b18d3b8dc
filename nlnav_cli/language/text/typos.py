"""Typo correction against the lexicon only.

A word is corrected only when it is unknown, not protected (real English
words that happen to be close to a direction word, and place names), long
enough to judge, and within a small edit distance of exactly the lexicon's
direction vocabulary. Anything else is left alone so that place names such
as "lab" or "den" survive untouched.
"""

from __future__ import annotations

from nlnav_cli.language.text.lexicon import Lexicon


def osa_distance(a: str, b: str, limit: int) -> int:
    """Optimal string alignment distance (Damerau with adjacent swaps), capped at limit + 1."""
    if abs(len(a) - len(b)) > limit:
        return limit + 1
    prev2: list[int] = []
    prev = list(range(len(b) + 1))
    for i in range(1, len(a) + 1):
        cur = [i] + [0] * len(b)
        for j in range(1, len(b) + 1):
            cost = 0 if a[i - 1] == b[j - 1] else 1
            cur[j] = min(prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + cost)
            if i > 1 and j > 1 and a[i - 1] == b[j - 2] and a[i - 2] == b[j - 1]:
                cur[j] = min(cur[j], prev2[j - 2] + 1)
        if min(cur) > limit:
            return limit + 1
        prev2, prev = prev, cur
    return prev[len(b)]


def allowed_distance(word: str) -> int:
    """Short words tolerate one slip, long words two; three letters or fewer none."""
    if len(word) <= 3:
        return 0
    return 1 if len(word) <= 5 else 2


def correct_word(
    word: str, lex: Lexicon, stop_words: frozenset[str], real_words: frozenset[str] = frozenset()
) -> str:
    """The lexicon word meant by ``word``, or ``word`` itself when unsure.

    A word the English model has seen (``real_words``: "length", "cable") is a word in
    its own right: it is corrected only for a single slip, never two."""
    if not word.isascii() or not word.isalpha():
        return word
    if word in lex.typo_protected or word in stop_words or lex.known_word(word):
        return word
    limit = allowed_distance(word)
    if word in real_words:
        limit = min(limit, 1)
    if limit == 0:
        return _swapped(word, lex)
    best, best_d, tie = word, limit + 1, False
    for target in lex.typo_targets:
        d = osa_distance(word, target, limit)
        if d < best_d:
            best, best_d, tie = target, d, False
        elif d == best_d and target != best:
            tie = True
    if best_d > limit or tie:
        return word
    return best


def _swapped(word: str, lex: Lexicon) -> str:
    """Three letters: only two neighbours swapped ("ned" -> "end"), never a new letter."""
    if len(word) != 3:
        return word
    hits = [t for t in lex.typo_targets if len(t) == 3 and sorted(t) == sorted(word)]
    hits = [t for t in hits if osa_distance(word, t, 1) == 1]
    return hits[0] if len(hits) == 1 else word


_PLACING = frozenset({"the", "to", "on", "at", "a"})  # "on the write", "to the write"


def sound_alike(before: str, word: str, after: list[str], lex: Lexicon) -> str:
    """A real word that sounds like a side, where only a side can stand: "turn write", "the
    first door on your write". Spelling by ear is no slip of the keys, so edit distance
    does not find it; "write it down" is left alone."""
    target = lex.sound_alikes.get(word)
    if target is None:
        return word
    nxt = after[0] if after else ""
    for slot in lex.typo_slots:
        if target in slot["targets"] and (
            before in slot["before"] or before in _PLACING or nxt in slot["after"]
        ):
            return target
    return word


def slot_typo(before: str, word: str, after: list[str], lex: Lexicon, before2: str = "") -> str:
    """A real word one slip from a side or an ordinal, where only that can stand: "turn
    tight", "on your lefty", "the forth one". Anywhere else ("a tight turn", "go forth")
    the word is left as it is."""
    if word in lex.sound_alikes:
        return sound_alike(before, word, after, lex)
    if len(word) < 4 or not word.isalpha() or lex.known_word(word):  # protection is the slot
        return word
    nxt = after[0] if after else ""
    for slot in lex.typo_slots:
        after_the = before == "the" and before2 in slot.get("before_the", ())  # "on the tight"
        opens = before in slot["before"] or after_the
        if opens and (nxt in slot["after"] or not nxt or not nxt.isalpha()):
            hits = [t for t in slot["targets"] if osa_distance(word, t, 1) == 1]
            if len(hits) == 1:
                return hits[0]
    return word


def _cluster_said_whole(word: str, lex: Lexicon) -> str:
    """ "lef" left, "roun" round, "las" last: a final cluster without its last consonant."""
    for last, clusters in lex.reduced_clusters.items():
        said = word + last
        if any(said.endswith(c) for c in clusters) and lex.known_word(said):
            return said
    return word


def r_less(word: str, lex: Lexicon, real_words: frozenset[str]) -> str:
    """The lexicon word an r-less spelling ("doah" door, "theah" there) or a regional
    vowel ("aht" out, "roond" round) stands for: spelt as said, so edit distance is no
    guide; tried only on a word nobody knows."""
    if len(word) < 3 or lex.known_word(word):
        return word
    reduced = _cluster_said_whole(word, lex)  # "lef", "las": real words to the model, too
    if reduced != word or word in real_words:
        return reduced
    for spelt, replacements in lex.vowel_spellings.items():  # "aht": out, "roond": round
        at = word.find(spelt)
        while at >= 0:
            for r in replacements:
                said = word[:at] + r + word[at + len(spelt) :]
                if lex.known_word(said):
                    return said
            at = word.find(spelt, at + 1)
    if len(word) < 4:
        return word
    for ending, replacements in lex.r_less_endings.items():
        if word.endswith(ending):
            stem = word[: -len(ending)]
            for r in replacements:
                said = lex.dialect_spellings.get(stem + r, stem + r)  # "deah": "dere", there
                if lex.known_word(said):
                    return said
    return word
