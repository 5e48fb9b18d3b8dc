"""A picture and a summary of a world file, so people can check the houses they draw.

The world (walls, regions, poses) is the simulator's truth; showing it to a
person is the display's job, never the controller's.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

from nlnav_cli.dialog.meta import heading_deg
from nlnav_cli.sim.world import World

PALETTE = ("#dbe9f6", "#fde2c8", "#dff2d8", "#f6d5e5", "#e8e0f5", "#fff3bf", "#d7f0ef")


def summary(world: World) -> list[str]:
    """Plain lines: size, regions and poses (headings in degrees, 0 = east, 90 = north,
    -90 = south: the same signed convention as the chat's toolbar and :places)."""
    x0, y0, x1, y1 = world.bounds
    lines = [
        f"{world.name} ({world.path}): {x1 - x0:.1f} m x {y1 - y0:.1f} m, "
        f"{len(world.spaces)} spaces, {len(world.doors)} doors, {len(world.wall_boxes)} wall boxes",
        "regions: " + ", ".join(world.regions),
    ]
    for name, pose in world.poses.items():
        heading = heading_deg(pose.yaw_rad)  # the one convention: (-180, 180], left positive
        lines.append(f"pose {name}: x={pose.x_m:.2f} y={pose.y_m:.2f} heading {heading:.0f} deg")
    return lines


def _region_label(
    fig: Any, ax: Any, region: str, rect: tuple[float, ...], world: World
) -> tuple[float, float, float, float]:
    """The region's name inside its largest space: shrunk until it fits between the walls,
    and moved to the top of the space when a named pose (its arrow) sits in the middle."""
    rx0, ry0, rx1, ry1 = rect[:4]
    cx, cy, va = (rx0 + rx1) / 2, (ry0 + ry1) / 2, "center"
    if any(rx0 <= p.x_m <= rx1 and ry0 <= p.y_m <= ry1 for p in world.poses.values()):
        cy, va = ry1 - 0.12, "top"
    label = ax.text(cx, cy, region, ha="center", va=va, fontsize=11, weight="bold",
                    color="#444444")  # fmt: skip
    renderer = fig.canvas.get_renderer()
    to_px = ax.transData.transform
    room_px = (to_px((rx1, ry0))[0] - to_px((rx0, ry0))[0]) * 0.85  # a margin from each wall
    size = 11.0
    while size > 5.0 and label.get_window_extent(renderer).width > room_px:
        size -= 0.5
        label.set_fontsize(size)
    box = label.get_window_extent(renderer).transformed(ax.transData.inverted())
    return (box.x0, box.y0, box.x1, box.y1)


def save_world_png(
    world: World, path: str | Path, *, dpi: int = 110
) -> dict[str, tuple[float, float, float, float]]:
    """Draw regions (coloured, named), doors, walls, furniture and named poses to a PNG.
    Returns where each region's name was drawn (x0, y0, x1, y1 in metres).

    Raises ``nlnav_cli.ui.map_view.PlotUnavailable`` when matplotlib is missing.
    """
    from nlnav_cli.ui.map_view import PlotUnavailable

    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        from matplotlib.patches import Circle, Rectangle
    except ImportError as exc:  # the optional [plot] extra
        raise PlotUnavailable(str(exc)) from None

    x0, y0, x1, y1 = world.bounds
    width_in = min(12.0, max(4.0, (x1 - x0) * 0.7))
    height_in = min(14.0, max(3.0, (y1 - y0) * 0.7))
    fig, ax = plt.subplots(figsize=(width_in, height_in))
    colour = {name: PALETTE[i % len(PALETTE)] for i, name in enumerate(world.regions)}
    centres: dict[str, list[tuple[float, float, float, float, float]]] = {}
    for region, rx0, ry0, rx1, ry1 in world.spaces:
        ax.add_patch(Rectangle((rx0, ry0), rx1 - rx0, ry1 - ry0, color=colour[region], lw=0))
        area = (rx1 - rx0) * (ry1 - ry0)
        centres.setdefault(region, []).append((rx0, ry0, rx1, ry1, area))
    for dx0, dy0, dx1, dy1 in world.doors:
        ax.add_patch(Rectangle((dx0, dy0), dx1 - dx0, dy1 - dy0, color="#ffffff", lw=0))
    for wx0, wy0, wx1, wy1 in world.wall_boxes:
        ax.add_patch(Rectangle((wx0, wy0), wx1 - wx0, wy1 - wy0, color="#333333", lw=0))
    for item in world.furniture:
        if item.kind == "cylinder":
            ax.add_patch(Circle((item.x_m, item.y_m), item.size_m / 2, color="#8d6e63"))
        else:
            half = item.size_m / 2
            ax.add_patch(
                Rectangle(
                    (item.x_m - half, item.y_m - half), item.size_m, item.size_m, color="#8d6e63"
                )
            )
    for name, pose in world.poses.items():
        dx, dy = 0.45 * math.cos(pose.yaw_rad), 0.45 * math.sin(pose.yaw_rad)
        ax.annotate(
            "",
            xy=(pose.x_m + dx, pose.y_m + dy),
            xytext=(pose.x_m, pose.y_m),
            arrowprops={"arrowstyle": "-|>", "color": "#c62828", "lw": 2},
        )
        ax.text(pose.x_m, pose.y_m - 0.3, name, ha="center", va="top", fontsize=8, color="#c62828")
    ax.set_xlim(x0 - 0.3, x1 + 0.3)
    ax.set_ylim(y0 - 0.3, y1 + 0.3)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m, east)")
    ax.set_ylabel("y (m, north)")
    ax.set_title(f"world '{world.name}'")
    ax.grid(True, color="#eeeeee", lw=0.5)
    fig.tight_layout()
    ax.apply_aspect()  # the final data-to-pixel scale, so labels can be measured
    labels = {
        region: _region_label(fig, ax, region, max(parts, key=lambda p: p[4]), world)
        for region, parts in centres.items()
    }
    fig.savefig(path, dpi=dpi)
    plt.close(fig)
    return labels
