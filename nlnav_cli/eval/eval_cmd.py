"""``nlnav eval FILE.jsonl``: the thesis's user study as a command.

Exit codes: 0 when the study ran (even with failed cases), 1 when a corpus line was
unusable (the good cases still run and are reported) or ``--min-rate`` is given and a
group is below it, 2 for unusable arguments.
"""

from __future__ import annotations

import argparse
import os
import sys
from contextlib import nullcontext
from pathlib import Path
from typing import Any

from rich.console import Console
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

from nlnav_cli.cli_common import add_fault_arguments, add_robot_arguments, faults_from_args
from nlnav_cli.eval.cases.corpus import load_corpus
from nlnav_cli.eval.cases.result import CaseResult
from nlnav_cli.eval.physics.runner import RunConfig, run_cases
from nlnav_cli.eval.reporting.report import TEXT_MAX_CHARS, below, render, summarize, to_json
from nlnav_cli.messages import say
from nlnav_cli.safe_text import clean


def register(subparsers: Any) -> None:
    p = subparsers.add_parser(
        "eval",
        help="run a corpus of directions on the simulated robot and report successes per group",
        description="Each JSON line is a case {id, world, start, text, goal, path[, group]}: "
        "the text is parsed, the robot drives, and the case succeeds when it ends in the goal "
        "by the given path, in state Ready, without touching anything.",
    )
    p.add_argument("file", type=Path, help="a corpus file, one JSON case per line")
    p.add_argument("--json", action="store_true", help="print one JSON object instead of tables")
    p.add_argument(
        "--jobs",
        type=int,
        default=os.cpu_count() or 1,
        help="worker processes (default: the number of cores)",
    )
    add_robot_arguments(p, world=False)
    add_fault_arguments(p)
    p.add_argument("--plot", type=Path, metavar="FILE.png", help="bar chart of success per group")
    p.add_argument(
        "--min-rate",
        type=float,
        default=None,
        metavar="R",
        help="exit 1 when any group's success rate is below R (0..1), as CI does",
    )
    p.add_argument(
        "--max-sim-s",
        type=float,
        default=900.0,
        help="stop and fail a case still driving after this many simulated seconds",
    )
    p.add_argument(
        "--parse-only",
        action="store_true",
        help="no physics: judge each parsed queue on the route graph of the world file (fast)",
    )
    p.add_argument(
        "--compare-physics",
        type=Path,
        metavar="PHYSICS.json",
        help="with --parse-only: agreement with a saved physics run (nlnav eval FILE --json)",
    )
    p.add_argument(
        "--today",
        action="store_true",
        help="with --parse-only: judge as today's controller behaves, not the full RCL contract",
    )
    p.add_argument(
        "--physics",
        action="store_true",
        help="for a dialog corpus: drive the simulated robot too (slow); default: the graph",
    )
    p.set_defaults(func=run)
    from nlnav_cli.eval.physics import faults_table

    faults_table.register(subparsers)


def _bad(why: str) -> int:
    print(clean(say("eval.bad_args", why=why), limit=TEXT_MAX_CHARS), file=sys.stderr)
    return 2


def run(args: argparse.Namespace) -> int:
    out = Console(highlight=False)
    err = Console(stderr=True, highlight=False)
    try:
        faults = faults_from_args(args)
    except ValueError as exc:
        return _bad(str(exc))
    if args.jobs < 1:
        return _bad("--jobs must be 1 or more")
    if args.min_rate is not None and not 0.0 <= args.min_rate <= 1.0:
        return _bad("--min-rate is a rate between 0 and 1, e.g. 0.95")
    if args.max_sim_s <= 0:
        return _bad("--max-sim-s must be above 0")
    if args.plot is not None:
        from nlnav_cli.eval.reporting.plot import plotting_available

        if not plotting_available():
            return _bad(say("eval.no_plot"))
    path = str(args.file)
    from nlnav_cli.eval.cases.dialogs import is_dialog_file

    if is_dialog_file(args.file):
        from nlnav_cli.eval.dialog_cmd import run_dialogs_cmd

        return run_dialogs_cmd(args, out)
    try:
        cases, errors = load_corpus(args.file)
    except (OSError, UnicodeDecodeError) as exc:
        return _bad(say("eval.no_file", path=path, why=getattr(exc, "strerror", None) or exc))
    for e in errors:
        print(clean(e.text(path), limit=TEXT_MAX_CHARS), file=sys.stderr)
    if not cases:
        return _bad(say("eval.no_cases", path=path))

    if args.parse_only or args.compare_physics is not None:
        from nlnav_cli.eval.parse_only_cmd import run_parse_only_cmd

        return run_parse_only_cmd(args, out, cases, errors)

    config = RunConfig(robot=args.robot, seed=args.seed, faults=faults, max_sim_s=args.max_sim_s)
    show_bar = err.is_terminal and not args.json
    bar = (
        Progress(
            TextColumn("eval"),
            BarColumn(),
            MofNCompleteColumn(),
            TextColumn("{task.fields[ok]} ok"),
            TimeElapsedColumn(),
            console=err,
            transient=True,
        )
        if show_bar
        else None
    )
    with bar if bar is not None else nullcontext():
        task = bar.add_task("eval", total=len(cases), ok=0) if bar is not None else None
        ok_count = 0

        def on_result(res: CaseResult) -> None:
            nonlocal ok_count
            ok_count += int(res.ok)
            if bar is not None and task is not None:
                bar.update(task, advance=1, ok=ok_count)

        try:
            results = run_cases(cases, config, jobs=args.jobs, on_result=on_result)
        except KeyboardInterrupt:
            print("Interrupted.", file=sys.stderr)
            return 130

    summary = summarize(results, errors)
    if args.json:
        sys.stdout.write(to_json(results, summary, path) + "\n")
    else:
        render(out, results, summary, path)
    if args.plot is not None:
        from nlnav_cli.eval.reporting.plot import plot_groups

        plot_groups(summary, args.plot, title=Path(path).name)
        print(say("eval.plot_saved", path=args.plot), file=sys.stderr)
    if args.min_rate is not None:
        low = below(summary, args.min_rate)
        for group, rate in low:
            print(
                clean(say("eval.below_rate", group=group, rate=rate, min_rate=args.min_rate)),
                file=sys.stderr,
            )
        if low:
            return 1
    if errors:  # the lines were reported above; a corpus with unusable lines is not a pass
        print(clean(say("files.eval_bad_lines", count=len(errors), path=path)), file=sys.stderr)
        return 1
    return 0
