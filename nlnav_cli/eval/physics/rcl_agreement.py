"""Generated RCL cases run both ways: physics and the route graph, and how often they agree.

    python -m nlnav_cli.eval.physics.rcl_agreement --jobs 2 --save /tmp/rcl_physics.jsonl
    python -m nlnav_cli.eval.physics.rcl_agreement --load /tmp/rcl_physics.jsonl  # graph side only
    python -m nlnav_cli.eval.physics.rcl_agreement --jobs 1 --only cross_junction --world apartment

Every named pose of each world gets the same queues: each command with small
counts on both sides, after the moves that get a robot out of where it stands
(from a room: turn around, or leave and turn either way). A case agrees when
the graph ends in the same state (Ready or Error), in the same region, by the
same path as physics. Figures are given for the graph as today's controller
behaves (``today``) and for the full RCL contract.
"""

from __future__ import annotations

import argparse
import json
import multiprocessing as mp
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from nlnav_cli.eval.cases.judge import collapse

BODIES: tuple[tuple[list[Any], ...], ...] = (
    (["count_left", 1],), (["count_left", 2],), (["count_right", 1],), (["count_right", 2],),
    (["count_doors_left", 1],), (["count_doors_right", 1],),
    (["count_halls_left", 1],), (["count_halls_right", 1],),
    (["count_wide_left", 1],), (["count_wide_right", 1],),
    (["last_left", 1],), (["last_right", 1],),
    (["pass_left", 1], ["count_left", 1]), (["pass_right", 1], ["count_right", 1]),
    (["down_hall_turn", "left"],), (["down_hall_turn", "right"],),
    (["go_down_hall"],), (["move_forward", 2],), (["cross_junction"],),
)  # fmt: skip
FROM_ROOM = ([["turn_around"]], [["exit_room"], ["turn_left"]], [["exit_room"], ["turn_right"]])


def generated_cases(world: str) -> list[dict[str, Any]]:
    from nlnav_cli.eval.graph.route_graph import graph_for

    g = graph_for(world)
    out = []
    for pose_name, pose in g.world.poses.items():
        region = g.floor.region_at(pose.x_m, pose.y_m)
        prefixes = FROM_ROOM if not g.is_hall(region) else ([],)
        for k, pre in enumerate(prefixes):
            for j, body in enumerate(BODIES):
                queue = [*pre, *body]
                out.append({"id": f"{world}-{pose_name}-{k}-{j}", "world": world,
                            "start": pose_name, "queue": queue})  # fmt: skip
    return out


_sims: dict[str, Any] = {}


def _physics(case: dict[str, Any]) -> dict[str, Any]:
    """One queue on the simulator, as the study runner drives it (a fresh executor with an
    empty place book, one simulator per world reset to the start; no faults: no random draw)."""
    from nlnav_cli.control.executor import Executor
    from nlnav_cli.eval.cases.places import MemoryPlaces
    from nlnav_cli.rcl import command_from_json
    from nlnav_cli.sim.simulator import Simulator

    sim = _sims.get(case["world"])
    if sim is None:
        sim = _sims[case["world"]] = Simulator(case["world"], start=case["start"])
    sim.reset(case["start"])
    queue = tuple(command_from_json(c) for c in case["queue"])
    t0 = sim.time_s()
    result = Executor(sim, places=MemoryPlaces()).run(
        queue, should_stop=lambda: sim.time_s() - t0 > 900.0
    )
    return {**case, "status": str(result.status), "final_region": sim.region(),
            "regions": list(collapse(sim.regions_visited())), "collisions": sim.collisions,
            "message": result.message}  # fmt: skip


