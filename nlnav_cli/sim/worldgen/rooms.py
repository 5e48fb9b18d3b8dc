"""Rooms, doors and furniture along the walls of a hall skeleton (all in whole centimetres).

Each long side of each hall is cut into stretches of solid wall (between junctions, bends
and dead ends). Along a stretch, rooms are laid side by side, sharing 10 cm walls, each with
one or two doors (or one doorless opening) that start at least 30 cm from the stretch's ends.
A room that would come closer than a wall's thickness to anything already placed is made
shallower, or left out.
"""

from __future__ import annotations

import random
from dataclasses import dataclass, field

from nlnav_cli.sim.worldgen.layout import Hall, Rect, grid

WALL_CM = 10
DOOR_WIDTH_CM = (70, 160)
OPENING_WIDTH_CM = (150, 300)  # doorless openings
DOOR_GAP_CM = (30, 300)  # solid wall between neighbouring doors on one side
CORNER_GAP_CM = (30, 200)  # from a corner, bend, junction or dead end to the first door
ROOM_DEPTH_CM = (200, 500)
ROOM_FRONT_CM = (200, 450)  # least width of a room along its hall
MIN_DEPTH_CM = 200
TWO_DOOR_P = 0.15
OPENING_P = 0.12
NAMES = ("office", "store", "kitchen", "classroom", "lab", "meeting", "bedroom", "bath")
OPEN_NAMES = ("lounge", "waiting", "living_room")


@dataclass(frozen=True)
class Side:
    hall: Hall
    name: str  # "west" | "east" | "south" | "north"
    line: int  # the wall's inner face (x for west/east, y for south/north)
    outward: int  # -1 or +1 along the side's normal
    along: str  # "y" for west/east sides, "x" for south/north


@dataclass(frozen=True)
class Stretch:
    side: Side
    a: int
    b: int


@dataclass
class Room:
    region: str
    rect: Rect
    doors: list[Rect]
    side: Side
    front: tuple[int, int]  # extent along the hall
    door_spans: list[tuple[int, int]]
    depth: int


@dataclass
class Plan:
    halls: list[Hall]
    rooms: list[Room] = field(default_factory=list)
    spaces: list[Rect] = field(default_factory=list)


def sides(hall: Hall) -> list[Side]:
    x0, y0, x1, y1 = hall.rect
    if hall.axis == "y":
        return [Side(hall, "west", x0, -1, "y"), Side(hall, "east", x1, 1, "y")]
    return [Side(hall, "south", y0, -1, "x"), Side(hall, "north", y1, 1, "x")]


def stretches(side: Side, halls: list[Hall]) -> list[Stretch]:
    """The parts of a side's wall line not open to another hall."""
    x0, y0, x1, y1 = side.hall.rect
    lo, hi = (y0, y1) if side.along == "y" else (x0, x1)
    cuts: list[tuple[int, int]] = []
    for other in halls:
        if other is side.hall:
            continue
        ox0, oy0, ox1, oy1 = other.rect
        if side.along == "y":
            edge = ox1 if side.outward < 0 else ox0
            span = (max(lo, oy0), min(hi, oy1))
        else:
            edge = oy1 if side.outward < 0 else oy0
            span = (max(lo, ox0), min(hi, ox1))
        if edge == side.line and span[1] > span[0]:
            cuts.append(span)
    out: list[Stretch] = []
    pos = lo
    for ca, cb in sorted(cuts):
        if ca > pos:
            out.append(Stretch(side, pos, ca))
        pos = max(pos, cb)
    if hi > pos:
        out.append(Stretch(side, pos, hi))
    return out


def separation(a: Rect, b: Rect) -> int:
    """Gap between two rectangles (negative when they overlap), the larger of the two axes."""
    return max(b[0] - a[2], a[0] - b[2], b[1] - a[3], a[1] - b[3])


def _room_rect(side: Side, front: tuple[int, int], depth: int) -> Rect:
    near = side.line + side.outward * WALL_CM
    far = near + side.outward * depth
    n0, n1 = sorted((near, far))
    if side.along == "y":
        return (n0, front[0], n1, front[1])
    return (front[0], n0, front[1], n1)


def _door_rect(side: Side, span: tuple[int, int]) -> Rect:
    n0, n1 = sorted((side.line, side.line + side.outward * WALL_CM))
    if side.along == "y":
        return (n0, span[0], n1, span[1])
    return (span[0], n0, span[1], n1)


