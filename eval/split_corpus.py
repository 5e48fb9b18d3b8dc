"""Split independent writers' directions into a dev set and a sealed test set.

The writers (eval/README.md, "Independent corpora") saw only a map picture and a plain
description; their raw files (eval/independent/raw/) are the input. A line is sealed when
the sha256 of its writer and text falls in the first TEST_SHARE of the hash range, so a
line's set never changes when more lines are written, and nobody chooses it.
Run: ``python eval/split_corpus.py OUT_DIR RAW.jsonl [RAW.jsonl ...]``.
Dialog files (lines with "turns") are split the same way by world.
``--seal-all`` (before OUT_DIR) seals every line: a fresh corpus written after the parser
work, scored once and never read (round 3, eval/README.md).
"""

from __future__ import annotations

import hashlib
import json
import math
import sys
from collections import defaultdict
from pathlib import Path

TEST_SHARE = 0.35  # of each line's hash range; lines read before sealing stay in dev
FIRST_WRITERS = frozenset({"w1", "w2"})
FIRST_SHARE = 0.3  # the first split's sealed share of each route group


def _key(writer: str, row: dict) -> str:
    body = row.get("text") or json.dumps(row.get("turns"), sort_keys=True)
    return hashlib.sha256(f"{writer}|{body}".encode()).hexdigest()


def _group(row: dict) -> str:
    if "turns" in row:
        return f"dialog-{row['world']}"
    return f"{row['world']}-{row['start']}-{row['goal']}"


def _first_split_dev(groups: dict[str, list[tuple[str, dict]]]) -> set[str]:
    """Keys of the lines the parser's engineers read before the per-line rule was fixed.

    The first split ranked each route group of the first two writers' files by hash and
    sealed the top 30%; its dev lines were read while tuning, so they stay in dev."""
    seen: set[str] = set()
    for rows in groups.values():
        early = sorted((kr for kr in rows if kr[1]["writer"] in FIRST_WRITERS), key=lambda k: k[0])
        seen.update(k for k, _ in early[math.ceil(FIRST_SHARE * len(early)) :])
    return seen


def split(raw_files: list[Path], seal_all: bool = False) -> tuple[list[dict], list[dict]]:
    groups: dict[str, list[tuple[str, dict]]] = defaultdict(list)
    for path in raw_files:
        writer = path.stem
        for line in path.read_text(encoding="utf-8").splitlines():
            if line.strip():
                row = json.loads(line)
                row["writer"] = writer
                groups[_group(row)].append((_key(writer, row), row))
    seen = _first_split_dev(groups)
    dev: list[dict] = []
    test: list[dict] = []
    for name in sorted(groups):
        for k, (key, row) in enumerate(sorted(groups[name], key=lambda kr: kr[0])):
            row = {"id": f"{name}-{row['writer']}-{k:03d}", "group": name, **row}
            sealed = seal_all or int(key, 16) < TEST_SHARE * 16 ** len(key) and key not in seen
            (test if sealed else dev).append(row)
    return dev, test


def main(argv: list[str]) -> int:
    if not argv or argv[0] in ("-h", "--help") or len(argv) < 2 + (argv[0] == "--seal-all"):
        print(__doc__)
        return 0 if argv[:1] in (["-h"], ["--help"]) else 2
    seal_all = argv[:1] == ["--seal-all"]
    argv = argv[1:] if seal_all else argv
    out = Path(argv[0])
    dev, test = split([Path(p) for p in argv[1:]], seal_all)
    rows_seen = dev or test
    kinds = {"turns" in r for r in dev + test}
    if len(kinds) > 1:  # one output file per kind: split dialogs and directions apart
        print("dialog files and direction files are split in separate runs", file=sys.stderr)
        return 2
    stem = "dialogs" if rows_seen and "turns" in rows_seen[0] else "directions"
    for name, rows in (("dev", dev), ("test", test)):
        if seal_all and name == "dev":
            continue
        path = out / f"{stem}_{name}.jsonl"
        text = "".join(json.dumps(r, ensure_ascii=False) + "\n" for r in rows)
        path.write_text(text, encoding="utf-8")
        digest = hashlib.sha256(text.encode()).hexdigest()
        print(f"{path}: {len(rows)} lines, sha256 {digest}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
