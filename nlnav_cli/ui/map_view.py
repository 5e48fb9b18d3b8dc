"""Pictures of the robot's own map: text for the terminal (rich) and a PNG (matplotlib, optional).

The terminal picture shows what the robot knows (walls, free floor, unknown),
its trail, its saved places and itself as an arrow, in the map frame turned so
that the heading it started with points up. The PNG adds, when the caller passes the
world and the simulator's truth, the true walls faintly underneath and the
true trail beside the estimated one, so a person can see drift. Only this ui
module draws the truth; the control layer never sees it.
"""

from __future__ import annotations

import copy
import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from rich.text import Text

from nlnav_cli.control.mapping.grid import OccupancyGrid
from nlnav_cli.sim.interfaces import Pose2D

ARROWS = "→↗↑↖←↙↓↘"  # by heading, counter-clockwise from the map's +x
WALL, FLOOR, UNKNOWN, TRAIL, PLACE = "█", "·", " ", "•", "◆"


class PlotUnavailable(RuntimeError):
    """matplotlib is not installed (the optional [plot] extra)."""


@dataclass(frozen=True)
class MapScene:
    """Everything drawn, in the map frame."""

    grid: OccupancyGrid
    pose: Pose2D
    trail: tuple[tuple[float, float], ...]
    places: tuple[tuple[str, Pose2D], ...]


def scene_of(session: Any) -> MapScene | None:
    """The scene of a dialog Session (engineer D's), or None when it has no map."""
    tracker = session.executor.tracker
    grid = getattr(tracker, "grid", None)
    if grid is None:
        return None
    if getattr(session, "driving", False):  # another thread moves the robot: draw a copy
        grid = copy.copy(grid)
        grid.logodds = grid.logodds.copy()
    pose = session.pose() if hasattr(session, "pose") else tracker.pose
    places = tuple(session.kb.all_items()) if hasattr(session.kb, "all_items") else ()
    return MapScene(grid, pose, tuple(getattr(tracker, "trail", ())), places)


def _up(x: Any, y: Any) -> tuple[Any, Any]:
    """Map frame -> picture frame: the start heading points up, left is left."""
    return -y, x


def _known_box(scene: MapScene) -> tuple[float, float, float, float]:
    """(u0, v0, u1, v1) of what is worth drawing, in the picture frame."""
    g = scene.grid
    xs, ys = g.cell_centres()
    rows, cols = np.nonzero(~g.unknown())
    px = [scene.pose.x_m, *(p.x_m for _, p in scene.places)]
    py = [scene.pose.y_m, *(p.y_m for _, p in scene.places)]
    if len(rows):
        px += [float(xs[cols.min()]), float(xs[cols.max()])]
        py += [float(ys[rows.min()]), float(ys[rows.max()])]
    us, vs = _up(np.array(px), np.array(py))
    m = 0.3
    return float(us.min()) - m, float(vs.min()) - m, float(us.max()) + m, float(vs.max()) + m


