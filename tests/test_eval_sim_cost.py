"""eval/sim_cost.py: the arithmetic of the instruction split and the reading of valgrind's summary
(the counting itself needs valgrind and minutes, so it is run by hand, not here)."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import pytest

_SPEC = importlib.util.spec_from_file_location(
    "sim_cost", Path(__file__).resolve().parents[1] / "eval" / "sim_cost.py"
)
assert _SPEC is not None and _SPEC.loader is not None
sim_cost = importlib.util.module_from_spec(_SPEC)
sys.modules["sim_cost"] = sim_cost  # dataclasses look their module up there
_SPEC.loader.exec_module(sim_cost)


def test_split_subtracts_each_child_from_the_next() -> None:
    counts = {"steps": 200_000, "ticks": 100_000, "sweeps": 25_000}
    g = 10**6
    s = sim_cost.split(1_000 * g, 3_000 * g, 4_000 * g, 9_000 * g, counts)
    assert (s.physics, s.simulator, s.controller) == (2_000 * g, 1_000 * g, 5_000 * g)
    assert s.total == 8_000 * g
    rows = s.rows(floor_rtf=200.0)
    assert rows[0].split()[0] == "physics" and "25.0%" in rows[0]
    assert "10k a step" in rows[0] and "10.0k a tick" in rows[1] and "200k a sweep" in rows[2]
    assert rows[-1].startswith("projected sim_rtf at a floor of 200x: 50.0x")


def test_parse_refs_reads_the_last_total() -> None:
    text = "==1== Collected : 6,129,051,252\n==1==\n==1== I   refs:      6,129,051,252\n"
    assert sim_cost.parse_refs(text) == 6_129_051_252
    with pytest.raises(ValueError):
        sim_cost.parse_refs("no summary here")
