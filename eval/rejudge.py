"""Judge the RCL queues of an earlier parse-only run with this tree's oracle.

Usage: ``python eval/rejudge.py CORPUS RUN.json``, where RUN.json is
``nlnav eval CORPUS --parse-only --json`` of any commit (a worktree of an older one, say).
Why: when the oracle changes, an old commit's score mixes two things, its parser and its
oracle; this keeps the parser's queues and questions and asks today's oracle about them.
Prints the total and how many of the run's passes fail now. Only totals are printed, so a
sealed corpus stays unread. ``python eval/rejudge.py CORPUS RUN.json OUT.json`` also writes
the run with today's verdicts, for ``eval/by_voice.py CORPUS OUT.json`` (per world, voice).
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

from nlnav_cli.eval.cases.corpus import load_corpus
from nlnav_cli.eval.graph.parse_only import judge_on_graph


def main(corpus: str, run: str, out: str | None = None) -> int:
    rows, _ = load_corpus(Path(corpus))  # a bad line was reported by the run being judged
    cases = {c.id: c for c in rows}
    data = json.loads(Path(run).read_text(encoding="utf-8"))
    items = data["items"]
    ok = lost = 0
    for x in items:
        if x["status"] == "Question":
            continue  # asked before driving: a miss under any oracle
        parsed = {"rcl": x["rcl"], "frames": x["frames"], "understood": True, "unknown": []}
        now = judge_on_graph(cases[x["id"]], parsed).ok
        ok += now
        lost += x["ok"] and not now
        x["ok"] = now
    print(f"{ok}/{len(items)} under this tree's oracle; {lost} of the run's passes fail now")
    if out is not None:
        Path(out).write_text(json.dumps(data), encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:4]) if len(sys.argv) in (3, 4) else print(__doc__) or 2)