def render(scene: MapScene, width: int = 80, height: int | None = None) -> Text:
    """The map as rich Text at most ``width`` characters wide and ``height`` rows tall (a
    character is twice as tall as wide), drawn with the heading the robot started with
    pointing up."""
    width = max(20, int(width))
    u0, v0, u1, v1 = _known_box(scene)
    cell_w = max((u1 - u0) / width, scene.grid.resolution_m)  # metres per character column
    if height is not None:
        cell_w = max(cell_w, (v1 - v0) / (2.0 * max(4, int(height))))
    cell_h = 2.0 * cell_w
    n_cols = max(1, min(width, math.ceil((u1 - u0) / cell_w)))
    n_rows = max(1, math.ceil((v1 - v0) / cell_h))
    g = scene.grid
    xs, ys = g.cell_centres()
    gu, gv = _up(*np.meshgrid(xs, ys))
    ci = np.floor((gu - u0) / cell_w).astype(int)
    ri = np.floor((v1 - gv) / cell_h).astype(int)  # row 0 at the top
    inside = (ci >= 0) & (ci < n_cols) & (ri >= 0) & (ri < n_rows)
    occ = np.zeros((n_rows, n_cols), dtype=bool)
    free = np.zeros((n_rows, n_cols), dtype=bool)
    occ[ri[inside & g.occupied()], ci[inside & g.occupied()]] = True
    free[ri[inside & g.free()], ci[inside & g.free()]] = True
    chars = np.where(occ, WALL, np.where(free, FLOOR, UNKNOWN)).astype(object)
    styles = np.where(occ, "bold", np.where(free, "dim", "")).astype(object)

    def put(x: float, y: float, ch: str, style: str) -> tuple[int, int] | None:
        u, v = _up(x, y)
        c, r = int((u - u0) // cell_w), int((v1 - v) // cell_h)
        if 0 <= r < n_rows and 0 <= c < n_cols:
            chars[r, c], styles[r, c] = ch, style
            return r, c
        return None

    for x, y in scene.trail:
        put(x, y, TRAIL, "yellow")
    labels: list[tuple[int, int, str]] = []
    for name, p in scene.places:
        at = put(p.x_m, p.y_m, PLACE, "bold cyan")
        if at is not None:
            labels.append((at[0], at[1] + 1, name))
    for r, c, name in labels:
        _label(chars, styles, r, c, name)
    octant = round((scene.pose.yaw_rad + math.pi / 2) / (math.pi / 4)) % 8
    put(scene.pose.x_m, scene.pose.y_m, ARROWS[octant], "bold green")
    out = Text(no_wrap=True, overflow="crop")
    for r in range(n_rows):
        for c in range(n_cols):
            out.append(chars[r, c], style=styles[r, c] or None)
        if r < n_rows - 1:
            out.append("\n")
    return _trim(out)


def legend() -> str:
    """What the map's characters mean (one line)."""
    from nlnav_cli.messages import say

    return say("chat.map_legend", wall=WALL, floor=FLOOR, trail=TRAIL, place=PLACE, me=ARROWS[2])


def _label(chars: np.ndarray, styles: np.ndarray, r: int, c: int, name: str) -> None:
    """Write ``name`` beside the mark at (r, c): right, left, above or below, wherever it
    covers no wall; to the right over whatever is there when no side is clear."""
    n_rows, n_cols = chars.shape
    n = len(name)
    spots = [(r, c + 1), (r, c - n), (r - 1, c - n // 2), (r + 1, c - n // 2)]
    for rr, cc in spots:
        if 0 <= rr < n_rows and cc >= 0 and cc + n <= n_cols:
            span = chars[rr, cc : cc + n]
            if all(ch not in (WALL, PLACE) and ch not in ARROWS for ch in span):
                break
    else:
        rr, cc = r, c + 1
    for k, ch in enumerate(name):
        if 0 <= rr < n_rows and 0 <= cc + k < n_cols:
            chars[rr, cc + k], styles[rr, cc + k] = ch, "cyan"


def _trim(text: Text) -> Text:
    """Drop blank lines at the top and bottom."""
    lines = text.split("\n")
    keep = [i for i, ln in enumerate(lines) if ln.plain.strip()]
    if not keep:
        return text
    return Text("\n").join(lines[keep[0] : keep[-1] + 1])


def map_text(session: Any, width: int = 80, height: int | None = None) -> str:
    """The map as plain text with its legend (what the piped chat prints for :map)."""
    scene = scene_of(session)
    if scene is None:
        from nlnav_cli.messages import say

        return say("chat.map_unavailable")
    return render(scene, width, height).plain + "\n" + legend()


def save_png(
    path: str | Path,
    scene: MapScene,
    *,
    true_walls: Iterable[tuple[float, float, float, float]] = (),
    start_world: Pose2D | None = None,
    true_trail: Sequence[tuple[float, float]] = (),
    title: str | None = None,
) -> dict[str, Any]:
    """Write the map as an image; the truth (world frame) is moved into the map frame by
    ``start_world``. Returns the title and legend drawn. Raises PlotUnavailable when
    matplotlib is missing."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        from matplotlib.patches import Polygon
    except ImportError:
        raise PlotUnavailable("matplotlib") from None
    g = scene.grid
    img = np.full(g.shape, 0.75)
    img[g.free()] = 1.0
    img[g.occupied()] = 0.0
    x0, y0, x1, y1 = g.extent()
    bx0, by0, bx1, by1 = _known_box(scene)
    fig, ax = plt.subplots(figsize=(8, 8 * (by1 - by0) / max(bx1 - bx0, 1e-6) + 0.5), dpi=110)
    # picture frame = map frame turned so the start heading points up: u = -y, v = x
    ax.imshow(
        img.T[:, ::-1], cmap="gray", vmin=0, vmax=1, extent=(-y1, -y0, x0, x1), origin="lower"
    )
    if start_world is not None:
        for wx0, wy0, wx1, wy1 in true_walls:
            corners = [(wx0, wy0), (wx1, wy0), (wx1, wy1), (wx0, wy1)]
            m = _to_map(corners, start_world)
            ax.add_patch(Polygon(np.stack(_up(m[:, 0], m[:, 1]), axis=1), color="tab:red",
                                 alpha=0.18, lw=0))  # fmt: skip
    if scene.trail:  # wide and pale underneath, so the true trail on top stays visible
        e = np.asarray(scene.trail)
        eu, ev = _up(e[:, 0], e[:, 1])
        ax.plot(eu, ev, color="tab:blue", lw=4.0, alpha=0.45, solid_capstyle="round",
                label="estimated trail (the robot's own)", zorder=3)  # fmt: skip
    if start_world is not None and true_trail:
        t = _to_map(true_trail, start_world)
        tu, tv = _up(t[:, 0], t[:, 1])
        ax.plot(tu, tv, color="tab:red", lw=1.2, ls=(0, (4, 2)),
                label="true trail (simulator)", zorder=4)  # fmt: skip
    spots: list[tuple[float, float, list[str]]] = []  # places at one spot share a label
    for name, p in scene.places:
        pu, pv = _up(p.x_m, p.y_m)
        near = next((sp for sp in spots if math.hypot(sp[0] - pu, sp[1] - pv) < 0.25), None)
        if near is None:
            spots.append((pu, pv, [name]))
        else:
            near[2].append(name)
    for pu, pv, names in spots:
        ax.plot(pu, pv, "D", color="tab:cyan", ms=6, zorder=5)
        ax.annotate(", ".join(names), (pu, pv), xytext=(5, -12), textcoords="offset points",
                    fontsize=9, zorder=6)  # fmt: skip
    pz = scene.pose
    pu, pv = _up(pz.x_m, pz.y_m)
    du, dv = _up(0.3 * math.cos(pz.yaw_rad), 0.3 * math.sin(pz.yaw_rad))
    ax.arrow(pu, pv, du, dv, width=0.05, color="tab:green", length_includes_head=True)
    ax.set_xlim(bx0, bx1)
    ax.set_ylim(by0, by1)
    ax.set_aspect("equal")
    ax.set_title(title or "The robot's map, from its lidar and odometry", fontsize=11)
    ax.set_xlabel("metres to the right of the start")
    ax.set_ylabel("metres ahead of the start")
    shown: list[str] = []
    if scene.trail or true_trail:
        shown = [t.get_text() for t in ax.legend(loc="best", fontsize=8).get_texts()]
    fig.tight_layout()
    fig.savefig(str(path))
    plt.close(fig)
    return {"title": ax.get_title(), "legend": shown}


def _to_map(points: Iterable[tuple[float, float]], start_world: Pose2D) -> np.ndarray:
    """World-frame points into the map frame (origin = the start pose)."""
    pts = np.asarray(list(points), dtype=float)
    c, s = math.cos(start_world.yaw_rad), math.sin(start_world.yaw_rad)
    dx, dy = pts[:, 0] - start_world.x_m, pts[:, 1] - start_world.y_m
    return np.stack([c * dx + s * dy, -s * dx + c * dy], axis=1)
