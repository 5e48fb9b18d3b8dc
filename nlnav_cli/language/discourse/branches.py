"""A side corridor said, then turned into: "there's a small corridor on your right, turn
right into it", "then the side passage, turn left down it".

The corridor is a branch of the hall the robot is in, so the turn is made where that
branch opens (``count_halls_*``), not at the end of the hall (a turn said alone) and not
at the first opening of any kind.
"""

from __future__ import annotations

from dataclasses import replace

from nlnav_cli.language.clauses.frame import Frame
from nlnav_cli.rcl import SIDES

_INTO_IT = frozenset({"it", "that", "this", "there", "into", "inside"})
_GOING = frozenset({"to", "till", "until", "where", "up", "down", "along", "top", "end"})
_SKIPPED = frozenset({"note", "skip", "save"})  # said between: what places the branch


def turned_into_the_branch(frames: list[Frame], branch_words: frozenset[str]) -> list[Frame]:
    """The turn said next after a branch, into it or straight after it, is the branch
    taken; notes, passes and names said between only place it."""
    out = list(frames)
    for k, f in enumerate(out):
        if not _a_branch_said(f, branch_words):
            continue
        for j in range(k + 1, len(out)):
            g = out[j]
            if g.action in _SKIPPED:
                continue
            side = g.direction if g.direction in SIDES else f.direction
            into = bool(_INTO_IT & set(g.words)) or j == k + 1 and g.action == "turn"
            if into and side in SIDES and g.action in ("turn", "down_hall") and g.count is None:
                out[k] = replace(f, action="note")
                out[j] = Frame("count", side, 1, words=g.words, relative=True, kind="hall")
                _said_side_is_the_branch(out, k, side)
            break
    return out


def _a_branch_said(f: Frame, branch_words: frozenset[str]) -> bool:
    """ "there's a small corridor on your right" (a hallway mentioned); "the side passage",
    said alone with a word for a branch (said with no such word, "the corridor" is the
    way to follow)."""
    if f.action == "mention" and f.kind == "hall":
        return True
    said = set(f.words)
    alone = not said & _GOING  # not "right to the top where it meets the short corridor"
    return f.action == "down_hall" and f.bare and alone and bool(branch_words & said)


def _said_side_is_the_branch(frames: list[Frame], k: int, side: str) -> None:
    """ "On the right, small corridor, turn right": the side said before the branch is
    where it is, no turn of its own."""
    before = frames[k - 1] if k else None
    if before is not None and before.action == "turn" and before.bare and before.direction == side:
        frames[k - 1] = replace(before, action="note")
