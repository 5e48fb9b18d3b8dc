"""Scores of a parse-only or physics run by world, route group and voice.

Usage: ``nlnav eval CORPUS --parse-only --json > RUN.json`` then
``python eval/by_voice.py CORPUS RUN.json``. The corpus lines carry the writer's
``voice`` tag ("teen texter", "Spanish speaker, learner English"); the run has each
case's outcome. Prints the worst groups first, so the weak spots are the headline.
"""

from __future__ import annotations

import json
import sys
from collections import defaultdict
from pathlib import Path


def _rows(path: Path) -> dict[str, dict]:
    out = {}
    for line in path.read_text(encoding="utf-8").splitlines():
        if line.strip():
            row = json.loads(line)
            out[row["id"]] = row
    return out


def _table(title: str, tally: dict[str, list[int]], limit: int | None = None) -> None:
    print(f"\n{title}")
    items = sorted(tally.items(), key=lambda kv: (kv[1][0] / kv[1][1], kv[0]))
    for name, (ok, n) in items[:limit]:
        print(f"  {ok / n:6.1%}  {ok:4d}/{n:<4d}  {name}")


def main(argv: list[str]) -> int:
    corpus, run = _rows(Path(argv[0])), json.loads(Path(argv[1]).read_text(encoding="utf-8"))
    by: dict[str, dict[str, list[int]]] = defaultdict(lambda: defaultdict(lambda: [0, 0]))
    for item in run["items"]:
        row = corpus.get(item["id"], {})
        for table, key in (
            ("world", row.get("world", "?")),
            ("route group", item.get("group", "?")),
            ("voice", row.get("voice", "?")),
            ("writer", row.get("writer", "?")),
        ):
            by[table][key][0] += bool(item["ok"])
            by[table][key][1] += 1
    total = sum(v[1] for v in by["world"].values())
    ok = sum(v[0] for v in by["world"].values())
    print(f"all: {ok}/{total} = {ok / total:.1%}")
    _table("by world (worst first)", by["world"])
    _table("by writer", by["writer"])
    _table("by route group, the 15 worst", by["route group"], 15)
    _table("by voice, the 20 worst", by["voice"], 20)
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
