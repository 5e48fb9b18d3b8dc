"""pass_things_left/right N: drive on past N things standing against that side's wall.

People give the way by what they pass: "after the second plant, the next door on the
right", "go past both benches, then the door on your left". A bench or a plant against
the wall is no opening, so the counters leave it out; this behaviour counts it. From each
sweep it takes the hits on that side that stand out from the wall line (kept by a
``SideCounter``, which a thing never moves) by ``THING_MIN_DEPTH_M`` or more, yet stay
clear of the robot's own lane: what the follower steers past is not passed by the wall.
Their places along the axis are grouped into things, each one's extent growing as more
of it is seen. The robot stops ``pass_beyond_m`` past the Nth one's far edge, so a count
started there counts what comes after it. The route graph's mirror is
``eval.graph.surroundings.things_beside``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from nlnav_cli.control.behaviours.counting import Turned, drive_past, feed, new_counter
from nlnav_cli.control.contracts import Failure
from nlnav_cli.control.motion.driver import Driver, View

THING_MIN_DEPTH_M = 0.2  # stands this far out from the wall line (a bench, a plant: 0.3-0.6)
LOOK_BEHIND_M = 1.0  # hits read from this far behind the robot...
LOOK_AHEAD_M = 2.5  # ...to this far ahead (an end wall farther off is not read as a thing)
SPLIT_M = 0.25  # hits farther apart than this along the axis are two things
BESIDE_M = 0.3  # a thing ending this little behind the robot is beside it: still to pass
# (the landing of a turn can stop abreast of a bench that stands right at the corner)
MIN_HITS = 3  # a thing is seen in one sweep by at least this many hits


@dataclass(frozen=True)
class Thing:
    """Something against the wall, by its extent along the axis (odometry s)."""

    near_s: float
    far_s: float


class ThingSpotter:
    """The things against one side's wall, merged over sweeps, in order along the axis."""

    def __init__(self, side: str, lane_m: float) -> None:
        self.sign = 1.0 if side == "left" else -1.0
        self.lane_m = lane_m  # half the robot's width and the guard's margin
        self.things: list[Thing] = []

    def update(self, s: float, wall_m: float | None, ax: np.ndarray, ay: np.ndarray) -> None:
        if wall_m is None or wall_m - THING_MIN_DEPTH_M <= self.lane_m:
            return  # no wall line yet, or a side too narrow for anything to stand by it
        lat = self.sign * ay
        sel = (lat > self.lane_m) & (lat < wall_m - THING_MIN_DEPTH_M)
        sel &= (ax > -LOOK_BEHIND_M) & (ax < LOOK_AHEAD_M)
        xs = np.sort(s + ax[sel])
        if xs.size < MIN_HITS:
            return
        cuts = np.flatnonzero(np.diff(xs) > SPLIT_M) + 1
        for group in np.split(xs, cuts):
            if group.size >= MIN_HITS:
                self._merge(Thing(float(group[0]), float(group[-1])))

    def _merge(self, seen: Thing) -> None:
        """One thing with every one it touches: a bench first seen in two parts (half of it
        hidden) is one bench once a sweep shows the whole of it."""
        touching = [
            t for t in self.things
            if seen.near_s <= t.far_s + SPLIT_M and seen.far_s >= t.near_s - SPLIT_M
        ]  # fmt: skip
        near = min([seen.near_s, *(t.near_s for t in touching)])
        far = max([seen.far_s, *(t.far_s for t in touching)])
        rest = [t for t in self.things if t not in touching]
        self.things = sorted([*rest, Thing(near, far)], key=lambda t: t.near_s)

    def ahead_of(self, s: float) -> list[Thing]:
        return [t for t in self.things if t.far_s > s]


def pass_things(
    drv: Driver,
    side: str,
    n: int,
    *,
    seed: bool = True,
    after_s: float | None = None,
    turned: Turned | None = None,
) -> None:
    """Drive on past N things against ``side``'s wall; stop just past the Nth one."""
    p = drv.params
    counter = new_counter(drv, side, seed, after_s, turned)  # keeps the wall line
    spotter = ThingSpotter(side, drv.limits.half_width_m + p.guard_margin_m)
    s0 = drv.along()[0] - BESIDE_M
    drv.counted, drv.target = 0, n

    def goal() -> float | None:
        things = spotter.ahead_of(s0)
        return things[n - 1].far_s + p.pass_beyond_m if len(things) >= n else None

    def seen(view: View) -> None:
        feed(drv, counter, view)
        s, l_robot = drv.along(view)
        spotter.update(s, counter.wall_distance(s, l_robot), view.ax, view.ay)
        drv.counted = sum(1 for t in spotter.ahead_of(s0) if t.far_s < s)

    def failed(s: float) -> Failure:
        passed = sum(1 for t in spotter.ahead_of(s0) if t.far_s < s)
        return Failure("robot.things_not_found", {"counted": passed, "wanted": n, "side": side})

    drive_past(drv, goal, seen, failed)
