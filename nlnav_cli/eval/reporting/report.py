"""The study's outcome as the thesis reports it: successes per path, then every failure."""

from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from rich.console import Console
from rich.table import Table
from rich.text import Text

from nlnav_cli.eval.cases.corpus import CorpusError
from nlnav_cli.eval.cases.result import CaseResult
from nlnav_cli.safe_text import clean

# The table shows a case, not a file: a 100 KB direction is cut, with its length said.
TEXT_MAX_CHARS = 300
FIELD_MAX_CHARS = 60


@dataclass(frozen=True)
class Tally:
    n: int
    ok: int

    @property
    def rate(self) -> float:
        return self.ok / self.n if self.n else 0.0

    def to_json(self) -> dict[str, Any]:
        return {"n": self.n, "ok": self.ok, "rate": round(self.rate, 4)}


@dataclass(frozen=True)
class Summary:
    groups: dict[str, Tally]  # in order of first appearance in the corpus
    total: Tally
    errors: tuple[CorpusError, ...]


def summarize(results: Sequence[CaseResult], errors: Sequence[CorpusError] = ()) -> Summary:
    counts: dict[str, list[int]] = {}
    for r in results:
        c = counts.setdefault(r.group, [0, 0])
        c[0] += 1
        c[1] += int(r.ok)
    groups = {g: Tally(n, ok) for g, (n, ok) in counts.items()}
    total = Tally(len(results), sum(int(r.ok) for r in results))
    return Summary(groups, total, tuple(errors))


def below(summary: Summary, min_rate: float) -> list[tuple[str, float]]:
    """Groups whose success rate is under ``min_rate``."""
    return [(g, t.rate) for g, t in summary.groups.items() if t.rate < min_rate]


def to_json(results: Sequence[CaseResult], summary: Summary, corpus_path: str) -> str:
    return json.dumps(
        {
            "corpus": corpus_path,
            "items": [r.to_json() for r in results],
            "groups": {g: t.to_json() for g, t in summary.groups.items()},
            "total": summary.total.to_json(),
            "errors": [{"line": e.line, "message": e.message} for e in summary.errors],
        },
        ensure_ascii=True,  # ids and texts from the corpus: no raw controls reach a terminal
    )


def _pct(t: Tally) -> str:
    return f"{100.0 * t.rate:.1f}%"


def group_table(summary: Summary) -> Table:
    table = Table(title="Successes per group")
    table.add_column("group")
    table.add_column("ok", justify="right")
    table.add_column("cases", justify="right")
    table.add_column("success", justify="right")
    for g, t in summary.groups.items():
        table.add_row(clean(g, limit=FIELD_MAX_CHARS), str(t.ok), str(t.n), _pct(t))
    table.add_section()
    table.add_row("total", str(summary.total.ok), str(summary.total.n), _pct(summary.total))
    return table


def _frames_text(frames: Sequence[dict[str, Any]]) -> str:
    parts = []
    for f in frames:
        bits = [str(f.get(k)) for k in ("action", "direction", "count", "destination") if f.get(k)]
        parts.append("(" + " ".join(bits) + ")")
    return " ".join(parts) or "-"


def failure_text(r: CaseResult) -> Text:
    out = Text()
    out.append(clean(r.id, limit=FIELD_MAX_CHARS), style="bold red")
    out.append(f"  {clean(r.text, limit=TEXT_MAX_CHARS)}\n")
    out.append("  frames: ", style="dim")
    out.append(clean(_frames_text(r.frames), limit=TEXT_MAX_CHARS) + "\n")
    out.append("  rcl:    ", style="dim")
    out.append((json.dumps([list(c) for c in r.rcl]) if r.rcl else "-") + "\n")
    out.append("  ended:  ", style="dim")
    ended = f"{r.final_region or '-'} ({r.status}); path: {' > '.join(r.regions) or '-'}"
    out.append(clean(ended, limit=TEXT_MAX_CHARS) + "\n")
    out.append("  reason: ", style="dim")
    out.append(clean(r.reason or "-", limit=TEXT_MAX_CHARS))
    return out


def render(
    console: Console,
    results: Sequence[CaseResult],
    summary: Summary,
    corpus_path: str,
) -> None:
    """Plain/rich report: the per-group table, the corpus errors, then each failure."""
    console.print(group_table(summary))
    for e in summary.errors:
        console.print(Text(clean(e.text(corpus_path), limit=TEXT_MAX_CHARS), style="yellow"))
    failures = [r for r in results if not r.ok]
    if failures:
        console.print(Text(f"\nFailures ({len(failures)}):", style="bold"))
        for r in failures:
            console.print(failure_text(r))
