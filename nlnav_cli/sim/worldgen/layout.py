"""Hall skeletons for generated worlds: straight, L-bend, T, 4-way crossing and loop.

All coordinates are whole centimetres on a 5 cm grid (the world format's grid), so the same
seed always prints the same bytes. A hall is one or more axis-aligned rectangles sharing a
region name; where halls meet, the junction square belongs to one of them.
"""

from __future__ import annotations

import random
from dataclasses import dataclass

# Documented ranges (centimetres); worlds/README.md lists them.
HALL_WIDTH_CM = (90, 250)
HALL_LENGTH_CM = (500, 3000)  # one hall segment, end to end
BRANCH_LENGTH_CM = (300, 1200)  # the arms of a T or a crossing, the leg after a bend
LOOP_SIDE_CM = (900, 2200)  # outer size of a ring corridor
KINDS = ("straight", "bend", "tee", "cross", "loop")

Rect = tuple[int, int, int, int]  # x0, y0, x1, y1 in cm


@dataclass(frozen=True)
class Hall:
    region: str
    rect: Rect
    axis: str  # "x" (runs east-west) or "y" (runs north-south)


@dataclass(frozen=True)
class Skeleton:
    kind: str
    halls: tuple[Hall, ...]
    start: tuple[int, int, int]  # x, y (cm), heading in degrees: at a hall end, facing along it


def grid(rng: random.Random, lo_cm: int, hi_cm: int) -> int:
    """A uniform draw on the 5 cm grid in [lo, hi]."""
    return 5 * rng.randint(-(-lo_cm // 5), hi_cm // 5)


def width(rng: random.Random) -> int:
    return grid(rng, *HALL_WIDTH_CM)


def skeleton(rng: random.Random, kind: str | None = None) -> Skeleton:
    kind = kind or rng.choice(KINDS)
    w1 = width(rng)
    if kind == "loop":
        return _loop(rng)
    long_hall = rng.random() < 0.2
    length = grid(rng, 2000, HALL_LENGTH_CM[1]) if long_hall else grid(rng, 600, 1600)
    start = (w1 // 2 // 5 * 5, 60, 90)
    main = Hall("hall_1", (0, 0, w1, length), "y")
    if kind == "straight":
        return Skeleton(kind, (main,), start)
    w2 = width(rng)
    if kind == "bend":
        leg = grid(rng, *BRANCH_LENGTH_CM)
        if rng.random() < 0.5:  # bend right (east)
            second = Hall("hall_2", (w1, length - w2, w1 + leg, length), "x")
        else:  # bend left (west)
            second = Hall("hall_2", (-leg, length - w2, 0, length), "x")
        # The bend's corner square stays in hall_1; its outer wall runs on: an L.
        return Skeleton(kind, (main, second), start)
    west, east = grid(rng, *BRANCH_LENGTH_CM), grid(rng, *BRANCH_LENGTH_CM)
    cross = Hall("hall_2", (-west, length, w1 + east, length + w2), "x")
    if kind == "tee":
        return Skeleton(kind, (main, cross), start)
    north = grid(rng, *BRANCH_LENGTH_CM)
    beyond = Hall("hall_3", (0, length + w2, w1, length + w2 + north), "y")
    return Skeleton("cross", (main, cross, beyond), start)


def _loop(rng: random.Random) -> Skeleton:
    """A ring: four corridors round a core, the corner squares in the south and north ones."""
    sx, sy = grid(rng, *LOOP_SIDE_CM), grid(rng, *LOOP_SIDE_CM)
    ws, we, wn, ww = (min(width(rng), 180) for _ in range(4))
    halls = (
        Hall("hall_south", (0, 0, sx, ws), "x"),
        Hall("hall_east", (sx - we, ws, sx, sy - wn), "y"),
        Hall("hall_north", (0, sy - wn, sx, sy), "x"),
        Hall("hall_west", (0, ws, ww, sy - wn), "y"),
    )
    return Skeleton("loop", halls, (60, ws // 2 // 5 * 5, 0))
