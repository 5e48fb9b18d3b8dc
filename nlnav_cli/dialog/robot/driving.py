"""Driving a plan: the first reply before anything moves, then the run and its outcome.

A plan's queue is shown ("I understood: ...") before the robot moves; ``run_plan`` drives
it on the executor, tracks the odometry distance for the progress display and words how
the run ended. ``:step`` runs one command of a queue waiting for a yes.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import replace
from typing import TYPE_CHECKING, Any

from nlnav_cli.control.contracts import Progress, ProgressFn, RobotState
from nlnav_cli.dialog import outcome
from nlnav_cli.dialog.describe import describe_plan
from nlnav_cli.dialog.pending import AwaitingConfirm, AwaitingPlace
from nlnav_cli.dialog.reply import Kind, Plan, Reply
from nlnav_cli.messages import say
from nlnav_cli.rcl import Command

if TYPE_CHECKING:
    from nlnav_cli.dialog.session import Session


def rcl_json(queue: tuple[Command, ...]) -> tuple[tuple[Any, ...], ...]:
    """The queue as a reply shows it."""
    return tuple(tuple(c.to_json()) for c in queue)


def drive_plan(
    session: Session,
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
    words = session.words
    base.setdefault("rcl", rcl_json(queue))  # what runs now
    base.setdefault("plan", describe_plan(queue, words))
    if rest:
        first = say("chat.step_now", plan=describe_plan(queue, words))
    elif kind is Kind.ANSWER:
        first = say("chat.going_ahead")  # the queue was shown with the question
    else:
        first = say("chat.understood", plan=describe_plan(queue, words))
    shown = session.reply(line, kind, f"{first} {aside}" if aside else first, **base)
    return Plan(shown, queue, place, rest, {"kind": kind, **base})


def step_plan(session: Session, line: str) -> Plan | Reply:
    """``:step``: run only the next command of the queue waiting for a yes."""
    pending = session.pending
    if not isinstance(pending, AwaitingConfirm):
        return session.reply(line, Kind.META, say("chat.step_nothing"))
    session.pending = AwaitingPlace(pending.place) if pending.place else None
    first, rest = pending.queue[:1], pending.queue[1:]
    return drive_plan(session, line, first, pending.place, rest=rest, kind=Kind.ANSWER)


def run_plan(
    session: Session,
    plan: Plan,
    on_progress: ProgressFn | None,
    should_stop: Callable[[], bool] | None,
) -> Plan:
    """Run the plan's queue on the robot and word the outcome."""
    queue, line = plan.queue, plan.reply.input
    walked = [0.0]

    def progress(p: Progress) -> None:
        last = session.last_progress
        if last is not None and last.index <= p.index:
            walked[0] += math.hypot(p.pose.x_m - last.pose.x_m, p.pose.y_m - last.pose.y_m)
        # odometry distance for every command (go_to's planner drives on its own)
        p = replace(p, distance_m=max(p.distance_m, walked[0]))
        session.truth_snapshot = session.rig.truth()  # the simulator, read on its own thread
        session.last_progress = p
        if on_progress is not None:
            on_progress(p)

    def stop() -> bool:
        return session.stopping or (should_stop is not None and should_stop())

    session.last_progress = None
    session.moved = True
    session.set_driving(True)
    try:
        result = session.executor.run(queue, on_progress=progress, should_stop=stop)
    finally:
        session.set_driving(False)
    said = outcome.after_run(session, queue, result, plan.place, text=line)
    session.arrived = (
        result.status is RobotState.READY
        and not result.cancelled
        and any(c.name not in ("save_location", "stop") for c in queue)
    )
    if plan.rest and result.status is RobotState.READY and not result.cancelled:
        said = outcome.next_step(session, said, plan.rest, plan.place)
    fields = dict(plan.fields)
    kind = fields.pop("kind", Kind.DIRECTIONS)
    return Plan(session.reply(line, kind, result=result, **said, **fields))
