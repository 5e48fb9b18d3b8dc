"""The scan readings that stopped a study path under lidar noise 0.05 m (issue 10).

Each test draws the noise many times from one seed: a reading that holds only without
noise, or only for most draws, fails.
"""

from __future__ import annotations

import math

import numpy as np
from test_control_geometry import LIMITS, Seg, cast, corridor, view_of

from nlnav_cli.control.behaviours.counting import jamb_beside
from nlnav_cli.control.motion.hall import doorway_ahead, obstacle_ahead
from nlnav_cli.sim.interfaces import Scan

DRAWS = 200


def noisy(scan: Scan, rng: np.random.Generator, sigma_m: float = 0.05) -> Scan:
    return Scan(0.0, scan.ranges_m + rng.normal(0.0, sigma_m, scan.ranges_m.size))


def room_facing_its_door(face_x: float) -> list[Seg]:
    """A room 3.5 m across (walls 1.45 m right, 2.05 m left) whose 0.9 m door is straight
    ahead in a wall ``face_x`` off, with a hallway across beyond it (house, room C)."""
    a, b = -0.45, 0.45
    segs: list[Seg] = [(-3.0, -1.45, face_x, -1.45), (-3.0, 2.05, face_x, 2.05)]
    segs += [(face_x, -1.45, face_x, a), (face_x, b, face_x, 2.05)]
    segs += [(face_x, a, face_x + 0.1, a), (face_x, b, face_x + 0.1, b)]
    segs += [(face_x + 1.3, -4.0, face_x + 1.3, 4.0)]  # the hallway's far wall
    return segs


def test_a_room_close_to_its_own_door_is_no_hallway_ending_in_a_doorway() -> None:
    # 0.28 m from the wall's face: its hits, pulled nearer by the noise, are not the walls of
    # a 1 m hallway beside the robot (the study's path 3 stopped in room C, seed 4)
    rng = np.random.default_rng(4)
    clean = view_of(cast(room_facing_its_door(0.28)))
    assert doorway_ahead(clean, LIMITS.half_width_m, 1.8) is None
    scan = cast(room_facing_its_door(0.28))
    hits = [
        doorway_ahead(view_of(noisy(scan, rng)), LIMITS.half_width_m, 1.8) for _ in range(DRAWS)
    ]
    assert all(h is None for h in hits), sum(h is not None for h in hits)


def test_a_doorway_ending_a_hallway_is_still_found_under_the_official_noise() -> None:
    segs: list[Seg] = [(-2.0, -0.6, 1.5, -0.6), (-2.0, 0.6, 1.5, 0.6)]
    segs += [(1.5, -0.6, 1.5, -0.45), (1.5, 0.45, 1.5, 0.6), (1.5, -3.0, 1.5, -0.6)]
    rng = np.random.default_rng(1)  # 0.01 m, as the official simulation (the window beside
    scan = cast(segs)  # the body, not up to 0.25 m ahead, must not lose it)
    hits = [
        doorway_ahead(view_of(noisy(scan, rng, 0.01)), LIMITS.half_width_m, 1.8) for _ in range(50)
    ]
    assert sum(h is not None and abs(h - 1.5) < 0.25 for h in hits) >= 40


def test_an_end_wall_under_noise_is_no_obstacle_and_a_post_is() -> None:
    # one beam thrown 0.15 m short cut the end wall's chain of hits in two (path 3's end):
    # before the fix 2 in 3 of these sweeps were "blocked"; now at most 1 in 200
    rng = np.random.default_rng(4)
    blocked = 0
    for end_x in (0.45, 0.55, 0.7):
        end = cast(corridor(end_x=end_x))
        for _ in range(DRAWS):
            blocked += obstacle_ahead(view_of(noisy(end, rng)), LIMITS.half_length_m, 0.21)
    assert blocked <= 3 * DRAWS // 200, blocked
    post: list[Seg] = [(0.5, -0.2, 0.5, 0.2), (0.5, -0.2, 0.9, -0.2), (0.5, 0.2, 0.9, 0.2)]
    boxed = cast(corridor() + post)
    posts = [
        obstacle_ahead(view_of(noisy(boxed, rng)), LIMITS.half_length_m, 0.21) for _ in range(DRAWS)
    ]
    assert all(posts), DRAWS - sum(posts)


def out_of_wide_opening() -> list[Seg]:
    """Just out of a 2 m doorless opening (its wall 0.03-0.13 m behind), facing across a
    1.1 m hallway that runs on 4 m to the left and 3 m to the right; the room behind is 5 m
    wide (apartment, in_living)."""
    segs: list[Seg] = []
    for sign, reach in ((1.0, 4.0), (-1.0, 3.0)):
        segs += [(-0.03, sign * 1.0, -0.03, sign * reach), (-0.13, sign * 1.0, -0.03, sign * 1.0)]
        segs += [(-0.13, sign * 1.0, -0.13, sign * 2.5), (-3.0, sign * 2.5, -0.13, sign * 2.5)]
        segs += [(-0.03, sign * reach, 1.07, sign * reach)]  # the hallway's ends
    segs += [(1.07, -3.0, 1.07, 4.0)]  # the hallway's far wall, across
    return segs


def test_the_jamb_beside_a_wide_opening_just_left_is_read_and_a_side_wall_is_not() -> None:
    v = view_of(cast(out_of_wide_opening()))
    for side in ("left", "right"):
        jamb = jamb_beside(v.ax, v.ay, side, 2.0)
        assert jamb is not None and math.isclose(jamb, 1.0, abs_tol=0.03)
    hall = view_of(cast(corridor()))  # a hallway's wall runs along the way: no jamb
    assert jamb_beside(hall.ax, hall.ay, "left", 2.0) is None
