"""Openings described one by one, as the robot will come to them, each with its verdict.

"On your left you'll see a big opening - that's not it. Then a door - not that either.
Then another door - that's it!" A teacher, a tour guide or a careful friend walks the
robot past each opening and says whether it is the one. The mentions are counted on
their side in ``to_rcl`` (``route.mentions``); this module reads the two kinds of block
that continue such a list: a refusal of the opening just described (it is passed), and
a bare "then a door" that describes the next one on the same side.
"""

from __future__ import annotations

from nlnav_cli.language.clauses.blocks import Sym
from nlnav_cli.language.clauses.frame import Frame
from nlnav_cli.language.discourse.corrections import NEGATIONS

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
