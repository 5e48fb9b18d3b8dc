"""The knowledge base of places: named poses in the map frame, kept in one JSON file per world.

It implements control's PlaceBook, so save_location and go_to_location use it
directly. Every change is written at once and atomically (temporary file, fsync,
rename), so a crash never loses a place nor leaves half a file. A file that
cannot be read is never overwritten: the session keeps its places in memory and
says so.

Saving is careful with what is already on disk (see ``write_places``): it replaces
only a new file or an nlnav places file of the same world, writes through a symlink
to its target, keeps an existing file's mode and owner, and creates folders only in
nlnav's own data folder. Two sessions sharing one file lock it (``fcntl.flock`` on
its folder) and read-merge-write under the lock, so both sets of places survive; a
name both sessions saved keeps the pose of the most recent save. Temporary files
left by a killed save are removed under the same lock.
"""

from __future__ import annotations

import contextlib
import fcntl
import json
import math
import os
import re
import stat
import tempfile
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from nlnav_cli.files import MAX_PLACES_BYTES, kind_of, read_bytes
from nlnav_cli.messages import say
from nlnav_cli.paths import user_data_dir
from nlnav_cli.safe_text import clean
from nlnav_cli.sim.interfaces import Pose2D

FORMAT = "nlnav-places"
LOCK_WAIT_S = 10.0  # how long a save waits for another session's save to finish
VERSION = 1


class KbError(Exception):
    """A places file that cannot be read or written; ``str()`` is for a person."""


@dataclass(frozen=True)
class KbNotice:
    """Something the person should be told about the places file."""

    key: str
    fields: dict[str, Any]

    def text(self) -> str:
        return clean(say(self.key, **self.fields))  # a path or a reason from a file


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


def atomic_write_text(
    path: Path, text: str, *, make_dirs: bool = True, like: os.stat_result | None = None
) -> None:
    """Temporary file in the same folder, fsync, rename, fsync the folder.

    With ``like`` (the stat of the file being replaced) the new file keeps its mode and,
    where permitted, its owner; a new file is private to the user (0600).
    """
    if make_dirs:
        path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        if like is not None:
            os.fchmod(fd, stat.S_IMODE(like.st_mode))
            with contextlib.suppress(OSError):  # only root may give a file away
                os.fchown(fd, like.st_uid, like.st_gid)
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


@contextlib.contextmanager
def folder_lock(folder: Path, wait_s: float = LOCK_WAIT_S) -> Iterator[None]:
    """An exclusive lock shared by every nlnav process saving into ``folder``.

    The folder, not the file, is locked: the file is replaced by a rename, so a lock
    on it would be a lock on an inode nobody opens again. No lock file is left behind.
    """
    fd = os.open(folder, os.O_RDONLY | getattr(os, "O_DIRECTORY", 0))
    try:
        deadline = time.monotonic() + wait_s
        while True:  # saves hold it for milliseconds; a stopped process must not hang us
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
                break
            except BlockingIOError:
                if time.monotonic() > deadline:
                    raise KbError(say("files.lock_busy", seconds=wait_s)) from None
                time.sleep(0.01)
        yield
    finally:
        os.close(fd)  # closing releases the lock


def remove_stray_temporaries(path: Path) -> int:
    """Delete ``.NAME.*.tmp`` files a killed save left beside ``path``; call under the lock."""
    removed = 0
    with contextlib.suppress(OSError):
        for entry in os.scandir(path.parent):
            name = entry.name
            if (
                name.startswith(f".{path.name}.")
                and name.endswith(".tmp")
                and entry.is_file(follow_symlinks=False)
            ):
                with contextlib.suppress(OSError):
                    os.unlink(entry.path)
                    removed += 1
    return removed


def save_target(path: Path) -> Path:
    """Where a save really goes: through symlinks (even a dangling one) to their target."""
    return Path(os.path.realpath(path))


def check_existing(target: Path, world: str) -> tuple[os.stat_result | None, dict[str, Any]]:
    """The stat and parsed contents of what a save would replace; raises KbError to refuse.

    Only a missing file, an empty one, or an nlnav places file of ``world`` may be
    replaced; a device, folder, FIFO or anybody else's file is left alone.
    """
    try:
        st = os.stat(target)
    except FileNotFoundError:
        return None, {}
    except OSError as exc:
        raise KbError(exc.strerror or str(exc)) from None
    if not stat.S_ISREG(st.st_mode):
        raise KbError(say("files.not_regular", kind=kind_of(st.st_mode)))
    if st.st_size == 0:
        return st, {}
    try:
        data = read_places_file(target)
    except KbError as exc:
        raise KbError(say("files.save_not_places", why=exc)) from None
    if data["world"] and data["world"] != world:
        raise KbError(say("files.save_other_world", other=data["world"], world=world))
    return st, data


