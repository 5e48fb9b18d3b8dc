"""Things by the wall that a route passes: "after the second plant, the next door on the right".

A bench or a plant is no opening, so it never adds to a count; but a person who says
"the door after the bench" counts from it, and the robot can see it (RCL
``pass_things_left/right``). A block that passes or counts from furniture gets a note of
kind "thing" (how many, on which side, if said); once the route is read as a whole, a note
that a relative count follows on the same stretch ("the next door", "the first door")
becomes the pass. Before an ordinal counted from where the robot stands ("the second door
on the left, after the bench") the thing only confirms the route, and stays a note.
The note's ``relative`` is False for an ordinal ("the second plant"): that one is counted
from where the stretch of the way began (``to_rcl``), not from here.
"""

from __future__ import annotations

from dataclasses import replace

from nlnav_cli.language.clauses.blocks import Sym
from nlnav_cli.language.clauses.frame import Frame
from nlnav_cli.language.text.lexicon import Lexicon
from nlnav_cli.language.text.nlp import Tok
from nlnav_cli.rcl import SIDES

_PASSING = frozenset({"PAST", "AFTER"})  # word classes that pass a thing or count from it
_PASSING_WORDS = frozenset({"after", "past", "beyond"})
_BETWEEN = frozenset({"FILL", "INDEF", "ORD", "CARD"})  # "past the second", "after both"
_NEGATED = frozenset({"not", "never", "dont", "no"})
_OVER = frozenset({"note", "skip", "mention", "move"})  # said between the thing and the count


def thing_passed(block: list[Sym], toks: tuple[Tok, ...], lex: Lexicon) -> Frame | None:
    """The note for a thing by the wall that ``block`` passes, or None.

    "past the plant" is one thing, "after the second bench" two (the count ends at the
    second), "both benches" two; "past the benches" says no number and is left out. The
    side is the one said right after the thing ("the plant on your right"); else the count
    that follows decides it."""
    if _NEGATED & {s.text for s in block}:
        return None
    for k, s in enumerate(block):
        if s.text not in lex.furniture_nouns:
            continue
        j = k - 1
        while j >= 0 and (block[j].cls in _BETWEEN or _describing(block[j])):
            j -= 1
        if j >= 0:
            passing = block[j].cls in _PASSING or block[j].value == "skip"
        else:  # "After the second plant, ...": the block began after its "after"
            at = block[0].index - 1
            passing = at >= 0 and toks[at].text in _PASSING_WORDS
        if not passing:
            continue
        said = [x for x in block[j + 1 : k] if x.cls in ("ORD", "CARD", "INDEF")]
        plural = s.text.endswith("s") and (s.text[:-1] in lex.furniture_nouns or s.text[:-2]
                                           in lex.furniture_nouns)  # fmt: skip
        n = int(said[-1].value) if said and said[-1].cls != "INDEF" else None  # type: ignore[call-overload]
        if n is None and plural:
            return None  # "past the benches": how many is not said
        side = None
        for x in block[k + 1 : k + 5]:
            if x.cls == "SIDE" and x.value in SIDES:
                side = str(x.value)
                break
            if x.cls not in ("FILL", "OTHER"):
                break
        words = tuple(x.text for x in block[max(j, 0) : k + 1])
        ordinal = bool(said) and said[-1].cls == "ORD"  # "the second plant": of the stretch
        return Frame("note", side, n or 1, kind="thing", words=words, relative=not ordinal)
    return None


def _describing(s: Sym) -> bool:
    """A word that describes the thing: "the potted plant", "the long wooden bench"."""
    return s.cls == "OTHER" and s.value in ("ADJ", "VERB")


def passes_by_things(frames: list[Frame]) -> list[Frame]:
    """A thing's note before a relative count on the same stretch becomes the pass."""
    out = list(frames)
    for i, f in enumerate(out):
        if f.action != "note" or f.kind != "thing":
            continue
        j = i + 1
        while j < len(out) and out[j].action in _OVER and out[j].kind != "thing":
            j += 1
        if j == len(out):
            continue
        d = out[j]
        relative = d.relative or d.count in (None, 1)
        if d.action != "count" or d.problem or d.refers or not relative:
            continue  # not "the next door" ("go in there": the one already chosen)
        if d.direction not in SIDES or f.direction not in (None, d.direction):
            continue  # a plant on the right in a list of the doors on the left passed
        out[i] = replace(f, action="skip", direction=d.direction)
    return out