def _fit(plan: Plan, side: Side, front: tuple[int, int], depth: int) -> int | None:
    """The deepest depth (<= ``depth``) at which the room keeps a wall from everything."""
    while depth >= MIN_DEPTH_CM:
        rect = _room_rect(side, front, depth)
        if all(separation(rect, s) >= WALL_CM for s in plan.spaces):
            return depth
        depth -= 50
    return None


def fill_stretch(rng: random.Random, plan: Plan, st: Stretch, counter: list[int]) -> None:
    # Rooms keep a wall's thickness from the stretch's ends: a joining hall, or the hall's
    # end wall (a 10 cm step there, never an accidental opening).
    a, b = st.a + WALL_CM, st.b - WALL_CM
    pos = st.a + grid(rng, *CORNER_GAP_CM)
    room_start = a
    while pos + DOOR_WIDTH_CM[0] + CORNER_GAP_CM[0] <= st.b:
        two = rng.random() < TWO_DOOR_P
        opening = not two and rng.random() < OPENING_P
        spans: list[tuple[int, int]] = []
        p = pos
        for _ in range(2 if two else 1):
            w = grid(rng, *(OPENING_WIDTH_CM if opening else DOOR_WIDTH_CM))
            spans.append((p, p + w))
            p += w + grid(rng, 50, 300)
        last = spans[-1][1]
        if last + CORNER_GAP_CM[0] > st.b:  # the door would come too close to the end
            spans = [s for s in spans if s[1] + CORNER_GAP_CM[0] <= st.b]
            if not spans:
                break
            last = spans[-1][1]
        end = max(last + grid(rng, 10, 150), room_start + grid(rng, *ROOM_FRONT_CM))
        end = min(end, b)
        if end < last + 10 or end - room_start < 150:
            break
        depth = grid(rng, *ROOM_DEPTH_CM) + (100 if opening else 0)
        got = _fit(plan, st.side, (room_start, end), depth)
        if got is not None:
            counter[0] += 1
            names = OPEN_NAMES if opening else NAMES
            region = f"{rng.choice(names)}_{counter[0]}"
            rect = _room_rect(st.side, (room_start, end), got)
            doors = [_door_rect(st.side, s) for s in spans]
            plan.rooms.append(Room(region, rect, doors, st.side, (room_start, end), spans, got))
            plan.spaces.append(rect)
        room_start = end + WALL_CM
        pos = max(room_start + grid(rng, 10, 80), last + grid(rng, *DOOR_GAP_CM))


def furnish_halls(rng: random.Random, plan: Plan) -> list[tuple[str, int, int, int]]:
    """Benches (boxes) and plants (cylinders) against the walls of halls 1.4 m wide or more."""
    items: list[tuple[str, int, int, int]] = []
    door_spans: dict[int, list[tuple[int, int]]] = {}
    for room in plan.rooms:
        door_spans.setdefault(id(room.side.hall), []).extend(room.door_spans)
    for hall in plan.halls:
        x0, y0, x1, y1 = hall.rect
        width = (x1 - x0) if hall.axis == "y" else (y1 - y0)
        if width < 140:
            continue
        busy = door_spans.get(id(hall), [])
        for side in sides(hall):
            for st in stretches(side, plan.halls):
                if rng.random() < 0.5:
                    continue
                kind = rng.choice(("box", "cylinder"))
                size = grid(rng, 35, 55) if kind == "box" else grid(rng, 30, 50)
                if width - size - 5 < 85:
                    continue
                lo, hi = st.a + 150, st.b - 150
                if hi <= lo:
                    continue
                t = grid(rng, lo, hi)
                if any(s0 - 50 - size < t < s1 + 50 + size for s0, s1 in busy):
                    continue
                if any(_close(it, hall, t) for it in items):
                    continue
                inward = side.line - side.outward * (size // 2 + 5)
                inward = inward // 5 * 5 if side.outward > 0 else -(-inward // 5) * 5
                x, y = (inward, t) if side.along == "y" else (t, inward)
                items.append((kind, x, y, size))
    return items


def _close(item: tuple[str, int, int, int], hall: Hall, t: int) -> bool:
    _, x, y, _ = item
    x0, y0, x1, y1 = hall.rect
    if not (x0 <= x <= x1 and y0 <= y <= y1):
        return False
    along = y if hall.axis == "y" else x
    return abs(along - t) < 150
