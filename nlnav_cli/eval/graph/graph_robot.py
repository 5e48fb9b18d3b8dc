"""A robot on the route graph: where it stands, which way it faces, the trail it drove.

Its moves are the controller's: along a leg on the hallway's line, and into an
opening as the count commands enter one (centre on it, turn 90 degrees,
advance past the frame). The symbolic executor drives it command by command.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from nlnav_cli.control.behaviours.counting import (
    CORNER_LOOK_M,
    DOOR_PLANE_M,
    END_ZONE_M,
    ZONE_TOL_M,
    enter_cap_m,
)
from nlnav_cli.control.behaviours.doorway import HALL_MAX_M, WALL_HALF_M
from nlnav_cli.eval.graph.floor import heading_index, heading_yaw
from nlnav_cli.eval.graph.route_graph import Leg, Opening, RouteGraph
from nlnav_cli.sim.interfaces import Pose2D


@dataclass
class GraphRobot:
    """A robot on the graph: position, heading (quarter turns) and the trail it drove."""

    graph: RouteGraph
    x_m: float
    y_m: float
    h: int
    trail: list[tuple[float, float]] = field(default_factory=list)
    entry: tuple[int, float, float] | None = None  # where the last turn into a way was made
    start: Pose2D = field(default_factory=lambda: Pose2D(0.0, 0.0, 0.0))

    @classmethod
    def at(cls, graph: RouteGraph, pose: Pose2D) -> GraphRobot:
        r = cls(graph, pose.x_m, pose.y_m, heading_index(pose.yaw_rad), start=pose)
        r.trail.append((pose.x_m, pose.y_m))
        return r

    @property
    def pose(self) -> Pose2D:
        return Pose2D(float(self.x_m), float(self.y_m), heading_yaw(self.h))

    def map_pose(self) -> Pose2D:
        """The pose in the map frame (the start pose is its origin), as the tracker keeps it."""
        s = self.start
        dx, dy = self.x_m - s.x_m, self.y_m - s.y_m
        c, sn = math.cos(s.yaw_rad), math.sin(s.yaw_rad)
        yaw = math.atan2(
            math.sin(heading_yaw(self.h) - s.yaw_rad), math.cos(heading_yaw(self.h) - s.yaw_rad)
        )
        return Pose2D(c * dx + sn * dy, -sn * dx + c * dy, yaw)

    def world_pose(self, m: Pose2D) -> Pose2D:
        s = self.start
        c, sn = math.cos(s.yaw_rad), math.sin(s.yaw_rad)
        return Pose2D(
            s.x_m + c * m.x_m - sn * m.y_m, s.y_m + sn * m.x_m + c * m.y_m, s.yaw_rad + m.yaw_rad
        )

    def go(self, x_m: float, y_m: float) -> None:
        """Drive straight to (x, y); the trail keeps the corners, the judge samples it."""
        self.x_m, self.y_m = float(x_m), float(y_m)
        self.trail.append((self.x_m, self.y_m))

    def regions(self) -> tuple[str, ...]:
        """Regions the trail passes through, sampled every 5 cm, repeats collapsed."""
        out: list[str] = []
        seg = self.graph.segment_regions
        for a, b in zip(self.trail, self.trail[1:] or self.trail, strict=False):
            for r in seg(a, b):
                if not out or out[-1] != r:
                    out.append(r)
        return tuple(out)

    # -- on a leg ----------------------------------------------------------------------
    def leg(self) -> Leg:
        return self.graph.leg(self.x_m, self.y_m, self.h)

    def along(self, leg: Leg, u_m: float) -> None:
        x, y = self.graph.floor.view(leg.h).to_world(u_m, leg.line_m)
        self.go(x, y)

    def stop_at(self, leg: Leg, gap_m: float, doorway_ends: bool = True) -> float:
        end = leg.end_m if doorway_ends else leg.lane_end_m
        return max(end - self.graph.limits.half_length_m - gap_m, leg.start_m)

    def step_out(self) -> None:
        """Turning in a door frame turns in the hallway beside it: first out to its middle.

        (Today's controller turns in the frame and stops askew, issue 10 class 7.)"""
        dx, dy = ((1, 0), (0, 1), (-1, 0), (0, -1))[self.h]
        px, py = self.x_m + 0.15 * dx, self.y_m + 0.15 * dy
        for _, x0, y0, x1, y1 in self.graph.world.spaces:
            if x0 <= px <= x1 and y0 <= py <= y1:
                lo, hi = (x0, x1) if dx else (y0, y1)
                if hi - lo <= HALL_MAX_M:  # the controller's step_out_of_frame: the middle
                    mid = 0.5 * (lo + hi)
                    self.go(mid if dx else self.x_m, self.y_m if dx else mid)
                else:  # no wall across within reach: a plain step out
                    step = 0.5 * (WALL_HALF_M + 1.2) + 0.05
                    self.go(self.x_m + step * dx, self.y_m + step * dy)
                return

    def enter(self, leg: Leg, op: Opening) -> None:
        p = self.graph.params
        self.along(leg, op.near_m + min(op.width_m / 2.0, 0.9))
        self.h = (self.h + (1 if op.side == "left" else -1)) % 4
        self.entry = (self.h, self.x_m, self.y_m)  # the turn point, before the advance
        depth = min(max(op.wall_m + p.enter_extra_m, 0.9), enter_cap_m(op.wall_m, p))
        view = self.graph.floor.view(self.h)
        u, v = view.to_view(self.x_m, self.y_m)
        lim = self.graph.limits
        room = self.graph.lane_end(self.h, u, v, lim.half_width_m + p.guard_margin_m)
        # not on through a doorway across the way beyond the opening's own frame (a short
        # hallway turned into that ends in a door), as the controller's landing
        ahead_leg = self.graph.leg(self.x_m, self.y_m, self.h)
        door = ahead_leg.door_ahead_m
        if door is not None and door > u + op.wall_m + DOOR_PLANE_M:
            room = min(room, door)
        # nor into the corner where it ends close by (a side opening reaching the end wall)
        if ahead_leg.lane_end_m - u <= CORNER_LOOK_M:
            end = ahead_leg.lane_end_m - END_ZONE_M - ZONE_TOL_M
            corners = [o.near_m for o in ahead_leg.openings if o.far_m >= end]
            room = min([room, *(c for c in corners if c > u + op.wall_m + DOOR_PLANE_M)])
        ahead = min(depth, room - u - lim.half_length_m - p.stop_gap_m)
        self.go(*view.to_world(u + max(ahead, 0.0), v))


@dataclass(frozen=True)
class Landing:
    """Where turning into an opening leads: the region, the pose and the leg ahead."""

    region: str | None
    pose: Pose2D
    leg: Leg


def turn_into(graph: RouteGraph, leg: Leg, op: Opening) -> Landing:
    """Turn into ``op`` of ``leg`` as the count commands do (centre, turn, advance)."""
    x, y = graph.floor.view(leg.h).to_world(leg.start_m, leg.line_m)
    bot = GraphRobot(graph, x, y, leg.h)
    bot.enter(leg, op)
    return Landing(graph.floor.region_at(bot.x_m, bot.y_m), bot.pose, bot.leg())
