"""How well the route graph stands in for physics: parse-only verdicts against a physics run.

The physics run is a saved ``nlnav eval FILE --json``; cases are matched by id.
The figure that matters is agreement on the cases physics passes (the graph
must pass them too); the stricter one is the same outcome on every case (same
status, final region and path, pass or fail).
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from nlnav_cli.eval.cases.result import CaseResult


@dataclass(frozen=True)
class Disagreement:
    id: str
    text: str
    rcl: list[Any]
    physics: str  # "ok" or the physics reason, with where it ended
    graph: str

    @property
    def physics_failed(self) -> bool:
        return not self.physics.startswith("ok:")

    def to_json(self) -> dict[str, Any]:
        return {"id": self.id, "text": self.text, "rcl": self.rcl, "physics": self.physics,
                "graph": self.graph}  # fmt: skip


@dataclass(frozen=True)
class Agreement:
    matched: int  # cases in both runs
    physics_ok: int
    both_ok: int  # of physics_ok, the graph passes too
    same_verdict: int  # pass/fail the same
    same_outcome: int  # same status, final region and path
    disagreements: tuple[Disagreement, ...]  # verdicts that differ

    @property
    def graph_only(self) -> int:
        """Cases the graph passes and physics fails: the parse-only figure's overcount."""
        return sum(d.physics_failed for d in self.disagreements)

    @property
    def on_physics_passes(self) -> float:
        return self.both_ok / self.physics_ok if self.physics_ok else 1.0

    def to_json(self) -> dict[str, Any]:
        return {
            "matched": self.matched,
            "physics_ok": self.physics_ok,
            "both_ok": self.both_ok,
            "graph_only_ok": self.graph_only,
            "agreement_on_physics_passes": round(self.on_physics_passes, 4),
            "same_verdict": self.same_verdict,
            "same_outcome": self.same_outcome,
            "disagreements": [d.to_json() for d in self.disagreements],
        }


def load_physics(path: Path) -> dict[str, dict[str, Any]]:
    """The items of a saved physics run by id; raises OSError/ValueError when unreadable."""
    data = json.loads(Path(path).read_text(encoding="utf-8"))
    if not isinstance(data, dict) or not isinstance(data.get("items"), list):
        raise ValueError("not the JSON of 'nlnav eval FILE --json' (no 'items' list)")
    return {str(i["id"]): i for i in data["items"]}


def _ended(
    ok: bool, reason: str | None, status: str, final: str | None, path: Sequence[str]
) -> str:
    where = f"{final or '-'} via {' > '.join(path) or '-'} ({status})"
    return f"ok: {where}" if ok else f"{reason}: {where}"


def compare(graph: Sequence[CaseResult], physics: dict[str, dict[str, Any]]) -> Agreement:
    matched = phys_ok = both = same_v = same_o = 0
    diffs = []
    for g in graph:
        ph = physics.get(g.id)
        if ph is None:
            continue
        matched += 1
        p_ok = bool(ph["ok"])
        phys_ok += p_ok
        both += p_ok and g.ok
        same_v += p_ok == g.ok
        same_o += (
            str(ph["status"]) == g.status
            and ph.get("final_region") == g.final_region
            and tuple(ph.get("regions", ())) == tuple(g.regions)
        )
        if p_ok != g.ok:
            diffs.append(
                Disagreement(
                    g.id,
                    g.text,
                    [list(c) for c in g.rcl],
                    _ended(
                        p_ok,
                        ph.get("reason"),
                        ph["status"],
                        ph.get("final_region"),
                        ph.get("regions", ()),
                    ),
                    _ended(g.ok, g.reason, g.status, g.final_region, g.regions),
                )  # fmt: skip
            )
    return Agreement(matched, phys_ok, both, same_v, same_o, tuple(diffs))
