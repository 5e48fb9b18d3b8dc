"""Dialog corpora: multi-turn conversations, one JSON object a line, with what each turn must do.

    {"id": "d1", "world": "house", "start": "start", "voice": "...",
     "turns": [{"user": "go to the kitchen", "expect": "ask"},
               {"user": "take the second door on the left, that's the kitchen", "expect": "B"}]}

``expect`` is a region (after the turn the robot is there and it asked nothing),
"ask" (it answered with a question and did not drive) or "stay" (it did not
move and asked nothing, e.g. naming a place). A file is a dialog corpus when
its first case has a ``turns`` key.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from nlnav_cli.eval.cases.corpus import CorpusError, WorldLookup, json_lines, world_lookup_from_sim
from nlnav_cli.files import MAX_CORPUS_BYTES, read_text

SPECIAL = ("ask", "stay")


@dataclass(frozen=True)
class Turn:
    user: str
    expect: str


@dataclass(frozen=True)
class Dialog:
    id: str
    world: str
    start: str
    voice: str
    turns: tuple[Turn, ...]
    line: int


def is_dialog_file(path: Path) -> bool:
    """The first non-blank line is a JSON object with ``turns`` (unreadable: False, and
    the corpus loader then says why). Read with the same bounds as any corpus."""
    try:
        text = read_text(path, max_bytes=MAX_CORPUS_BYTES)
        first = next((line for line in text.splitlines() if line.strip()), "")
        obj = json.loads(first) if first else None
    except (OSError, UnicodeDecodeError, json.JSONDecodeError, RecursionError):
        return False
    return isinstance(obj, dict) and "turns" in obj


def _check(obj: Any, facts: WorldLookup) -> str | None:
    if not isinstance(obj, dict):
        return "a dialog is a JSON object with id, world, start and turns"
    for key in ("id", "world", "start"):
        if not isinstance(obj.get(key), str) or not obj[key].strip():
            return f"field '{key}' must be a non-empty string"
    turns = obj.get("turns")
    if not isinstance(turns, list) or not turns:
        return "field 'turns' must be a non-empty list"
    try:
        world = facts(obj["world"])
    except (ValueError, OSError) as exc:
        return f"unknown world '{obj['world']}': {exc}"
    if obj["start"] not in world.poses:
        return f"world '{obj['world']}' has no pose '{obj['start']}'"
    for k, t in enumerate(turns, start=1):
        if not isinstance(t, dict) or not isinstance(t.get("user"), str):
            return f"turn {k} needs a 'user' string"
        exp = t.get("expect")
        if not isinstance(exp, str) or (exp not in SPECIAL and exp not in world.regions):
            return f"turn {k}: 'expect' must be ask, stay or a region of '{obj['world']}'"
    return None


def parse_dialogs(lines: list[str], facts: WorldLookup) -> tuple[list[Dialog], list[CorpusError]]:
    dialogs: list[Dialog] = []
    errors: list[CorpusError] = []
    seen: set[str] = set()
    for lineno, obj in json_lines(lines, errors):
        why = _check(obj, facts)
        if why is None and obj["id"] in seen:
            why = f"id '{obj['id']}' was already used"
        if why is not None:
            errors.append(CorpusError(lineno, why))
            continue
        seen.add(obj["id"])
        turns = tuple(Turn(t["user"], t["expect"]) for t in obj["turns"])
        voice = obj.get("voice") if isinstance(obj.get("voice"), str) else ""
        dialogs.append(Dialog(obj["id"], obj["world"], obj["start"], voice, turns, lineno))
    return dialogs, errors


def load_dialogs(
    path: Path, facts: WorldLookup | None = None
) -> tuple[list[Dialog], list[CorpusError]]:
    text = read_text(path, max_bytes=MAX_CORPUS_BYTES)
    return parse_dialogs(text.splitlines(), facts or world_lookup_from_sim())
