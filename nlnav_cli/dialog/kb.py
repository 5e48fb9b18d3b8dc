"""The knowledge base of places: named poses in the map frame, kept in one JSON file per world.

It implements control's PlaceBook, so save_location and go_to_location use it
directly. Every change is written at once and atomically (temporary file, fsync,
rename), so a crash never loses a place nor leaves half a file. A file that
cannot be read is never overwritten: the session keeps its places in memory and
says so.
"""

from __future__ import annotations

import contextlib
import json
import math
import os
import re
import tempfile
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from nlnav_cli.messages import say
from nlnav_cli.paths import user_data_dir
from nlnav_cli.sim.interfaces import Pose2D

FORMAT = "nlnav-places"
VERSION = 1


class KbError(Exception):
    """A places file that cannot be read or written; ``str()`` is for a person."""


@dataclass(frozen=True)
class KbNotice:
    """Something the person should be told about the places file."""

    key: str
    fields: dict[str, Any]

    def text(self) -> str:
        return say(self.key, **self.fields)


def place_key(name: str) -> str:
    """How names are compared: case, spacing and a leading 'the' do not matter."""
    key = " ".join(str(name).lower().split())
    return key[4:] if key.startswith("the ") else key


def default_kb_path(world_name: str) -> Path:
    safe = re.sub(r"[^A-Za-z0-9_.-]+", "_", world_name) or "world"
    return user_data_dir() / "places" / f"{safe}.json"


def atomic_write_json(path: Path, data: Any) -> None:
    """Write JSON so the file is either the old one or the whole new one, even after a crash."""
    atomic_write_text(path, json.dumps(data, indent=2, sort_keys=True) + "\n")


