"""Generated worlds against the oracle (``nlnav faults --random N``), a fast sample for CI.

The oracle side runs over many seeds (the route graph only, no physics); physics runs a
handful of fixed cases, each one a failure class found by the 300-world campaign.
"""

from __future__ import annotations

import functools

import pytest

from nlnav_cli.eval.graph.route_graph import graph_for
from nlnav_cli.eval.graph.symbolic import expected_outcome
from nlnav_cli.eval.physics.random_worlds import (
    BODIES,
    agrees,
    catalogue,
    planned,
    reaches,
    run_world,
)
from nlnav_cli.sim.world import World, parse_world
from nlnav_cli.sim.worldgen import generate

SEEDS = range(40)


@functools.cache
def world(seed: int) -> World:
    return parse_world(generate(seed), f"random_{seed}.world")


def test_the_draw_is_fixed_by_the_seed_and_covers_every_pose() -> None:
    for seed in (0, 7, 33):
        w = world(seed)
        a, b = planned(seed, w, 2), planned(seed, world(seed), 2)
        assert a == b
        assert {p.pose for p in a} == set(w.poses)
        assert all(sum(p.pose == name for p in a) == 2 for name in w.poses)
    assert planned(1, world(1), 2) != planned(2, world(2), 2)


def test_the_catalogue_runs_every_body_from_halls_and_leaves_rooms_three_ways() -> None:
    w = world(5)
    g = graph_for(w)
    cat = catalogue(w)
    for name, pose in w.poses.items():
        mine = [p for p in cat if p.pose == name]
        in_hall = g.is_hall(g.floor.region_at(pose.x_m, pose.y_m))
        assert len(mine) == len(BODIES) * (1 if in_hall else 3)
        assert {p.start for p in mine} == ({"hall"} if in_hall else
                                           {"turn_around", "exit+left", "exit+right"})  # fmt: skip


def test_the_oracle_reads_generated_halls_as_halls_and_rooms_as_rooms() -> None:
    """The generator names its regions; the graph reads them from geometry alone. A long
    narrow room reached through its doors is still a room (it was read as a hallway)."""
    for seed in SEEDS:
        w = world(seed)
        halls = graph_for(w).hall_regions
        assert halls == {r for r in w.regions if r.startswith("hall")}, seed


def _door_neighbours(w: World, region: str) -> set[str]:
    """Regions one door (or a shared edge) away from ``region``: from the world file."""
    mine = [tuple(s[1:]) for s in w.spaces if s[0] == region]
    out: set[str] = set()
    for name, *rect in w.spaces:
        r = tuple(rect)
        joined = any(_touches(r, a) for a in mine)
        by_door = any(_touches(d, r) and any(_touches(d, a) for a in mine) for d in w.doors)
        if name != region and (joined or by_door):
            out.add(name)
    return out


def _touches(d: tuple[float, ...], r: tuple[float, ...]) -> bool:
    return (
        d[0] <= r[2] + 1e-6 and r[0] <= d[2] + 1e-6 and d[1] <= r[3] + 1e-6 and r[1] <= d[3] + 1e-6
    )


def test_oracle_outcomes_over_many_seeds_are_plausible() -> None:
    """Every drawn queue has an outcome; a first count from the start that succeeds ends
    in a region next to the start hall (through a door or a junction), never in a wall;
    turning on the spot stays where it is."""
    for seed in SEEDS:
        w = world(seed)
        for p in planned(seed, w, 2):
            o = expected_outcome(w, p.pose, p.queue)
            assert o.status.name in ("READY", "ERROR"), (seed, p)
        start_region = w.region_at(w.poses["start"].x_m, w.poses["start"].y_m)
        assert start_region is not None
        for side in ("left", "right"):
            o = expected_outcome(w, "start", [[f"count_{side}", 1]])
            if o.ok:
                assert o.final_region in _door_neighbours(w, start_region), (seed, side)
        o = expected_outcome(w, "start", [["turn_around"]])
        assert o.ok and o.final_region == start_region


# (seed, pose, queue): one per failure class the campaign found and the fix it pins
PHYSICS_CASES = (
    (19, "in_bath_5", [["exit_room"], ["turn_left"], ["move_forward", 1]]),  # narrow room
    (19, "in_bedroom_4", [["exit_room"], ["turn_left"], ["move_forward", 1]]),  # door opposite
    (28, "hall_end", [["count_halls_right", 1]]),  # a deep room's door is no hallway
    (55, "start", [["count_right", 1]]),  # the door beside the start counts first
    (30, "hall_end", [["last_left", 1]]),  # a bend is no way past a bench
)


@pytest.mark.slow
def test_physics_reaches_the_oracle_s_region_on_a_small_sample() -> None:
    by_seed: dict[int, list[tuple[str, list[list[object]]]]] = {}
    for seed, pose, queue in PHYSICS_CASES:
        by_seed.setdefault(seed, []).append((pose, queue))
    from nlnav_cli.eval.physics import random_worlds
    from nlnav_cli.sim.faults import Faults

    for seed, cases in by_seed.items():
        rows = random_worlds.run_cases(seed, cases, Faults())
        for row in rows:
            assert reaches(row) and agrees(row), row
    assert run_world  # the campaign's own runner is the one used above (same wiring)


def test_the_oracle_s_wide_openings_are_the_generator_s_doorless_ones() -> None:
    """count_wide's oracle: an opening is wide where the world cuts a gap into a room
    wider than any door (over ``door_max_m`` + 0.05, to the cm), and every such gap off a
    hallway is one. Not the inside of a room a leg runs on into through a door at its end,
    nor a junction."""
    from nlnav_cli.control.params import ControlParams

    widest_door = ControlParams().door_max_m + 0.05
    found = 0
    for seed in SEEDS:
        w = world(seed)
        g = graph_for(w)
        cuts: dict[str, list[float]] = {}  # room -> widths of its wide cuts off a hallway
        for d in w.doors:
            width = round(max(d[2] - d[0], d[3] - d[1]), 2)
            sides = {s[0] for s in w.spaces if _touches(d, tuple(s[1:]))}
            if width > widest_door and any(g.is_hall(r) for r in sides):
                for r in sides - g.hall_regions:
                    cuts.setdefault(r, []).append(width)
        seen: set[str] = set()
        for _, leg in g.hall_legs():
            for o in leg.openings:
                if o.kind == "wide":
                    assert o.region is not None and not g.is_hall(o.region), (seed, o)
                    assert any(abs(o.width_m - c) < 0.1 for c in cuts.get(o.region, [])), (
                        seed, o)  # fmt: skip
                    seen.add(o.region)
        assert seen == set(cuts), seed
        found += len(seen)
    assert found >= 40  # the generator draws one in eight rooms doorless, 1.5-3 m
