"""count_doors_X / count_halls_X / count_wide_X: count one kind of opening.

Openings are found as by the plain count; their kind is read from what the
scan shows through them (``SideCounter.kind``, openings.py): a doorway into a
room, or a hallway going on. A *wide* opening is a doorway into a room wider
than any door (``door_max_m``): the doorless gap into a waiting area or a
living room, which people pick by its width ("the big opening on the left").
"""

from __future__ import annotations

import math

import numpy as np

from nlnav_cli.control.behaviours.counting import Turned, enter, feed, new_counter
from nlnav_cli.control.contracts import Failure
from nlnav_cli.control.motion.drive import follow
from nlnav_cli.control.motion.driver import CommandFailed, Driver, View
from nlnav_cli.control.params import ControlParams
from nlnav_cli.control.sensing.openings import DOOR, HALL, KindEvidence, SideCounter
from nlnav_cli.messages import ordinal
from nlnav_cli.sim.interfaces import RobotLimits

WIDE = "wide"
END_M = 0.15  # a far jamb this near the wall ahead is that wall: the opening ends the way
ROOM_HITS = 6  # a wide opening shows a room (KindEvidence.kind's count), never by default
WIDER_M = 0.025  # a gap reads wide once it measures this much over door_max_m + 0.05
# (jambs are measured to 1-2 cm; openings are drawn to 5 cm, so a 1.65 m one stays a door)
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
        end_s = s + lane_end(view.ax, view.ay, drv.limits, p.guard_margin_m)
        kinds = [
            as_kind(kind, counter, i, counter.kind(i, s), s, end_s, p)
            for i in range(len(counter.openings))
        ]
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
        view = drv.sense()
        s = drv.along(view)[0]
        end_s = s + lane_end(view.ax, view.ay, drv.limits, p.guard_margin_m)
        final = [
            i for i in range(len(counter.openings))
            if as_kind(kind, counter, i, counter.kind(i, s) or _final_kind(counter, i), math.inf,
                       end_s, p) == kind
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


def lane_end(ax: np.ndarray, ay: np.ndarray, limits: RobotLimits, margin_m: float) -> float:
    """How far ahead of the robot (axis frame) the way ends: the nearest hit in its lane."""
    lane = (ax > limits.half_length_m - 0.02) & (np.abs(ay) <= limits.half_width_m + margin_m)
    return float(np.min(ax[lane], initial=math.inf))


def as_kind(
    want: str,
    counter: SideCounter,
    i: int,
    seen: str | None,
    s: float,
    end_s: float,
    p: ControlParams,
) -> str | None:
    """The kind of opening ``i`` for a count of ``want``, the robot at ``s`` along the axis
    and the way ahead ending at ``end_s``.

    A wide opening is still a door for count_doors (a room is entered through it). For
    count_wide a doorway into a room reads WIDE once both jambs are seen farther apart
    than any door (``door_max_m`` + 0.05, by ``WIDER_M``) and a room shows through it and
    no hallway: at least ``ROOM_HITS`` room hits, three for each hit on the lines going on
    from the jambs (a door by default, passed with nothing seen, is no ground to call it
    wide). A junction can look like a door for a sweep or two (a bench in the far corner
    of a T bounds the gap; the crossing hall's far wall shows as a room), so it stays
    undecided while the robot comes up to it and is a plain door once passed.

    Never wide: an opening whose far jamb was never seen (no width to go by), or one whose
    far side is the wall that ends the way (where the hallway turns; doors by the corner
    show rooms through both its sides)."""
    if want != WIDE or seen != DOOR:
        return seen
    op = counter.openings[i]
    if not math.isfinite(op.far_s):
        return None
    if op.far_s - op.near_s <= p.door_max_m + 0.05 + WIDER_M or op.far_s >= end_s - END_M:
        return DOOR
    ev = counter.evidence[i] if i < len(counter.evidence) else KindEvidence()
    if ev.room >= max(ROOM_HITS, 3 * ev.hall):
        return WIDE
    return None if s <= op.far_s + 0.3 else DOOR
