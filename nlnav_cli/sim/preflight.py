"""What a simulator's construction checks that needs no physics, so a front end can check
a start at once and build the simulator (pybullet) only when the robot first has to move.

``Simulator`` calls the same functions, so the errors and their wording are one.
"""

from __future__ import annotations

import math

from nlnav_cli.messages import say
from nlnav_cli.sim.faults import Faults
from nlnav_cli.sim.interfaces import Pose2D, RobotLimits
from nlnav_cli.sim.robots import robot_spec
from nlnav_cli.sim.world import World, WorldError

OBSTACLE_DIAMETER_M = 0.4  # the --obstacle cylinder
# A start this far beyond the footprint circle from every static body is free: the URDF
# bodies lie inside that circle (tests/test_sim_physics.py checks it).
PREFLIGHT_MARGIN_M = 0.05


def resolve_start(world: World, start: str | Pose2D) -> Pose2D:
    """The start pose by name; raises WorldError when the world has no such pose."""
    if isinstance(start, Pose2D):
        return start
    pose = world.poses.get(start)
    if pose is None:
        known = ", ".join(world.poses)
        raise WorldError(say("cli.pose_not_found", world=world.name, pose=start, known=known))
    return pose


def check_obstacle_clear(
    faults: Faults, limits: RobotLimits, pose: Pose2D, start: str | Pose2D
) -> None:
    """The --obstacle cylinder must not stand on the robot (it would be born inside it)."""
    if faults.obstacle_xy is None:
        return
    x, y = faults.obstacle_xy
    clear_m = limits.footprint_radius_m + OBSTACLE_DIAMETER_M / 2 + 0.05
    if math.hypot(x - pose.x_m, y - pose.y_m) < clear_m:
        name = start if isinstance(start, str) else f"{pose.x_m:.2f},{pose.y_m:.2f}"
        raise WorldError(say("world.obstacle_on_robot", x=x, y=y, pose=name, clear_m=clear_m))


def preflight(world: World, start: str | Pose2D, robot: str, faults: Faults | None = None) -> bool:
    """The checks ``Simulator(...)`` makes, without connecting to pybullet.

    Raises what the constructor raises for an unknown robot, start pose or an obstacle on
    the robot. Returns True when the start is provably free (no wall or obstacle within
    ``PREFLIGHT_MARGIN_M`` of the robot's footprint circle, no random clutter), so the
    constructor's own contact check (``_check_free``) cannot fail either; False when only
    the physics can tell. A front end may then build the simulator when it first drives.
    """
    faults = faults or Faults()
    limits = robot_spec(robot).limits()
    pose = resolve_start(world, start)
    check_obstacle_clear(faults, limits, pose, start)
    if faults.clutter:
        return False  # placed by the random draw, in the simulator
    reach_m = limits.footprint_radius_m + PREFLIGHT_MARGIN_M
    x, y = pose.x_m, pose.y_m
    boxes = [
        (min(x0, x1), min(y0, y1), max(x0, x1), max(y0, y1)) for x0, y0, x1, y1 in world.wall_boxes
    ]
    circles: list[tuple[float, float, float]] = []
    for f in world.furniture:
        if f.kind == "box":
            half = f.size_m / 2
            boxes.append((f.x_m - half, f.y_m - half, f.x_m + half, f.y_m + half))
        else:
            circles.append((f.x_m, f.y_m, f.size_m / 2))
    if faults.obstacle_xy is not None:
        circles.append((*faults.obstacle_xy, OBSTACLE_DIAMETER_M / 2))
    for x0, y0, x1, y1 in boxes:
        if math.hypot(max(x0 - x, 0.0, x - x1), max(y0 - y, 0.0, y - y1)) <= reach_m:
            return False
    return all(math.hypot(cx - x, cy - y) - r > reach_m for cx, cy, r in circles)
