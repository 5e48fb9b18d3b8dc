"""Openings described one by one, as the robot will come to them, each with its verdict.

"On your left you'll see a big opening - that's not it. Then a door - not that either.
Then another door - that's it!" A teacher, a tour guide or a careful friend walks the
robot past each opening and says whether it is the one. The mentions are counted on
their side in ``to_rcl`` (``route.mentions``); this module reads the blocks that continue
such a list: a refusal of the opening just described (it is passed), a bare "then a door"
that describes the next one on the same side, "another door" near the end; and the
counting a person asks for ("count the doors on your left: one, two, three - go in at
three").
"""

from __future__ import annotations

from dataclasses import replace

from nlnav_cli.language.clauses.blocks import Sym
from nlnav_cli.language.clauses.frame import Frame
from nlnav_cli.language.clauses.opening_kinds import opening_kind
from nlnav_cli.language.discourse.corrections import NEGATIONS
from nlnav_cli.language.text.lexicon import Lexicon

SIGHTED = frozenset({"mention", "skip"})  # the frames a list of openings is made of
_POINTING = frozenset({"it", "that", "this"})
_REFUSING = NEGATIONS | {"wrong", "nope"}
_REFUSAL_WORDS = _POINTING | _REFUSING | {"is", "s", "one", "either", "ours", "yours", "mine"}
_REFUSAL_WORDS |= {"the", "room", "door"}
_ANOTHER = frozenset({"a", "an", "another", "one"})
_SAYS_MORE = frozenset({"VERB", "SIDE", "ORD", "NEXT", "LAST", "END", "PATH", "JUNC"})


def rejects_mention(block: list[Sym]) -> bool:
    """ "that's not ours", "not that either", "that's the wrong room": the opening just
    described is passed, not taken (a refusal in no more words than that)."""
    texts = {s.text for s in block if s.cls != "SEP"}
    return bool(texts & _REFUSING) and bool(texts & _POINTING) and texts <= _REFUSAL_WORDS


def sights_another(block: list[Sym], got: list[Frame], frames: list[Frame]) -> bool:
    """ "Then a door.", "then another door": one more opening described, with no side of
    its own, right after a list of openings described on one side."""
    steps = [f for f in frames if f.action != "note"]  # past a verdict or "then a bench"
    if not got or any(f.action != "note" for f in got) or not steps:
        return False
    if steps[-1].action not in SIGHTED or steps[-1].direction is None:
        return False
    if steps[-1].action == "skip" and not steps[-1].relative:
        return False  # "pass the first two doors. A door ...": counted, not described
    said = [s for s in block if s.cls not in ("SEP", "FILL") or s.text in _ANOTHER]
    if len(said) != 2 or said[0].text not in _ANOTHER or said[1].cls != "ENTR":
        return False
    return not any(s.cls in _SAYS_MORE for s in block)


def another_near_the_end(block: list[Sym], got: list[Frame], frames: list[Frame]) -> bool:
    """ "Near the end of the hallway there is another door on your left": one more opening
    of a list on that side (described or passed), placed near the end, not a turn there."""
    if len(got) != 1 or got[0].action != "end_turn" or got[0].direction is None:
        return False
    if not any(s.text == "another" for s in block) or not any(s.cls == "ENTR" for s in block):
        return False
    steps = [f for f in frames if f.action != "note"]
    return bool(steps) and any(
        f.action in SIGHTED and f.direction == got[0].direction for f in steps[-3:]
    )


def counting_said(block: list[Sym], got: list[Frame], lex: Lexicon) -> tuple[str, str] | None:
    """ "count the doors on your left": the side and the kind the next count is of (the
    counting aloud after it, "one, two, three", is no step); ``None`` for any other block."""
    counts = any(s.cls == "VERB" and s.value == "count" for s in block)
    if not counts or len(got) != 1 or got[0].action != "note" or got[0].direction is None:
        return None
    kind = opening_kind(block, lex)
    return (got[0].direction, kind) if kind in ("door", "hall", "wide", "opening") else None


_MOST = 20  # more openings than this on one side is no count anybody says aloud


def said_while_counting(got: list[Frame], block: list[Sym], side: str, kind: str) -> list[Frame]:
    """The frames of a block said while counting: a count with no kind of its own is of the
    kind counted ("the fourth one is yours": the fourth door), and "go in at three" is the
    third of them (read as a go-to "at three" or an "enter" before)."""
    numbers = [int(s.value) for s in block if s.cls == "CARD" and isinstance(s.value, int | float)]
    named = not any(s.cls in ("OTHER", "ENTR") for s in block)  # "go in at three"; "room 3"
    out = []
    for f in got:
        if f.action == "count" and f.kind is None and f.direction in (None, side):
            f = replace(f, direction=side, kind=kind)
        elif f.action in ("enter", "goto") and numbers and 0 < numbers[-1] <= _MOST and named:
            f = Frame("count", side, numbers[-1], kind=kind, words=f.words)
        out.append(f)
    return out


def counted_aloud(frames: list[Frame]) -> list[Frame]:
    """ "left side door 1, door 2, door 3. Go in door 3": doors counted one by one in a
    list are the robot's count as it goes, one decision: the one gone into (said again
    after the list), or else the last one counted."""
    out = list(frames)
    for k, f in enumerate(out):
        if not _a_count_of(f, 1, f.direction) or f.direction is None:
            continue
        run = [k]
        for j in range(k + 1, len(out)):
            g = out[j]
            if _a_count_of(g, len(run) + 1, f.direction) and g.kind == f.kind:
                run.append(j)
            elif not (g.action == "note" and g.count is None):
                break  # "door 1 no. bench. door 2": a note between keeps the list going
        if len(run) < 2:
            continue
        chosen = next(
            (
                out[j].count
                for j in range(run[-1] + 1, len(out))
                if _a_count_of(out[j], None, f.direction)
            ),
            len(run),
        )
        for j in run[1:]:
            out[j] = replace(out[j], action="note")
        out[k] = replace(f, action="count", count=chosen, relative=False, loose=False)
        return out
    return out


def _a_count_of(f: Frame, n: int | None, side: str | None) -> bool:
    """A count (or its note) of door ``n`` (any, if None) on ``side``, without a verb."""
    if f.action not in ("count", "note") or f.count is None or f.relative or not f.bare:
        return False
    return (n is None or f.count == n) and f.direction in (None, side) and f.kind == "door"
