"""``nlnav eval DIALOGS.jsonl``: a dialog corpus, scored per turn and per dialog."""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence

from rich.console import Console
from rich.table import Table
from rich.text import Text

from nlnav_cli.eval.cases.dialogs import load_dialogs
from nlnav_cli.eval.dialog_run import DialogResult, run_dialogs
from nlnav_cli.messages import say


def summary(results: Sequence[DialogResult]) -> dict[str, object]:
    turns = [t for r in results for t in r.turns]
    return {
        "dialogs": {"n": len(results), "ok": sum(r.ok for r in results)},
        "turns": {"n": len(turns), "ok": sum(t.ok for t in turns)},
    }


def run_dialogs_cmd(args: argparse.Namespace, out: Console) -> int:
    path = str(args.file)
    try:
        dialogs, errors = load_dialogs(args.file)
    except (OSError, UnicodeDecodeError) as exc:
        return _bad(say("eval.no_file", path=path, why=getattr(exc, "strerror", None) or exc))
    for e in errors:
        print(e.text(path), file=sys.stderr)
    if not dialogs:
        return _bad(say("eval.no_cases", path=path))
    results = run_dialogs(dialogs, physics=args.physics, robot=args.robot)
    summ = summary(results)
    if args.json:
        obj = {"corpus": path, "mode": "physics" if args.physics else "graph",
               "items": [r.to_json() for r in results], **summ,
               "errors": [{"line": e.line, "message": e.message} for e in errors]}  # fmt: skip
        sys.stdout.write(json.dumps(obj, ensure_ascii=False) + "\n")
    else:
        _render(out, results, summ)
    rate = summ["dialogs"]["ok"] / summ["dialogs"]["n"]  # type: ignore[index]
    if args.min_rate is not None and (rate < args.min_rate or errors):
        return 1
    return 0


def _bad(why: str) -> int:
    print(say("eval.bad_args", why=why), file=sys.stderr)
    return 2


def _render(out: Console, results: Sequence[DialogResult], summ: dict) -> None:
    table = Table(title="Dialogs")
    for col in ("dialog", "voice", "turns ok", "ok"):
        table.add_column(col)
    for r in results:
        n_ok = sum(t.ok for t in r.turns)
        table.add_row(r.id, r.voice or "-", f"{n_ok}/{len(r.turns)}", "yes" if r.ok else "no")
    out.print(table)
    d, t = summ["dialogs"], summ["turns"]
    out.print(Text(f"dialogs {d['ok']}/{d['n']}, turns {t['ok']}/{t['n']}", style="bold"))
    for r in results:
        for k, turn in enumerate(r.turns, start=1):
            if not turn.ok:
                out.print(Text(f"{r.id} turn {k}: {turn.user!r}\n  expected {turn.expect}, got "
                               f"{turn.got}; rcl {json.dumps([list(c) for c in turn.rcl])}\n"
                               f"  said: {turn.reply}"))  # fmt: skip
        for e in r.errors:
            out.print(Text(f"{r.id}: internal error {e}", style="red"))
