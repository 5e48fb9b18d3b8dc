"""round_bend: follow the hallway to where it bends and turn with it.

"Follow the hall round the bend" says no side: a person sees which way the hall
goes on. So does the robot: at the end of the straight it looks for the opening
on each side; a bend has exactly one. Two open sides is a junction, where the
person must say which way, and none is a dead end. The one way on must be a hallway
(its walls run on from the corner, ``bends.bend_side``'s reading): a door at a dead
end, or a room's far end seen from inside the room, is no bend.
"""

from __future__ import annotations

from nlnav_cli.control.behaviours.bends import kind_here
from nlnav_cli.control.behaviours.counting import Turned, end_opening, enter
from nlnav_cli.control.contracts import Failure
from nlnav_cli.control.motion.drive import follow
from nlnav_cli.control.motion.driver import CommandFailed, Driver, View
from nlnav_cli.control.sensing.geometry import side_distance
from nlnav_cli.control.sensing.openings import HALL, SideCounter


def round_bend(drv: Driver, on_turn=None) -> Turned:
    """Returns where it turned, as down_hall_turn."""
    p = drv.params
    counters = {side: SideCounter(side, p) for side in ("left", "right")}

    def hook(view: View) -> bool:
        s, l_robot = drv.along(view)
        for side, counter in counters.items():
            side_m = side_distance(view.scan, side, p.side_half_window_deg, view.rel_yaw_rad)
            counter.update(s, l_robot, side_m, view.ax, view.ay)
        return False

    follow(drv, stop_gap_m=p.end_gap_m, max_m=p.max_forward_m, on_view=hook)
    found = {side: end_opening(drv, c, side) for side, c in counters.items()}
    open_sides = [side for side, op in found.items() if op is not None]
    if len(open_sides) != 1:
        key = "robot.bend_both_ways" if open_sides else "robot.no_bend"
        raise CommandFailed(Failure(key))
    side = open_sides[0]
    op = found[side]
    assert op is not None
    if kind_here(drv, counters[side], side, op, drv.sense()) != HALL:
        raise CommandFailed(Failure("robot.no_bend"))
    counters[side].openings.append(op)
    return Turned(side, enter(drv, counters[side], side, on_turn))
