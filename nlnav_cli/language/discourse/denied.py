"""A door described and then denied across a relative clause: "the door on the right that
comes just before it is not to be used", "the door on the left, which you pass first, is
not it".

The clause reader ends the description at the relative pronoun, so the door reads as a
door chosen and the verdict ("is not it") as a note with no door of its own. The verdict
is the main verb's: the door said is the one to pass, as in "the door on the right is not
it".
"""

from __future__ import annotations

from dataclasses import replace

from nlnav_cli.language.clauses.frame import Frame
from nlnav_cli.language.discourse.corrections import NEGATIONS

_RELATIVE = frozenset({"that", "which", "who", "whose"})
_VERDICT_REACH = 2  # the relative clause and the verdict after it


def denied_across_a_relative(frames: list[Frame], where: list[tuple[int, str]]) -> list[Frame]:
    """Each door described with no verb, then a relative clause, then a negated verdict on
    its side (or none) in the same sentence, becomes that door passed."""
    out = list(frames)
    for k, f in enumerate(out):
        if f.action != "count" or not f.bare or f.direction is None or NEGATIONS & set(f.words):
            continue
        after = out[k + 1 : k + 1 + _VERDICT_REACH]
        relative = _relative_in(f.words[1:]) or bool(after) and _relative_in(after[0].words[:2])
        if not relative:
            continue
        for j, g in enumerate(after, start=k + 1):
            if where[j][0] != where[k][0]:
                break
            said = g.action in ("note", "skip") or g.action == "move" and g.distance_m is None
            if not said or g.direction not in (None, f.direction):  # "comes before it" drives
                break
            if NEGATIONS & set(g.words):
                out[k] = replace(f, action="skip")
                out[j] = replace(g, action="note")
                break
    return out


_DEMONSTRATED = frozenset({"one", "ones", "door", "doors", "room", "is", "s", "way", "side"})


def _relative_in(words: tuple[str, ...]) -> bool:
    """ "that you pass first", "which comes before it"; "that one", "that is it" point."""
    return any(
        w in _RELATIVE and (k + 1 == len(words) or words[k + 1] not in _DEMONSTRATED)
        for k, w in enumerate(words)
    )
