"""Scan geometry and opening counting on hand-built scans (no physics).

The scans come from a tiny ray caster over axis-aligned wall segments, with the
robot at the origin facing +x: a corridor 1.2 m wide (walls at y = +-0.6).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from numpy.testing import assert_allclose

from nlnav_cli.control.motion.driver import View
from nlnav_cli.control.motion.hall import doorway_ahead, free_gaps, obstacle_ahead
from nlnav_cli.control.params import ControlParams
from nlnav_cli.control.sensing.geometry import (
    FAR_M,
    base_points,
    front_gap,
    side_distance,
    to_axis,
    wall_direction,
)
from nlnav_cli.control.sensing.openings import SideCounter, opening_span
from nlnav_cli.sim.interfaces import Pose2D, RobotLimits, Scan

LIMITS = RobotLimits(
    model="test",
    wheel_radius_m=0.033,
    wheel_separation_m=0.287,
    max_linear_mps=0.26,
    max_angular_radps=1.82,
    footprint_radius_m=0.255,
    half_length_m=0.08,
    half_width_m=0.153,
    lidar_offset_x_m=0.0,
)

Seg = tuple[float, float, float, float]  # x0, y0, x1, y1 (axis-aligned)


def cast(segments: list[Seg], *, yaw_rad: float = 0.0, x0: float = 0.0, y0: float = 0.0) -> Scan:
    """360 one-degree beams from (x0, y0) heading yaw; inf beyond 3.5 m."""
    ranges = np.full(360, math.inf)
    for i in range(360):
        a = yaw_rad + math.radians(i)
        dx, dy = math.cos(a), math.sin(a)
        best = math.inf
        for sx0, sy0, sx1, sy1 in segments:
            if abs(sy0 - sy1) < 1e-12 and abs(dy) > 1e-12:  # horizontal segment
                t = (sy0 - y0) / dy
                x = x0 + t * dx
                if t > 0 and min(sx0, sx1) - 1e-9 <= x <= max(sx0, sx1) + 1e-9:
                    best = min(best, t)
            elif abs(sx0 - sx1) < 1e-12 and abs(dx) > 1e-12:  # vertical segment
                t = (sx0 - x0) / dx
                y = y0 + t * dy
                if t > 0 and min(sy0, sy1) - 1e-9 <= y <= max(sy0, sy1) + 1e-9:
                    best = min(best, t)
        ranges[i] = best if 0.12 <= best <= 3.5 else math.inf
    return Scan(stamp_s=0.0, ranges_m=ranges)


def corridor(door_left: tuple[float, float] | None = None, end_x: float | None = None) -> list[Seg]:
    segs: list[Seg] = [(-5.0, -0.6, 5.0, -0.6)]
    if door_left is None:
        segs.append((-5.0, 0.6, 5.0, 0.6))
    else:
        a, b = door_left
        segs += [(-5.0, 0.6, a, 0.6), (b, 0.6, 5.0, 0.6), (a, 0.6, a, 0.7), (b, 0.6, b, 0.7)]
        segs += [(a - 1.0, 3.6, b + 1.0, 3.6)]  # the room's far wall
    if end_x is not None:
        segs.append((end_x, -0.6, end_x, 0.6))
    return segs


def test_side_distance_is_the_perpendicular_wall_distance() -> None:
    scan = cast(corridor())
    assert_allclose(side_distance(scan, "left", 10.0), 0.6, atol=1e-6)
    assert_allclose(side_distance(scan, "right", 10.0), 0.6, atol=1e-6)


def test_side_distance_ignores_a_few_dropped_beams() -> None:
    scan = cast(corridor())
    r = scan.ranges_m.copy()
    r[[85, 88, 93, 95]] = math.inf  # 4 of 21 beams lost
    assert_allclose(side_distance(Scan(0.0, r), "left", 10.0), 0.6, atol=0.01)


def test_side_distance_through_a_door_is_far() -> None:
    scan = cast(corridor(door_left=(-0.45, 0.45)))
    assert side_distance(scan, "left", 10.0) > 3.0


def test_askew_robot_still_measures_square_to_the_hallway() -> None:
    yaw = math.radians(4.0)
    scan = cast(corridor(), yaw_rad=yaw)
    assert_allclose(side_distance(scan, "left", 10.0, rel_yaw_rad=yaw), 0.6, atol=0.003)


def test_front_gap_measures_from_the_bumper_in_the_swept_lane() -> None:
    x, y = base_points(cast(corridor(end_x=2.0)), LIMITS)
    assert_allclose(front_gap(x, y, LIMITS, 0.06), 2.0 - LIMITS.half_length_m, atol=1e-6)
    x, y = base_points(cast(corridor()), LIMITS)
    assert front_gap(x, y, LIMITS, 0.06) == FAR_M


def test_wall_direction_finds_a_tilted_wall() -> None:
    yaw = math.radians(-3.0)  # robot turned 3 deg right: the walls look turned 3 deg left
    x, y = base_points(cast(corridor(), yaw_rad=yaw), LIMITS)
    ax, ay = to_axis(x, y, 0.0)
    fit = wall_direction(ax, ay, "left", 0.6)
    assert fit is not None
    assert_allclose(math.degrees(fit[0]), 3.0, atol=0.1)


def test_opening_span_finds_both_jambs() -> None:
    x, y = base_points(cast(corridor(door_left=(-0.1, 0.8))), LIMITS)
    near, far = opening_span(x, y, "left", 1.1)
    assert_allclose([near, far], [-0.1, 0.8], atol=0.03)


def test_free_gaps_between_obstacles() -> None:
    gaps = free_gaps(np.array([-0.6, -0.1, 0.2, 0.6]), 1.0)
    assert gaps == [(-1.0, -0.6), (-0.6, -0.1), (-0.1, 0.2), (0.2, 0.6), (0.6, 1.0)]


def feed_along(counter: SideCounter, world_segments, xs) -> list:
    """Move the robot along x through the world, feeding the counter one sweep per step."""
    found = []
    for x in xs:
        scan = cast(world_segments, x0=float(x))
        bx, by = base_points(scan, LIMITS)
        side_m = side_distance(scan, counter.side, 10.0)
        op = counter.update(float(x), 0.0, side_m, bx, by)
        if op is not None:
            found.append(op)
    return found


def two_doors_left() -> list[Seg]:
    segs: list[Seg] = [(-1.0, -0.6, 9.0, -0.6)]
    segs += [(-1.0, 0.6, 2.0, 0.6), (2.9, 0.6, 5.0, 0.6), (5.9, 0.6, 9.0, 0.6)]
    segs += [(2.0, 0.6, 2.0, 3.6), (2.9, 0.6, 2.9, 0.7), (5.0, 0.6, 5.0, 3.6), (5.9, 0.6, 5.9, 0.7)]
    segs += [(1.0, 3.6, 7.0, 3.6)]
    return segs


def test_counter_counts_each_door_once_with_its_extent() -> None:
    counter = SideCounter("left", ControlParams())
    found = feed_along(counter, two_doors_left(), np.arange(0.0, 7.0, 0.05))
    assert len(found) == 2
    assert_allclose([found[0].near_s, found[0].far_s], [2.0, 2.9], atol=0.06)
    assert_allclose([found[1].near_s, found[1].far_s], [5.0, 5.9], atol=0.06)
    assert_allclose(found[0].wall_m, 0.6, atol=0.02)


def test_counter_ignores_the_right_side_doors_when_counting_left() -> None:
    mirrored = [(x0, -y0, x1, -y1) for x0, y0, x1, y1 in two_doors_left()]
    counter = SideCounter("left", ControlParams())
    assert feed_along(counter, mirrored, np.arange(0.0, 7.0, 0.05)) == []
    counter = SideCounter("right", ControlParams())
    assert len(feed_along(counter, mirrored, np.arange(0.0, 7.0, 0.05))) == 2


def test_a_box_by_the_wall_is_not_an_opening_and_does_not_lower_the_baseline() -> None:
    # a 0.4 m box standing against the left wall at x 2.0..2.4, then plain wall
    segs: list[Seg] = [(-1.0, -0.6, 8.0, -0.6), (-1.0, 0.6, 8.0, 0.6)]
    segs += [(2.0, 0.2, 2.4, 0.2), (2.0, 0.2, 2.0, 0.6), (2.4, 0.2, 2.4, 0.6)]
    counter = SideCounter("left", ControlParams())
    assert feed_along(counter, segs, np.arange(0.0, 6.0, 0.05)) == []
    assert_allclose(counter.wall_distance(6.0, 0.0), 0.6, atol=0.02)


def test_a_narrow_gap_is_not_an_opening() -> None:
    # a 0.3 m slot in the wall: deep, but too narrow for the robot
    segs: list[Seg] = [(-1.0, -0.6, 8.0, -0.6), (-1.0, 0.6, 3.0, 0.6), (3.3, 0.6, 8.0, 0.6)]
    segs += [(3.0, 0.6, 3.0, 3.0), (3.3, 0.6, 3.3, 3.0)]
    counter = SideCounter("left", ControlParams())
    assert feed_along(counter, segs, np.arange(0.0, 6.0, 0.05)) == []


def test_leaving_a_wide_room_waits_for_a_wall_before_taking_the_baseline() -> None:
    # the left side is open (> 2 m) until x = 1.0, then a corridor wall with a door at 3..3.9
    segs: list[Seg] = [(-1.0, -0.6, 8.0, -0.6), (1.0, 0.6, 3.0, 0.6), (3.9, 0.6, 8.0, 0.6)]
    segs += [(3.0, 0.6, 3.0, 3.4), (3.9, 0.6, 3.9, 0.7)]
    counter = SideCounter("left", ControlParams())
    found = feed_along(counter, segs, np.arange(0.0, 6.0, 0.05))
    assert len(found) == 1
    assert_allclose(found[0].near_s, 3.0, atol=0.06)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_counter_under_noise_and_dropout(seed: int) -> None:
    rng = np.random.default_rng(seed)
    counter = SideCounter("left", ControlParams())
    found = []
    for x in np.arange(0.0, 7.0, 0.05):
        scan = cast(two_doors_left(), x0=float(x))
        r = scan.ranges_m + rng.normal(0.0, 0.02, 360)
        r[rng.random(360) < 0.05] = math.inf
        noisy = Scan(0.0, r)
        bx, by = base_points(noisy, LIMITS)
        op = counter.update(float(x), 0.0, side_distance(noisy, "left", 10.0), bx, by)
        if op is not None:
            found.append(op)
    assert len(found) == 2
    assert_allclose([found[0].near_s, found[1].near_s], [2.0, 5.0], atol=0.1)


def view_of(scan: Scan) -> View:
    x, y = base_points(scan, LIMITS)
    return View(scan, Pose2D(0.0, 0.0, 0.0), 0.0, x, y, x, y, 0.0, 0.0)


def test_an_end_wall_is_not_an_obstacle_but_a_post_is() -> None:
    assert not obstacle_ahead(view_of(cast(corridor(end_x=0.5))), LIMITS.half_length_m, 0.21)
    post: list[Seg] = [(0.5, -0.2, 0.5, 0.2), (0.5, -0.2, 0.9, -0.2), (0.5, 0.2, 0.9, 0.2)]
    assert obstacle_ahead(view_of(cast(corridor() + post)), LIMITS.half_length_m, 0.21)


def test_a_wall_met_at_a_slant_is_not_an_obstacle() -> None:
    scan = cast([(0.6, -3.0, 0.6, 3.0)], yaw_rad=math.radians(40.0))
    assert not obstacle_ahead(view_of(scan), LIMITS.half_length_m, 0.21)


def test_a_doorway_across_the_hallway_is_found() -> None:
    # the hallway (walls at +-0.6) runs into a wall at x = 1.5 with a 0.9 m door in it
    segs: list[Seg] = [(-2.0, -0.6, 1.5, -0.6), (-2.0, 0.6, 1.5, 0.6)]
    segs += [(1.5, -0.6, 1.5, -0.45), (1.5, 0.45, 1.5, 0.6), (1.5, -3.0, 1.5, -0.6)]
    door = doorway_ahead(view_of(cast(segs)), LIMITS.half_width_m, 1.8)
    assert door is not None
    assert_allclose(door, 1.5, atol=0.1)
    assert doorway_ahead(view_of(cast(corridor())), LIMITS.half_width_m, 1.8) is None


def l_bend_right(door: tuple[float, float] | None) -> list[Seg]:
    """The hallway (walls at +-0.6) ends in a wall at x = 1.5; its right wall stops at
    x = 0.4, where a side hallway goes off right; ``door`` (y from, to) is in the end wall."""
    segs: list[Seg] = [(-2.0, 0.6, 1.5, 0.6), (-2.0, -0.6, 0.4, -0.6), (0.4, -0.6, 0.4, -3.0)]
    if door is None:
        return [*segs, (1.5, -3.0, 1.5, 0.6)]
    lo, hi = door
    return [*segs, (1.5, -3.0, 1.5, lo), (1.5, hi, 1.5, 0.6), (1.5, lo, 1.6, lo)]


def test_a_doorway_flush_with_the_side_that_opens_at_the_end_is_found() -> None:
    # the L-bend of the apartment: the door in the end wall reaches 0.1 m past the right
    # wall's line, where the side hallway opens; the end wall runs on past its jamb
    door = doorway_ahead(view_of(cast(l_bend_right((-0.7, 0.1)))), LIMITS.half_width_m, 1.8)
    assert door is not None
    assert_allclose(door, 1.5, atol=0.1)
    assert doorway_ahead(view_of(cast(l_bend_right(None))), LIMITS.half_width_m, 1.8) is None
    # a crossing instead (the left wall stops at x = 0.4 too): a door across the cross hall
    # is for cross_junction, not the end of this hall
    crossing = [seg for seg in l_bend_right((-0.7, 0.1)) if seg != (-2.0, 0.6, 1.5, 0.6)]
    crossing += [(-2.0, 0.6, 0.4, 0.6), (0.4, 0.6, 0.4, 3.0)]
    assert doorway_ahead(view_of(cast(crossing)), LIMITS.half_width_m, 1.8) is None


def test_median_is_numpys_bit_for_bit() -> None:
    """geometry.median replaces np.median on the controller's hot path: same float, odd and
    even sizes, ties, one element; nan for none."""
    from nlnav_cli.control.sensing.geometry import median

    rng = np.random.default_rng(7)
    for n in [1, 2, 3, 4, 5, 36, 37, 360, *rng.integers(1, 400, size=200).tolist()]:
        a = rng.normal(0.0, rng.uniform(0.01, 5.0), size=n)
        if n % 3 == 0:
            a = np.round(a, 1)  # ties
        assert median(a) == float(np.median(a)), n
    assert math.isnan(median(np.array([])))
