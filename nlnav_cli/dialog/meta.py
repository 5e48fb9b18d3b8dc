"""Meta-commands (``:help``, ``:where``...): a registry, so :help and the tests list them all."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

from nlnav_cli.dialog.places.kb import KbError
from nlnav_cli.dialog.reply import Kind, Plan, Reply
from nlnav_cli.dialog.words import DialogWords, default_words
from nlnav_cli.messages import say

if TYPE_CHECKING:
    from nlnav_cli.dialog.session import Session

Handler = Callable[["Session", str, str], "Reply | Plan"]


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
    """Metres to the decimetre, as shown ('1.4 m'), stable in transcripts."""
    return round(value_m, 1) + 0.0  # + 0.0 turns -0.0 into 0.0


def heading_deg(yaw_rad: float, step_deg: float = 1.0) -> float:
    """The one heading convention of every display: degrees from the start heading,
    counter-clockwise (to the left) positive, in (-180, 180], to the nearest ``step_deg``."""
    wrapped = math.degrees(math.atan2(math.sin(yaw_rad), math.cos(yaw_rad)))
    deg = step_deg * round(wrapped / step_deg)
    return 180.0 if deg <= -180.0 else deg + 0.0


def _heading(yaw_rad: float) -> float:
    """To the nearest 5 degrees: what a person needs."""
    return heading_deg(yaw_rad, 5.0)


def count_places(count: int) -> str:
    """'1 place', '2 places'."""
    return say("chat.count_place" if count == 1 else "chat.count_places", count=count)


def place_names(session: Session) -> str:
    """'start, kitchen' (every place it knows, as :places lists them), or '-'."""
    return say("chat.words_join").join(session.kb.names()) or "-"


def places_saved_where(session: Session) -> str:
    """Where the places go: the file, or memory only."""
    if session.kb.path is not None and session.kb.writable:
        return say("chat.places_file", path=str(session.kb.path))
    return say("chat.places_memory")


def memory_notice(session: Session) -> str:
    """At start: what it remembers from last time and from where, or that it starts fresh
    ('' when the places file could not be read: its own notice says so)."""
    kb, world = session.kb, session.world.name
    names = say("chat.words_join").join(n for n, _ in kb.items())
    if kb.path is None:
        return say("chat.memory_fresh", world=world)
    if not kb.writable:
        return ""  # the start-up notice already says why the file was left alone
    if len(kb):
        places = count_places(len(kb))
        return say("chat.memory_loaded", places=places, world=world, path=kb.path, names=names)
    return say("chat.memory_empty", world=world, path=str(kb.path))


def _say(session: Session, line: str, text: str, **fields: Any) -> Reply:
    return session.reply(line, Kind.META, text, **fields)


def help_examples(words: DialogWords | None = None) -> dict[str, list[str]]:
    """Example sentences for each kind of thing a person can say (data/dialog.toml)."""
    return {kind: list(sentences) for kind, sentences in (words or default_words()).help_examples}


def _help(session: Session, line: str, arg: str) -> Reply:
    rows = [say("chat.help_examples_header")]
    for kind, sentences in help_examples(session.words).items():
        quoted = say("chat.words_join").join(f'"{s}"' for s in sentences)
        rows.append(say("chat.help_example_line", kind=kind, sentences=quoted))
    rows.append(say("chat.help_header"))
    rows += [say("chat.help_line", usage=c.usage, description=c.description) for c in COMMANDS]
    rows.append(say("chat.help_while_driving"))
    rows.append(places_saved_where(session))
    return _say(session, line, "\n".join(rows), view="help")


def nearest_place(session: Session, pose: Any) -> tuple[float, str] | None:
    """(metres, name) of the known place nearest ``pose`` (the robot's own estimate)."""
    near = [(math.hypot(p.x_m - pose.x_m, p.y_m - pose.y_m), n) for n, p in session.kb.all_items()]
    return min(near) if near else None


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
    near = nearest_place(session, pose)
    if near:
        dist_m, name = near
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
    rows = [say("chat.places_header", places=count_places(len(items)))]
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
    return _say(session, line, say("chat.saved_file", places=count_places(count), path=str(path)))


def _load(session: Session, line: str, arg: str) -> Reply:
    path = Path(arg).expanduser()
    try:
        data = session.kb.import_file(path)
    except KbError as exc:
        return _say(session, line, say("chat.kb_load_failed", path=str(path), why=str(exc)))
    names = list(data["places"])
    listed = say("chat.words_join").join(names) or "-"
    text = say("chat.loaded_file", places=count_places(len(names)), path=str(path), names=listed)
    if "map" in data["extra"] and session.adopt_map(data["extra"]["map"]):
        text = f"{text} {say('chat.loaded_map')}"
    return _say(session, line, text)


def _reset(session: Session, line: str, arg: str) -> Reply:
    session.reset()
    count = count_places(len(session.kb.all_items()))
    text = say("chat.reset", start=session.rig.start, places=count, names=place_names(session))
    return _say(session, line, text)


def _world(session: Session, line: str, arg: str) -> Reply:
    try:
        session.switch_world(arg)
    except (ValueError, KeyError, OSError) as exc:  # WorldError is a ValueError
        why = exc.args[0] if isinstance(exc, KeyError) and exc.args else str(exc)
        return _say(session, line, say("chat.world_error", why=why))
    text = say(
        "chat.world_changed",
        world=session.world.name,
        start=session.rig.start,
        places=count_places(len(session.kb.all_items())),
        names=place_names(session),
    )
    return _say(session, line, text)


def _map(session: Session, line: str, arg: str) -> Reply:
    if getattr(session.executor.tracker, "grid", None) is None:
        return _say(session, line, say("chat.map_unavailable"))
    return _say(session, line, "", view="map")


def _confirm(session: Session, line: str, arg: str) -> Reply:
    value = arg.lower()
    if value not in ("on", "off"):
        return _say(session, line, say("chat.meta_usage", usage=BY_NAME["confirm"].usage))
    session.confirm = value == "on"
    return _say(session, line, say(f"chat.confirm_{value}"))


def _step(session: Session, line: str, arg: str) -> Reply | Plan:
    return session.step_plan(line)


def _quit(session: Session, line: str, arg: str) -> Reply:
    return _say(session, line, say("chat.bye"), quit=True)


COMMANDS: tuple[MetaCommand, ...] = (
    MetaCommand("help", ":help", False, _help),
    MetaCommand("where", ":where", False, _where),
    MetaCommand("places", ":places", False, _places),
    MetaCommand("map", ":map", False, _map),
    MetaCommand("confirm", ":confirm on|off", True, _confirm),
    MetaCommand("step", ":step", False, _step),
    MetaCommand("save", ":save FILE", True, _save),
    MetaCommand("load", ":load FILE", True, _load),
    MetaCommand("reset", ":reset", False, _reset),
    MetaCommand("world", ":world NAME", True, _world),
    MetaCommand("quit", ":quit", False, _quit),
)
BY_NAME = {c.name: c for c in COMMANDS}
ALIASES = {"exit": "quit", "q": "quit", "bye": "quit", "?": "help", "h": "help"}
# What answers while the robot drives: these only read (a snapshot of) the state.
READ_ONLY = frozenset({"help", "where", "places", "map"})


def canonical(name: str) -> str | None:
    """The meta-command a name (or alias) means, or None."""
    name = name.lower()
    name = ALIASES.get(name, name)
    return name if name in BY_NAME else None


def run_meta(session: Session, line: str, body: str) -> Reply | Plan:
    """``body`` is the text after the colon: 'save places.json'. ``:step`` gives a Plan."""
    name, _, arg = body.strip().partition(" ")
    name, arg = name.lower(), arg.strip()
    cmd = BY_NAME.get(ALIASES.get(name, name))
    if cmd is None:
        return _say(session, line, say("chat.meta_unknown", name=name[:30]))
    if cmd.needs_arg and not arg:
        return _say(session, line, say("chat.meta_usage", usage=cmd.usage))
    return cmd.handler(session, line, arg)
