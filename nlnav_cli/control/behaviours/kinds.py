"""count_doors_X / count_halls_X / count_wide_X: count one kind of opening.

Openings are found as by the plain count; their kind is read from what the
scan shows through them (``SideCounter.kind``, openings.py): a doorway into a
room, or a hallway going on. A *wide* opening is a doorway into a room wider
than any door (``door_max_m``): the doorless gap into a waiting area or a
living room, which people pick by its width ("the big opening on the left").
"""

from __future__ import annotations

import math

from nlnav_cli.control.contracts import Failure
from nlnav_cli.control.counting import Turned, enter, feed, new_counter
from nlnav_cli.control.drive import follow
from nlnav_cli.control.driver import CommandFailed, Driver, View
from nlnav_cli.control.openings import DOOR, HALL, SideCounter
from nlnav_cli.control.params import ControlParams
from nlnav_cli.messages import ordinal

WIDE = "wide"
NOUNS = {DOOR: "door", HALL: "hallway", WIDE: "wide opening"}


def count_kind_and_enter(
    drv: Driver,
    side: str,
    n: int,
    kind: str,
    on_turn=None,
    *,
    seed: bool = True,
    after_s: float | None = None,
    turned: Turned | None = None,
) -> None:
    """As count_and_enter, but only openings of ``kind`` (DOOR, HALL or WIDE) count.

    Every opening is still found as by the plain count; its kind comes from what the
    scan shows through it (``SideCounter.kind``), usually before the robot is abreast
    of it. The robot stops at the Nth of the kind and enters it (back up if it went on).
    """
    counter = new_counter(drv, side, seed, after_s, turned)
    drv.counted, drv.target = 0, n
    p = drv.params
    chosen: list[int] = []

    def hook(view: View) -> bool:
        feed(drv, counter, view)
        s = drv.along(view)[0]
        kinds = [_as(kind, counter, i, counter.kind(i, s), p) for i in range(len(counter.openings))]
        matching = [i for i, k in enumerate(kinds) if k == kind]
        undecided = [i for i, k in enumerate(kinds) if k is None]
        drv.counted = len(matching)
        if len(matching) >= n and not any(i < matching[n - 1] for i in undecided):
            chosen.append(matching[n - 1])
            return True
        return False

    how = follow(drv, stop_gap_m=p.stop_gap_m, max_m=p.max_forward_m, on_view=hook)
    if how != "hook":
        # at the end: an opening still undecided is judged by what was seen of it
        s = drv.along()[0]
        final = [
            i for i in range(len(counter.openings))
            if _as(kind, counter, i, counter.kind(i, s) or _final_kind(counter, i), p) == kind
        ]  # fmt: skip
        if len(final) < n:
            fields = {"ordinal": ordinal(n), "noun": NOUNS[kind], "side": side}
            raise CommandFailed(Failure("robot.count_not_found", fields))
        chosen.append(final[n - 1])
    last = chosen[0] == len(counter.openings) - 1
    enter(drv, counter, side, on_turn, index=-1 if last else chosen[0])


def _final_kind(counter: SideCounter, i: int) -> str:
    op = counter.openings[i]
    width = op.far_s - op.near_s if math.isfinite(op.far_s) else math.inf
    return counter.evidence[i].final_kind(width) if i < len(counter.evidence) else DOOR


def _as(want: str, counter: SideCounter, i: int, seen: str | None, p: ControlParams) -> str | None:
    """The kind of opening ``i`` for a count of ``want``. A wide opening is still a door
    for count_doors (a room is entered through it); for count_wide a doorway into a room
    reads WIDE once its jambs are seen farther apart than any door, and is undecided
    while its far jamb is still ahead."""
    if want != WIDE or seen != DOOR:
        return seen
    op = counter.openings[i]
    if not math.isfinite(op.far_s):
        return None
    return WIDE if op.far_s - op.near_s > p.door_max_m + 0.05 else DOOR
