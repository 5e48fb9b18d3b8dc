"""A side said again to be sure, and a pause typed inside a phrase.

Some people check each side as they type it: "turn left - yes, left - then ...", "the
door on the right (the right, not left)". The second saying is the same side, not a turn
of its own, so it goes. Others trail off mid-phrase: "then... left... and the second...
door... on the right": an ellipsis after a word that needs the next ("the", "second",
"on"), or before a phrase that places the word before it ("on the right"), is a pause in
the phrase, not the end of a sentence.
"""

from __future__ import annotations

from nlnav_cli.language.text.lexicon import Lexicon

# the lexicon's affirmations less "right" and "ok": "left, right" is two sides, "left, ok
# left" a pause before the same turn said as a step
_AFFIRMING = frozenset({"yes", "yeah", "yep", "yup", "exactly"})
_SKIPPED = frozenset({",", "-", "\u2014", "\u2013", "(", ")"})
_INSIDE = frozenset({"the", "your", "ur", "my", "on", "to", "not", "no", ",", "side", "hand"})
_OPEN, _CLOSE = "(", ")"


def sides_checked(words: list[str], lex: Lexicon) -> list[str]:
    """The words without a side said again to be sure."""
    out: list[str] = []
    k = 0
    while k < len(words):
        side = lex.directions.get(out[-1]) if out else None
        if side in ("left", "right") and (end := _checked_end(words, k, side, lex)) is not None:
            k = end
            continue
        out.append(words[k])
        k += 1
    return out


def _checked_end(words: list[str], k: int, side: str, lex: Lexicon) -> int | None:
    """The index after a check of ``side`` opening at ``k``: "- yes , left -" or
    "( the right , not left )"; None when the words there say more."""
    if words[k] == _OPEN and _CLOSE in words[k + 1 : k + 9]:
        close = words.index(_CLOSE, k + 1)
        inside = words[k + 1 : close]
        sides = [(j, lex.directions.get(w)) for j, w in enumerate(inside)]
        said = [(j, d) for j, d in sides if d in ("left", "right")]
        other = [w for w in inside if w not in _INSIDE and lex.directions.get(w) is None]
        kept = [d for j, d in said if j == 0 or inside[j - 1] not in ("not", "no")]
        return close + 1 if said and not other and kept == [side] else None
    j = k
    while j < len(words) and words[j] in _SKIPPED:
        j += 1
    if j >= len(words) or words[j] not in _AFFIRMING:
        return None
    j += 1
    while j < len(words) and words[j] in _SKIPPED:
        j += 1
    if j >= len(words) or lex.directions.get(words[j]) != side:
        return None
    j += 1
    while j < len(words) and words[j] in ("-", "\u2014", "\u2013", ")"):
        j += 1
    return j


def pauses_in_phrases(words: list[str], lex: Lexicon) -> list[str]:
    """The words without an ellipsis typed inside a phrase."""
    out: list[str] = []
    k = 0
    while k < len(words):
        nxt = words[k + 3] if k + 3 < len(words) else ""
        joined = out and (_goes_on(out, lex) or nxt in _PLACING)  # "door... on the right"
        joined = joined and nxt not in _BREAKING_OFF and nxt not in lex.hesitations
        if words[k : k + 3] == [".", ".", "."] and joined:
            k += 3
            while k < len(words) and words[k] == ".":
                k += 1  # "the second.... door"
            continue
        out.append(words[k])
        k += 1
    return out


_GOES_ON = frozenset({"the", "a", "an", "your", "ur", "my", "on", "to", "into", "at", "of"})
_PLACING = frozenset({"on", "of"})  # a phrase that places the word before the pause


_BREAKING_OFF = frozenset({"no", "not", "sorry", "wait", "actually", "i", "oops"})  # "to the... no"


def _goes_on(before: list[str], lex: Lexicon) -> bool:
    """The words end in one that needs the next: an article, a preposition, or a count
    after its article ("the second..."; "turn around first..." ends its step)."""
    word = before[-1]
    counted = word in lex.ordinals and len(before) > 1 and before[-2] in _GOES_ON
    return word in _GOES_ON or counted
