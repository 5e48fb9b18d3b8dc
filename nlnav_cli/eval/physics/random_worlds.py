"""``nlnav faults --random N``: generated worlds, physics against the route-graph oracle.

For each seed 0..N-1 the world generator draws a floor plan (``nlnav world --random
SEED``). From every named pose a fixed catalogue of RCL queues can be run: the bodies of
``rcl_agreement.BODIES`` (each command with small counts, both sides), straight from a hall
pose, and from a room pose after each of ``FROM_ROOM`` (turn around; leave and turn left;
leave and turn right). ``per_pose`` of them are drawn for each pose with
``random.Random(seed)``, so a seed always runs the same queues. Each queue runs once on the
simulator (one Simulator per world, reset to the pose) and once on the oracle
(``symbolic.expected_outcome``). A run *reaches* when physics ends in the region the oracle
names with no collision; it *agrees* when the state (Ready or Error) is the same too.

The truth (regions, collisions) is read here, on the evaluation side; the controller sees
only the scan and odometry, as everywhere.
"""

from __future__ import annotations

import random
import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from typing import Any

from nlnav_cli.eval.physics.rcl_agreement import BODIES, FROM_ROOM
from nlnav_cli.sim.faults import Faults

PREFIX_NAMES = ("turn_around", "exit+left", "exit+right")
MAX_SIM_S = 400.0  # a 30 m hall takes ~120 s; a run still driving after this is stuck


@dataclass(frozen=True)
class Planned:
    pose: str
    start: str  # "hall" or the room prefix's name
    queue: list[list[Any]]
    kind: str  # the body's first command: what is being tested


def world_text(seed: int) -> str:
    from nlnav_cli.sim.worldgen import generate

    return generate(seed)


def skeleton_kind(text: str) -> str:
    """The layout kind the generator writes in its header comment, e.g. ``cross``."""
    head = text.split("\n", 1)[0]
    return head[head.rfind("(") + 1 : head.rfind(")")] if "(" in head else "?"


def catalogue(world: Any) -> list[Planned]:
    """Every (pose, prefix, body) of a loaded world, in a fixed order."""
    from nlnav_cli.eval.graph.route_graph import graph_for

    g = graph_for(world)
    out: list[Planned] = []
    for name, pose in g.world.poses.items():
        in_hall = g.is_hall(g.floor.region_at(pose.x_m, pose.y_m))
        prefixes = [("hall", [])] if in_hall else list(zip(PREFIX_NAMES, FROM_ROOM, strict=True))
        for start, pre in prefixes:
            for body in BODIES:
                queue = [list(c) for c in (*pre, *body)]
                out.append(Planned(name, start, queue, str(body[0][0])))
    return out


def planned(seed: int, world: Any, per_pose: int | None) -> list[Planned]:
    """``per_pose`` queues a pose (None: all), drawn from the seed, in catalogue order."""
    full = catalogue(world)
    if per_pose is None:
        return full
    rng = random.Random(seed)
    out: list[Planned] = []
    for name in dict.fromkeys(p.pose for p in full):
        mine = [p for p in full if p.pose == name]
        picked = set(rng.sample(range(len(mine)), min(per_pose, len(mine))))
        out += [p for i, p in enumerate(mine) if i in picked]
    return out


def run_world(
    seed: int, per_pose: int | None, faults: Faults, max_sim_s: float = MAX_SIM_S
) -> list[dict[str, Any]]:
    """All planned runs of one generated world: the oracle's outcome and physics'."""
    from nlnav_cli.sim.world import parse_world

    world = parse_world(world_text(seed), f"random_{seed}")
    plan = planned(seed, world, per_pose)
    return run_cases(seed, [(p.pose, p.queue) for p in plan], faults, max_sim_s, plan)


