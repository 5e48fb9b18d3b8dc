"""Running dialog corpora through the real ``Session.handle``, scored turn by turn.

By default the robot is the route-graph rig (``graph_rig.py``), so a dialog
takes milliseconds; ``physics=True`` drives the simulated robot instead. A turn
passes when it did what ``expect`` says: a region (it is there afterwards and
asked nothing), "ask" (it asked and did not move) or "stay" (it neither moved
nor asked). A dialog passes when every turn does.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

from nlnav_cli.eval.cases.dialogs import Dialog, Turn

MOVED_M = 0.05  # the robot moved if it ended this far from where the turn began
TURNED_RAD = math.radians(20.0)


@dataclass(frozen=True)
class TurnResult:
    user: str
    expect: str
    ok: bool
    got: str  # "ask", "stay", or the region it ended in (with "moved" / "asked")
    reply: str
    rcl: tuple[tuple[Any, ...], ...]

    def to_json(self) -> dict[str, Any]:
        return {"user": self.user, "expect": self.expect, "ok": self.ok, "got": self.got,
                "reply": self.reply, "rcl": [list(c) for c in self.rcl]}  # fmt: skip


@dataclass(frozen=True)
class DialogResult:
    id: str
    voice: str
    turns: tuple[TurnResult, ...]
    errors: tuple[str, ...]  # internal errors the session recorded
    wall_time_s: float

    @property
    def ok(self) -> bool:
        return not self.errors and all(t.ok for t in self.turns)

    def to_json(self) -> dict[str, Any]:
        return {"id": self.id, "voice": self.voice, "ok": self.ok,
                "turns": [t.to_json() for t in self.turns], "errors": list(self.errors),
                "wall_time_s": round(self.wall_time_s, 4)}  # fmt: skip


def score_turn(turn: Turn, before: dict[str, Any], after: dict[str, Any], reply: Any) -> TurnResult:
    """Did the turn do what it should? ``before``/``after`` are the rig's truth."""
    moved = math.hypot(after["x"] - before["x"], after["y"] - before["y"]) > MOVED_M
    dyaw = math.atan2(
        math.sin(after["yaw"] - before["yaw"]), math.cos(after["yaw"] - before["yaw"])
    )
    moved = moved or abs(dyaw) > TURNED_RAD
    asked = reply.question is not None
    if turn.expect == "ask":
        ok = asked and not moved
    elif turn.expect == "stay":
        ok = not asked and not moved
    else:
        ok = not asked and after.get("region") == turn.expect
    if asked and not moved:
        got = "ask"
    elif not moved:
        got = "stay"
    else:
        got = f"{after.get('region') or 'outside'}" + (" (asked)" if asked else "")
    rcl = tuple(tuple(c) for c in getattr(reply, "rcl", ()))
    return TurnResult(turn.user, turn.expect, ok, got, reply.reply, rcl)


def run_dialog(dialog: Dialog, *, physics: bool = False, robot: str = "waffle_pi") -> DialogResult:
    from nlnav_cli.dialog.session import Session
    from nlnav_cli.eval.graph.graph_rig import GraphRig

    t0 = time.perf_counter()
    rig = None if physics else GraphRig(dialog.world, dialog.start, robot)
    session = Session(dialog.world, dialog.start, robot, memory_only=True, rig=rig)
    try:
        turns = []
        for turn in dialog.turns:
            before = session.truth()
            reply = session.handle(turn.user)
            turns.append(score_turn(turn, before, session.truth(), reply))
        errors = tuple(session.internal_errors)
    finally:
        session.close()
    return DialogResult(dialog.id, dialog.voice, tuple(turns), errors, time.perf_counter() - t0)


def run_dialogs(
    dialogs: Sequence[Dialog],
    *,
    physics: bool = False,
    robot: str = "waffle_pi",
    on_result: Callable[[DialogResult], None] | None = None,
) -> list[DialogResult]:
    out = []
    for d in dialogs:
        res = run_dialog(d, physics=physics, robot=robot)
        out.append(res)
        if on_result is not None:
            on_result(res)
    return out
