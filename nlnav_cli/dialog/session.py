"""The dialog core: one line in, one Reply out. Every front end (REPL, piped, tests) calls it.

It holds the robot (Rig), the knowledge base of places and the pending
question, parses each line, asks when it cannot act, runs the queue and words
the outcome. It never prints.
"""

from __future__ import annotations

import threading
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any

from nlnav_cli.control.contracts import Progress, ProgressFn, RobotState
from nlnav_cli.dialog import lifecycle, meta
from nlnav_cli.dialog.lifecycle import START_PLACE
from nlnav_cli.dialog.lines import plan_line
from nlnav_cli.dialog.pending import Pending
from nlnav_cli.dialog.reply import Kind, Plan, Reply
from nlnav_cli.dialog.robot import busy, driving
from nlnav_cli.dialog.robot.rig import Rig
from nlnav_cli.dialog.words import DialogWords, clean_line, default_words, meta_of
from nlnav_cli.dialog.words import place_phrase as _phrase
from nlnav_cli.messages import say
from nlnav_cli.rcl import Command
from nlnav_cli.sim.faults import Faults
from nlnav_cli.sim.interfaces import Pose2D
from nlnav_cli.sim.world import World

__all__ = ["START_PLACE", "Session"]


class Session:
    def __init__(
        self,
        world: str | World = "house",
        start: str = "start",
        robot: str = "waffle_pi",
        seed: int = 0,
        faults: Faults | None = None,
        kb_path: str | Path | None = None,
        *,
        words: DialogWords | None = None,
        memory_only: bool = False,
        rig: Any = None,
    ) -> None:
        """``rig`` replaces the physics robot (eval's route-graph rig runs dialogs fast)."""
        self.words = words or default_words()
        self.pace: float | None = None  # sim seconds per wall second; None = full speed
        self.pending: Pending = None
        self.persons: set[str] = set()  # go-to names that are people ("Where is Miguel?")
        self.found_at: dict[str, list[str]] = {}  # place -> people said to be there
        self.internal_errors: list[str] = []  # bugs turned into plain replies (tests assert none)
        self.last_progress: Progress | None = None
        self._stop = threading.Event()
        self._busy = threading.Lock()
        self._driving = False
        self.confirm = False  # preview mode: show the queue and wait for yes before driving
        self.truth_snapshot: Mapping[str, Any] = {}
        self._kb_explicit = kb_path is not None
        self._memory_only = memory_only
        self.rig = rig or Rig(world, start, robot, seed, faults or Faults(), lambda: self.pace)
        self.moved = False  # driven since the session (or :reset) began
        self.arrived = False  # the last line drove the robot where the person sent it
        kb_file = Path(kb_path) if kb_path is not None else None
        self.kb = lifecycle.open_kb(self, kb_file, memory_only)
        self.rig.new_executor(self.kb, lifecycle.stored_grid(self.kb))  # built when first needed
        # a first snapshot for the display (the toolbar's simulator region); before the
        # robot is built it is the start, read from the simulator only when looked at
        self.truth_snapshot = self.rig.truth()

    # -- state a front end may read ----------------------------------------------------
    @property
    def world(self) -> World:
        return self.rig.world

    @property
    def executor(self) -> Any:
        """The robot's executor (building the simulator, if nothing has needed it yet)."""
        return self.rig.executor

    @property
    def state(self) -> RobotState:
        ex = self.rig.executor_if_built
        return ex.state if ex is not None else RobotState.READY

    @property
    def current(self) -> Command | None:
        ex = self.rig.executor_if_built
        return ex.current if ex is not None else None

    @property
    def running(self) -> bool:
        """Handling a line (which may be driving the robot)."""
        return self._busy.locked()

    @property
    def driving(self) -> bool:
        """The robot is moving (not just planning or answering)."""
        return self._driving

    @property
    def stopping(self) -> bool:
        """A stop was asked for the line being handled."""
        return self._stop.is_set()

    def meta_name(self, line: str) -> str | None:
        """The meta-command a line is (':where', 'where am I', 'quit'), else None."""
        name, _ = self.meta_parts(clean_line(line))
        return None if name is None else (meta.canonical(name) or name)

    def pose(self) -> Pose2D:
        """The robot's own estimate (map frame), never the truth."""
        if self._driving and self.last_progress is not None:
            return self.last_progress.pose  # read from another thread while the robot drives
        return self.executor.tracker.pose

    def truth(self) -> dict[str, Any]:
        """The simulator's view (display and tests only); a snapshot while the robot drives."""
        return dict(self._truth_view())

    def _truth_view(self) -> Mapping[str, Any]:
        """truth() as a reply holds it: not read from an unbuilt simulator until looked at."""
        if self._driving:
            return dict(self.truth_snapshot)
        self.truth_snapshot = self.rig.truth()
        return self.truth_snapshot

    def startup_notices(self) -> list[str]:
        """What to tell the person before the first prompt (e.g. an unreadable places file)."""
        return [n.text() for n in self.kb.take_notices()]

    def memory_notice(self) -> str:
        """What it remembers from last time and from where, or that it starts fresh."""
        return meta.memory_notice(self)

    def place_phrase(self, name: str) -> str:
        """ "the kitchen", but a person asked about by name: "where Miguel is"."""
        if name in self.persons:
            return name.title()
        return _phrase(name, self.words)

    def stop(self) -> None:
        """Ask a running queue to stop (thread-safe: the REPL calls it while handle() runs)."""
        self._stop.set()

    # -- the entry points ----------------------------------------------------------------
    def handle(self, line: str, *, on_progress: ProgressFn | None = None) -> Reply:
        """One line in, one reply out: plan() then run(), for piped mode and the tests.

        A stop() from now on stops what this line starts."""
        with self._busy:
            self._stop.clear()
            plan = self._guarded(line, lambda: plan_line(self, line))
            if not plan.drives:
                return plan.reply
            return self._guarded(
                line, lambda: driving.run_plan(self, plan, on_progress, None)
            ).reply

    def plan(self, line: str) -> Plan:
        """What ``line`` means and, when it drives, the queue to show before anything moves."""
        with self._busy:
            self._stop.clear()
            return self._guarded(line, lambda: plan_line(self, line))

    def run(
        self,
        plan: Plan,
        on_progress: ProgressFn | None = None,
        should_stop: Callable[[], bool] | None = None,
    ) -> Reply:
        """Drive ``plan``'s queue and word the outcome (the frames and queue included)."""
        if not plan.drives:
            return plan.reply
        with self._busy:
            return self._guarded(
                plan.reply.input, lambda: driving.run_plan(self, plan, on_progress, should_stop)
            ).reply

    def during_run(self, line: str) -> Reply:
        """A line typed while the robot drives (see dialog/robot/busy.py)."""
        return busy.during_run(self, line)

    def meta_parts(self, text: str) -> tuple[str | None, str]:
        """('where', 'where') for ':where' or 'where am I'; (None, '') for directions."""
        if text.startswith(":"):
            body = text[1:]
            return body.strip().partition(" ")[0].lower(), body
        said = meta_of(text, self.words)
        return (said, said) if said is not None else (None, "")

    def _guarded(self, line: str, work: Callable[[], Plan]) -> Plan:
        try:
            return work()
        except Exception as exc:  # a bug must not end the chat; it is recorded for the tests
            self.internal_errors.append(f"{type(exc).__name__}: {exc}")
            ex = self.rig.executor_if_built
            if ex is not None and ex.state not in (RobotState.READY, RobotState.ERROR):
                ex.state = RobotState.ERROR  # needs new directions, like a failure
                ex.current = None
            text = say("chat.run_error", why=f"{type(exc).__name__}: {exc}")
            text = f"{text} {say('chat.where_next')}"
            return Plan(self.reply(line, Kind.INVALID, text, question=say("chat.where_next")))

    def reply(self, line: str, kind: Kind, reply: str, **fields: Any) -> Reply:
        """While the robot drives (an answer from the front end's thread) the simulator is
        not touched (truth() is the last snapshot) and notices wait for the outcome."""
        notices = [] if self._driving else [n.text() for n in self.kb.take_notices()]
        if notices:
            reply = " ".join([reply, *notices])
        return Reply(
            input=line,
            kind=kind,
            status=str(self.state),
            reply=reply,
            truth=self._truth_view(),
            **fields,
        )

    # -- what meta-commands and front ends use ------------------------------------------
    def set_driving(self, on: bool) -> None:
        """The robot started (True) or stopped (False) moving; see ``driving``."""
        self._driving = on

    def step_plan(self, line: str) -> Plan | Reply:
        """``:step``: run only the next command of the queue waiting for a yes."""
        return driving.step_plan(self, line)

    def adopt_map(self, record: Any) -> bool:
        """Use a map loaded with :load, if the robot has not moved yet (same map frame)."""
        return lifecycle.adopt_map(self, record)

    def reset(self) -> None:
        """A new episode: the robot back at its start, fresh odometry; places are kept."""
        self.pending = None
        self.moved = False
        self.rig.reset(self.kb)

    def switch_world(self, world: str) -> None:
        """Raises (WorldError, ValueError, KeyError) when the world cannot be opened."""
        memory_only = self._memory_only or self._kb_explicit  # --kb is the first world's
        lifecycle.switch_world(self, world, memory_only)
        self._memory_only = memory_only

    def close(self) -> None:
        """Save the places (already written after each change) and free the simulator."""
        lifecycle.close(self)
