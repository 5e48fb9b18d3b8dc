"""A side in brackets after what it is the side of: "pass door (right), bench, door
(right)", "the kitchen (on your left)".

Brackets end a clause for the reader, so the side would be read alone, as a turn or a
door of its own. Said right after a word, a bracketed side only says where that thing
is: the brackets go and the side is said as "on the <side>".
"""

from __future__ import annotations

from nlnav_cli.language.text.lexicon import Lexicon

_OPEN, _CLOSE = "(", ")"
_ON = frozenset({"on", "to"})
_POSSESSIVE = frozenset({"the", "your", "ur", "my", "its"})
_HAND = frozenset({"side", "hand", "handside"})


def sides_in_brackets(words: list[str], lex: Lexicon) -> list[str]:
    out: list[str] = []
    k = 0
    while k < len(words):
        side, end = _bracketed_side(words, k, lex) if out else (None, k)
        if side is not None and out[-1] not in lex.separators and out[-1] not in lex.directions:
            out.extend(("on", "the", side))
            k = end
            continue
        out.append(words[k])
        k += 1
    return out


def _bracketed_side(words: list[str], k: int, lex: Lexicon) -> tuple[str | None, int]:
    """The side said alone in the brackets opening at ``k`` ("(right)", "(on your
    left)", "(left side)") and the index after them; (None, k) when they say more."""
    if words[k] != _OPEN or _CLOSE not in words[k + 1 : k + 6]:
        return None, k
    close = words.index(_CLOSE, k + 1)
    inside = words[k + 1 : close]
    sides = [w for w in inside if lex.directions.get(w) in ("left", "right")]
    rest = [w for w in inside if w not in sides and w not in _ON | _POSSESSIVE | _HAND]
    if len(sides) != 1 or rest:
        return None, k
    return lex.directions[sides[0]], close + 1
