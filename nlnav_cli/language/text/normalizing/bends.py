"""A bend said as a place the robot stops short of: "almost to where it turns right", "just
before the hall bends left".

Read word by word, "where it turns right" turns the robot right, yet the door the person
means is before the bend: the robot never takes it. Said short of the bend, the bend is
the end of the hall as the robot drives it, so it reads as "almost to the end", which
makes the next door on a side the last one there (``to_rcl``: ``near_end``). "Before it
bends" is "before the corner", a place that drives nowhere.
"""

from __future__ import annotations

from nlnav_cli.rcl import SIDES

_APPROACH = frozenset({"almost", "nearly"})
_UP_TO = frozenset({"up", "to", "till", "until", "til"})
_BEND_VERBS = frozenset({"turns", "turn", "bends", "bend", "curves", "curve", "swings", "corners"})
_BEND_NOUNS = frozenset({"bend", "corner", "turn", "turning", "curve"})


def bends_stopped_short_of(words: list[str], path_nouns: frozenset[str]) -> list[str]:
    """ "almost to where it turns right", "nearly to the bend", "just before the hall bends
    left": short of the bend, as "almost to the end" and "before the corner"."""
    out: list[str] = []
    k = 0
    while k < len(words):
        w = words[k]
        if w in _APPROACH:
            j = k + 1
            while j < len(words) and words[j] in _UP_TO:
                j += 1
            end = _bend_at(words, j, path_nouns)
            if end:
                out.extend((w, "to", "the", "end"))
                k = end
                continue
        if w == "before":
            end = _bend_clause(words, k + 1, path_nouns)
            if end:
                out.extend(("before", "the", "corner"))
                k = end
                continue
        out.append(w)
        k += 1
    return out


def _bend_at(words: list[str], k: int, path_nouns: frozenset[str]) -> int:
    """Where "where it turns right", "the bend" or "the end where it bends" ends (0: none)."""
    if words[k : k + 1] == ["where"]:
        return _bend_clause(words, k + 1, path_nouns)
    if words[k : k + 1] == ["the"] and words[k + 1 : k + 2] and words[k + 1] in _BEND_NOUNS:
        return k + 2
    if words[k : k + 2] == ["the", "end"] and words[k + 2 : k + 3] == ["where"]:
        return _bend_clause(words, k + 3, path_nouns) or k + 2
    return 0


def _bend_clause(words: list[str], k: int, path_nouns: frozenset[str]) -> int:
    """The end of "it turns right", "the hall bends to the left", "the narrow hall turns the
    corner" from ``k`` (0: no such clause there)."""
    if words[k : k + 1] == ["it"]:
        k += 1
    elif words[k : k + 1] == ["the"] and path_nouns & set(words[k + 1 : k + 3]):
        k += 2 if words[k + 1] in path_nouns else 3
    else:
        return 0
    if not (words[k : k + 1] and words[k] in _BEND_VERBS):
        return 0
    k += 1
    if words[k : k + 2] == ["the", "corner"]:
        k += 2
    if words[k : k + 2] == ["to", "the"] and words[k + 2 : k + 3] and words[k + 2] in SIDES:
        k += 2
    if words[k : k + 1] and words[k] in SIDES:
        k += 1
    return k
