"""The queue runner (thesis Table 3.1): one RCL command at a time, states Ready/Run/Turn/Error.

An error stops the queue in state Error and keeps the reason (a ``Failure``)
for the dialog to ask about; "stop" from the person (``should_stop``) halts
the robot, drops the queue and returns to Ready.
"""

from __future__ import annotations

import contextlib
import math
from collections.abc import Iterable

from nlnav_cli.control.behaviours.bends import go_down_hall
from nlnav_cli.control.behaviours.counting import (
    Turned,
    count_and_enter,
    down_hall_turn,
    last_and_enter,
    pass_openings,
)
from nlnav_cli.control.behaviours.doorway import exit_room, step_out_of_frame
from nlnav_cli.control.behaviours.junction import cross_junction
from nlnav_cli.control.behaviours.kinds import WIDE, count_kind_and_enter
from nlnav_cli.control.behaviours.round_bend import round_bend
from nlnav_cli.control.behaviours.things import pass_things
from nlnav_cli.control.contracts import (
    Failure,
    Navigator,
    PlaceBook,
    Progress,
    ProgressFn,
    RobotState,
    RunResult,
    StopFn,
    Tracker,
)
from nlnav_cli.control.mapping.odom_tracker import OdometryTracker
from nlnav_cli.control.motion.drive import move_forward
from nlnav_cli.control.motion.driver import Cancelled, CommandFailed, Driver
from nlnav_cli.control.motion.turning import turn_by
from nlnav_cli.control.params import ControlParams
from nlnav_cli.control.sensing.openings import DOOR, HALL
from nlnav_cli.rcl import Command
from nlnav_cli.sim.interfaces import RobotIO, RobotPort


