"""Opening kinds (issue 10, class 2): a door into a room told from a hallway going on, by the scan.

Hand-built scans from the ray caster of tests/test_control_geometry.py: the
robot drives along a 1.2 m corridor (walls at y = +-0.6) past one opening on
the left, and the counter sums what it sees through it.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from test_control_geometry import LIMITS, Seg, cast

from nlnav_cli.control.params import ControlParams
from nlnav_cli.control.sensing.geometry import base_points, side_distance
from nlnav_cli.control.sensing.openings import DOOR, HALL, SideCounter


def with_left(opening: list[Seg], a: float, b: float) -> list[Seg]:
    return [(-2.0, -0.6, 9.0, -0.6), (-2.0, 0.6, a, 0.6), (b, 0.6, 9.0, 0.6)] + opening


def room_behind(a: float, b: float, lo: float, hi: float) -> list[Seg]:
    """A room x lo..hi, y 0.7..3.7, entered through a door a..b in the 0.1 m wall."""
    return [
        (a, 0.6, a, 0.7), (b, 0.6, b, 0.7),
        (lo, 0.7, a, 0.7), (b, 0.7, hi, 0.7),
        (lo, 0.7, lo, 3.7), (hi, 0.7, hi, 3.7), (lo, 3.7, hi, 3.7),
    ]  # fmt: skip


def hall_off(a: float, b: float) -> list[Seg]:
    """A side hallway a..b wide going on north past the lidar's reach."""
    return [(a, 0.6, a, 8.0), (b, 0.6, b, 8.0)]


def drive_past(segs: list[Seg], xs: np.ndarray, counter: SideCounter, noise_m: float, seed: int):
    """Feed ``counter`` a sweep at each x of ``xs`` (the robot on y = 0); yield (x, bx, by)."""
    rng = np.random.default_rng(seed)
    for x in xs:
        scan = cast(segs, x0=float(x))
        if noise_m:
            r = scan.ranges_m + rng.normal(0.0, noise_m, scan.ranges_m.size)
            scan = type(scan)(0.0, r)
        bx, by = base_points(scan, LIMITS)
        counter.update(float(x), 0.0, side_distance(scan, "left", 10.0), bx, by)
        yield float(x), bx, by


def kinds_seen(segs: list[Seg], xs: np.ndarray, noise_m: float = 0.0, seed: int = 0) -> list:
    counter = SideCounter("left", ControlParams())
    for _ in drive_past(segs, xs, counter, noise_m, seed):
        pass
    return [counter.kind(i, float(xs[-1])) for i in range(len(counter.openings))]


ALONG = np.arange(0.0, 6.0, 0.05)


@pytest.mark.parametrize(
    ("opening", "far_jamb", "kind"),
    [
        (room_behind(3.0, 3.9, 1.5, 5.5), 3.9, DOOR),  # a plain door, room on both sides
        (room_behind(3.0, 3.9, 2.75, 6.0), 3.9, DOOR),  # 0.15 m from the room's corner
        (room_behind(3.0, 5.0, 1.8, 6.5), 5.0, DOOR),  # a 2 m doorless opening into a room
        (hall_off(3.0, 3.9), 3.9, HALL),  # a 0.9 m side corridor
        (hall_off(3.0, 4.2), 4.2, HALL),
        (hall_off(3.0, 5.5), 5.5, HALL),  # 2.5 m wide
    ],
)
@pytest.mark.parametrize("noise_m", [0.0, 0.01])
def test_the_kind_of_an_opening_is_read_from_what_shows_through_it(
    opening: list[Seg], far_jamb: float, kind: str, noise_m: float
) -> None:
    segs = with_left(opening, 3.0, far_jamb)
    assert kinds_seen(segs, ALONG, noise_m) == [kind]


def test_the_kind_is_known_by_the_time_the_robot_is_beside_the_opening() -> None:
    # so count_doors/halls can stop at the right one without driving past it
    door = with_left(room_behind(3.0, 3.9, 1.5, 5.5), 3.0, 3.9)
    assert kinds_seen(door, np.arange(0.0, 3.2, 0.05)) == [DOOR]
    hall = with_left(hall_off(3.0, 4.2), 3.0, 4.2)
    assert kinds_seen(hall, np.arange(0.0, 3.4, 0.05)) == [HALL]


# -- class 1: an opening beside the robot when a count starts -------------------------------
def test_a_straight_side_wall_is_found_beside_a_door_but_not_in_a_door_frame() -> None:
    from test_control_exit_pass import room
    from test_control_geometry import corridor

    from nlnav_cli.control.sensing.openings import straight_wall

    def wall(segs: list[Seg], **pose: float) -> float | None:
        x, y = base_points(cast(segs, **pose), LIMITS)
        return straight_wall(x, y, "left", 2.0)

    assert wall(corridor(door_left=(-0.45, 0.45))) == pytest.approx(0.6, abs=0.02)
    assert wall(corridor(door_left=(-0.3, 0.6))) == pytest.approx(0.6, abs=0.02)
    assert wall(room([("e", 0.2, 1.1)])) == pytest.approx(1.5, abs=0.02)  # a room's wall is one
    # in the east door frame of the room, facing out across a hallway
    frame = room([("e", 0.2, 1.1)]) + [(1.6, 0.2, 1.6, -1.5), (1.6, 1.1, 1.6, 1.5)]
    assert wall(frame, x0=1.55, y0=0.65) is None


