"""Running an RCL queue on the route graph: the physics executor's outcome, without physics.

Each command does what its behaviour in ``nlnav_cli/control`` does, on the
legs of ``route_graph``: counts start where the robot stands, an opening is
entered at near jamb + min(width/2, 0.9 m) with a 90 degree turn and an
advance of wall + 0.75 m (0.9-1.6 m, yet at least wall + 0.5 m; short of a doorway across
the way or a corner ending it beyond the opening's frame: the landing), ``down_hall_turn``
takes the last opening on that side within a metre of the end, ``last_*`` leaves out the
opening whose far side is the end wall unless nothing else would do,
``pass_*`` stops 0.15 m past the far jamb, ``exit_room`` stops in the frame
of the nearest way out facing out. Beyond today's controller (issue 10), as
the RCL contract says: ``count_doors_*``/``count_halls_*``/``count_wide_*`` count one kind of
opening, ``go_down_hall`` follows bends up to a junction or dead end,
``cross_junction`` goes straight over the next junction into the way
opposite (stopping ``INTO_M`` past its far corner; a count next counts from that
corner), or through the doorway straight ahead when the hallway ends in one
first (into the room, ``enter_extra_m`` past the wall line, as a count enters),
and a wide doorless opening is a way out of a room.

What the scan would show around the robot beyond the legs (a doorway across the lane,
furniture, the line behind it) is read in ``surroundings.py``.

``expected_outcome(world, start, queue)`` is the oracle for generated worlds.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

from nlnav_cli.control.behaviours.junction import INTO_M
from nlnav_cli.control.contracts import Failure, PlaceBook, RobotState, RunResult
from nlnav_cli.control.motion.drive import SHORT_TOLERANCE_M
from nlnav_cli.eval.cases.places import MemoryPlaces
from nlnav_cli.eval.graph.exits import in_hallway, nearest_exit
from nlnav_cli.eval.graph.floor import heading_index
from nlnav_cli.eval.graph.goto import path_between
from nlnav_cli.eval.graph.graph_robot import GraphRobot, Landing, turn_into  # noqa: F401 (API)
from nlnav_cli.eval.graph.route_graph import Leg, Opening, graph_for
from nlnav_cli.eval.graph.surroundings import (
    abreast,
    corner_door,
    door_across,
    door_ahead,
    furniture_ahead,
    jamb_ahead,
    leg_behind,
    open_beside,
    sees,
    things_beside,
)
from nlnav_cli.messages import ordinal
from nlnav_cli.rcl import Command, command_from_json
from nlnav_cli.sim.interfaces import Pose2D
from nlnav_cli.sim.world import World

MAX_BENDS = 12
DOOR_IS_OPPOSITE_M = 0.3  # as the controller: a doorway this near the junction's far side
INSIDE_M = 0.3  # ...and through it once this far past its plane (behaviours/junction.py)
_NOUNS = {"doors": "door", "halls": "hallway", "wide": "wide opening"}  # as kinds.NOUNS says
_DRIVES = frozenset(
    {"move_forward", "count_left", "count_right", "count_doors_left", "count_doors_right",
     "count_halls_left", "count_halls_right", "count_wide_left", "count_wide_right",
     "last_left", "last_right", "pass_left", "pass_right", "pass_things_left",
     "pass_things_right", "down_hall_turn", "go_down_hall", "cross_junction"}
)  # fmt: skip


@dataclass(frozen=True)
class Outcome:
    """How a queue ends on the graph: as ``RunResult`` plus the truth the judge reads."""

    status: RobotState
    completed: int
    failure: Failure | None
    failed_index: int | None
    regions: tuple[str, ...]  # repeats collapsed
    final_region: str | None
    pose: Pose2D  # world frame
    saved: tuple[str, ...] = ()

    @property
    def ok(self) -> bool:
        return self.status is RobotState.READY

    def run_result(self) -> RunResult:
        return RunResult(
            self.status, self.completed, self.failure, self.failed_index, False, self.saved
        )


class _Fail(Exception):
    def __init__(self, key: str, **fields: object) -> None:
        super().__init__(key)
        self.failure = Failure(key, dict(fields))


class SymbolicExecutor:
    """Runs queues on the graph; the place book maps names to map-frame poses."""

    def __init__(
        self, robot: GraphRobot, places: PlaceBook | None = None, *, today: bool = False
    ) -> None:
        self.robot = robot
        self.places = places
        self.today = today  # as today's controller does it, without the contract's additions
        self._entry: tuple[int, float, float] | None = None
        self._left_room = False  # the first count after exit_room does not count that room
        self._followed = False  # the last drive followed a hall to its end
        self._at_corner = False  # ...and then turned on the spot there: its door is not counted
        # down_hall_turn/round_bend: the side turned to and the turn point (its corner door)
        self._turned: tuple[str, int, float, float] | None = None
        self._corner_at: tuple[str, int, float, float] | None = None  # ...for this command
        self._turned_to = ""
        self._seed = True
        self.state = RobotState.READY
        self.current: Command | None = None

    def run(self, queue: Iterable[Command]) -> Outcome:
        saved: list[str] = []
        cmds = tuple(queue)
        for i, cmd in enumerate(cmds):
            try:
                self._entry, self.robot.entry = self.robot.entry, None
                left_room, self._left_room = self._left_room, False
                at_corner, self._at_corner = self._at_corner, False
                self._corner_at, self._turned = self._turned, None
                self._one(cmd, saved, seed=not left_room and not at_corner)
                if cmd.name in ("down_hall_turn", "round_bend") and self.robot.entry:
                    self._turned = (self._turned_to, *self.robot.entry)
                elif cmd.name in ("save_location", "stop"):
                    self._turned = self._corner_at  # as the executor: still its corner
                kept = cmd.name in ("save_location", "stop", "turn_left", "turn_right")
                self._left_room = (
                    cmd.name == "exit_room" or left_room and (kept or cmd.name == "turn_around")
                )
                still = cmd.name in ("save_location", "stop")
                on_spot = cmd.name in ("turn_left", "turn_right")  # as the executor: the corner
                self._at_corner = on_spot and self._followed or at_corner and still
                self._followed = cmd.name == "go_down_hall" or self._followed and still
            except _Fail as exc:
                self.state = RobotState.ERROR
                return self._outcome(RobotState.ERROR, i, exc.failure, i, saved)
        self.state = RobotState.READY
        return self._outcome(RobotState.READY, len(cmds), None, None, saved)

    def _outcome(self, status, completed, failure, failed, saved) -> Outcome:  # type: ignore[no-untyped-def]
        r = self.robot
        final = region_of(r)
        regions = tuple(r.regions())
        if final is not None and regions[-1:] != (final,):
            regions = (*regions, final)  # out of a room, stopped in its door frame
        return Outcome(status, completed, failure, failed, regions, final, r.pose, tuple(saved))

    def _one(self, cmd: Command, saved: list[str], seed: bool = True) -> None:
        r, name, arg = self.robot, cmd.name, cmd.arg
        self._seed = seed
        if name == "stop":
            return
        if name == "cross_junction" and self.today:
            raise _Fail("robot.unknown_command", name=name)
        if name in _DRIVES and jamb_ahead(self.robot):
            raise _Fail("robot.blocked")
        if name in ("turn_left", "turn_right", "turn_around"):
            if name != "turn_around" and not self.today and r.graph.floor.in_door(r.x_m, r.y_m):
                r.step_out()
            r.h = (r.h + {"turn_left": 1, "turn_right": -1, "turn_around": 2}[name]) % 4
        elif name == "move_forward":
            self._forward(float(arg) if arg else None)
        elif name.startswith("count_"):
            kind = {"doors": ("door", "wide"), "halls": ("hall",), "wide": ("wide",)}.get(
                name.split("_")[1]
            )
            kind = None if self.today else kind
            noun = _NOUNS.get(name.split("_")[1], "opening") if kind is not None else "opening"
            self._count(str(name.rsplit("_", 1)[1]), int(arg), kind, noun)  # type: ignore[arg-type]
        elif name in ("last_left", "last_right"):
            self._last(name.split("_")[1], int(arg))  # type: ignore[arg-type]
        elif name in ("pass_left", "pass_right"):
            self._pass(name.split("_")[1], int(arg))  # type: ignore[arg-type]
        elif name in ("pass_things_left", "pass_things_right"):
            self._pass_things(name.rsplit("_", 1)[1], int(arg))  # type: ignore[arg-type]
        elif name == "down_hall_turn":
            leg = r.leg()
            self._end_turn(leg, str(arg))
        elif name == "go_down_hall":
            self._down_hall()
        elif name == "round_bend":
            leg = r.leg()
            if not leg.end.startswith("bend_"):
                both = leg.end in ("T", "junction")
                raise _Fail("robot.bend_both_ways" if both else "robot.no_bend")
            self._end_turn(leg, leg.end.removeprefix("bend_"))
        elif name == "cross_junction":
            self._cross()
        elif name == "exit_room":
            self._exit()
        elif name == "save_location":
            if self.places is None:
                raise _Fail("robot.no_places")
            self.places.save(str(arg), r.map_pose())
            saved.append(str(arg))
        elif name == "go_to_location":
            self._go_to(str(arg))
        else:
            raise _Fail("robot.unknown_command", name=name)

    def _forward(self, asked: float | None) -> None:
        """The controller's ``drive.move_forward``: the distance asked, or up to what is ahead,
        failing as it does when a wall stops it short (without a distance: not moving at all)."""
        r, p = self.robot, self.robot.graph.params
        leg = r.leg()
        dist = min(asked if asked is not None else p.default_forward_m, p.max_forward_m)
        wall = r.stop_at(leg, p.stop_gap_m, doorway_ends=False)
        if wall < leg.start_m + dist and not self.today:
            door_line = door_across(self.robot, leg)
            if door_line is not None:
                leg = r.graph.leg(r.x_m, r.y_m, leg.h, line_m=door_line)
                wall = r.stop_at(leg, p.stop_gap_m, doorway_ends=False)
        r.along(leg, min(leg.start_m + dist, wall))
        driven = min(dist, wall - leg.start_m)
        short_of = dist - SHORT_TOLERANCE_M if asked is not None else SHORT_TOLERANCE_M
        if wall < leg.start_m + dist and driven < short_of:
            if driven < SHORT_TOLERANCE_M:
                raise _Fail("robot.no_room_ahead")
            raise _Fail("robot.stopped_short", driven_m=driven)
        if asked is not None and asked > p.max_forward_m + SHORT_TOLERANCE_M:
            raise _Fail("robot.stopped_at_cap", driven_m=driven, max_m=p.max_forward_m)

    def _count(
        self, side: str, n: int, kinds: tuple[str, ...] | None, noun: str = "opening"
    ) -> None:
        r, p = self.robot, self.robot.graph.params
        leg = self._count_leg()
        stop = r.stop_at(leg, p.stop_gap_m)
        seen = [o for o in leg.side(side) if o.confirm_m <= stop + 1e-6]
        seen = self._with_beside(leg, side, seen)
        if kinds is not None:
            seen = [o for o in seen if o.kind in kinds]
        if len(seen) < n:
            r.along(leg, stop)
            raise _Fail("robot.count_not_found", ordinal=ordinal(n), noun=noun, side=side)
        r.along(leg, max(seen[n - 1].confirm_m, leg.start_m))
        r.enter(leg, seen[n - 1])

    def _with_beside(self, leg: Leg, side: str, ops: list[Opening]) -> list[Opening]:
        for first in (self._beside(leg, side), self._corner_door(leg, side)):
            if first is not None:
                ops = [first, *(o for o in ops if o.near_m > first.far_m - 0.05)]
        return ops

    def _corner_door(self, leg: Leg, side: str) -> Opening | None:
        """After down_hall_turn or round_bend, the door on the other side spanning the turn
        point; the count leg starts at the turn point, so it is not on it."""
        if self.today or not self._seed or self._corner_at is None:
            return None
        return corner_door(self.robot, leg, side, self._corner_at)

    def _beside(self, leg: Leg, side: str) -> Opening | None:
        """The opening the robot stands abreast of, which the controller counts first
        (``counting.new_counter``, or its first sweep reads the jamb beside as the wall).
        Not after a turn (the count runs from the turn point), in a door frame, or on
        the first count after exit_room (that is the room just left)."""
        if self.today or not self._seed or leg.start_m != self.robot.leg().start_m:
            return None
        return abreast(self.robot, leg, side)

    def _count_leg(self) -> Leg:
        """The leg a count runs on: from where the robot stands, or (the contract) from the
        turn that brought it here, so a door just past a corner counts (issue 10 class 1)."""
        r = self.robot
        here = r.leg()
        if self.today or self._entry is None or self._entry[0] != r.h:
            return here
        if not r.graph.is_hall(self._here()):
            # the turn went into a room: the counter sees no hallway's wall there, and the
            # room widening past its own doorway is no opening to count (physics: none found)
            return here
        h, x, y = self._entry
        return r.graph.leg(x, y, h, line_m=here.line_m)

    def _last(self, side: str, n: int) -> None:
        r, p = self.robot, self.robot.graph.params
        leg = self._count_leg()
        stop = r.stop_at(leg, p.last_look_m)
        first = self._with_beside(leg, side, [])
        doors = self._last_read(leg, side, n, stop, first)
        end = r.stop_at(leg, p.stop_gap_m)
        if n > len(doors) and end > stop + 0.05:
            # too few from there: on to the end and read again (the controller's rule)
            doors = self._last_read(leg, side, n, end, first)
        if n > len(doors):
            raise _Fail("robot.last_not_found", ordinal=ordinal(n), found=len(doors), side=side)
        r.enter(leg, doors[len(doors) - n])

    def _last_read(
        self, leg: Leg, side: str, n: int, stop: float, first: list[Opening]
    ) -> list[Opening]:
        self.robot.along(leg, stop)
        # openings not passed yet are read from the scan where the robot stopped: only
        # those it can see (a room's doorway hides the hall beyond it)
        every = [o for o in leg.side(side) if o.confirm_m <= stop or sees(self.robot, leg, o, stop)]
        if first:
            every = [first[0], *(o for o in every if o.near_m > first[0].far_m - 0.05)]
        doors = [o for o in every if o.far_m < leg.end_m - 0.1]
        return doors if n <= len(doors) else every

    def _pass(self, side: str, n: int) -> None:
        r, p = self.robot, self.robot.graph.params
        leg = self._count_leg()
        stop = r.stop_at(leg, p.stop_gap_m)
        seen = [o for o in leg.side(side) if o.confirm_m <= stop + 1e-6]
        seen = self._with_beside(leg, side, seen)
        goal = seen[n - 1].far_m + p.pass_beyond_m if len(seen) >= n else math.inf
        if goal - 0.1 > stop:
            r.along(leg, stop)
            passed = sum(1 for o in seen if o.far_m < stop)
            raise _Fail("robot.pass_not_found", counted=passed, wanted=n, noun="opening", side=side)
        r.along(leg, min(goal, r.stop_at(leg, 0.6 * p.stop_gap_m, doorway_ends=False)))

    def _pass_things(self, side: str, n: int) -> None:
        """``behaviours.things.pass_things``: on past the Nth thing by that side's wall."""
        r, p = self.robot, self.robot.graph.params
        leg = r.leg()
        stop = r.stop_at(leg, p.stop_gap_m)
        face, obstacle = furniture_ahead(r, leg)  # in the lane: the guard stops before it
        if face is not None:
            stop = min(stop, max(face - r.graph.limits.half_length_m - p.stop_gap_m, leg.start_m))
        things = [t for t in things_beside(r, leg, side) if t[0] < stop]
        goal = things[n - 1][1] + p.pass_beyond_m if len(things) >= n else math.inf
        if goal - 0.1 > stop:
            r.along(leg, stop)
            if obstacle:
                raise _Fail("robot.blocked")
            passed = sum(1 for t in things if t[1] < stop)
            raise _Fail("robot.things_not_found", counted=passed, wanted=n, side=side)
        goal = max(goal, leg.start_m)  # one beside the robot is passed already
        r.along(leg, min(goal, r.stop_at(leg, 0.6 * p.stop_gap_m, doorway_ends=False)))

    def _end_turn(self, leg: Leg, side: str) -> None:
        r, p = self.robot, self.robot.graph.params
        self._turned_to = side
        s = r.stop_at(leg, p.end_gap_m)
        r.along(leg, s)
        near = [o for o in leg.side(side) if o.far_m - s > -1.0 and o.near_m - s < 0.4]
        if not near:
            near = open_beside(r, leg, side, s)
        at_end = self._followed and s - leg.start_m < 1.0  # go_down_hall stopped here
        behind = leg_behind(r, leg) if not near and at_end else None
        if behind is not None:
            # already at the end (go_down_hall stopped here): ``end_opening`` reads the scan
            # up to a metre back, so a door ending just before the end wall is the turn
            near = [o for o in behind.side(side) if o.far_m - s > -1.0 and o.near_m - s < 0.4]
        if not near:
            raise _Fail("robot.no_turn_at_end", side=side)
        r.enter(leg, near[-1])

    def _down_hall(self) -> None:
        """To the end of the hallway, and on round its bends (one way on, to one side)."""
        r = self.robot
        home = (r.x_m, r.y_m)
        seen: set[tuple[int, int, int]] = set()
        for _ in range(MAX_BENDS):
            leg = r.leg()
            key = (leg.h, int(round(leg.line_m / 0.1)), int(round(leg.end_m / 0.1)))
            if key in seen:  # round a ring: on to where it began, and stop there
                r.go(*home)
                raise _Fail("robot.too_long")
            seen.add(key)
            bend = leg.end.startswith("bend_") and r.graph.is_hall(self._here())
            if not bend or self.today:
                end = r.stop_at(leg, r.graph.params.end_gap_m)
                face, obstacle = furniture_ahead(r, leg) if not self.today else (None, False)
                if face is not None:  # the guard stops before it, as before an end wall
                    gap = r.graph.limits.half_length_m + r.graph.params.end_gap_m
                    end = min(end, max(face - gap, leg.start_m))
                r.along(leg, end)
                if obstacle:
                    raise _Fail("robot.blocked")
                return
            self._end_turn(leg, leg.end.removeprefix("bend_"))
        raise _Fail("robot.too_long")

    def _cross(self) -> None:
        """Over the first hallway junction into the way opposite, or, when a doorway comes
        first (the hallway ends in it, or it is the way opposite), through it into the room."""
        r, p = self.robot, self.robot.graph.params
        leg = r.leg()
        halls = [o for o in leg.openings if o.kind == "hall" and o.far_m > leg.start_m + 0.3]
        far = max((o.far_m for o in halls if o.near_m < halls[0].far_m), default=math.inf)
        door = door_ahead(r, leg)
        if door is not None and door[0] < far + DOOR_IS_OPPOSITE_M:
            self._through(leg, *door)
            return
        if not halls:
            r.along(leg, r.stop_at(leg, p.stop_gap_m, doorway_ends=False))
            raise _Fail("robot.no_junction")
        limit = leg.lane_end_m - r.graph.limits.half_length_m - p.stop_gap_m
        if limit < far + 0.3:
            r.along(leg, r.stop_at(leg, p.stop_gap_m))
            raise _Fail("robot.no_junction")
        r.along(leg, min(far + INTO_M, limit))
        # a count next counts from the far corner: "over the crossing, then the first door on
        # the left" is a door just past it, which the robot may stop beside
        self.robot.entry = (leg.h, *r.graph.floor.view(leg.h).to_world(far, leg.line_m))

    def _through(self, leg: Leg, plane_m: float, mid_m: float) -> None:
        """Into the doorway's gap (the follower centres in it) and on inside as a count
        enters a room: ``enter_extra_m`` past the wall line, facing in."""
        r, g = self.robot, self.robot.graph
        p, lim = g.params, g.limits
        r.along(leg, max(leg.start_m, plane_m - 0.6))
        view = g.floor.view(leg.h)
        r.go(*view.to_world(plane_m, mid_m))
        room = g.lane_end(leg.h, plane_m, mid_m, lim.half_width_m + p.guard_margin_m)
        stop = min(plane_m + p.enter_extra_m, room - lim.half_length_m - p.stop_gap_m)
        r.go(*view.to_world(max(stop, plane_m), mid_m))
        if stop < plane_m + INSIDE_M:
            raise _Fail("robot.blocked")  # something right inside the doorway

    def _exit(self) -> None:
        r = self.robot
        g = r.graph
        if g.floor.in_door(r.x_m, r.y_m):
            return  # already standing in the frame
        if in_hallway(g, r.x_m, r.y_m):
            raise _Fail("robot.no_exit")
        region = self._here()
        way = nearest_exit(g, region, r.x_m, r.y_m, wide=not self.today) if region else None
        if way is None:
            raise _Fail("robot.no_exit")
        dx, dy = ((1, 0), (0, 1), (-1, 0), (0, -1))[way.h]
        stage = g.params.exit_stage_m
        r.go(way.x_m - stage * dx, way.y_m - stage * dy)
        r.go(way.x_m, way.y_m)
        r.h = way.h

    def _go_to(self, name: str) -> None:
        r = self.robot
        goal = self.places.lookup(name) if self.places is not None else None
        if goal is None:
            raise _Fail("nav.unknown_place", name=name)
        w = r.world_pose(goal)
        path = path_between(r.graph, (r.x_m, r.y_m), (w.x_m, w.y_m))
        if path is None:
            raise _Fail("nav.no_way", name=name)
        for x, y in path[1:]:
            r.go(x, y)
        r.go(w.x_m, w.y_m)
        r.h = heading_index(w.yaw_rad)

    def _here(self) -> str | None:
        return self.robot.graph.floor.region_at(self.robot.x_m, self.robot.y_m)


