"""Clutter: boxes and person-sized cylinders placed by the seed against the walls.

The rules keep every route drivable: an obstacle stands against a solid stretch
of wall (never in a door or within ``DOOR_CLEARANCE_M`` of any opening), leaves
at least ``PASSAGE_M`` free beside it, keeps away from named poses and from the
other obstacles, so a hallway is narrowed but never closed.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from nlnav_cli.sim.walls import FreeGrid, rasterise
from nlnav_cli.sim.world import WALL_THICKNESS_M, Rect, World

SIZE_RANGE_M = (0.3, 0.5)
WALL_GAP_M = (0.0, 0.05)  # touching or near the wall
DOOR_CLEARANCE_M = 0.6  # from any door or junction opening
PASSAGE_M = 0.65  # free width left beside an obstacle
POSE_CLEARANCE_M = 0.6  # from a named pose to the obstacle's edge
SPACING_M = 0.7  # edge to edge between two obstacles
TRIES_PER_OBSTACLE = 400
HALL_WIDTH_M = 2.0  # a space narrower than this is a hallway
HALL_WEIGHT = 3.0


class Obstacle(NamedTuple):
    kind: str  # "box" (size = side) or "cylinder" (size = diameter)
    x: float
    y: float
    size: float


def place_clutter(
    world: World, n: int, rng: np.random.Generator, existing: list[Obstacle] | None = None
) -> list[Obstacle]:
    """Up to ``n`` obstacles (fewer only if the world has no room left for them)."""
    grid = rasterise(world.free_rects(), WALL_THICKNESS_M)
    placed: list[Obstacle] = []
    others = list(existing or [])
    spaces = [s[1:] for s in world.spaces]
    # Spaces are picked by wall length, hallways (narrow spaces) HALL_WEIGHT times as often:
    # clutter matters most where the robot follows walls and counts doors.
    weights = np.array(
        [2 * (r[2] - r[0] + r[3] - r[1]) * (HALL_WEIGHT if _is_hall(r) else 1.0) for r in spaces]
    )
    weights = weights / weights.sum()
    for _ in range(n * TRIES_PER_OBSTACLE):
        if len(placed) == n:
            break
        rect = spaces[int(rng.choice(len(spaces), p=weights))]
        edge = int(rng.integers(4))
        size = float(rng.uniform(*SIZE_RANGE_M))
        kind = "box" if rng.random() < 0.5 else "cylinder"
        gap = float(rng.uniform(*WALL_GAP_M))
        along = float(rng.random())
        cand = _candidate(rect, edge, size, gap, along, kind)
        if cand is None or _near_opening(cand, rect, grid):
            continue
        if _acceptable(cand, edge, gap, grid, world, others + placed):
            placed.append(cand)
    return placed


def _is_hall(rect: Rect) -> bool:
    return min(rect[2] - rect[0], rect[3] - rect[1]) < HALL_WIDTH_M


def _candidate(
    rect: Rect, edge: int, size: float, gap: float, along: float, kind: str
) -> Obstacle | None:
    """Edges: 0 south, 1 north, 2 west, 3 east; ``along`` in [0, 1) picks the spot."""
    x0, y0, x1, y1 = rect
    lo, hi = (x0, x1) if edge < 2 else (y0, y1)
    if hi - lo < size:
        return None
    t = lo + size / 2 + along * (hi - lo - size)
    off = gap + size / 2
    cx, cy = {
        0: (t, y0 + off),
        1: (t, y1 - off),
        2: (x0 + off, t),
        3: (x1 - off, t),
    }[edge]
    return Obstacle(kind, round(cx, 3), round(cy, 3), round(size, 3))


def _near_opening(ob: Obstacle, rect: Rect, grid: FreeGrid) -> bool:
    """Free floor just outside the space's edges (a door, a junction with the next space)
    within DOOR_CLEARANCE_M of the obstacle."""
    c = DOOR_CLEARANCE_M + ob.size / 2 + grid.res_m  # a cell more: cells are tested by centre
    near = (ob.x - c, ob.y - c, ob.x + c, ob.y + c)
    band = grid.res_m
    x0, y0, x1, y1 = rect
    strips = (
        (x0, y0 - band, x1, y0),
        (x0, y1, x1, y1 + band),
        (x0 - band, y0, x0, y1),
        (x1, y0, x1 + band, y1),
    )
    for sx0, sy0, sx1, sy1 in strips:
        clip = (max(sx0, near[0]), max(sy0, near[1]), min(sx1, near[2]), min(sy1, near[3]))
        if clip[0] < clip[2] and clip[1] < clip[3] and grid.window(grid.free, clip).any():
            return True
    return False


def _acceptable(
    ob: Obstacle, edge: int, gap: float, grid: FreeGrid, world: World, others: list[Obstacle]
) -> bool:
    h = ob.size / 2
    foot = (ob.x - h, ob.y - h, ob.x + h, ob.y + h)
    if not grid.window(grid.free, foot).all():
        return False
    if any(_rect_distance(foot, d) < DOOR_CLEARANCE_M for d in world.doors):
        return False
    c = DOOR_CLEARANCE_M
    strip_d = 0.05
    # Behind the obstacle and DOOR_CLEARANCE_M either side of it: solid, no opening.
    behind, beside = {
        0: (
            (foot[0] - c, foot[1] - gap - strip_d, foot[2] + c, foot[1] - gap),
            (foot[0], foot[3], foot[2], foot[3] + PASSAGE_M),
        ),
        1: (
            (foot[0] - c, foot[3] + gap, foot[2] + c, foot[3] + gap + strip_d),
            (foot[0], foot[1] - PASSAGE_M, foot[2], foot[1]),
        ),
        2: (
            (foot[0] - gap - strip_d, foot[1] - c, foot[0] - gap, foot[3] + c),
            (foot[2], foot[1], foot[2] + PASSAGE_M, foot[3]),
        ),
        3: (
            (foot[2] + gap, foot[1] - c, foot[2] + gap + strip_d, foot[3] + c),
            (foot[0] - PASSAGE_M, foot[1], foot[0], foot[3]),
        ),
    }[edge]
    if grid.window(grid.free, behind).any():
        return False
    if not grid.window(grid.free, beside).all():
        return False
    for pose in world.poses.values():
        pt = (pose.x_m, pose.y_m, pose.x_m, pose.y_m)
        if _rect_distance(foot, pt) < POSE_CLEARANCE_M:
            return False
    for other in others:
        oh = other.size / 2
        ofoot = (other.x - oh, other.y - oh, other.x + oh, other.y + oh)
        if _rect_distance(foot, ofoot) < SPACING_M:
            return False
    return True


def _rect_distance(a: Rect, b: Rect) -> float:
    dx = max(b[0] - a[2], a[0] - b[2], 0.0)
    dy = max(b[1] - a[3], a[1] - b[3], 0.0)
    return float(np.hypot(dx, dy))
