"""World files: a line-based text format a person can edit to draw their own house.

A world is free space (named rectangles, grouped into regions), doors (openings
cut through the walls between spaces), named poses and optional furniture. The
walls are not written down: ``walls.py`` builds them around the free space.
The format is documented in ``worlds/README.md``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

from nlnav_cli.files import MAX_WORLD_BYTES, read_text
from nlnav_cli.messages import say
from nlnav_cli.paths import worlds_dir
from nlnav_cli.sim.interfaces import Pose2D

Rect = tuple[float, float, float, float]  # x0, y0, x1, y1 (metres)
WALL_THICKNESS_M = 0.1
WALL_HEIGHT_M = 0.5
_EPS = 1e-9
MAX_EXTENT_M = 100.0  # walls are rasterised on a fine grid; this keeps it a few MB


class WorldError(ValueError):
    """A world that cannot be loaded; the message names the file and, if known, the line."""

    def __init__(self, message: str, *, path: str = "", line: int | None = None) -> None:
        super().__init__(message)
        self.path = path
        self.line = line


@dataclass(frozen=True)
class Furniture:
    kind: str  # "box" (square, size = side) or "cylinder" (size = diameter)
    x_m: float
    y_m: float
    size_m: float


@dataclass(frozen=True, eq=False)
class World:
    name: str
    path: Path
    spaces: tuple[tuple[str, float, float, float, float], ...]  # (region, x0, y0, x1, y1)
    doors: tuple[Rect, ...]
    poses: dict[str, Pose2D]  # world frame
    regions: tuple[str, ...]  # in order of first appearance
    furniture: tuple[Furniture, ...]
    wall_boxes: tuple[Rect, ...]  # merged wall rectangles, built from free space
    bounds: Rect  # outer extent of the walls

    def region_at(self, x_m: float, y_m: float) -> str | None:
        """The region of the space rectangle containing the point (doors and walls: None)."""
        for region, x0, y0, x1, y1 in self.spaces:
            if x0 <= x_m <= x1 and y0 <= y_m <= y1:
                return region
        return None

    def free_rects(self) -> tuple[Rect, ...]:
        return tuple(s[1:] for s in self.spaces) + self.doors


def load_world(name_or_path: str | Path) -> World:
    """A shipped world by name (``house``) or any world file by path."""
    text_name = str(name_or_path)
    path = Path(text_name)
    special = not _is_file(path) and not _is_dir(path) and _exists(path)  # read_text refuses it
    if not _is_file(path) and not special:
        stem = text_name.removesuffix(".world")
        shipped = worlds_dir() / f"{stem}.world"
        if "/" in text_name or "\\" in text_name or not stem.strip() or not _is_file(shipped):
            if text_name.strip() and _is_dir(path):
                raise WorldError(say("world.not_a_file", path=path), path=str(path))
            known = ", ".join(shipped_worlds()) or "none"
            raise WorldError(say("cli.world_not_found", name=text_name, known=known))
        path = shipped
    try:
        # utf-8-sig: a byte-order mark from a Windows editor
        text = read_text(path, max_bytes=MAX_WORLD_BYTES, encoding="utf-8-sig")
    except (OSError, UnicodeDecodeError) as exc:
        raise WorldError(say("world.unreadable", path=path, why=exc), path=str(path)) from None
    return parse_world(text, path)


def _is_file(path: Path) -> bool:
    try:
        return path.is_file()
    except (OSError, ValueError):  # a name too long, or with a NUL in it
        return False


def _exists(path: Path) -> bool:
    try:
        return path.exists()
    except (OSError, ValueError):
        return False


def _is_dir(path: Path) -> bool:
    try:
        return path.is_dir()
    except (OSError, ValueError):
        return False


def shipped_worlds() -> list[str]:
    return sorted(p.stem for p in worlds_dir().glob("*.world"))


def parse_world(text: str, path: str | Path = "<world>") -> World:
    """Parse and check a world file's text; any problem raises WorldError naming the line."""
    from nlnav_cli.sim.walls import wall_rectangles  # local: walls imports Rect from here

    p = Path(path)
    name = p.stem
    spaces: list[tuple[str, float, float, float, float]] = []
    space_lines: list[int] = []
    doors: list[Rect] = []
    door_lines: list[int] = []
    poses: dict[str, Pose2D] = {}
    pose_lines: dict[str, int] = {}
    furniture: list[Furniture] = []
    furniture_lines: list[int] = []

    def fail(lineno: int | None, why: str) -> WorldError:
        if lineno is None:
            return WorldError(say("world.error_file", path=p, why=why), path=str(p))
        return WorldError(
            say("cli.bad_world", path=p, line=lineno, why=why), path=str(p), line=lineno
        )

    def numbers(lineno: int, words: list[str], count: int, what: str) -> list[float]:
        if len(words) != count:
            raise fail(lineno, say("world.arity", keyword=what, count=count, got=len(words)))
        out = []
        for w in words:
            try:
                v = float(w)
            except ValueError:
                raise fail(lineno, say("world.bad_number", word=w)) from None
            if not math.isfinite(v) or abs(v) > 1000.0:
                raise fail(lineno, say("world.bad_number", word=w))
            out.append(v)
        return out

    def rect(lineno: int, vals: list[float]) -> Rect:
        x0, y0, x1, y1 = vals
        if x1 - x0 < 0.05 - _EPS or y1 - y0 < 0.05 - _EPS:
            raise fail(lineno, say("world.bad_rect"))
        return (x0, y0, x1, y1)

    for lineno, raw in enumerate(text.splitlines(), start=1):
        words = raw.split("#", 1)[0].split()
        if not words:
            continue
        key, args = words[0].lower(), words[1:]
        if key == "name":
            if len(args) != 1:
                raise fail(lineno, say("world.arity", keyword="name", count=1, got=len(args)))
            name = args[0]
        elif key == "space":
            if len(args) != 5:
                raise fail(lineno, say("world.arity", keyword="space", count=5, got=len(args)))
            spaces.append((args[0], *rect(lineno, numbers(lineno, args[1:], 4, "space"))))
            space_lines.append(lineno)
        elif key == "door":
            doors.append(rect(lineno, numbers(lineno, args, 4, "door")))
            door_lines.append(lineno)
        elif key == "pose":
            if len(args) != 4:
                raise fail(lineno, say("world.arity", keyword="pose", count=4, got=len(args)))
            x, y, deg = numbers(lineno, args[1:], 3, "pose")
            if args[0] in poses:
                raise fail(
                    lineno, say("world.duplicate_pose", pose=args[0], other=pose_lines[args[0]])
                )
            poses[args[0]] = Pose2D(
                x, y, math.atan2(math.sin(math.radians(deg)), math.cos(math.radians(deg)))
            )
            pose_lines[args[0]] = lineno
        elif key in ("box", "cylinder"):
            x, y, size = numbers(lineno, args, 3, key)
            if not 0.05 <= size <= 3.0:
                raise fail(lineno, say("world.bad_size", size=size))
            furniture.append(Furniture(key, x, y, size))
            furniture_lines.append(lineno)
        else:
            raise fail(lineno, say("world.unknown_keyword", word=words[0]))

    if not spaces:
        raise fail(None, say("world.no_space"))
    xs0 = [r[1] for r in spaces] + [d[0] for d in doors]
    ys0 = [r[2] for r in spaces] + [d[1] for d in doors]
    xs1 = [r[3] for r in spaces] + [d[2] for d in doors]
    ys1 = [r[4] for r in spaces] + [d[3] for d in doors]
    width, height = max(xs1) - min(xs0), max(ys1) - min(ys0)
    if max(width, height) > MAX_EXTENT_M:
        raise fail(None, say("world.too_big", width=width, height=height, limit=MAX_EXTENT_M))
    _check_overlaps(spaces, space_lines, fail)
    all_free: list[Rect] = [s[1:] for s in spaces] + doors
    for rect_, lineno in zip(doors, door_lines, strict=True):
        touching = {i for i, s in enumerate(spaces) if _touch(rect_, s[1:])}
        if len(touching) < 2:
            raise fail(lineno, say("world.door_alone"))
    if "start" not in poses:
        raise fail(None, say("world.no_start"))
    for pname, pose in poses.items():
        if not _inside_any(pose.x_m, pose.y_m, [s[1:] for s in spaces], margin_m=0.15):
            raise fail(pose_lines[pname], say("world.pose_outside", pose=pname))
    for item, lineno in zip(furniture, furniture_lines, strict=True):
        if not _inside_any(item.x_m, item.y_m, all_free, margin_m=0.0):
            raise fail(lineno, say("world.furniture_outside"))

    regions = tuple(dict.fromkeys(s[0] for s in spaces))
    walls = wall_rectangles(all_free, WALL_THICKNESS_M)
    xs = [v for r in walls for v in (r[0], r[2])]
    ys = [v for r in walls for v in (r[1], r[3])]
    return World(
        name=name,
        path=p,
        spaces=tuple(spaces),
        doors=tuple(doors),
        poses=poses,
        regions=regions,
        furniture=tuple(furniture),
        wall_boxes=tuple(walls),
        bounds=(min(xs), min(ys), max(xs), max(ys)),
    )


def _check_overlaps(spaces, space_lines, fail) -> None:  # type: ignore[no-untyped-def]
    for i, a in enumerate(spaces):
        for j in range(i):
            b = spaces[j]
            if a[0] != b[0] and _overlap_area(a[1:], b[1:]) > _EPS:
                raise fail(
                    space_lines[i],
                    say("world.overlap", region=a[0], other=b[0], other_line=space_lines[j]),
                )


def _overlap_area(a: Rect, b: Rect) -> float:
    w = min(a[2], b[2]) - max(a[0], b[0])
    h = min(a[3], b[3]) - max(a[1], b[1])
    return max(w, 0.0) * max(h, 0.0)


def _touch(a: Rect, b: Rect) -> bool:
    """Rectangles that share an edge segment of positive length (or overlap)."""
    w = min(a[2], b[2]) - max(a[0], b[0])
    h = min(a[3], b[3]) - max(a[1], b[1])
    return (w > _EPS and h > -_EPS) or (h > _EPS and w > -_EPS)


def _inside_any(x: float, y: float, rects: list[Rect], margin_m: float) -> bool:
    return any(
        r[0] + margin_m <= x <= r[2] - margin_m and r[1] + margin_m <= y <= r[3] - margin_m
        for r in rects
    )