# -- count_wide: a doorless opening wider than any door, told from doors and junctions --------
def wide_calls(segs: list[Seg], xs: np.ndarray, noise_m: float = 0.0, seed: int = 0) -> list:
    """What count_wide_left makes of each opening at every sweep (``kinds.as_kind``),
    the robot driving along y = 0 at the x of ``xs``; then at the end, as when the drive
    stops there."""
    from nlnav_cli.control.behaviours.kinds import WIDE, as_kind, lane_end

    p = ControlParams()
    counter = SideCounter("left", p)
    calls: list[list] = []
    for x, bx, by in drive_past(segs, xs, counter, noise_m, seed):
        end_x = x + lane_end(bx, by, LIMITS, p.guard_margin_m)
        calls.append(
            [as_kind(WIDE, counter, i, counter.kind(i, x), x, end_x, p)
             for i in range(len(counter.openings))]
        )  # fmt: skip
    last = [counter.kind(i, math.inf) or DOOR for i in range(len(counter.openings))]
    calls.append([as_kind(WIDE, counter, i, k, math.inf, end_x, p) for i, k in enumerate(last)])
    return calls


def first_call(calls: list[list]) -> list:
    """Each opening's first decided kind (what the count acts on), in order."""
    n = len(calls[-1])
    return [next((c[i] for c in calls if len(c) > i and c[i] is not None), None) for i in range(n)]


@pytest.mark.parametrize("noise_m", [0.0, 0.01, 0.03])
def test_a_doorless_opening_wider_than_any_door_is_wide_before_the_robot_passes_it(
    noise_m: float,
) -> None:
    from nlnav_cli.control.behaviours.kinds import WIDE

    segs = with_left(room_behind(3.0, 5.0, 1.8, 6.5), 3.0, 5.0)  # 2 m, no door
    calls = wide_calls(segs, ALONG, noise_m)
    assert first_call(calls) == [WIDE]
    decided = next(x for x, c in zip(ALONG, calls, strict=False) if c and c[0] == WIDE)
    assert decided < 5.0  # before the far jamb: the robot need not back up to enter


@pytest.mark.parametrize("noise_m", [0.0, 0.01, 0.03])
@pytest.mark.parametrize(
    "opening",
    [
        room_behind(3.0, 4.6, 1.8, 6.5),  # a 1.6 m double door: the widest door
        room_behind(3.0, 4.65, 1.8, 6.5),  # 1.65 m: no wider than door_max_m + 0.05
        room_behind(3.0, 3.9, 1.5, 5.5),  # a plain door
        hall_off(3.0, 5.5),  # a 2.5 m side hallway
    ],
)
def test_doors_and_side_hallways_are_never_wide(opening: list[Seg], noise_m: float) -> None:
    from nlnav_cli.control.behaviours.kinds import WIDE

    far = max(s[0] for s in opening if s[1] == 0.6)
    calls = wide_calls(with_left(opening, 3.0, far), ALONG, noise_m)
    assert all(WIDE not in c for c in calls)


def test_a_junction_at_the_end_is_never_wide() -> None:
    """The way ends at a crossing hall 2.4 m across, a bench in its far corner (the clinic's
    side corridor meeting the hall): the bench bounds the gap on the left at 1.9 m and the
    crossing hall's far wall shows through it as a room would, but so do the crossing
    hall's walls on the lines going on from the jambs. Nor is the right arm wide, whose far
    side is the wall ahead."""
    from nlnav_cli.control.behaviours.kinds import WIDE

    b0, b1 = 0.85, 1.35
    segs: list[Seg] = [
        (-2.0, 0.6, 3.0, 0.6), (-2.0, -0.6, 3.0, -0.6),  # the corridor, up to the crossing
        (3.0, 0.6, 3.0, 8.0), (3.0, -0.6, 3.0, -8.0),  # the crossing hall's near wall
        (5.4, -8.0, 5.4, 8.0),  # ... and its far wall, ahead
        (4.9, b0, 5.4, b0), (4.9, b0, 4.9, b1), (4.9, b1, 5.4, b1),  # the bench
    ]  # fmt: skip
    calls = wide_calls(segs, np.arange(0.0, 4.95, 0.05))
    assert calls[-1] and all(WIDE not in c for c in calls)


def test_a_wide_opening_just_before_a_dead_end_is_wide() -> None:
    # 0.4 m of wall past it, then the end wall; the right wall runs on across from it
    from nlnav_cli.control.behaviours.kinds import WIDE

    segs: list[Seg] = [
        (-2.0, 0.6, 3.0, 0.6), (5.0, 0.6, 5.4, 0.6), (-2.0, -0.6, 5.4, -0.6),
        (5.4, -0.6, 5.4, 0.6), *room_behind(3.0, 5.0, 1.8, 6.5),
    ]  # fmt: skip
    assert first_call(wide_calls(segs, np.arange(0.0, 4.95, 0.05))) == [WIDE]


def test_an_opening_with_nothing_seen_through_it_is_not_wide() -> None:
    # 1.8 m onto open floor beyond the lidar's reach: a door by default once passed, but
    # nothing shows it is a room, so it is not called wide (the hall the robot came out
    # into, seen from its doorway)
    from nlnav_cli.control.behaviours.kinds import WIDE

    calls = wide_calls(with_left([], 3.0, 4.8), ALONG)
    assert calls[-1] and all(WIDE not in c for c in calls)
