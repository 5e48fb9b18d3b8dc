"""Physics verdicts for whole corpora from one physics run per distinct queue.

Without faults the simulator draws no random number, so a queue from a start
always ends the same way: a corpus of 450 directions has about 100 distinct
queues. This parses every case, drives each distinct (world, start, queue)
once (kept in a JSON-lines cache, so a stopped run resumes), and writes for
each corpus the file ``--compare-physics`` reads, judged as the study runner
judges (``judge.verdict``; a case the chat would ask about first is a Question).

    python -m nlnav_cli.eval.corpus_physics eval/*.jsonl --cache /tmp/q.jsonl --out /tmp
    nlnav eval eval/office.jsonl --compare-physics /tmp/office.physics.json
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from nlnav_cli.eval.corpus import load_corpus
from nlnav_cli.eval.judge import question_for, verdict
from nlnav_cli.eval.rcl_agreement import run_physics


def _key(world: str, start: str, rcl: Any) -> str:
    return json.dumps([world, start, rcl])


def main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("corpora", nargs="+", type=Path)
    ap.add_argument("--cache", type=Path, required=True, help="physics outcomes (JSON lines)")
    ap.add_argument("--out", type=Path, required=True, help="folder for NAME.physics.json")
    ap.add_argument("--jobs", type=int, default=2)
    args = ap.parse_args(argv)
    from nlnav_cli.language.parser import parse_many

    done: dict[str, dict[str, Any]] = {}
    if args.cache.exists():
        for line in args.cache.read_text(encoding="utf-8").splitlines():
            if line.strip():
                rec = json.loads(line)
                done[rec["id"]] = rec
    per_corpus = []
    todo: dict[str, dict[str, Any]] = {}
    for path in args.corpora:
        cases, _ = load_corpus(path)
        parsed = [p.to_json() for p in parse_many([c.text for c in cases])]
        per_corpus.append((path, cases, parsed))
        for c, p in zip(cases, parsed, strict=True):
            if question_for(p["understood"], p["unknown"], p["rcl"]) is None:
                k = _key(c.world, c.start, p["rcl"])
                if k not in done:
                    todo[k] = {"id": k, "world": c.world, "start": c.start, "queue": p["rcl"]}
    print(f"{len(todo)} distinct queues to drive, {len(done)} cached", file=sys.stderr)
    if todo:
        with args.cache.open("a", encoding="utf-8") as fh:
            for rec in run_physics(list(todo.values()), args.jobs, save=None, each=fh):
                done[rec["id"]] = rec
    for path, cases, parsed in per_corpus:
        items = []
        for c, p in zip(cases, parsed, strict=True):
            q = question_for(p["understood"], p["unknown"], p["rcl"])
            if q is not None:
                items.append({"id": c.id, "ok": False, "reason": q, "status": "Question",
                              "final_region": None, "regions": []})  # fmt: skip
                continue
            ph = done[_key(c.world, c.start, p["rcl"])]
            reason = verdict(
                goal=c.goal,
                path=c.path,
                final_region=ph["final_region"],
                regions=ph["regions"],
                ready=ph["status"] == "Ready",
                failure_message=ph["message"],
                collisions=ph["collisions"],
            )
            items.append({"id": c.id, "ok": reason is None, "reason": reason,
                          "status": ph["status"], "final_region": ph["final_region"],
                          "regions": ph["regions"]})  # fmt: skip
        out = args.out / f"{path.stem}.physics.json"
        out.write_text(json.dumps({"corpus": str(path), "items": items}), encoding="utf-8")
        ok = sum(i["ok"] for i in items)
        print(f"{path}: physics {ok}/{len(items)} ok -> {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