class Executor:
    def __init__(
        self,
        io: RobotIO,
        *,
        params: ControlParams | None = None,
        tracker: Tracker | None = None,
        places: PlaceBook | None = None,
        navigator: Navigator | None = None,
    ) -> None:
        self.io = RobotPort.of(io)  # scan, odometry, step, clock, limits: nothing else
        self.params = params or ControlParams()
        self.tracker: Tracker = tracker or OdometryTracker()
        self.places = places
        self.navigator = navigator
        self.state = RobotState.READY
        self.current: Command | None = None
        self.failure: Failure | None = None
        self._drv = Driver(self.io, self.tracker, self.params)
        self._in_frame = False  # exit_room left the robot in a door frame, facing out
        self._left_room = False  # ...and it has at most turned since: the room is beside it
        self._followed = False  # the last drive followed a hall to its end (go_down_hall)
        self._at_corner = False  # ...and then turned on the spot there
        self._turned: Turned | None = None  # down_hall_turn/round_bend: the door at its corner
        self._crossed_s: float | None = None  # cross_junction stopped past this far corner
        self.tracker.observe(self._drv.odom, self.io.scan())

    def run(
        self,
        queue: Iterable[Command],
        on_progress: ProgressFn | None = None,
        should_stop: StopFn | None = None,
    ) -> RunResult:
        """Run ``queue``; returns when it is done, failed, or the person said stop."""
        drv = self._drv
        cmds = tuple(queue)
        stop = should_stop or (lambda: False)
        drv.should_stop = stop
        start_m = drv.travelled_m
        saved: list[str] = []
        at = [0]  # index of the running command, read by report()

        def report() -> None:
            if on_progress is None or self.current is None:
                return
            on_progress(
                Progress(
                    index=at[0],
                    command=self.current,
                    state=self.state,
                    counted=drv.counted,
                    target=drv.target,
                    distance_m=drv.travelled_m - start_m,
                    sim_time_s=self.io.time_s(),
                    pose=self.tracker.pose,
                )
            )

        drv.on_view = report
        self.failure = None
        try:
            for i, cmd in enumerate(cmds):
                at[0] = i
                self.current = cmd
                self.state = RobotState.TURN if cmd.name.startswith("turn") else RobotState.RUN
                drv.begin_command()
                report()
                if stop():
                    raise Cancelled
                failure = self._one(cmd, saved)
                if failure is not None:
                    raise CommandFailed(failure)
        except Cancelled:
            self._safe_halt()
            self.state, self.current = RobotState.READY, None
            return RunResult(RobotState.READY, at[0], cancelled=True, saved=tuple(saved))
        except CommandFailed as exc:
            self._safe_halt()
            self.state, self.failure, self.current = RobotState.ERROR, exc.failure, None
            return RunResult(RobotState.ERROR, at[0], exc.failure, at[0], saved=tuple(saved))
        finally:
            drv.should_stop = lambda: False
            drv.on_view = lambda: None
        self.state, self.current = RobotState.READY, None
        return RunResult(RobotState.READY, len(cmds), saved=tuple(saved))

    def _safe_halt(self) -> None:
        drv = self._drv
        drv.should_stop = lambda: False
        drv.begin_command()  # a fresh time bound for the halt itself
        with contextlib.suppress(CommandFailed):
            drv.halt()

    def _on_turn(self, turning: bool) -> None:
        self.state = RobotState.TURN if turning else RobotState.RUN

    def _one(self, cmd: Command, saved: list[str]) -> Failure | None:
        """One command, with what the robot remembers of leaving a room just before.

        A turn after exit_room is made in the hallway's middle, not in the frame; and
        the first count after leaving does not count the room it came out of.
        """
        in_frame, self._in_frame = self._in_frame, False
        left_room, self._left_room = self._left_room, False
        crossed, self._crossed_s = self._crossed_s, None
        if cmd.name in ("turn_left", "turn_right") and in_frame:
            step_out_of_frame(self._drv)  # turn in the hallway, not in the frame
        at_corner, self._at_corner = self._at_corner, False
        seed = not left_room and not at_corner
        turned, self._turned = self._turned, None
        failure = self._dispatch(cmd, saved, seed=seed, after_s=crossed, turned=turned)
        still = cmd.name in ("save_location", "stop")
        if failure is None and still:
            self._turned = turned  # a count after the end turn still counts its corner door
        elif failure is not None:
            self._turned = None
        # turned on the spot where the hall it followed ends: the door beside is the corner's,
        # ahead of it as it came (people do not count it), not one along the new way
        on_spot = cmd.name in ("turn_left", "turn_right")
        self._at_corner = failure is None and (on_spot and self._followed or at_corner and still)
        followed = cmd.name == "go_down_hall" or self._followed and still
        self._followed = failure is None and followed
        if failure is None and still:
            self._crossed_s = crossed  # a count after the crossing still counts from it
        self._in_frame = failure is None and (cmd.name == "exit_room" or in_frame and still)
        turned = cmd.name in ("turn_left", "turn_right", "turn_around")
        self._left_room = failure is None and (
            cmd.name == "exit_room" or left_room and (still or turned)
        )
        return failure

    def _dispatch(
        self,
        cmd: Command,
        saved: list[str],
        *,
        seed: bool,
        after_s: float | None = None,
        turned: Turned | None = None,
    ) -> Failure | None:
        drv, name, arg = self._drv, cmd.name, cmd.arg
        after = {"seed": seed, "after_s": after_s, "turned": turned}
        if name == "stop":
            drv.halt()
        elif name == "move_forward":
            move_forward(drv, float(arg) if arg is not None else None)
        elif name == "turn_left":
            turn_by(drv, math.pi / 2)
        elif name == "turn_right":
            turn_by(drv, -math.pi / 2)
        elif name == "turn_around":
            turn_by(drv, math.pi)
        elif name in ("count_left", "count_right"):
            side = name.split("_")[1]
            count_and_enter(drv, side, int(arg), self._on_turn, **after)
        elif name.startswith(("count_doors_", "count_halls_", "count_wide_")):
            kind = {"doors": DOOR, "halls": HALL, "wide": WIDE}[name.split("_")[1]]
            side = name.rsplit("_", 1)[1]
            count_kind_and_enter(drv, side, int(arg), kind, self._on_turn, **after)
        elif name == "cross_junction":
            self._crossed_s = cross_junction(drv)
        elif name in ("last_left", "last_right"):
            side = name.split("_")[1]
            last_and_enter(drv, side, int(arg), self._on_turn, **after)
        elif name in ("pass_left", "pass_right"):
            pass_openings(drv, name.split("_")[1], int(arg), **after)
        elif name in ("pass_things_left", "pass_things_right"):
            pass_things(drv, name.rsplit("_", 1)[1], int(arg), **after)
        elif name == "exit_room":
            exit_room(drv, self._on_turn)
        elif name == "go_down_hall":
            go_down_hall(drv, self._on_turn)
        elif name == "round_bend":
            self._turned = round_bend(drv, self._on_turn)
        elif name == "down_hall_turn":
            self._turned = down_hall_turn(drv, str(arg), self._on_turn, seed=seed)
        elif name == "save_location":
            if self.places is None:
                return Failure("robot.no_places")
            self.places.save(str(arg), self.tracker.pose)
            saved.append(str(arg))
        elif name == "go_to_location":
            return self._go_to(str(arg))
        else:
            return Failure("robot.unknown_command", {"name": name})
        return None

    def _go_to(self, name: str) -> Failure | None:
        if self.navigator is None:
            return Failure("nav.not_available")
        goal = self.places.lookup(name) if self.places is not None else None
        if goal is None:
            return Failure("nav.unknown_place", {"name": name})
        drv = self._drv
        failure = self.navigator.go_to(
            self.io, self.tracker, goal, name, drv.should_stop, on_step=drv.on_view
        )
        # the navigator steps the robot itself: pick up where it left the odometry
        drv.odom = self.io.odometry()
        drv.view = None
        if failure is None:
            drv.set_axis(drv.odom.pose.yaw_rad)
        return failure
