"""Clutter placement: along walls, never in or near a door, never closing a hallway."""

from __future__ import annotations

import math

import numpy as np
import pytest

from nlnav_cli.sim.clutter import (
    DOOR_CLEARANCE_M,
    LANE_REACH_M,
    PASSAGE_M,
    POSE_CLEARANCE_M,
    SPACING_M,
    Obstacle,
    place_clutter,
)
from nlnav_cli.sim.world import load_world

SEEDS = range(12)


def _footprint(ob: Obstacle) -> tuple[float, float, float, float]:
    h = ob.size / 2
    return (ob.x - h, ob.y - h, ob.x + h, ob.y + h)


def _gap(a: tuple[float, ...], b: tuple[float, ...]) -> float:
    dx = max(b[0] - a[2], a[0] - b[2], 0.0)
    dy = max(b[1] - a[3], a[1] - b[3], 0.0)
    return math.hypot(dx, dy)


def _space_of(world, ob: Obstacle):
    f = _footprint(ob)
    for space in world.spaces:
        _, x0, y0, x1, y1 = space
        if x0 <= f[0] and f[2] <= x1 and y0 <= f[1] and f[3] <= y1:
            return space
    return None


@pytest.mark.parametrize("name", ["house", "office"])
def test_clutter_rules(name: str) -> None:
    world = load_world(name)
    total = 0
    for seed in SEEDS:
        obs = place_clutter(world, 6, np.random.default_rng(seed))
        assert len(obs) == 6
        total += len(obs)
        for i, ob in enumerate(obs):
            assert ob.kind in ("box", "cylinder")
            assert 0.3 <= ob.size <= 0.5
            foot = _footprint(ob)
            space = _space_of(world, ob)
            assert space is not None, ob  # wholly inside one space, so never in a door
            _, x0, y0, x1, y1 = space
            to_wall = min(foot[0] - x0, x1 - foot[2], foot[1] - y0, y1 - foot[3])
            assert to_wall <= 0.05 + 1e-6, ob  # against a wall
            for door in world.doors:
                assert _gap(foot, door) >= DOOR_CLEARANCE_M - 1e-6, (ob, door)
            for pose in world.poses.values():
                assert _gap(foot, (pose.x_m, pose.y_m, pose.x_m, pose.y_m)) >= POSE_CLEARANCE_M
            for other in obs[:i]:
                assert _gap(foot, _footprint(other)) >= SPACING_M - 1e-6
            # the way stays passable: free width from the obstacle to the opposite side
            sides = {
                "west": (foot[0] - x0, x1 - foot[2]),
                "east": (x1 - foot[2], foot[0] - x0),
                "south": (foot[1] - y0, y1 - foot[3]),
                "north": (y1 - foot[3], foot[1] - y0),
            }
            against = min(sides, key=lambda k: sides[k][0])
            assert sides[against][1] >= PASSAGE_M - 1e-6, (ob, against)
    assert total == 6 * len(SEEDS)


def test_clutter_is_deterministic_and_varies_with_the_seed() -> None:
    world = load_world("house")
    a = place_clutter(world, 6, np.random.default_rng(3))
    b = place_clutter(world, 6, np.random.default_rng(3))
    c = place_clutter(world, 6, np.random.default_rng(4))
    assert a == b and a != c


def test_clutter_never_at_a_junction() -> None:
    """hall1 opens into hall2 and the entrance: no obstacle within the clearance of those."""
    world = load_world("house")
    junctions = [(1.2, 6.5, 1.2, 7.7), (0.0, 1.5, 1.2, 1.5), (6.8, 6.5, 8.0, 6.5)]
    for seed in SEEDS:
        for ob in place_clutter(world, 10, np.random.default_rng(seed)):
            for j in junctions:
                assert _gap(_footprint(ob), j) >= DOOR_CLEARANCE_M - 1e-6, (ob, j)


def test_a_crowded_world_gets_fewer_rather_than_bad_ones() -> None:
    world = load_world("house")
    obs = place_clutter(world, 40, np.random.default_rng(0))
    assert 10 < len(obs) < 40
    for i, ob in enumerate(obs):
        for other in obs[:i]:
            assert _gap(_footprint(ob), _footprint(other)) >= SPACING_M - 1e-6


def test_two_obstacles_never_pinch_a_hallway() -> None:
    """A box already stands on hall1's east wall: nothing placed on the west wall within
    LANE_REACH_M along the hall may leave less than PASSAGE_M between the two."""
    world = load_world("house")
    box = Obstacle("box", 1.0, 4.6, 0.4)  # x 0.8..1.2: hall1 is 0..1.2 wide
    for seed in range(40):
        for ob in place_clutter(world, 8, np.random.default_rng(seed), [box]):
            f = _footprint(ob)
            if world.region_at(ob.x, ob.y) != "hall1" or f[0] > 0.05:
                continue  # only obstacles against hall1's west wall
            along_gap = max(f[1] - 4.8, 4.4 - f[3])
            if along_gap < LANE_REACH_M:
                assert 0.8 - f[2] >= PASSAGE_M - 1e-6, ob
    # and the rule really bites: without the box, that stretch of west wall gets obstacles
    free_spots = [
        ob
        for seed in range(40)
        for ob in place_clutter(world, 8, np.random.default_rng(seed))
        if world.region_at(ob.x, ob.y) == "hall1"
        and _footprint(ob)[0] <= 0.05
        and 3.4 < ob.y < 5.8
        and 0.8 - _footprint(ob)[2] < PASSAGE_M
    ]
    assert free_spots, "no obstacle ever stood there, so the test above proved nothing"
