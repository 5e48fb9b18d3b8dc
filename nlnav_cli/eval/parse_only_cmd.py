"""The ``--parse-only`` branch of ``nlnav eval``: run, report, and compare with physics."""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence

from rich.console import Console
from rich.text import Text

from nlnav_cli.eval.cases.corpus import Case, CorpusError
from nlnav_cli.eval.graph.parse_only import Throughput, run_parse_only
from nlnav_cli.eval.physics.agreement import Agreement, compare, load_physics
from nlnav_cli.eval.reporting.report import below, render, summarize, to_json
from nlnav_cli.messages import say


def run_parse_only_cmd(
    args: argparse.Namespace, out: Console, cases: Sequence[Case], errors: Sequence[CorpusError]
) -> int:
    physics = None
    if args.compare_physics is not None:
        try:
            physics = load_physics(args.compare_physics)
        except (OSError, ValueError, KeyError, TypeError) as exc:
            print(say("eval.bad_args", why=f"--compare-physics {args.compare_physics}: {exc}"),
                  file=sys.stderr)  # fmt: skip
            return 2
    try:
        results, speed = run_parse_only(cases, robot=args.robot, jobs=args.jobs, today=args.today)
    except KeyboardInterrupt:
        print("Interrupted.", file=sys.stderr)
        return 130
    summary = summarize(results, errors)
    agreement = compare(results, physics) if physics is not None else None
    path = str(args.file)
    if args.json:
        obj = json.loads(to_json(results, summary, path))
        obj["mode"] = "parse-only" + (" (controller today)" if args.today else "")
        obj["throughput"] = speed.to_json()
        if agreement is not None:
            obj["agreement"] = agreement.to_json()
        sys.stdout.write(json.dumps(obj, ensure_ascii=False) + "\n")
    else:
        render(out, results, summary, path)
        out.print(_speed_line(speed))
        if agreement is not None:
            _print_agreement(out, agreement)
    if args.min_rate is not None:
        low = below(summary, args.min_rate)
        for group, rate in low:
            print(say("eval.below_rate", group=group, rate=rate, min_rate=args.min_rate),
                  file=sys.stderr)  # fmt: skip
        if low or errors:
            return 1
    return 0


def _speed_line(speed: Throughput) -> Text:
    return Text(
        f"\nparse-only: {speed.cases} sentences in {speed.wall_s:.2f} s = "
        f"{speed.sentences_per_s:.0f} sentences/s (parsing {speed.parse_s:.2f} s, "
        f"judging on the graph {speed.judge_s:.2f} s, summed over workers); "
        f"{speed.per_cpu_s:.0f} sentences per CPU second"
    )


def _print_agreement(out: Console, a: Agreement) -> None:
    out.print(
        Text(
            f"\nagreement with physics: {a.both_ok}/{a.physics_ok} of the cases physics passes "
            f"({100.0 * a.on_physics_passes:.1f}%); the graph passes {a.graph_only} that physics "
            f"fails; same verdict {a.same_verdict}/{a.matched}; "
            f"same outcome (status, room, path) {a.same_outcome}/{a.matched}",
            style="bold",
        )
    )
    for d in a.disagreements:
        out.print(Text(f"{d.id}  {d.text}\n  rcl:     {json.dumps(d.rcl)}\n"
                       f"  physics: {d.physics}\n  graph:   {d.graph}"))  # fmt: skip
