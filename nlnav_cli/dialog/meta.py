"""Meta-commands (``:help``, ``:where``...): a registry, so :help and the tests list them all."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

from nlnav_cli.dialog.kb import KbError
from nlnav_cli.dialog.reply import Kind, Reply
from nlnav_cli.messages import say

if TYPE_CHECKING:
    from nlnav_cli.dialog.session import Session

Handler = Callable[["Session", str, str], Reply]


@dataclass(frozen=True)
class MetaCommand:
    name: str
    usage: str  # ":save FILE"
    needs_arg: bool
    handler: Handler

    @property
    def description(self) -> str:
        return say(f"chat.meta_{self.name}")


def _about(value_m: float) -> float:
    """Metres to the nearest half metre: what a person needs, and stable in transcripts."""
    return 0.5 * round(value_m / 0.5) + 0.0  # + 0.0 turns -0.0 into 0.0


def _heading(yaw_rad: float) -> float:
    """Degrees counter-clockwise from the start heading, to the nearest 5 (what a person needs)."""
    return (5.0 * round(math.degrees(yaw_rad) / 5.0)) % 360.0


def _say(session: Session, line: str, text: str, **fields: Any) -> Reply:
    return session.reply(line, Kind.META, text, **fields)


def _help(session: Session, line: str, arg: str) -> Reply:
    rows = [say("chat.help_header")]
    rows += [say("chat.help_line", usage=c.usage, description=c.description) for c in COMMANDS]
    return _say(session, line, "\n".join(rows), view="help")


def _where(session: Session, line: str, arg: str) -> Reply:
    pose = session.pose()
    parts = [
        say(
            "chat.where",
            x_m=_about(pose.x_m),
            y_m=_about(pose.y_m),
            heading_deg=_heading(pose.yaw_rad),
        )
    ]
    near = [(math.hypot(p.x_m - pose.x_m, p.y_m - pose.y_m), n) for n, p in session.kb.all_items()]
    if near:
        dist_m, name = min(near)
        if dist_m <= session.words.at_place_m:
            parts.append(say("chat.where_at", place=session.place_phrase(name)))
        elif dist_m <= session.words.near_place_m:
            parts.append(
                say("chat.where_near", distance_m=dist_m, place=session.place_phrase(name))
            )
    return _say(session, line, " ".join(parts))


def _places(session: Session, line: str, arg: str) -> Reply:
    items = session.kb.all_items()
    if not items:
        return _say(session, line, say("chat.no_places"))
    rows = [say("chat.places_header", count=len(items))]
    for name, p in items:
        heading = _heading(p.yaw_rad)
        rows.append(
            say(
                "chat.place_line",
                name=name,
                x_m=_about(p.x_m),
                y_m=_about(p.y_m),
                heading_deg=heading,
            )
        )
    return _say(session, line, "\n".join(rows))


def _save(session: Session, line: str, arg: str) -> Reply:
    path = Path(arg).expanduser()
    try:
        count = session.kb.export(path)
    except KbError as exc:
        return _say(session, line, say("chat.kb_write_failed", path=str(path), why=str(exc)))
    return _say(session, line, say("chat.saved_file", count=count, path=str(path)))


def _load(session: Session, line: str, arg: str) -> Reply:
    path = Path(arg).expanduser()
    try:
        data = session.kb.import_file(path)
    except KbError as exc:
        return _say(session, line, say("chat.kb_load_failed", path=str(path), why=str(exc)))
    names = list(data["places"])
    listed = say("chat.words_join").join(names) or "-"
    text = say("chat.loaded_file", count=len(names), path=str(path), names=listed)
    if "map" in data["extra"] and session.adopt_map(data["extra"]["map"]):
        text = f"{text} {say('chat.loaded_map')}"
    return _say(session, line, text)


def _reset(session: Session, line: str, arg: str) -> Reply:
    session.reset()
    return _say(
        session, line, say("chat.reset", start=session.rig.start, count=len(session.kb.items()))
    )


def _world(session: Session, line: str, arg: str) -> Reply:
    try:
        session.switch_world(arg)
    except (ValueError, KeyError, OSError) as exc:  # WorldError is a ValueError
        why = exc.args[0] if isinstance(exc, KeyError) and exc.args else str(exc)
        return _say(session, line, say("chat.world_error", why=why))
    count = len(session.kb.items())
    text = say("chat.world_changed", world=session.world.name, start=session.rig.start, count=count)
    return _say(session, line, text)


def _map(session: Session, line: str, arg: str) -> Reply:
    if getattr(session.executor.tracker, "grid", None) is None:
        return _say(session, line, say("chat.map_unavailable"))
    return _say(session, line, "", view="map")


def _quit(session: Session, line: str, arg: str) -> Reply:
    return _say(session, line, say("chat.bye"), quit=True)


COMMANDS: tuple[MetaCommand, ...] = (
    MetaCommand("help", ":help", False, _help),
    MetaCommand("where", ":where", False, _where),
    MetaCommand("places", ":places", False, _places),
    MetaCommand("map", ":map", False, _map),
    MetaCommand("save", ":save FILE", True, _save),
    MetaCommand("load", ":load FILE", True, _load),
    MetaCommand("reset", ":reset", False, _reset),
    MetaCommand("world", ":world NAME", True, _world),
    MetaCommand("quit", ":quit", False, _quit),
)
BY_NAME = {c.name: c for c in COMMANDS}
ALIASES = {"exit": "quit", "q": "quit", "?": "help", "h": "help"}


def run_meta(session: Session, line: str, body: str) -> Reply:
    """``body`` is the text after the colon: 'save places.json'."""
    name, _, arg = body.strip().partition(" ")
    name, arg = name.lower(), arg.strip()
    cmd = BY_NAME.get(ALIASES.get(name, name))
    if cmd is None:
        return _say(session, line, say("chat.meta_unknown", name=name[:30]))
    if cmd.needs_arg and not arg:
        return _say(session, line, say("chat.meta_usage", usage=cmd.usage))
    return cmd.handler(session, line, arg)
