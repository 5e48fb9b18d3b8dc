"""The dialog core: one line in, one Reply out. Every front end (REPL, piped, tests) calls it.

It holds the robot (Rig), the knowledge base of places and the pending
question, parses each line, asks when it cannot act, runs the queue and words
the outcome. It never prints.
"""

from __future__ import annotations

import threading
from pathlib import Path
from typing import Any

from nlnav_cli.control.contracts import Progress, ProgressFn, RobotState
from nlnav_cli.control.grid import OccupancyGrid
from nlnav_cli.dialog import meta, outcome
from nlnav_cli.dialog.describe import describe_plan
from nlnav_cli.dialog.kb import KbNotice, KnowledgeBase, default_kb_path, place_key
from nlnav_cli.dialog.pending import AwaitingConfirm, AwaitingPlace, Pending, pending_place
from nlnav_cli.dialog.reply import Kind, Reply
from nlnav_cli.dialog.rig import Rig, grid_from_json
from nlnav_cli.dialog.words import (
    Answer,
    DialogWords,
    answer_of,
    clean_line,
    default_words,
    meta_of,
)
from nlnav_cli.dialog.words import place_phrase as _phrase
from nlnav_cli.language.parser import parse
from nlnav_cli.messages import say
from nlnav_cli.rcl import Command
from nlnav_cli.sim.faults import Faults
from nlnav_cli.sim.interfaces import Pose2D
from nlnav_cli.sim.world import World

