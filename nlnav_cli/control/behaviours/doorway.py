"""exit_room: find the doorway in one lidar sweep, line up square to it, drive into its frame.

A doorway is a gap in the surrounding wall: two jamb points (beams next to
which the range jumps far out) 0.6-1.6 m apart, the wall going on in line with
them on both sides, and the beams between them passing the jamb line and
going well past it. Edges at the lidar's range limit are not jambs, so the far
end of a long hallway is never a doorway; and in a hallway (walls close on
both sides) there is no room to leave at all. The robot stops with its centre
in the door frame, facing out, so counting afterwards starts from the doorway
exactly as after a plain turn toward it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from nlnav_cli.control.contracts import Failure
from nlnav_cli.control.motion.drive import drive_to_s
from nlnav_cli.control.motion.driver import CommandFailed, Driver
from nlnav_cli.control.motion.hall import WIDE_MAX_M
from nlnav_cli.control.motion.turning import turn_by
from nlnav_cli.control.params import ControlParams
from nlnav_cli.control.sensing.geometry import FAR_M, base_points, to_axis, wall_direction
from nlnav_cli.sim.interfaces import Pose2D, RobotLimits, Scan, wrap_angle

WALL_HALF_M = 0.05  # the frame's middle lies this far past the jamb line (walls are ~0.1 m)
HALL_MAX_M = 2.6  # a wall nearer than this straight out of a door is a hallway's far wall
HALL_OPEN_M = 3.0  # a hallway runs on at least this far one way or the other...
HALL_KEEPS = 0.75  # ...about as wide as where the robot stands (furniture narrows it a little)
HALL_LONG_M = 6.0  # ...and is longer than this, end wall to end wall, where both are seen


@dataclass(frozen=True)
class Doorway:
    """A doorway in the base frame: its jamb points, centre and outward unit normal."""

    ax_m: float
    ay_m: float
    bx_m: float
    by_m: float

    @property
    def centre(self) -> tuple[float, float]:
        return 0.5 * (self.ax_m + self.bx_m), 0.5 * (self.ay_m + self.by_m)

    @property
    def inner_centre(self) -> tuple[float, float]:
        """The centre moved onto the jamb nearer the robot along the normal.

        The far jamb is often seen on its side face, up to a wall's thickness out.
        """
        cx, cy = self.centre
        nx, ny = self.normal
        shift = min(self.ax_m * nx + self.ay_m * ny, self.bx_m * nx + self.by_m * ny)
        shift -= cx * nx + cy * ny
        return cx + shift * nx, cy + shift * ny

    @property
    def width_m(self) -> float:
        return math.hypot(self.bx_m - self.ax_m, self.by_m - self.ay_m)

    @property
    def normal(self) -> tuple[float, float]:
        """Unit normal of the jamb line pointing away from the robot (out of the room)."""
        tx, ty = (self.bx_m - self.ax_m) / self.width_m, (self.by_m - self.ay_m) / self.width_m
        nx, ny = ty, -tx
        cx, cy = self.centre
        return (nx, ny) if nx * cx + ny * cy >= 0.0 else (-nx, -ny)


def in_hallway(bx: np.ndarray, by: np.ndarray, params: ControlParams) -> bool:
    """Two straight, parallel walls close on both sides, in some direction: a hallway, not a room.

    Tried every 5 degrees (the robot may stand askew); the walls must fit lines along
    that direction, so the two walls of a room's corner seen across it do not count,
    and run on past the robot both ways, so furniture standing in a room does not.
    """
    for deg in range(0, 180, 5):
        ax, ay = to_axis(bx, by, math.radians(deg))
        near = []
        for sign in (1.0, -1.0):
            lat = sign * ay[(np.abs(ax) < 1.2) & (sign * ay > 0.05)]
            if lat.size < 12:
                break
            near.append(_wall_line(lat))
        if len(near) < 2 or sum(near) >= params.corridor_max_m:
            continue
        sides = zip(("left", "right"), near, strict=True)
        fits = [wall_direction(ax, ay, side, d) for side, d in sides]
        if not all(f is not None and abs(f[0]) < math.radians(10.0) for f in fits):
            continue
        if not all(_runs_on(ax, sign * ay, d) for sign, d in zip((1.0, -1.0), near, strict=True)):
            continue
        askew = [
            (f[0], sign) for f, sign in zip(fits, (1.0, -1.0), strict=True) if abs(f[0]) > ASKEW_RAD
        ]  # type: ignore[index]
        if not all(_runs_on_square(bx, by, deg, a, sign) for a, sign in askew):
            continue
        # the lane is read square to the walls as fitted, not at the 5 degree step: 10
        # degrees askew, a narrow room's doorway lets a slanted lane out to the hall beyond
        ax, ay = to_axis(bx, by, math.radians(deg) - 0.5 * (fits[0][0] + fits[1][0]))  # type: ignore[index]
        # a hallway (6 m or more) goes on at least one way, as wide as here; a narrow
        # room closes both ends (its door may show the hall beyond, through a narrow gap),
        # and so does one whose two end walls are both in sight, under HALL_LONG_M apart
        lane = np.abs(ay) < 0.25
        free = {w: float(np.min(w * ax[lane & (w * ax > 0.0)], initial=FAR_M)) for w in (1.0, -1.0)}
        if free[1.0] + free[-1.0] < HALL_LONG_M:
            continue
        for way in (1.0, -1.0):
            if free[way] >= HALL_OPEN_M and _width_on(ax * way, ay) >= HALL_KEEPS * sum(near):
                return True
    return False


def _width_on(ax: np.ndarray, ay: np.ndarray) -> float:
    """The free width around the robot's line 1-2 m ahead (a doorway narrows it)."""
    ys = ay[(ax > 1.0) & (ax < 2.0)]
    lo = float(np.max(ys[ys < 0.0], initial=-FAR_M))
    hi = float(np.min(ys[ys > 0.0], initial=FAR_M))
    return hi - lo