_AHEAD_M = (0.1, 0.2, 0.3, 0.4, 0.5)  # probes past a door frame's depth


def region_of(r: GraphRobot) -> str | None:
    """The region the robot is in; standing in a door frame, the one it faces: where
    exit_room's stop in the frame has put it, as the physics run's robot, whose body is
    already through, is."""
    floor = r.graph.floor
    here = floor.region_at(r.x_m, r.y_m)
    if here is not None or not floor.in_door(r.x_m, r.y_m):
        return here
    dx, dy = ((1, 0), (0, 1), (-1, 0), (0, -1))[r.h]
    for d in _AHEAD_M:
        region = floor.region_at(r.x_m + d * dx, r.y_m + d * dy)
        if region is not None:
            return region
    return None


DictPlaces = MemoryPlaces  # the symbolic run's place book is the study's


def expected_outcome(
    world: str | World,
    start: str | Pose2D,
    queue: Sequence[Command] | Sequence[Sequence[object]],
    *,
    robot: str = "waffle_pi",
    places: PlaceBook | None = None,
    today: bool = False,
) -> Outcome:
    """What the queue should do from the named pose (or a world-frame pose): the oracle.

    ``today`` runs it as today's controller does (every opening counts for count_doors/halls,
    no cross_junction, go_down_hall stops at a bend, no way out through a wide opening)."""
    graph = graph_for(world, robot)
    pose = graph.world.poses[start] if isinstance(start, str) else start
    cmds = tuple(c if isinstance(c, Command) else command_from_json(list(c)) for c in queue)
    book = places or DictPlaces()
    if book.lookup("start") is None:
        book.save("start", Pose2D(0.0, 0.0, 0.0))  # where it began is always known (map origin)
    ex = SymbolicExecutor(GraphRobot.at(graph, pose), book, today=today)
    return ex.run(cmds)
