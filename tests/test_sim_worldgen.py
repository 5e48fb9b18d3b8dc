"""Generated worlds: the same seed gives the same bytes, every world loads, the robot fits
at every named pose, and the documented ranges hold."""

from __future__ import annotations

import functools
import math
import re

import pytest

from nlnav_cli.cli import main
from nlnav_cli.sim.robots import robot_limits
from nlnav_cli.sim.simulator import Simulator
from nlnav_cli.sim.world import World, parse_world
from nlnav_cli.sim.worldgen import generate
from nlnav_cli.sim.worldgen.layout import KINDS

SEEDS = range(120)
EPS = 1e-6


@functools.cache
def world(seed: int, kind: str | None = None) -> World:
    """Parsed once per test session: building the walls is most of a world's load time."""
    return parse_world(generate(seed, kind), f"random_{seed}.world")


def test_the_same_seed_gives_the_same_bytes() -> None:
    for seed in (0, 1, 17, 123456):
        assert generate(seed) == generate(seed)
    assert len({generate(s) for s in range(20)}) == 20


def test_every_world_loads_and_every_pose_fits_geometrically() -> None:
    """A disc of the robot's footprint radius (the largest, waffle_pi) around every pose is
    free floor, clear of furniture: the robot can turn on the spot wherever it is put."""
    radius = robot_limits("waffle_pi").footprint_radius_m + 0.02
    for seed in SEEDS:
        w = world(seed)
        assert {"start", "hall_end"} <= set(w.poses)
        assert sum(name.startswith("in_") for name in w.poses) >= 1, seed
        free = w.free_rects()
        for name, pose in w.poses.items():
            for k in range(24):
                a = 2 * math.pi * k / 24
                x, y = pose.x_m + radius * math.cos(a), pose.y_m + radius * math.sin(a)
                assert any(r[0] <= x <= r[2] and r[1] <= y <= r[3] for r in free), (seed, name)
            for f in w.furniture:
                reach = f.size_m / 2 * (math.sqrt(2) if f.kind == "box" else 1.0) + radius
                assert math.hypot(f.x_m - pose.x_m, f.y_m - pose.y_m) > reach, (seed, name)


def _halls(w: World) -> list[tuple[float, float, float, float]]:
    return [s[1:] for s in w.spaces if s[0].startswith("hall_")]


def test_documented_ranges_hold() -> None:
    kinds: set[str] = set()
    two_door_rooms = openings = hall_furniture = room_furniture = long_halls = 0
    for seed in SEEDS:
        text = generate(seed)
        kinds.add(re.search(r"\((\w+)\)", text.splitlines()[0]).group(1))  # type: ignore[union-attr]
        w = world(seed)
        halls = _halls(w)
        for x0, y0, x1, y1 in halls:
            assert 0.9 - EPS <= min(x1 - x0, y1 - y0) <= 2.5 + EPS
            assert max(x1 - x0, y1 - y0) <= 30.0 + EPS
            long_halls += max(x1 - x0, y1 - y0) >= 20.0
        per_room: dict[str, int] = {}
        for d in w.doors:
            across, along = sorted((d[2] - d[0], d[3] - d[1]))
            assert across == pytest.approx(0.1)
            assert 0.7 - EPS <= along <= 3.0 + EPS
            openings += along > 1.6 + EPS
            room = next(s[0] for s in w.spaces if not s[0].startswith("hall_") and _touch(d, s[1:]))
            per_room[room] = per_room.get(room, 0) + 1
        two_door_rooms += sum(n == 2 for n in per_room.values())
        _doors_apart(w)
        for f in w.furniture:
            in_hall = any(h[0] <= f.x_m <= h[2] and h[1] <= f.y_m <= h[3] for h in halls)
            hall_furniture += in_hall
            room_furniture += not in_hall
    assert kinds == set(KINDS)
    assert min(two_door_rooms, openings, hall_furniture, room_furniture, long_halls) >= 5


def _touch(a: tuple[float, ...], b: tuple[float, ...]) -> bool:
    w = min(a[2], b[2]) - max(a[0], b[0])
    h = min(a[3], b[3]) - max(a[1], b[1])
    return (w > EPS and h > -EPS) or (h > EPS and w > -EPS)


def _doors_apart(w: World) -> None:
    """Doors in one wall line keep >= 0.3 m of wall between them and from the hall's ends."""
    lines: dict[tuple[str, float], list[tuple[float, float]]] = {}
    for d in w.doors:
        if d[2] - d[0] < d[3] - d[1]:  # in a north-south wall
            lines.setdefault(("x", round(d[0], 2)), []).append((d[1], d[3]))
        else:
            lines.setdefault(("y", round(d[1], 2)), []).append((d[0], d[2]))
    for spans in lines.values():
        spans.sort()
        for (_, a1), (b0, _) in zip(spans, spans[1:], strict=False):
            assert b0 - a1 >= 0.3 - EPS or b0 - a1 < -EPS  # overlapping: walls across a hall
    halls = _halls(w)
    for d in w.doors:
        own = [h for h in halls if _touch(d, h)]
        assert len(own) == 1
        x0, y0, x1, y1 = own[0]
        if d[2] - d[0] < d[3] - d[1]:  # from the hall's end walls
            assert d[1] >= y0 + 0.3 - EPS and d[3] <= y1 - 0.3 + EPS
        else:
            assert d[0] >= x0 + 0.3 - EPS and d[2] <= x1 - 0.3 + EPS
        for h in halls:  # from junctions and bends: every other hall
            if h is not own[0]:
                gap = max(h[0] - d[2], d[0] - h[2], h[1] - d[3], d[1] - h[3])
                assert gap >= 0.3 - EPS


@pytest.mark.parametrize("kind", KINDS)
def test_the_robot_starts_at_every_pose_in_the_simulator(kind: str) -> None:
    w = world(7, kind)
    with Simulator(w, start="start") as sim:
        for name in w.poses:
            sim.reset(name)  # refuses a pose that puts the body into a wall or furniture
            assert sim.region() is not None
            assert sim.collisions == 0


def test_cli_prints_the_world_file(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["world", "--random", "42"]) == 0
    out = capsys.readouterr().out
    assert out == generate(42)
    assert parse_world(out).name == "random_42"