ASKEW_RAD = math.radians(2.5)  # half the 5 degree step: a wall fitted this far off it


def _runs_on_square(bx: np.ndarray, by: np.ndarray, deg: int, fit_rad: float, sign: float) -> bool:
    """``_runs_on`` read square to the wall as fitted too, not only along the 5 degree step: a
    table's 1 m face seen 5 degrees askew let the strip about its line take in hits of the
    table's side faces, and a meeting room with its table read as a hallway (no exit_room)."""
    ax, ay = to_axis(bx, by, math.radians(deg) - fit_rad)
    lat = sign * ay
    near = lat[(np.abs(ax) < 1.2) & (lat > 0.05)]
    return near.size >= 12 and _runs_on(ax, lat, _wall_line(near))


def _runs_on(ax: np.ndarray, lat: np.ndarray, wall_m: float) -> bool:
    """The wall's hits run on behind and ahead of the robot, over 1.5 m at least.

    A hallway's walls do; the face of a couch or a cupboard in a room does not. Seen
    2.5 m each way, so a door beside the robot at a hallway's end leaves enough wall.
    """
    x = ax[(np.abs(ax) < 2.5) & (np.abs(lat - wall_m) < 0.06)]
    return x.size >= 8 and float(np.ptp(x)) >= 1.5 and x.min() < -0.4 and x.max() > 0.4


def in_door_frame(bx: np.ndarray, by: np.ndarray) -> bool:
    """Jambs right beside the robot on both sides, and on one side no wall along the way.

    A hallway's walls run on fore and aft; a door frame's are only a wall thick.
    """
    beside = np.abs(bx) < 0.12
    sides = []
    for sign in (1.0, -1.0):
        lat = sign * by
        jamb = bool(np.any(beside & (lat > 0.05) & (lat < 0.8)))
        along = (np.abs(bx) > 0.25) & (np.abs(bx) < 0.8) & (lat > 0.05) & (lat < 1.0)
        sides.append((jamb, bool(np.any(along & (bx > 0))), bool(np.any(along & (bx < 0)))))
    both_jambs = all(j for j, _, _ in sides)
    return both_jambs and any(not ahead and not behind for _, ahead, behind in sides)


def _wall_line(lat_m: np.ndarray) -> float:
    """The lateral distance most hits share (5 cm bins): a wall along the direction.

    An end wall across the way spreads its hits over every distance, so it does not win.
    """
    bins = np.round(lat_m / 0.05)
    vals, counts = np.unique(bins, return_counts=True)
    peak = float(vals[int(np.argmax(counts))]) * 0.05
    return float(np.median(lat_m[np.abs(lat_m - peak) < 0.08]))