def run_physics(
    cases: Sequence[dict[str, Any]], jobs: int, save: Path | None = None, each: Any = None
) -> list[dict[str, Any]]:
    """Physics outcomes in case order; with ``save`` (or an open file ``each``) each is
    written (JSON lines) as it comes, so a long run that is stopped keeps what it did."""
    out: list[dict[str, Any]] = []
    fh = save.open("w", encoding="utf-8") if save is not None else each
    try:
        if jobs <= 1:
            results = map(_physics, cases)
        else:
            pool = mp.get_context("spawn").Pool(jobs)
            results = pool.imap(_physics, cases, chunksize=1)
        for res in results:
            out.append(res)
            if fh is not None:
                fh.write(json.dumps(res) + "\n")
                fh.flush()
    finally:
        if fh is not None and save is not None:
            fh.close()
        if jobs > 1:
            pool.close()
    return out


def interleaved(cases: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """Round robin over (world, pose, prefix) so a partial run samples every start."""
    groups: dict[str, list[dict[str, Any]]] = {}
    for c in cases:
        groups.setdefault(c["id"].rsplit("-", 1)[0], []).append(c)
    out = []
    for k in range(max(len(g) for g in groups.values())):
        out += [g[k] for g in groups.values() if k < len(g)]
    return out


def graph_side(case: dict[str, Any], today: bool) -> dict[str, Any]:
    from nlnav_cli.eval.graph.symbolic import expected_outcome

    o = expected_outcome(case["world"], case["start"], case["queue"], today=today)
    return {"status": str(o.status), "final_region": o.final_region, "regions": list(o.regions),
            "message": o.failure.text() if o.failure else "Done."}  # fmt: skip


def agreement(physics: Sequence[dict[str, Any]], today: bool) -> dict[str, Any]:
    ready = same_ready = same = same_msg = 0
    diffs = []
    for ph in physics:
        g = graph_side(ph, today)
        match = all(ph[k] == g[k] for k in ("status", "final_region", "regions"))
        same += match
        same_msg += match and ph["message"] == g["message"]
        if ph["status"] == "Ready" and not ph.get("collisions"):
            ready += 1
            same_ready += match
        if not match:
            keys = ("status", "final_region", "regions", "message")
            diffs.append(
                {
                    "id": ph["id"],
                    "queue": ph["queue"],
                    "physics": [ph[k] for k in keys],
                    "graph": [g[k] for k in keys],
                }
            )
    return {
        "cases": len(physics),
        "same": same,
        "same_with_message": same_msg,
        "physics_ready": ready,
        "same_on_physics_ready": same_ready,
        "disagreements": diffs,
    }


def main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--world", action="append", help="worlds (default: house, office)")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--save", type=Path, help="write the physics outcomes here (JSON lines)")
    ap.add_argument("--load", type=Path, help="read physics outcomes saved before (no physics)")
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--only", metavar="COMMAND", help="only the cases that end with this command")
    args = ap.parse_args(argv)
    if args.load is not None:
        lines = args.load.read_text(encoding="utf-8").splitlines()
        physics = [json.loads(line) for line in lines if line.strip()]
    else:
        cases = [c for w in (args.world or ["house", "office"]) for c in generated_cases(w)]
        cases = [c for c in cases if args.only is None or c["queue"][-1][0] == args.only]
        physics = run_physics(interleaved(cases), args.jobs, args.save)
    result = {mode: agreement(physics, mode == "today") for mode in ("today", "contract")}
    if args.json:
        print(json.dumps(result))
        return 0
    for mode, a in result.items():
        r = a["same_on_physics_ready"] / a["physics_ready"] if a["physics_ready"] else 1.0
        n_ok, n_ready = a["same_on_physics_ready"], a["physics_ready"]
        print(
            f"{mode}: same outcome on {n_ok}/{n_ready} cases physics ends Ready "
            f"({100 * r:.1f}%), on {a['same']}/{a['cases']} in all "
            f"({a['same_with_message']} with the same message too)"
        )
        for d in a["disagreements"]:
            print(f"  {d['id']} {json.dumps(d['queue'])}\n    physics {d['physics']}\n"
                  f"    graph   {d['graph']}")  # fmt: skip
    return 0


if __name__ == "__main__":
    sys.exit(main())