def atomic_write_text(path: Path, text: str) -> None:
    """Temporary file in the same folder, fsync, rename, fsync the folder."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            fh.write(text)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise
    try:  # make the rename itself durable
        dfd = os.open(path.parent, os.O_RDONLY)
        try:
            os.fsync(dfd)
        finally:
            os.close(dfd)
    except OSError:
        pass


def _pose_from(obj: Any, name: str) -> Pose2D:
    try:
        x, y, yaw = (float(obj[k]) for k in ("x_m", "y_m", "yaw_rad"))
    except (TypeError, KeyError, ValueError):
        raise KbError(f"place '{name}' needs numbers x_m, y_m and yaw_rad") from None
    if not all(math.isfinite(v) for v in (x, y, yaw)):
        raise KbError(f"place '{name}' has a coordinate that is not a finite number")
    return Pose2D(x, y, yaw)


def read_places_file(path: Path) -> dict[str, Any]:
    """The parsed file: {'world', 'start', 'places': {name: Pose2D}, 'extra'}; raises KbError."""
    try:
        raw = path.read_bytes()
    except FileNotFoundError:
        raise KbError("the file does not exist") from None
    except OSError as exc:
        raise KbError(exc.strerror or str(exc)) from None
    if not raw.strip():
        raise KbError("the file is empty")
    try:
        data = json.loads(raw.decode("utf-8"))
    except UnicodeDecodeError:
        raise KbError("it is not text (not UTF-8)") from None
    except json.JSONDecodeError as exc:
        raise KbError(f"it is not valid JSON ({exc.msg}, line {exc.lineno})") from None
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        raise KbError(f'it is not an nlnav places file (no "format": "{FORMAT}")')
    if data.get("version") != VERSION:
        raise KbError(f"it has version {data.get('version')!r}; this nlnav reads {VERSION}")
    places = data.get("places")
    if not isinstance(places, dict):
        raise KbError('it has no "places" object')
    extra = data.get("extra", {})
    return {
        "world": str(data.get("world", "")),
        "start": str(data.get("start", "")),
        "places": {str(n): _pose_from(p, str(n)) for n, p in places.items()},
        "extra": extra if isinstance(extra, dict) else {},
    }


class KnowledgeBase:
    """Named places for one world. ``notices`` collects what the person must be told."""

    def __init__(self, world: str, start: str, path: Path | None) -> None:
        self.world = world
        self.start = start
        self.path = path  # None: memory only
        self.writable = path is not None
        self.extra: dict[str, Any] = {}  # other layers' data saved with the places (e.g. a map)
        self.extra_source: Callable[[], dict[str, Any]] | None = None  # fresh extra at each write
        self._places: dict[str, tuple[str, Pose2D]] = {}  # key -> (name as said, pose)
        self._builtin: dict[str, tuple[str, Pose2D]] = {}  # known every session, never written
        self.notices: list[KbNotice] = []
        if path is not None:
            self._open(path)

    # -- the PlaceBook protocol --------------------------------------------------------
    def lookup(self, name: str) -> Pose2D | None:
        key = place_key(name)
        hit = self._places.get(key) or self._builtin.get(key)
        return hit[1] if hit else None

    def save(self, name: str, pose: Pose2D) -> None:
        self._places[place_key(name)] = (" ".join(str(name).split()), pose)
        self.flush()

    # -- the rest ----------------------------------------------------------------------
    def set_builtin(self, name: str, pose: Pose2D) -> None:
        """A place every session knows (the start pose), unless the person saves its name."""
        self._builtin[place_key(name)] = (name, pose)

    def names(self) -> list[str]:
        return [n for n, _ in self.all_items()]

    def items(self) -> list[tuple[str, Pose2D]]:
        """The places the person saved (what the file holds)."""
        return list(self._places.values())

    def all_items(self) -> list[tuple[str, Pose2D]]:
        extra = [v for k, v in self._builtin.items() if k not in self._places]
        return extra + list(self._places.values())

    def __contains__(self, name: object) -> bool:
        return isinstance(name, str) and self.lookup(name) is not None

    def __len__(self) -> int:
        return len(self._places)

    def take_notices(self) -> list[KbNotice]:
        out, self.notices = self.notices, []
        return out

    def _open(self, path: Path) -> None:
        if not path.exists():
            return  # a new file, written at the first save
        try:
            data = read_places_file(path)
        except KbError as exc:
            self._refuse("chat.kb_unreadable", path=str(path), why=str(exc))
            return
        if data["world"] and data["world"] != self.world:
            self._refuse("chat.kb_other_world", path=str(path), other=data["world"])
            return
        self._adopt(data)

    def _refuse(self, key: str, **fields: Any) -> None:
        self.writable = False
        self.notices.append(KbNotice(key, {"world": self.world, **fields}))

    def _adopt(self, data: dict[str, Any]) -> None:
        for name, pose in data["places"].items():
            self._places[place_key(name)] = (" ".join(name.split()), pose)
        extra = dict(data["extra"])
        if data["start"] and data["start"] != self.start:
            extra.pop("map", None)  # a map in another start's frame would mislead the tracker
            self.notices.append(
                KbNotice("chat.kb_other_start", {"other": data["start"], "start": self.start})
            )
        self.extra.update(extra)

    def to_json(self) -> dict[str, Any]:
        return {
            "format": FORMAT,
            "version": VERSION,
            "world": self.world,
            "start": self.start,
            "places": {
                n: {"x_m": p.x_m, "y_m": p.y_m, "yaw_rad": p.yaw_rad} for n, p in self.items()
            },
            "extra": {**self.extra, **(self.extra_source() if self.extra_source else {})},
        }

    def flush(self) -> None:
        """Write the places file now; a failure becomes a notice, never an exception."""
        if self.path is None:
            return
        if not self.writable:
            self.notices.append(KbNotice("chat.kb_not_saving", {"path": str(self.path)}))
            return
        try:
            atomic_write_json(self.path, self.to_json())
        except OSError as exc:
            self.notices.append(
                KbNotice(
                    "chat.kb_write_failed",
                    {"path": str(self.path), "why": exc.strerror or str(exc)},
                )
            )

    def export(self, path: Path) -> int:
        """``:save FILE``; raises KbError with a reason."""
        try:
            atomic_write_json(path, self.to_json())
        except OSError as exc:
            raise KbError(exc.strerror or str(exc)) from None
        return len(self)

    def import_file(self, path: Path) -> dict[str, Any]:
        """``:load FILE``: add the file's places (same names are replaced); raises KbError.

        Returns what the file held ({'places', 'extra', ...}) so the caller can use its map.
        """
        data = read_places_file(path)
        if data["world"] and data["world"] != self.world:
            raise KbError(f"it is for world '{data['world']}', not '{self.world}'")
        self._adopt(data)
        self.flush()
        return data