def find_doorway(
    scan: Scan, limits: RobotLimits, params: ControlParams, max_width_m: float | None = None
) -> Doorway | None:
    """The nearest doorway in the sweep (base frame), or None.

    Jambs ``door_min_m``..``door_max_m`` apart (or ``max_width_m``: a wide doorless
    opening is looked for only when no door is seen; its wall goes on in line on both
    sides, so a chord from a table's corner to a jamb across the room is none).
    """
    p = params
    widest = p.door_max_m if max_width_m is None else max_width_m
    r = np.asarray(scan.ranges_m, dtype=float)
    n = r.size
    ok = np.isfinite(r) & (r >= scan.range_min_m)
    rr = np.where(ok, r, FAR_M)
    th = scan.angles_rad()
    ox, oy = limits.lidar_offset_x_m, limits.lidar_offset_y_m
    x, y = ox + rr * np.cos(th), oy + rr * np.sin(th)
    jamb_ok = ok & (rr < scan.range_max_m - 0.15)
    # a jamb: the next two beams reach far past it (one dropped beam in a wall is no jamb)
    jump = p.jamb_jump_m
    rising = jamb_ok & (np.roll(rr, -1) - rr > jump) & (np.roll(rr, -2) - rr > jump)
    falling = jamb_ok & (np.roll(rr, 1) - rr > jump) & (np.roll(rr, 2) - rr > jump)
    rising, falling = np.nonzero(rising)[0], np.nonzero(falling)[0]  # opening CCW / CW of it
    best: tuple[float, Doorway] | None = None
    for a in rising:
        for b in falling:
            k = int((b - a) % n)
            if k < 4 or k > n // 3:
                continue
            door = Doorway(float(x[a]), float(y[a]), float(x[b]), float(y[b]))
            if not p.door_min_m <= door.width_m <= widest:
                continue
            between = (a + 1 + np.arange(k - 1)) % n
            if not _passes(door, rr[between], th[between], ox, oy, p.door_depth_m):
                continue
            walls = ((a - 1 - np.arange(90)) % n, (b + 1 + np.arange(90)) % n)
            beside = [_beside_jamb(door, x[w], y[w], ok[w]) for w in walls]
            # the wall goes on in line on both sides, or on one while the other is the
            # room's corner (a door up to 0.2 m from it: that wall turns toward the robot)
            if "line" not in beside or any(b_ is None for b_ in beside):
                continue
            if max_width_m is not None and beside != ["line", "line"]:
                continue  # a wide opening is a gap in one wall: a table's corner is no jamb
            dist = math.hypot(*door.centre)
            if best is None or dist < best[0]:
                best = (dist, door)
    return None if best is None else best[1]


def _passes(
    door: Doorway, r: np.ndarray, th: np.ndarray, ox: float, oy: float, depth_m: float
) -> bool:
    """Most beams between the jambs cross the jamb line and go on ``depth_m`` past it."""
    ex, ey = door.bx_m - door.ax_m, door.by_m - door.ay_m
    ux, uy = np.cos(th), np.sin(th)
    den = ux * ey - uy * ex
    num = (door.ax_m - ox) * ey - (door.ay_m - oy) * ex
    t_hit = np.where(np.abs(den) > 1e-9, num / np.where(np.abs(den) > 1e-9, den, 1.0), np.inf)
    through = (t_hit > 0) & (r > t_hit + depth_m)
    return r.size >= 3 and np.count_nonzero(through) >= 0.75 * r.size


def _beside_jamb(door: Doorway, px: np.ndarray, py: np.ndarray, ok: np.ndarray) -> str | None:
    """How the wall goes on beside a jamb: "line" (hits 0.2-0.6 m from it on the jamb
    line), "corner" (they are on the robot's side of it: the room's corner is right
    there), or None (they leave the line outward, or none are seen).

    So a chord across a room's corner (its walls leave the line at once) is not a door.
    """
    ex, ey = (door.bx_m - door.ax_m) / door.width_m, (door.by_m - door.ay_m) / door.width_m
    signed = (px - door.ax_m) * ey - (py - door.ay_m) * ex
    toward = -1.0 if (0.0 - door.ax_m) * ey - (0.0 - door.ay_m) * ex < 0.0 else 1.0
    near = np.minimum(
        np.hypot(px - door.ax_m, py - door.ay_m), np.hypot(px - door.bx_m, py - door.by_m)
    )
    beside = ok & (near > 0.2) & (near < 0.6)
    if int(np.count_nonzero(beside & (np.abs(signed) < 0.15))) >= 3:
        return "line"
    if int(np.count_nonzero(beside & (toward * signed > 0.1))) >= 3:
        return "corner"
    return None


