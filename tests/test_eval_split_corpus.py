"""eval/split_corpus.py writes one kind of line per run: a dialog file given beside
direction files would put dialogs into the direction set."""

from __future__ import annotations

import importlib.util
import json
from pathlib import Path

_SPEC = importlib.util.spec_from_file_location(
    "split_corpus", Path(__file__).resolve().parents[1] / "eval" / "split_corpus.py"
)
assert _SPEC is not None and _SPEC.loader is not None
split_corpus = importlib.util.module_from_spec(_SPEC)
_SPEC.loader.exec_module(split_corpus)

_DIRECTION = {"world": "house", "start": "start", "goal": "B", "path": ["hall1", "B"],
              "text": "second left", "voice": "v"}  # fmt: skip
_DIALOG = {"world": "house", "start": "start", "voice": "v",
           "turns": [{"user": "hello", "expect": "stay"}]}  # fmt: skip


def _write(path: Path, rows: list[dict]) -> Path:
    path.write_text("".join(json.dumps(r) + "\n" for r in rows), encoding="utf-8")
    return path


def test_sealing_one_kind_writes_its_file(tmp_path: Path) -> None:
    raw = _write(tmp_path / "g1.jsonl", [_DIRECTION])
    assert split_corpus.main(["--seal-all", str(tmp_path), str(raw)]) == 0
    assert (tmp_path / "directions_test.jsonl").read_text().count("\n") == 1


def test_dialogs_and_directions_together_are_refused(tmp_path: Path) -> None:
    a = _write(tmp_path / "g1.jsonl", [_DIRECTION])
    b = _write(tmp_path / "g4.jsonl", [_DIALOG])
    assert split_corpus.main(["--seal-all", str(tmp_path), str(a), str(b)]) == 2
    assert not list(tmp_path.glob("*_test.jsonl"))
