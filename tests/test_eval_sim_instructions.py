"""eval/sim_instructions.py: the reading of callgrind's summary (the counting itself needs
valgrind and minutes, so it is run by hand, not here)."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import pytest

_SPEC = importlib.util.spec_from_file_location(
    "sim_instructions", Path(__file__).resolve().parents[1] / "eval" / "sim_instructions.py"
)
assert _SPEC is not None and _SPEC.loader is not None
sim_instructions = importlib.util.module_from_spec(_SPEC)
_SPEC.loader.exec_module(sim_instructions)


def test_parse_collected_reads_the_last_count_with_or_without_commas() -> None:
    text = "==1== Collected : 1195068336\n==2== Collected : 6,129,051,252\n"
    assert sim_instructions.parse_collected(text) == 6_129_051_252
    with pytest.raises(ValueError):
        sim_instructions.parse_collected("no summary here")


def test_the_child_counts_the_paths_of_this_tree() -> None:
    child = sim_instructions.CHILD.format(root="/somewhere", what="mapping")
    assert "sys.path.insert(0, '/somewhere')" in child
    compile(child, "<child>", "exec")  # valid Python
    assert sim_instructions.RUNS == ("setup", "paths", "mapping")