def _middle(scan: Scan, limits: RobotLimits) -> tuple[float, float]:
    """The mean of every beam's end (no return: at the lidar's reach), base frame: the open room."""
    r = np.asarray(scan.ranges_m, dtype=float)
    r = np.where(np.isfinite(r) & (r >= scan.range_min_m), r, scan.range_max_m)
    th = scan.angles_rad()
    x = limits.lidar_offset_x_m + float(np.mean(r * np.cos(th)))
    return x, limits.lidar_offset_y_m + float(np.mean(r * np.sin(th)))


def _face(drv: Driver, yaw_rad: float, on_turn=None) -> None:
    """Turn in place to an odometry heading; the axis becomes that heading."""
    drv.set_axis(drv.odom.pose.yaw_rad)
    delta = wrap_angle(yaw_rad - drv.odom.pose.yaw_rad)
    if abs(delta) < math.radians(1.0):
        drv.set_axis(yaw_rad)
        return
    if on_turn is not None:
        on_turn(True)
    turn_by(drv, delta)
    if on_turn is not None:
        on_turn(False)


def _any_doorway(scan: Scan, limits: RobotLimits, p: ControlParams) -> Doorway | None:
    """A door, else a wide doorless opening; the wide one when it is the nearer.

    A door at the top of the door range (1.6 m) may measure a little wider; the door
    across the hallway, seen through it, must not win then."""
    door = find_doorway(scan, limits, p)
    wide = find_doorway(scan, limits, p, WIDE_MAX_M)
    if door is None or wide is None:
        return door or wide
    return wide if math.hypot(*wide.centre) < math.hypot(*door.centre) - 0.3 else door


JAMB_LOOK_M = 1.6  # a lone jamb is looked at again from this far: the other is then in reach
JAMB_CLEAR_M = 0.3  # the jamb is this far inside the lidar's reach: a wall going on is seen


def lone_jamb(scan: Scan, limits: RobotLimits) -> tuple[float, float] | None:
    """The nearest jamb (base frame) whose doorway runs on out of the lidar's reach, or None.

    A door farther off than the lidar reaches (a big room, the robot in its middle) shows
    its near jamb only: a wall beside it on one side, and on the other no return at all
    for the next beams, though a wall going on from a point that near would have been
    seen. ``find_doorway`` needs both jambs, so exit_room looks again from nearer.
    """
    r = np.asarray(scan.ranges_m, dtype=float)
    n = r.size
    ok = np.isfinite(r) & (r >= scan.range_min_m) & (r < scan.range_max_m - 0.05)
    rr = np.where(ok, r, FAR_M)
    th = scan.angles_rad()
    x = limits.lidar_offset_x_m + rr * np.cos(th)
    y = limits.lidar_offset_y_m + rr * np.sin(th)
    best: tuple[float, float, float] | None = None
    for step in (1, -1):  # the doorway counter-clockwise of the jamb, or clockwise
        out = ~np.roll(ok, -step) & ~np.roll(ok, -2 * step)
        near_in = ok & (rr < scan.range_max_m - JAMB_CLEAR_M)
        for a in np.nonzero(near_in & out)[0]:
            wall = (a - step * (1 + np.arange(60))) % n
            d = np.hypot(x[wall] - x[a], y[wall] - y[a])
            if np.count_nonzero(ok[wall] & (d > 0.2) & (d < 0.6)) < 3:
                continue
            if best is None or rr[a] < best[0]:
                best = (float(rr[a]), float(x[a]), float(y[a]))
    return None if best is None else (best[1], best[2])


