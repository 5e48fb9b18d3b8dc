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
LANE_REACH_M = 1.0  # along the wall, either side: no other obstacle in an obstacle's free lane
TRIES_PER_OBSTACLE = 400
TURN_DEPTH_MAX_M = 1.5  # how far into a space an opening's turning zone reaches
ZONE_MARGIN_M = 0.1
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
    lanes: list[Rect] = []
    others = list(existing or [])
    spaces = [s[1:] for s in world.spaces]
    # Spaces are picked by wall length, hallways (narrow spaces) HALL_WEIGHT times as often:
    # clutter matters most where the robot follows walls and counts doors.
    weights = np.array(
        [2 * (r[2] - r[0] + r[3] - r[1]) * (HALL_WEIGHT if _is_hall(r) else 1.0) for r in spaces]
    )
    weights = weights / weights.sum()
    zones = {rect: _turn_zones(rect, grid) for rect in spaces}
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
        if cand is None or _near_opening(cand, rect, grid) or _in_zone(cand, zones[rect]):
            continue
        lane = _acceptable(cand, edge, gap, grid, world, others + placed)
        if lane is None:
            continue
        # Two obstacles never narrow the same stretch from both sides: each one's free lane,
        # carried LANE_REACH_M along the wall either way, stays clear of the others.
        foot = _foot(cand)
        if any(_overlap(lane, _foot(o)) for o in others + placed) or any(
            _overlap(foot, other_lane) for other_lane in lanes
        ):
            continue
        placed.append(cand)
        lanes.append(lane)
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


def _turn_zones(rect: Rect, grid: FreeGrid) -> list[Rect]:
    """Where the robot turns through each opening of a space: the opening's span carried
    into the space as deep as it is wide (an L-bend's corner square, the floor inside a door)."""
    x0, y0, x1, y1 = rect
    band = grid.res_m
    zones: list[Rect] = []
    for edge, strip in enumerate(
        (
            (x0, y0 - band, x1, y0),
            (x0, y1, x1, y1 + band),
            (x0 - band, y0, x0, y1),
            (x1, y0, x1 + band, y1),
        )
    ):
        free = grid.window(grid.free, strip).ravel()
        lo = x0 if edge < 2 else y0
        edges = np.flatnonzero(np.diff(np.concatenate(([0], free.view(np.int8), [0]))))
        for i0, i1 in zip(edges[0::2], edges[1::2], strict=True):
            a, b = lo + i0 * grid.res_m, lo + i1 * grid.res_m
            d = min(b - a, TURN_DEPTH_MAX_M)
            zones.append(
                {
                    0: (a, y0, b, y0 + d),
                    1: (a, y1 - d, b, y1),
                    2: (x0, a, x0 + d, b),
                    3: (x1 - d, a, x1, b),
                }[edge]
            )
    return zones


def _in_zone(ob: Obstacle, zones: list[Rect]) -> bool:
    h = ob.size / 2
    foot = (ob.x - h, ob.y - h, ob.x + h, ob.y + h)
    return any(_rect_distance(foot, z) < ZONE_MARGIN_M for z in zones)


def _acceptable(
    ob: Obstacle, edge: int, gap: float, grid: FreeGrid, world: World, others: list[Obstacle]
) -> Rect | None:
    """None if the obstacle breaks a rule, else the free lane beside it, carried along."""
    h = ob.size / 2
    foot = (ob.x - h, ob.y - h, ob.x + h, ob.y + h)
    if not grid.window(grid.free, foot).all():
        return None
    if any(_rect_distance(foot, d) < DOOR_CLEARANCE_M for d in world.doors):
        return None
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
        return None
    if not grid.window(grid.free, beside).all():
        return None
    for pose in world.poses.values():
        pt = (pose.x_m, pose.y_m, pose.x_m, pose.y_m)
        if _rect_distance(foot, pt) < POSE_CLEARANCE_M:
            return None
    for other in others:
        oh = other.size / 2
        ofoot = (other.x - oh, other.y - oh, other.x + oh, other.y + oh)
        if _rect_distance(foot, ofoot) < SPACING_M:
            return None
    r = LANE_REACH_M
    if edge < 2:
        return (beside[0] - r, beside[1], beside[2] + r, beside[3])
    return (beside[0], beside[1] - r, beside[2], beside[3] + r)


def _foot(ob: Obstacle) -> Rect:
    h = ob.size / 2
    return (ob.x - h, ob.y - h, ob.x + h, ob.y + h)


def _overlap(a: Rect, b: Rect) -> bool:
    return a[0] < b[2] and b[0] < a[2] and a[1] < b[3] and b[1] < a[3]


def _rect_distance(a: Rect, b: Rect) -> float:
    dx = max(b[0] - a[2], a[0] - b[2], 0.0)
    dy = max(b[1] - a[3], a[1] - b[3], 0.0)
    return float(np.hypot(dx, dy))
