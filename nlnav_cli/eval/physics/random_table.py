"""The table of ``nlnav faults --random N``: pass rate, collisions, failures by kind, worst seeds.

``--save F.jsonl`` keeps every run (one JSON line each, written as each world finishes), and
``--load F.jsonl`` prints the table again from such a file without physics.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from collections import Counter
from pathlib import Path
from typing import Any

from nlnav_cli.eval.physics.random_worlds import MAX_SIM_S, agrees, reaches, run_campaign


def add_arguments(p: argparse.ArgumentParser) -> None:
    g = p.add_argument_group("generated worlds (--random N)")
    g.add_argument(
        "--random",
        type=int,
        metavar="N",
        help="instead of the study table: generated worlds seeds 0..N-1, physics vs the oracle",
    )
    g.add_argument("--first", type=int, default=0, metavar="S", help="with --random: start at S")
    g.add_argument(
        "--per-pose",
        type=int,
        default=2,
        metavar="K",
        help="queues drawn from the catalogue per named pose (0: the whole catalogue)",
    )
    g.add_argument(
        "--level",
        type=int,
        default=0,
        metavar="I",
        help="fault level: the row index in the study table (0: none)",
    )
    g.add_argument("--json", action="store_true", help="one JSON object instead of tables")
    g.add_argument("--save", type=Path, metavar="F.jsonl", help="write every run here")
    g.add_argument("--load", type=Path, metavar="F.jsonl", help="table from saved runs")
    g.add_argument(
        "--rejudge",
        action="store_true",
        help="with --load: ask the oracle again (physics as saved; the oracle as it is now)",
    )


def summarize(rows: list[dict[str, Any]], worst: int = 10) -> dict[str, Any]:
    n = len(rows)
    by_kind: dict[str, list[int]] = {}
    by_layout: dict[str, list[int]] = {}
    by_start: dict[str, list[int]] = {}
    fails_per_seed: Counter[int] = Counter()
    for r in rows:
        ok = reaches(r)
        for table, key in ((by_kind, r["kind"]), (by_layout, r["layout"]), (by_start, r["start"])):
            cell = table.setdefault(key, [0, 0])
            cell[0] += ok
            cell[1] += 1
        if not ok:
            fails_per_seed[r["seed"]] += 1
    failures = [r for r in rows if not reaches(r)]
    return {
        "worlds": len({r["seed"] for r in rows}),
        "runs": n,
        "reached": sum(reaches(r) for r in rows),
        "agreed": sum(agrees(r) for r in rows),
        "collisions": sum(r["collisions"] for r in rows),
        "runs_with_collision": sum(r["collisions"] > 0 for r in rows),
        "by_kind": by_kind,
        "by_layout": by_layout,
        "by_start": by_start,
        "worst_seeds": fails_per_seed.most_common(worst),
        "failures": failures,
    }


def _pct(a: int, b: int) -> str:
    return f"{a}/{b} ({100.0 * a / b:.1f}%)" if b else "-"


def markdown(s: dict[str, Any], note: str) -> str:
    lines = [
        f"Generated worlds: {s['worlds']}, runs: {s['runs']}",
        "",
        "| figure | value |",
        "|---|---|",
        f"| reach the oracle's region, 0 collisions | {_pct(s['reached'], s['runs'])} |",
        f"| ... and the same state (Ready/Error) | {_pct(s['agreed'], s['runs'])} |",
        f"| runs with a collision (contacts) | {s['runs_with_collision']} ({s['collisions']}) |",
        "",
    ]
    for title, key in (("command", "by_kind"), ("layout", "by_layout"), ("start", "by_start")):
        lines += [f"| {title} | reached | failed |", "|---|---|---|"]
        for name, (ok, n) in sorted(s[key].items(), key=lambda kv: kv[1][0] / kv[1][1]):
            lines.append(f"| {name} | {_pct(ok, n)} | {n - ok} |")
        lines.append("")
    worst = ", ".join(f"{seed} ({k})" for seed, k in s["worst_seeds"]) or "none"
    lines.append(f"Worst seeds (failed runs): {worst}")
    return "\n".join(lines) + f"\n\n{note}\n"


def failure_lines(s: dict[str, Any]) -> list[str]:
    return [
        f"seed {r['seed']} {r['pose']} {json.dumps(r['queue'])}: physics {r['physics']}"
        f" ({r['message']}) oracle {r['oracle']} collisions {r['collisions']}"
        for r in s["failures"]
    ]


def run(args: argparse.Namespace) -> int:
    from nlnav_cli.eval.physics.faults_table import LEVELS

    if args.load is not None:
        text = args.load.read_text(encoding="utf-8")
        rows = [json.loads(line) for line in text.splitlines() if line.strip()]
        note = f"Loaded from {args.load}."
        if args.rejudge:
            from nlnav_cli.eval.physics.random_worlds import rejudge

            rows = rejudge(rows)
            note += " Oracle asked again."
    else:
        if args.random < 1 or args.first < 0 or args.per_pose < 0 or args.jobs < 1:
            print("--random and --jobs must be 1 or more, --first and --per-pose 0 or more",
                  file=sys.stderr)  # fmt: skip
            return 2
        if not 0 <= args.level < len(LEVELS):
            print(f"--level is a row 0..{len(LEVELS) - 1} of the study table", file=sys.stderr)
            return 2
        lv = LEVELS[args.level]
        fh = args.save.open("w", encoding="utf-8") if args.save is not None else None
        done = [0]

        def on_world(got: list[dict[str, Any]]) -> None:
            done[0] += 1
            if fh is not None:
                fh.writelines(json.dumps(r) + "\n" for r in got)
                fh.flush()
            bad = sum(not reaches(r) for r in got)
            seed = got[0]["seed"] if got else "?"
            print(f"{done[0]}/{args.random} worlds (seed {seed}: {bad} failed)",
                  file=sys.stderr, flush=True)  # fmt: skip

        t0 = time.perf_counter()
        seeds = range(args.first, args.first + args.random)
        per_pose = args.per_pose or None
        try:
            rows = run_campaign(seeds, per_pose, lv.faults, args.jobs, MAX_SIM_S, on_world)
        finally:
            if fh is not None:
                fh.close()
        k = args.per_pose or "all"
        note = (
            f"Seeds {seeds.start}..{seeds.stop - 1}, {k} queue(s) per named pose, fault level "
            f"{args.level} ({lv.fault} {lv.level}); {time.perf_counter() - t0:.0f} s with "
            f"{args.jobs} jobs. Reproduce: `nlnav faults --random {args.random}"
            + (f" --first {args.first}" if args.first else "")
            + f" --per-pose {args.per_pose} --level {args.level}`."
        )
    s = summarize(rows)
    if args.json:
        sys.stdout.write(json.dumps({**s, "note": note}) + "\n")
    else:
        sys.stdout.write(markdown(s, note))
        for line in failure_lines(s):
            print(line, file=sys.stderr)
    return 0