def exit_room(drv: Driver, on_turn=None) -> None:
    """Face the room's doorway, drive up square to it and stop in its frame, facing out."""
    p = drv.params
    view = drv.sense()
    bx, by = base_points(view.scan, drv.limits)
    if in_door_frame(bx, by):
        drv.set_axis(drv.odom.pose.yaw_rad)
        return  # already standing in a doorway (said twice): nothing to do
    if in_hallway(bx, by, p):
        raise CommandFailed(Failure("robot.no_exit"))
    door = _any_doorway(view.scan, drv.limits, p)
    jamb = lone_jamb(view.scan, drv.limits) if door is None else None
    if jamb is not None:
        # a doorway farther than the lidar reaches shows one jamb: on toward it, look again
        q = drv.odom.pose
        c, s = math.cos(q.yaw_rad), math.sin(q.yaw_rad)
        _face(drv, math.atan2(s * jamb[0] + c * jamb[1], c * jamb[0] - s * jamb[1]), on_turn)
        step = min(math.hypot(*jamb) - JAMB_LOOK_M, 2.0)
        drive_to_s(drv, drv.along()[0] + max(step, 0.0))
        view = drv.sense()
        door = _any_doorway(view.scan, drv.limits, p)
    if door is None:
        # a far corner of a room bigger than the lidar's reach: one step toward the middle
        mx, my = _middle(view.scan, drv.limits)
        q = drv.odom.pose
        c, s = math.cos(q.yaw_rad), math.sin(q.yaw_rad)
        _face(drv, math.atan2(s * mx + c * my, c * mx - s * my), on_turn)
        drive_to_s(drv, drv.along()[0] + min(math.hypot(mx, my), 1.0))
        view = drv.sense()
        door = _any_doorway(view.scan, drv.limits, p)
    if door is None:
        raise CommandFailed(Failure("robot.no_exit"))
    cx, cy, nx, ny = _in_odom(view.pose, door)

    def offsets() -> tuple[float, float]:
        """(distance to the jamb line ahead along the normal, offset across it)."""
        q = drv.odom.pose
        dx, dy = cx - q.x_m, cy - q.y_m
        return dx * nx + dy * ny, -(dx * ny - dy * nx)

    to_line, across = offsets()
    if abs(across) > 0.06 or to_line > 2.0:
        # first to a spot on the door's normal just inside, so the last stretch is square
        gx, gy = cx - p.exit_stage_m * nx, cy - p.exit_stage_m * ny
        q = drv.odom.pose
        if math.hypot(gx - q.x_m, gy - q.y_m) > 0.1:  # (nearer: no heading worth turning to)
            _face(drv, math.atan2(gy - q.y_m, gx - q.x_m), on_turn)
            drive_to_s(drv, drv.along()[0] + math.hypot(gx - q.x_m, gy - q.y_m), align=False)
    _face(drv, math.atan2(ny, nx), on_turn)
    # a second look, nearer and square on: keep it if it is the same doorway
    view = drv.sense()
    again = _any_doorway(view.scan, drv.limits, p)
    if again is not None:
        cx2, cy2, _, _ = _in_odom(view.pose, again)
        if math.hypot(cx2 - cx, cy2 - cy) < 0.3:
            cx, cy = cx2, cy2
    to_line, _ = offsets()
    if to_line + WALL_HALF_M > 0.02:
        drive_to_s(drv, drv.along()[0] + to_line + WALL_HALF_M)


def _in_odom(pose: Pose2D, door: Doorway) -> tuple[float, float, float, float]:
    """The doorway's centre and outward normal in the odometry frame (seen from ``pose``)."""
    c, s = math.cos(pose.yaw_rad), math.sin(pose.yaw_rad)
    bcx, bcy = door.inner_centre
    bnx, bny = door.normal
    return (
        pose.x_m + c * bcx - s * bcy,
        pose.y_m + s * bcx + c * bcy,
        c * bnx - s * bny,
        s * bnx + c * bny,
    )


def step_out_of_frame(drv: Driver) -> None:
    """From the door frame (where exit_room stops, facing out) forward to the hallway's middle.

    So a turn after leaving a room is made in the hallway, clear of the jambs: in a
    narrow hall a turn in the frame would face a jamb. The middle is half way between
    the frame's outer face and the wall ahead (a hallway's width when none is near).
    """
    view = drv.sense()
    bx, by = base_points(view.scan, drv.limits)
    ahead = bx[(np.abs(by) < 0.1) & (bx > 0.0)]
    far = float(np.min(ahead)) if ahead.size else FAR_M
    if far > HALL_MAX_M:
        far = 1.2  # no wall across: a corridor goes on ahead; step as into a plain hallway
    step = 0.5 * (WALL_HALF_M + far)
    if step > 0.05:
        drv.set_axis(drv.odom.pose.yaw_rad)
        drive_to_s(drv, drv.along()[0] + step)
