"""Golden transcripts: replay each transcripts/*.txt in piped mode and compare exactly.

`pytest --update-golden` rewrites them from this run (then review the diff).
"""

from __future__ import annotations

import difflib
from pathlib import Path

import pytest

from nlnav_cli.dialog.places.kb import atomic_write_text
from nlnav_cli.ui.chat_cmd import replay
from nlnav_cli.ui.transcript import normalise

ROOT = Path(__file__).resolve().parents[1]
TRANSCRIPTS = sorted((ROOT / "transcripts").glob("*.txt"))
REQUIRED = {
    "study_paths",
    "unknown_place",
    "not_understood",
    "partly_understood",
    "failed_count",
    "save_load",
    "naming",
}


def test_the_required_transcripts_are_there() -> None:
    assert {p.stem for p in TRANSCRIPTS} >= REQUIRED


@pytest.mark.parametrize("path", TRANSCRIPTS, ids=[p.stem for p in TRANSCRIPTS])
def test_transcript(path: Path, update_golden: bool) -> None:
    result = replay(path)
    assert not isinstance(result, str), result
    expected, actual = result
    if update_golden:
        atomic_write_text(path, actual)
        return
    if normalise(expected) != normalise(actual):
        diff = "\n".join(
            difflib.unified_diff(
                normalise(expected).splitlines(),
                normalise(actual).splitlines(),
                f"{path.name} (golden)",
                "this run",
                lineterm="",
            )
        )
        pytest.fail(f"{path.name} differs (pytest --update-golden rewrites it):\n{diff}")
