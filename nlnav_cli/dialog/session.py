"""The dialog core: one line in, one Reply out. Every front end (REPL, piped, tests) calls it.

It holds the robot (Rig), the knowledge base of places and the pending
question, parses each line, asks when it cannot act, runs the queue and words
the outcome. It never prints.
"""

from __future__ import annotations

import math
import threading
from collections.abc import Callable, Mapping
from dataclasses import replace
from pathlib import Path
from typing import Any

from nlnav_cli.control.contracts import Progress, ProgressFn, RobotState
from nlnav_cli.control.grid import OccupancyGrid
from nlnav_cli.dialog import aliases, busy, meta, outcome
from nlnav_cli.dialog.describe import describe_plan
from nlnav_cli.dialog.going import going_to
from nlnav_cli.dialog.kb import KbNotice, KnowledgeBase, default_kb_path
from nlnav_cli.dialog.naming import going_parse, naming_of, naming_parse
from nlnav_cli.dialog.pending import AwaitingConfirm, AwaitingPlace, Pending, pending_place
from nlnav_cli.dialog.reply import Kind, Plan, Reply
from nlnav_cli.dialog.rig import Rig, grid_from_json
from nlnav_cli.dialog.words import (
    Answer,
    DialogWords,
    answer_of,
    clean_line,
    default_words,
    meta_of,
    quote_words,
)
from nlnav_cli.dialog.words import place_phrase as _phrase
from nlnav_cli.language.parser import parse, place_answer
from nlnav_cli.language.text.lexicon import load_lexicon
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
        self._arrived = False  # the last line drove the robot where the person sent it
        self.kb = self._open_kb(Path(kb_path) if kb_path is not None else None)
        self.rig.new_executor(self.kb, self._stored_grid())  # built when first needed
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
        name, _ = self._meta_name(clean_line(line))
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
            plan = self._guarded(line, lambda: self._plan(line))
            if not plan.drives:
                return plan.reply
            return self._guarded(line, lambda: self._run(plan, on_progress, None)).reply

    def plan(self, line: str) -> Plan:
        """What ``line`` means and, when it drives, the queue to show before anything moves."""
        with self._busy:
            self._stop.clear()
            return self._guarded(line, lambda: self._plan(line))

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
                plan.reply.input, lambda: self._run(plan, on_progress, should_stop)
            ).reply

    def during_run(self, line: str) -> Reply:
        """A line typed while the robot drives (see dialog/busy.py)."""
        return busy.during_run(self, line)

    def _meta_name(self, text: str) -> tuple[str | None, str]:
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

    def _plan(self, line: str) -> Plan:
        text = clean_line(line)
        if not text:
            return Plan(self._empty(line))
        if len(text) > self.words.max_line_chars:
            msg = say("chat.too_long", length=len(text), limit=self.words.max_line_chars)
            return Plan(self.reply(line, Kind.INVALID, msg, question=msg))
        name, body = self._meta_name(text)
        if name is not None:
            self._arrived = False
            return _as_plan(meta.run_meta(self, line, body))
        pending = self.pending
        answer = answer_of(text, self.words)
        if isinstance(pending, AwaitingConfirm) and answer is not None:
            self.pending = AwaitingPlace(pending.place) if pending.place else None
            if answer is Answer.YES:
                return self.drive_plan(line, pending.queue, pending.place, kind=Kind.ANSWER)
            msg = f"{say('chat.not_going')} {say('chat.where_next')}"
            return Plan(self.reply(line, Kind.ANSWER, msg, question=say("chat.where_next")))
        if isinstance(pending, AwaitingPlace) and answer is Answer.NO:
            self.pending = None
            msg = say("chat.dropped_question", place=self.place_phrase(pending.place))
            return Plan(self.reply(line, Kind.ANSWER, msg))
        if isinstance(pending, AwaitingPlace) and answer is Answer.YES:
            q = say("chat.ask_how")
            return Plan(self.reply(line, Kind.ANSWER, q, question=q))
        if isinstance(pending, AwaitingConfirm):
            self.pending = AwaitingPlace(pending.place) if pending.place else None
        return self._directions(line, text)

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

    def _directions(self, line: str, text: str) -> Plan:
        parsed = parse(text, known_places=self.kb.names())
        arrived, self._arrived = self._arrived, False
        naming = naming_of(
            text,
            load_lexicon(),
            bare_name_ok=arrived and self.pending is None,
            is_known=lambda name: self._resolve(name) is not None,
        )
        if naming is not None:  # "this room's the study": only a name, whatever else it says
            parsed = naming_parse(parsed, naming)
        elif not self._goes_to_known(parsed.rcl):
            there = going_to(text, load_lexicon(), self._resolve)
            if there is not None:  # "no, actually go to the front door again"
                parsed = going_parse(parsed, there)
        queue = tuple(parsed.rcl)
        base = {
            "frames": _frames(parsed),
            "rcl": tuple(tuple(c.to_json()) for c in queue),
            "understood": bool(parsed.understood),
            "unknown": tuple(parsed.unknown),
        }
        asked = self.pending.place if isinstance(self.pending, AwaitingPlace) else None
        where = place_answer(text, person=asked) if asked is not None else None
        known = aliases.resolve(where, self.kb.names(), self._titles()) if where else None
        if asked is not None and known is not None and known != asked:
            # "it's the room you started in", "she's in the kitchen": a short answer that
            # names a place the robot knows answers the question, whatever else it parsed as
            return self._person_is_at(line, asked, known, base)
        person = self._person_asked()
        if person is not None and not queue:
            where = place_answer(text, person=person)
            if where is not None:
                return self._person_is_at(line, person, where, base)
        if not queue and self.pending is None and answer_of(text, self.words) is not None:
            return Plan(self.reply(line, Kind.ANSWER, say("chat.no_question"), **base))
        if not queue and parsed.small_talk:
            return Plan(self.reply(line, Kind.ANSWER, say("chat.small_talk"), **base))
        if not queue and parsed.courtesy:
            return Plan(self.reply(line, Kind.ANSWER, say("chat.courtesy"), **base))
        if not queue:
            said = outcome.not_understood(self, parsed)
            return Plan(self.reply(line, Kind.DIRECTIONS, **said, **base))
        queue = self._known_names(queue)
        base["rcl"] = tuple(tuple(c.to_json()) for c in queue)
        missing = [
            str(c.arg) for c in queue if c.name == "go_to_location" and str(c.arg) not in self.kb
        ]
        if missing:
            self.pending = AwaitingPlace(missing[0])
            place = self.place_phrase(missing[0])
            if missing[0] in parsed.persons:  # "take this pen to Miguel": "Where is Miguel?"
                self.persons.add(missing[0])
                q = say("chat.where_is_person", person=missing[0].title())
                return Plan(self.reply(line, Kind.DIRECTIONS, q, question=q, **base))
            q = say("chat.ask_how")
            msg = f"{say('chat.unknown_place', place=place)} {q}"
            return Plan(self.reply(line, Kind.DIRECTIONS, msg, question=q, **base))
        queue = self._their_room(queue)
        base["rcl"] = tuple(tuple(c.to_json()) for c in queue)
        place = pending_place(self.pending)
        # The answer to the question is saved at the end, unless the person names a place
        # themselves: that names that place, and the question stays (after_run asks again).
        saves = [str(c.arg) for c in queue if c.name == "save_location"]
        if place is not None and not saves:
            queue = (*queue, Command("save_location", place))
            base["rcl"] = tuple(tuple(c.to_json()) for c in queue)
        elif place is not None and place not in saves and self._same_place(place, saves):
            queue = (*queue, Command("save_location", place))  # "the front entrance": "entrance"
            base["rcl"] = tuple(tuple(c.to_json()) for c in queue)
        for saved in [str(c.arg) for c in queue if c.name == "save_location"]:
            for who in self.found_at.pop(saved, ()):  # "Miguel is in the kitchen": there too
                queue = (*queue, Command("save_location", who))
            base["rcl"] = tuple(tuple(c.to_json()) for c in queue)
        plan = describe_plan(queue, self.words)
        if parsed.unknown or not parsed.understood:
            self.pending = AwaitingConfirm(queue, place)
            said = outcome.confirm(self, parsed, plan)
            return Plan(self.reply(line, Kind.DIRECTIONS, **said, **base))
        if self.confirm:
            self.pending = AwaitingConfirm(queue, place)
            return Plan(self.reply(line, Kind.DIRECTIONS, **outcome.preview(plan), **base))
        aside = ""
        if parsed.landmarks:  # "past the plant": said back, the rest of the route decides
            words = quote_words(tuple(parsed.landmarks), self.words)
            aside = say("chat.landmarks_unused", words=words)
        return self.drive_plan(line, queue, place, plan=plan, aside=aside, **base)

    def _known_names(self, queue: tuple[Command, ...]) -> tuple[Command, ...]:
        """A go-to name said another way than it was saved ("the playroom" for "kids
        playroom", "Anna" for "Anna's office") goes to the one known place it means."""
        known = self.kb.names()
        out = []
        for c in queue:
            if c.name == "go_to_location" and str(c.arg) not in self.kb:
                hit = aliases.resolve(str(c.arg), known, self._titles())
                c = Command("go_to_location", hit) if hit is not None else c
            out.append(c)
        return tuple(out)

    def _goes_to_known(self, queue: tuple[Command, ...]) -> bool:
        return any(c.name == "go_to_location" and self._resolve(str(c.arg)) for c in queue)

    def _resolve(self, name: str) -> str | None:
        return aliases.resolve(name, self.kb.names(), self._titles())

    def _same_place(self, place: str, saved: list[str]) -> bool:
        """The answer named the place asked about in other words ("the entrance" for "the
        front entrance"): it answers the question too."""
        return any(aliases.resolve(place, [name], self._titles(), loose=True) for name in saved)

    def _titles(self) -> frozenset[str]:
        return load_lexicon().person_words

    def _their_room(self, queue: tuple[Command, ...]) -> tuple[Command, ...]:
        """ "That's Tom's room" while asking "Where is Tom?": naming a place after the person
        asked about says the person is there, so the question is answered too."""
        person = self._person_asked()
        saved = [str(c.arg) for c in queue if c.name == "save_location"]
        if person is None or person in saved:
            return queue
        if any(set(person.split()) < set(name.split()) for name in saved):
            return (*queue, Command("save_location", person))
        return queue

    def _person_asked(self) -> str | None:
        """The person the pending question is about ("Where is Miguel?"), if it is one."""
        place = pending_place(self.pending)
        return place if place is not None and place in self.persons else None

    def _person_is_at(self, line: str, person: str, where: str, base: dict[str, Any]) -> Plan:
        """ "The kitchen" after "Where is Miguel?": go there if it is known, else ask the way;
        either way Miguel is remembered at the kitchen once the robot is there."""
        if where in self.kb:
            queue = (Command("go_to_location", where), Command("save_location", person))
            self.pending = AwaitingPlace(person)
            base["rcl"] = tuple(tuple(c.to_json()) for c in queue)
            return self.drive_plan(line, queue, person, plan=describe_plan(queue, self.words))
        self.found_at.setdefault(where, []).append(person)
        self.pending = AwaitingPlace(where)
        q = say("chat.ask_how")
        msg = f"{say('chat.unknown_place', place=self.place_phrase(where))} {q}"
        return Plan(self.reply(line, Kind.ANSWER, msg, question=q, **base))

    def step_plan(self, line: str) -> Plan | Reply:
        """``:step``: run only the next command of the queue waiting for a yes."""
        pending = self.pending
        if not isinstance(pending, AwaitingConfirm):
            return self.reply(line, Kind.META, say("chat.step_nothing"))
        self.pending = AwaitingPlace(pending.place) if pending.place else None
        first, rest = pending.queue[:1], pending.queue[1:]
        return self.drive_plan(line, first, pending.place, rest=rest, kind=Kind.ANSWER)

    def drive_plan(
        self,
        line: str,
        queue: tuple[Command, ...],
        place: str | None,
        *,
        rest: tuple[Command, ...] = (),
        kind: Kind = Kind.DIRECTIONS,
        aside: str = "",
        **base: Any,
    ) -> Plan:
        """A queue to run; its first reply says what will happen, before anything moves."""
        base.setdefault("rcl", tuple(tuple(c.to_json()) for c in queue))  # what runs now
        base.setdefault("plan", describe_plan(queue, self.words))
        if rest:
            first = say("chat.step_now", plan=describe_plan(queue, self.words))
        elif kind is Kind.ANSWER:
            first = say("chat.going_ahead")  # the queue was shown with the question
        else:
            first = say("chat.understood", plan=describe_plan(queue, self.words))
        shown = self.reply(line, kind, f"{first} {aside}" if aside else first, **base)
        return Plan(shown, queue, place, rest, {"kind": kind, **base})

    def _run(
        self,
        plan: Plan,
        on_progress: ProgressFn | None,
        should_stop: Callable[[], bool] | None,
    ) -> Plan:
        """Run the plan's queue on the robot and word the outcome."""
        queue, line = plan.queue, plan.reply.input
        walked = [0.0]

        def progress(p: Progress) -> None:
            last = self.last_progress
            if last is not None and last.index <= p.index:
                walked[0] += math.hypot(p.pose.x_m - last.pose.x_m, p.pose.y_m - last.pose.y_m)
            # odometry distance for every command (go_to's planner drives on its own)
            p = replace(p, distance_m=max(p.distance_m, walked[0]))
            self.truth_snapshot = self.rig.truth()  # the simulator, read on its own thread
            self.last_progress = p
            if on_progress is not None:
                on_progress(p)

        def stop() -> bool:
            return self._stop.is_set() or (should_stop is not None and should_stop())

        self.last_progress = None
        self._driving = self.moved = True
        try:
            result = self.executor.run(queue, on_progress=progress, should_stop=stop)
        finally:
            self._driving = False
        said = outcome.after_run(self, queue, result, plan.place, text=line)
        self._arrived = (
            result.status is RobotState.READY
            and not result.cancelled
            and any(c.name not in ("save_location", "stop") for c in queue)
        )
        if plan.rest and result.status is RobotState.READY and not result.cancelled:
            said = outcome.next_step(self, said, plan.rest, plan.place)
        fields = dict(plan.fields)
        kind = fields.pop("kind", Kind.DIRECTIONS)
        return Plan(self.reply(line, kind, result=result, **said, **fields))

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
        self.rig.new_executor(self.kb, grid)
        return True

    def reset(self) -> None:
        """A new episode: the robot back at its start, fresh odometry; places are kept."""
        self.pending = None
        self.moved = False
        self.rig.reset(self.kb)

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
        self.rig.new_executor(self.kb, self._stored_grid())

    def close(self) -> None:
        """Save the places (already written after each change) and free the simulator."""
        if len(self.kb) or self.moved:
            self.kb.flush()
        self.rig.close()


def _as_plan(result: Reply | Plan) -> Plan:
    return result if isinstance(result, Plan) else Plan(result)


def _as_reply(result: Reply | Plan) -> Reply:
    return result.reply if isinstance(result, Plan) else result


def _frames(parsed: Any) -> tuple[dict[str, Any], ...]:
    """The frames as JSON, with ``repeat`` when a block is said more than once ('two rights')."""
    out = []
    for frame, obj in zip(parsed.to_json()["frames"], parsed.frames, strict=False):
        row = dict(frame)
        if int(getattr(obj, "repeat", 1) or 1) > 1:
            row["repeat"] = int(obj.repeat)
        out.append(row)
    return tuple(out)
