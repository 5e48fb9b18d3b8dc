"""Physics verdicts for whole corpora from one physics run per distinct queue.

Without faults the simulator draws no random number, so a queue from a start
always ends the same way: a corpus of 450 directions has about 100 distinct
queues. This parses every case, drives each distinct (world, start, queue)
once (kept in a JSON-lines cache, so a stopped run resumes), and writes for
each corpus the file ``--compare-physics`` reads, judged as the study runner
judges (``judge.verdict``; a case the chat would ask about first is a Question).

    python -m nlnav_cli.eval.physics.corpus_physics eval/*.jsonl --cache /tmp/q.jsonl --out /tmp
    nlnav eval eval/office.jsonl --compare-physics /tmp/office.physics.json

Large corpora (the independent rounds have 400-600 distinct queues each, about
10 s of wall clock apiece on a shared machine) can be sampled: ``--limit N``
drives at most N new queues, taken in the order of the sha256 of (world, start,
queue), so nobody chooses them, every corpus is sampled alike and a later run
with a larger limit extends the same sample. A case whose queue was not driven
is left out of the file (``--compare-physics`` matches cases by id), so the
agreement is measured on the driven sample only; the summary says how many.
With ``--agree`` it also judges every parse on the route graph and prints, per
corpus, what ``--compare-physics`` prints (the cases physics passes, how many of
them the graph passes too, and the cases only the graph passes), and each
distinct queue whose outcome differs once, with how many cases it carries:

    python -m nlnav_cli.eval.physics.corpus_physics eval/independent/round*/directions_test.jsonl \
        --cache /tmp/q.jsonl --out /tmp/phys --limit 300 --agree

Corpora with the same file name (``round3/directions_test.jsonl``, ...) are
written as ``PARENT_NAME.physics.json``.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from nlnav_cli.eval.cases.corpus import load_corpus
from nlnav_cli.eval.cases.judge import question_for, verdict
from nlnav_cli.eval.physics.rcl_agreement import run_physics


def _key(world: str, start: str, rcl: Any) -> str:
    return json.dumps([world, start, rcl])


def _order(key: str) -> str:
    return hashlib.sha256(key.encode("utf-8")).hexdigest()


def _outcome(rec: dict[str, Any]) -> tuple[Any, ...]:
    return rec["status"], rec["final_region"], list(rec["regions"]), rec["collisions"]


def out_name(path: Path, paths: Sequence[Path]) -> str:
    """``STEM.physics.json``, or ``PARENT_STEM.physics.json`` when two corpora share a stem."""
    same = sum(p.stem == path.stem for p in paths) > 1
    return f"{path.parent.name}_{path.stem}.physics.json" if same else f"{path.stem}.physics.json"


def main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("corpora", nargs="+", type=Path)
    ap.add_argument("--cache", type=Path, required=True, help="physics outcomes (JSON lines)")
    ap.add_argument("--out", type=Path, required=True, help="folder for NAME.physics.json")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--agree", action="store_true", help="judge on the graph too and compare")
    ap.add_argument("--limit", type=int, help="drive at most N new queues (sha256 order)")
    ap.add_argument("--redrive", action="append", default=[], metavar="WORLD:START",
                    help="drive the cached queues from this start again (a controller change "
                         "acts there); the new outcomes replace the cached ones")  # fmt: skip
    ap.add_argument("--recheck", type=int, default=0, metavar="N",
                    help="drive the first N other cached queues (sha256 order) again and say "
                         "how many changed: the check that a change acts nowhere else")  # fmt: skip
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
    drive = sorted(todo.values(), key=lambda r: _order(r["id"]))
    if args.limit is not None:
        drive = drive[: max(args.limit, 0)]
        print(f"driving {len(drive)} of them (--limit)", file=sys.stderr)
    wanted = {tuple(w.split(":", 1)) for w in args.redrive}
    cached = sorted(done.values(), key=lambda r: _order(r["id"]))
    again = [r for r in cached if (r["world"], r["start"]) in wanted]
    check = [r for r in cached if (r["world"], r["start"]) not in wanted][: args.recheck]
    before = {r["id"]: r for r in again + check}
    drive += [{k: r[k] for k in ("id", "world", "start", "queue")} for r in again + check]
    if again or check:
        print(f"driving {len(again)} cached queues again (--redrive), {len(check)} to check "
              "(--recheck)", file=sys.stderr)  # fmt: skip
    if drive:
        with args.cache.open("a", encoding="utf-8") as fh:
            for rec in run_physics(drive, args.jobs, save=None, each=fh):
                done[rec["id"]] = rec  # (a later line of the cache wins when it is read)
        changed = [k for k, r in before.items() if _outcome(r) != _outcome(done[k])]
        moved = [k for k in changed if k in {r["id"] for r in check}]
        if before:
            print(f"{len(changed)} of {len(before)} queues driven again changed; of the "
                  f"{len(check)} checked, {len(moved)}", file=sys.stderr)  # fmt: skip
            for k in moved:
                print(f"  changed: {k}", file=sys.stderr)
    for path, cases, parsed in per_corpus:
        items = []
        for c, p in zip(cases, parsed, strict=True):
            q = question_for(p["understood"], p["unknown"], p["rcl"])
            if q is not None:
                items.append({"id": c.id, "ok": False, "reason": q, "status": "Question",
                              "final_region": None, "regions": []})  # fmt: skip
                continue
            ph = done.get(_key(c.world, c.start, p["rcl"]))
            if ph is None:
                continue  # not driven (--limit)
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
        out = args.out / out_name(path, args.corpora)
        out.write_text(json.dumps({"corpus": str(path), "items": items}), encoding="utf-8")
        ok = sum(i["ok"] for i in items)
        print(f"{path}: physics {ok}/{len(items)} ok ({len(items)} of {len(cases)} cases judged)"
              f" -> {out}")  # fmt: skip
        if args.agree:
            _agree(cases, parsed, {i["id"]: i for i in items}, done)
    return 0


def _agree(
    cases: Sequence[Any],
    parsed: Sequence[dict[str, Any]],
    physics: dict[str, dict[str, Any]],
    done: dict[str, dict[str, Any]],
) -> None:
    """Both directions of disagreement on the judged cases, then each differing queue once."""
    from nlnav_cli.eval.graph.parse_only import judge_on_graph
    from nlnav_cli.eval.physics.agreement import compare

    judged = [(c, p) for c, p in zip(cases, parsed, strict=True) if c.id in physics]
    graph = [judge_on_graph(c, p) for c, p in judged]
    a = compare(graph, physics)
    print(f"  graph passes {a.both_ok}/{a.physics_ok} of the cases physics passes "
          f"({100.0 * a.on_physics_passes:.1f}%), and {a.graph_only} physics fails; "
          f"same outcome {a.same_outcome}/{a.matched}")  # fmt: skip
    by_queue: dict[str, list[str]] = {}
    for (c, p), g in zip(judged, graph, strict=True):
        ph = physics[c.id]
        same = (ph["status"], ph["final_region"], list(ph["regions"])) == (
            g.status, g.final_region, list(g.regions))  # fmt: skip
        if not same:
            by_queue.setdefault(_key(c.world, c.start, p["rcl"]), []).append(c.id)
    for k, ids in sorted(by_queue.items(), key=lambda kv: -len(kv[1])):
        ph = done[k]
        world, start, rcl = json.loads(k)
        g = next(r for (c, _), r in zip(judged, graph, strict=True) if c.id == ids[0])
        print(f"  {len(ids)} case(s) {world} {start} {json.dumps(rcl)}\n"
              f"    physics {ph['status']} {ph['final_region']} {ph['regions']} {ph['message']}\n"
              f"    graph   {g.status} {g.final_region} {list(g.regions)} "
              f"{g.reason or ''}")  # fmt: skip


if __name__ == "__main__":
    sys.exit(main())
