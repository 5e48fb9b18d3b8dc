"""count_doors_X / count_halls_X: count only doorways into rooms, or only hallways branching off.

Openings are found as by the plain count; their kind is read from what the
scan shows through them (``SideCounter.kind``, openings.py).
"""

from __future__ import annotations

import math

from nlnav_cli.control.contracts import Failure
from nlnav_cli.control.counting import enter, feed, new_counter
from nlnav_cli.control.drive import follow
from nlnav_cli.control.driver import CommandFailed, Driver, View
from nlnav_cli.control.openings import DOOR, HALL, SideCounter
from nlnav_cli.messages import ordinal

NOUNS = {DOOR: "door", HALL: "hallway"}


def count_kind_and_enter(
    drv: Driver,
    side: str,
    n: int,
    kind: str,
    on_turn=None,
    *,
    seed: bool = True,
    after_s: float | None = None,
) -> None:
    """As count_and_enter, but only openings of ``kind`` (DOOR or HALL) count.

    Every opening is still found as by the plain count; its kind comes from what the
    scan shows through it (``SideCounter.kind``), usually before the robot is abreast
    of it. The robot stops at the Nth of the kind and enters it (back up if it went on).
    """
    counter = new_counter(drv, side, seed, after_s)
    drv.counted, drv.target = 0, n
    chosen: list[int] = []

    def hook(view: View) -> bool:
        feed(drv, counter, view)
        s = drv.along(view)[0]
        kinds = [counter.kind(i, s) for i in range(len(counter.openings))]
        matching = [i for i, k in enumerate(kinds) if k == kind]
        undecided = [i for i, k in enumerate(kinds) if k is None]
        drv.counted = len(matching)
        if len(matching) >= n and not any(i < matching[n - 1] for i in undecided):
            chosen.append(matching[n - 1])
            return True
        return False

    p = drv.params
    how = follow(drv, stop_gap_m=p.stop_gap_m, max_m=p.max_forward_m, on_view=hook)
    if how != "hook":
        # at the end: an opening still undecided is judged by what was seen of it
        s = drv.along()[0]
        final = [
            i for i in range(len(counter.openings))
            if (counter.kind(i, s) or _final_kind(counter, i)) == kind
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