def _is_inside(path: Path, folder: Path) -> bool:
    try:
        return path.is_relative_to(save_target(folder))
    except (OSError, ValueError):
        return False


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
        raw = read_bytes(path, max_bytes=MAX_PLACES_BYTES)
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
    except RecursionError:
        raise KbError("it is not valid JSON (nested too deeply)") from None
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
        self._dirty: set[str] = set()  # keys this session changed since its last write
        self.notices: list[KbNotice] = []
        if path is not None:
            self._open(path)

    # -- the PlaceBook protocol --------------------------------------------------------
    def lookup(self, name: str) -> Pose2D | None:
        key = place_key(name)
        hit = self._places.get(key) or self._builtin.get(key)
        return hit[1] if hit else None

    def save(self, name: str, pose: Pose2D) -> None:
        key = place_key(name)
        self._places[key] = (" ".join(str(name).split()), pose)
        self._dirty.add(key)
        self.flush()

    # -- the rest ----------------------------------------------------------------------
    def forget(self, name: str) -> bool:
        """Drop a place the person saved (a name taken back); the file forgets it too.
        Built-in places (the start) are never forgotten."""
        key = place_key(name)
        if key not in self._places:
            return False
        del self._places[key]
        self._dirty.add(key)  # written as gone: the merge keeps no file copy of it
        self.flush()
        return True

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

    def _adopt(self, data: dict[str, Any], *, changed: bool = False) -> None:
        for name, pose in data["places"].items():
            self._places[place_key(name)] = (" ".join(name.split()), pose)
            if changed:
                self._dirty.add(place_key(name))
        extra = dict(data["extra"])
        if data["start"] and data["start"] != self.start:
            extra.pop("map", None)  # a map in another start's frame would mislead the tracker
            self.notices.append(
                KbNotice("chat.kb_other_start", {"other": data["start"], "start": self.start})
            )
        self.extra.update(extra)

    def to_json(self, places: list[tuple[str, Pose2D]] | None = None) -> dict[str, Any]:
        return {
            "format": FORMAT,
            "version": VERSION,
            "world": self.world,
            "start": self.start,
            "places": {
                n: {"x_m": p.x_m, "y_m": p.y_m, "yaw_rad": p.yaw_rad}
                for n, p in (self.items() if places is None else places)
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
            merged = self.write_places(self.path, self._dirty)
        except KbError as exc:
            self.notices.append(
                KbNotice("chat.kb_write_failed", {"path": str(self.path), "why": str(exc)})
            )
            return
        self._places = merged  # places another session saved meanwhile are known here now
        self._dirty.clear()

    def write_places(self, path: Path, mine: set[str] | None) -> dict[str, tuple[str, Pose2D]]:
        """Read-merge-write ``path`` under the folder lock; returns the places written.

        The file's places are kept; this session's places fill in the rest, and those in
        ``mine`` (None: all of them) replace the file's, since this is the most recent
        save of them. Raises KbError when the file must not be replaced.
        """
        try:
            target = save_target(path)
        except ValueError:  # a NUL in the name
            raise KbError(say("files.bad_name")) from None
        folder = target.parent
        if not folder.is_dir():
            if not _is_inside(target, user_data_dir()):
                raise KbError(say("files.save_no_folder", folder=folder))
            try:
                folder.mkdir(parents=True, exist_ok=True)  # nlnav's own data folder
            except OSError as exc:
                raise KbError(exc.strerror or str(exc)) from None
        try:
            with folder_lock(folder):
                remove_stray_temporaries(target)
                st, data = check_existing(target, self.world)
                merged = dict(self._places)
                for name, pose in data.get("places", {}).items():
                    key = place_key(name)
                    if mine is None and key in self._places or mine and key in mine:
                        continue
                    merged[key] = (" ".join(name.split()), pose)
                text = json.dumps(self.to_json(list(merged.values())), indent=2, sort_keys=True)
                atomic_write_text(target, text + "\n", make_dirs=False, like=st)
        except OSError as exc:
            raise KbError(exc.strerror or str(exc)) from None
        return merged

    def export(self, path: Path) -> int:
        """``:save FILE``: this session's places win over a places file already there (the
        file's other places are kept); raises KbError with a reason."""
        return len(self.write_places(path, None))

    def import_file(self, path: Path) -> dict[str, Any]:
        """``:load FILE``: add the file's places (same names are replaced); raises KbError.

        Returns what the file held ({'places', 'extra', ...}) so the caller can use its map.
        """
        data = read_places_file(path)
        if data["world"] and data["world"] != self.world:
            raise KbError(f"it is for world '{data['world']}', not '{self.world}'")
        self._adopt(data, changed=True)
        self.flush()
        return data