START_PLACE = "start"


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
        self.internal_errors: list[str] = []  # bugs turned into plain replies (tests assert none)
        self.last_progress: Progress | None = None
        self._stop = threading.Event()
        self._busy = threading.Lock()
        self._driving = False
        self._kb_explicit = kb_path is not None
        self._memory_only = memory_only
        self.rig = rig or Rig(world, start, robot, seed, faults or Faults(), lambda: self.pace)
        self.moved = False  # driven since the session (or :reset) began
        self.kb = self._open_kb(Path(kb_path) if kb_path is not None else None)
        self.executor = self.rig.new_executor(self.kb, self._stored_grid())

    # -- state a front end may read ----------------------------------------------------
    @property
    def world(self) -> World:
        return self.rig.world

    @property
    def state(self) -> RobotState:
        return self.executor.state

    @property
    def current(self) -> Command | None:
        return self.executor.current

    @property
    def running(self) -> bool:
        """Handling a line (which may be driving the robot)."""
        return self._busy.locked()

    def pose(self) -> Pose2D:
        """The robot's own estimate (map frame), never the truth."""
        if self._driving and self.last_progress is not None:
            return self.last_progress.pose  # read from another thread while the robot drives
        return self.executor.tracker.pose

    def truth(self) -> dict[str, Any]:
        return self.rig.truth()

    def startup_notices(self) -> list[str]:
        """What to tell the person before the first prompt (e.g. an unreadable places file)."""
        return [n.text() for n in self.kb.take_notices()]

    def place_phrase(self, name: str) -> str:
        return _phrase(name, self.words)

    def stop(self) -> None:
        """Ask a running queue to stop (thread-safe: the REPL calls it while handle() runs)."""
        self._stop.set()

    # -- the one entry point -----------------------------------------------------------
    def handle(self, line: str, *, on_progress: ProgressFn | None = None) -> Reply:
        """One line in, one reply out. A stop() from now on stops what this line starts."""
        with self._busy:
            self._stop.clear()
            return self._guarded(line, on_progress)

    def _guarded(self, line: str, on_progress: ProgressFn | None) -> Reply:
        try:
            return self._handle(line, on_progress)
        except Exception as exc:  # a bug must not end the chat; it is recorded for the tests
            self.internal_errors.append(f"{type(exc).__name__}: {exc}")
            if self.executor.state not in (RobotState.READY, RobotState.ERROR):
                self.executor.state = RobotState.ERROR  # needs new directions, like a failure
                self.executor.current = None
            text = say("chat.run_error", why=f"{type(exc).__name__}: {exc}")
            text = f"{text} {say('chat.where_next')}"
            return self.reply(line, Kind.INVALID, text, question=say("chat.where_next"))

    def _handle(self, line: str, on_progress: ProgressFn | None) -> Reply:
        text = clean_line(line)
        if not text:
            return self._empty(line)
        if len(text) > self.words.max_line_chars:
            msg = say("chat.too_long", length=len(text), limit=self.words.max_line_chars)
            return self.reply(line, Kind.INVALID, msg, question=msg)
        if text.startswith(":"):
            return meta.run_meta(self, line, text[1:])
        said_meta = meta_of(text, self.words)
        if said_meta is not None:
            return meta.run_meta(self, line, said_meta)
        pending = self.pending
        answer = answer_of(text, self.words)
        if isinstance(pending, AwaitingConfirm) and answer is not None:
            self.pending = AwaitingPlace(pending.place) if pending.place else None
            if answer is Answer.YES:
                return self.run_queue(
                    line, pending.queue, pending.place, on_progress, kind=Kind.ANSWER
                )
            msg = f"{say('chat.not_going')} {say('chat.where_next')}"
            return self.reply(line, Kind.ANSWER, msg, question=say("chat.where_next"))
        if isinstance(pending, AwaitingPlace) and answer is Answer.NO:
            self.pending = None
            msg = say("chat.dropped_question", place=self.place_phrase(pending.place))
            return self.reply(line, Kind.ANSWER, msg)
        if isinstance(pending, AwaitingPlace) and answer is Answer.YES:
            return self.reply(line, Kind.ANSWER, say("chat.ask_how"), question=say("chat.ask_how"))
        if isinstance(pending, AwaitingConfirm):
            self.pending = AwaitingPlace(pending.place) if pending.place else None
        return self._directions(line, text, on_progress)

    def _empty(self, line: str) -> Reply:
        if isinstance(self.pending, AwaitingConfirm):
            q = say("chat.ask_go_ahead")
            return self.reply(line, Kind.EMPTY, f"{say('chat.answer_yes_no')} {q}", question=q)
        if isinstance(self.pending, AwaitingPlace):
            q = say("chat.ask_how")
            place = self.place_phrase(self.pending.place)
            return self.reply(
                line, Kind.EMPTY, f"{say('chat.still_asking', place=place)} {q}", question=q
            )
        return self.reply(line, Kind.EMPTY, say("chat.empty"))

    def _directions(self, line: str, text: str, on_progress: ProgressFn | None) -> Reply:
        parsed = parse(text, known_places=self.kb.names())
        queue = tuple(parsed.rcl)
        base = {
            "frames": tuple(dict(f) for f in parsed.to_json()["frames"]),
            "rcl": tuple(tuple(c.to_json()) for c in queue),
            "understood": bool(parsed.understood),
            "unknown": tuple(parsed.unknown),
        }
        if not queue and self.pending is None and answer_of(text, self.words) is not None:
            return self.reply(line, Kind.ANSWER, say("chat.no_question"), **base)
        if not queue:
            return self.reply(line, Kind.DIRECTIONS, **outcome.not_understood(self, parsed), **base)
        missing = [
            str(c.arg) for c in queue if c.name == "go_to_location" and str(c.arg) not in self.kb
        ]
        if missing:
            self.pending = AwaitingPlace(missing[0])
            place = self.place_phrase(missing[0])
            q = say("chat.ask_how")
            msg = f"{say('chat.unknown_place', place=place)} {q}"
            return self.reply(line, Kind.DIRECTIONS, msg, question=q, **base)
        place = pending_place(self.pending)
        saves = {place_key(str(c.arg)) for c in queue if c.name == "save_location"}
        if place is not None and place_key(place) not in saves:
            queue = (*queue, Command("save_location", place))  # the answer to the question
            base["rcl"] = tuple(tuple(c.to_json()) for c in queue)
        plan = describe_plan(queue, self.words)
        if parsed.unknown or not parsed.understood:
            self.pending = AwaitingConfirm(queue, place)
            return self.reply(line, Kind.DIRECTIONS, **outcome.confirm(self, parsed, plan), **base)
        return self.run_queue(line, queue, place, on_progress, plan=plan, **base)

    def run_queue(
        self,
        line: str,
        queue: tuple[Command, ...],
        place: str | None,
        on_progress: ProgressFn | None,
        **base: Any,
    ) -> Reply:
        """Run ``queue`` on the robot; ``place`` is the unknown place these directions answer."""
        base.setdefault("rcl", tuple(tuple(c.to_json()) for c in queue))
        base.setdefault("plan", describe_plan(queue, self.words))

        def progress(p: Progress) -> None:
            self.last_progress = p
            if on_progress is not None:
                on_progress(p)

        self.last_progress = None
        self._driving = self.moved = True
        try:
            result = self.executor.run(queue, on_progress=progress, should_stop=self._stop.is_set)
        finally:
            self._driving = False
        said = outcome.after_run(self, queue, result, place, text=line)
        return self.reply(line, base.pop("kind", Kind.DIRECTIONS), result=result, **said, **base)

    def reply(self, line: str, kind: Kind, reply: str, **fields: Any) -> Reply:
        notices = [n.text() for n in self.kb.take_notices()]
        if notices:
            reply = " ".join([reply, *notices])
        return Reply(
            input=line,
            kind=kind,
            status=str(self.executor.state),
            reply=reply,
            truth=self.truth(),
            **fields,
        )

    # -- what meta-commands and front ends use ------------------------------------------
    def _open_kb(self, path: Path | None) -> KnowledgeBase:
        if path is None and not self._memory_only:
            path = default_kb_path(self.rig.world.name)
        kb = KnowledgeBase(self.rig.world.name, self.rig.start, path)
        kb.set_builtin(START_PLACE, Pose2D(0.0, 0.0, 0.0))  # map frame origin = start pose
        kb.extra_source = self._map_record
        return kb

    def _map_record(self) -> dict[str, Any]:
        """The robot's map, saved with the places (mapping issue)."""
        grid = self.rig.grid()
        return {"map": grid.to_json()} if grid is not None else {}

    def _stored_grid(self, record: Any = None) -> OccupancyGrid | None:
        record = self.kb.extra.get("map") if record is None else record
        if record is None:
            return None
        try:
            return grid_from_json(record)
        except ValueError as exc:
            self.kb.extra.pop("map", None)
            path = str(self.kb.path) if self.kb.path else "-"
            self.kb.notices.append(KbNotice("chat.kb_map_damaged", {"path": path, "why": str(exc)}))
            return None

    def adopt_map(self, record: Any) -> bool:
        """Use a map loaded with :load, if the robot has not moved yet (same map frame)."""
        if self.moved:
            return False
        grid = self._stored_grid(record)
        if grid is None:
            return False
        self.executor = self.rig.new_executor(self.kb, grid)
        return True

    def reset(self) -> None:
        """A new episode: the robot back at its start, fresh odometry; places are kept."""
        self.pending = None
        self.moved = False
        self.executor = self.rig.reset(self.kb)

    def switch_world(self, world: str) -> None:
        """Raises (WorldError, ValueError, KeyError) when the world cannot be opened."""
        new = Rig(world, "start", self.rig.robot, self.rig.seed, self.rig.faults, lambda: self.pace)
        if len(self.kb) or self.moved:
            self.kb.flush()  # the old world's places and map, before its robot goes
        self.rig.close()
        self.rig = new
        self.pending = None
        if self._kb_explicit:
            self._memory_only = True  # the --kb file belongs to the first world
        self.moved = False
        self.kb = self._open_kb(None)
        self.executor = self.rig.new_executor(self.kb, self._stored_grid())

    def close(self) -> None:
        """Save the places (already written after each change) and free the simulator."""
        if len(self.kb) or self.moved:
            self.kb.flush()
        self.rig.close()
