"""Reading a study corpus: one JSON case per line, each bad line reported with its number.

A corpus is written by hand, so a typo in one line must not stop the study:
``load_corpus`` returns the good cases and a list of errors naming the line.
"""

from __future__ import annotations

import json
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from nlnav_cli.files import MAX_CORPUS_BYTES, read_text
from nlnav_cli.messages import say

REQUIRED = ("id", "world", "start", "text", "goal", "path")


@dataclass(frozen=True)
class Case:
    """One direction of the study: where the robot starts, what it is told, where it must end."""

    id: str
    world: str
    start: str
    text: str
    goal: str
    path: tuple[str, ...]
    group: str
    line: int  # 1-based line number in the corpus file
    index: int  # position among the good cases (seeds the simulator)


@dataclass(frozen=True)
class CorpusError:
    line: int
    message: str

    def text(self, path: str) -> str:
        return say("eval.bad_line", path=path, line=self.line, why=self.message)


@dataclass(frozen=True)
class WorldFacts:
    """What validation needs to know about a world: its start poses and region names."""

    poses: frozenset[str]
    regions: frozenset[str]


# Resolves a world name to its facts, or raises ValueError/OSError with a readable message.
WorldLookup = Callable[[str], WorldFacts]


def default_group(case_id: str) -> str:
    """The id up to its last '-' ("house-p1-007" -> "house-p1"); an id without one is its own."""
    head, sep, _ = case_id.rpartition("-")
    return head if sep and head else case_id


def world_lookup_from_sim() -> WorldLookup:
    """A cached lookup through the simulator's world loader."""
    from nlnav_cli.sim.world import load_world

    cache: dict[str, WorldFacts | Exception] = {}

    def lookup(name: str) -> WorldFacts:
        if name not in cache:
            try:
                w = load_world(name)
                cache[name] = WorldFacts(frozenset(w.poses), frozenset(w.regions))
            except Exception as exc:  # WorldError, FileNotFoundError, ... all name the problem
                cache[name] = exc
        got = cache[name]
        if isinstance(got, Exception):
            raise ValueError(str(got))
        return got

    return lookup


def _check(obj: Any, facts: WorldLookup) -> str | None:
    """Why this decoded line is not a usable case, or None."""
    if not isinstance(obj, dict):
        return 'a case is a JSON object like {"id": ..., "text": ...}'
    missing = [k for k in REQUIRED if k not in obj]
    if missing:
        return f"missing field(s): {', '.join(missing)}"
    for key in ("id", "world", "start", "text", "goal"):
        if not isinstance(obj[key], str) or not obj[key].strip():
            return f"field '{key}' must be a non-empty string"
    if "group" in obj and (not isinstance(obj["group"], str) or not obj["group"].strip()):
        return "field 'group' must be a non-empty string"
    path = obj["path"]
    if not isinstance(path, list) or not path or not all(isinstance(p, str) for p in path):
        return "field 'path' must be a non-empty list of region names"
    try:
        world = facts(obj["world"])
    except (ValueError, OSError) as exc:
        return f"unknown world '{obj['world']}': {exc}"
    if obj["start"] not in world.poses:
        return f"world '{obj['world']}' has no pose '{obj['start']}' (poses: {_known(world.poses)})"
    for region in (obj["goal"], *path):
        if region not in world.regions:
            known = _known(world.regions)
            return f"world '{obj['world']}' has no region '{region}' (regions: {known})"
    if path[-1] != obj["goal"]:
        return f"the path ends in '{path[-1]}' but the goal is '{obj['goal']}'"
    return None


def _known(names: Iterable[str]) -> str:
    return ", ".join(sorted(names))


def json_lines(lines: Iterable[str], errors: list[CorpusError]) -> Iterator[tuple[int, Any]]:
    """(line number, value) of each non-blank JSON line; a bad line becomes an error."""
    for lineno, raw in enumerate(lines, start=1):
        if not raw.strip():
            continue
        try:
            yield lineno, json.loads(raw)
        except json.JSONDecodeError as exc:
            errors.append(CorpusError(lineno, f"not JSON ({exc.msg} at column {exc.colno})"))
        except RecursionError:
            errors.append(CorpusError(lineno, "not JSON (nested too deeply)"))


def parse_corpus(lines: Iterable[str], facts: WorldLookup) -> tuple[list[Case], list[CorpusError]]:
    """Cases from JSON lines (blank lines skipped), plus an error for every unusable line."""
    cases: list[Case] = []
    errors: list[CorpusError] = []
    seen: dict[str, int] = {}
    for lineno, obj in json_lines(lines, errors):
        why = _check(obj, facts)
        if why is None and obj["id"] in seen:
            why = f"id '{obj['id']}' was already used on line {seen[obj['id']]}"
        if why is not None:
            errors.append(CorpusError(lineno, why))
            continue
        seen[obj["id"]] = lineno
        cases.append(
            Case(
                id=obj["id"],
                world=obj["world"],
                start=obj["start"],
                text=obj["text"],
                goal=obj["goal"],
                path=tuple(obj["path"]),
                group=obj.get("group") or default_group(obj["id"]),
                line=lineno,
                index=len(cases),
            )
        )
    return cases, errors


def load_corpus(
    path: Path, facts: WorldLookup | None = None
) -> tuple[list[Case], list[CorpusError]]:
    """Raises OSError / UnicodeDecodeError when the file itself cannot be read."""
    text = read_text(path, max_bytes=MAX_CORPUS_BYTES)
    return parse_corpus(text.splitlines(), facts or world_lookup_from_sim())
