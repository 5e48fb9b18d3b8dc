"""The direction corpus: many voices, exact RCL, at least 97% must parse right."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from rcl_compare import kind_blind

from nlnav_cli.language.parser import parse_many
from nlnav_cli.rcl import queue_to_json

CORPUS = Path(__file__).parent / "corpus" / "directions.jsonl"
PASS_RATE = 0.97


def load_rows() -> list[dict]:
    rows = []
    with CORPUS.open(encoding="utf-8") as fh:
        for n, line in enumerate(fh, 1):
            if line.strip():
                row = json.loads(line)
                row["line"] = n
                rows.append(row)
    return rows


def acceptable(row: dict) -> list[list]:
    return row["rcl_any"] if "rcl_any" in row else [row["rcl"]]


def test_corpus_is_large_and_well_formed() -> None:
    rows = load_rows()
    assert len(rows) >= 250
    for row in rows:
        assert isinstance(row["text"], str)
        assert row["world"] in ("house", "office")
        assert ("rcl" in row) != ("rcl_any" in row), row


@pytest.mark.parametrize("world", ["house", "office"])
def test_corpus_covers_both_worlds(world: str) -> None:
    assert sum(r["world"] == world for r in load_rows()) >= 40


def test_corpus_pass_rate() -> None:
    """Batched (one spaCy pass, 2-3x cheaper): parse_many gives what parse gives, pinned in
    test_eval_parse_only and identical on this whole corpus when it was switched."""
    rows = load_rows()
    failures = []
    for row, parsed in zip(rows, parse_many([r["text"] for r in rows]), strict=True):
        got = kind_blind(queue_to_json(parsed.rcl))
        if got not in [kind_blind(q) for q in acceptable(row)]:
            failures.append(
                f"line {row['line']}: {row['text']!r}\n  got {got}\n  want {acceptable(row)}"
            )
    rate = 1 - len(failures) / len(rows)
    print(f"\ncorpus: {len(rows) - len(failures)}/{len(rows)} = {rate:.1%}")
    for f in failures:
        print(f)
    assert rate >= PASS_RATE, f"{len(failures)} failures:\n" + "\n".join(failures)