def run_cases(
    seed: int,
    cases: list[tuple[str, list[list[Any]]]],
    faults: Faults,
    max_sim_s: float = MAX_SIM_S,
    plan: list[Planned] | None = None,
) -> list[dict[str, Any]]:
    """(pose, queue) runs on one generated world, in order: one Simulator, reset to each pose."""
    from nlnav_cli.control.executor import Executor
    from nlnav_cli.eval.cases.judge import collapse
    from nlnav_cli.eval.cases.places import MemoryPlaces
    from nlnav_cli.eval.graph.symbolic import expected_outcome
    from nlnav_cli.rcl import command_from_json
    from nlnav_cli.sim.simulator import Simulator
    from nlnav_cli.sim.world import parse_world

    text = world_text(seed)
    world = parse_world(text, f"random_{seed}")
    kind = skeleton_kind(text)
    if plan is None:
        plan = [Planned(pose, "?", queue, str(queue[-1][0])) for pose, queue in cases]
    rows: list[dict[str, Any]] = []
    sim = Simulator(world, start=plan[0].pose if plan else "start", seed=seed, faults=faults)
    try:
        for p in plan:
            o = expected_outcome(world, p.pose, p.queue)
            t_wall = time.perf_counter()
            sim.reset(p.pose)
            c0, t0 = sim.collisions, sim.time_s()
            res = Executor(sim, places=MemoryPlaces()).run(
                tuple(command_from_json(c) for c in p.queue),
                should_stop=lambda t0=t0: sim.time_s() - t0 > max_sim_s,
            )
            rows.append({
                "seed": seed, "layout": kind, "pose": p.pose, "start": p.start,
                "kind": p.kind, "queue": p.queue,
                "oracle": [str(o.status), o.final_region],
                "physics": [str(res.status), sim.region()],
                "regions": list(collapse(sim.regions_visited())),
                "oracle_regions": list(o.regions),
                "collisions": sim.collisions - c0,
                "message": res.message,
                "oracle_message": o.failure.text() if o.failure else "Done.",
                "sim_s": round(sim.time_s() - t0, 1),
                "wall_s": round(time.perf_counter() - t_wall, 2),
            })  # fmt: skip
    finally:
        sim.close()
    return rows


def rejudge(rows: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """Saved runs with the oracle's side computed again (physics as saved)."""
    from nlnav_cli.eval.graph.symbolic import expected_outcome
    from nlnav_cli.sim.world import parse_world

    worlds: dict[int, Any] = {}
    out = []
    for r in rows:
        w = worlds.get(r["seed"])
        if w is None:
            w = worlds[r["seed"]] = parse_world(world_text(r["seed"]), f"random_{r['seed']}")
        o = expected_outcome(w, r["pose"], r["queue"])
        out.append({**r, "oracle": [str(o.status), o.final_region],
                    "oracle_regions": list(o.regions),
                    "oracle_message": o.failure.text() if o.failure else "Done."})  # fmt: skip
    return out


def reaches(row: dict[str, Any]) -> bool:
    return row["physics"][1] == row["oracle"][1] and row["collisions"] == 0


def agrees(row: dict[str, Any]) -> bool:
    return reaches(row) and row["physics"][0] == row["oracle"][0]


def _task(item: tuple[int, int | None, Faults, float]) -> list[dict[str, Any]]:
    return run_world(*item)


def run_campaign(
    seeds: Iterable[int],
    per_pose: int | None,
    faults: Faults,
    jobs: int,
    max_sim_s: float = MAX_SIM_S,
    on_world: Callable[[list[dict[str, Any]]], None] | None = None,
) -> list[dict[str, Any]]:
    """Every world's rows, sorted by seed; one task per world over ``jobs`` processes."""
    import multiprocessing as mp

    items = [(s, per_pose, faults, max_sim_s) for s in seeds]
    rows: list[dict[str, Any]] = []
    if jobs <= 1 or len(items) <= 1:
        results: Iterable[list[dict[str, Any]]] = map(_task, items)
        pool = None
    else:
        pool = mp.get_context("spawn").Pool(min(jobs, len(items)))
        results = pool.imap_unordered(_task, items)
    try:
        for got in results:
            rows += got
            if on_world is not None:
                on_world(got)
    finally:
        if pool is not None:
            pool.close()
            pool.join()
    return sorted(rows, key=lambda r: r["seed"])
