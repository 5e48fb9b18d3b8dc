"""The route graph derived from world files: legs, openings by side and kind, ends, rooms.

Positions are checked in world metres with a tolerance of one raster cell and a
sweep (the counter confirms an opening two lidar sweeps in, 5 cm apart).
"""

from __future__ import annotations

from pathlib import Path

import pytest

from nlnav_cli.eval.graph.route_graph import KINDS, Leg, Opening, RouteGraph, graph_for
from nlnav_cli.sim.world import shipped_worlds

WORLDS = Path(__file__).parent / "worlds"
TOL_M = 0.06


def _y(g: RouteGraph, leg: Leg, u: float) -> float:
    return g.floor.view(leg.h).to_world(u, leg.line_m)[1]


def _x(g: RouteGraph, leg: Leg, u: float) -> float:
    return g.floor.view(leg.h).to_world(u, leg.line_m)[0]


def _sig(ops: list[Opening]) -> list[tuple[str, str | None]]:
    return [(o.kind, o.region) for o in ops]


def test_house_hallways_and_rooms() -> None:
    g = graph_for("house")
    assert g.hall_regions == {"entrance", "hall1", "hall2"}
    rooms = g.rooms()
    assert set(rooms) == {"A", "B", "C"}
    for exits in rooms.values():
        assert len(exits) == 1 and exits[0][0] == "door"
        assert exits[0][1] == pytest.approx(0.9, abs=0.01)


def test_house_hall1_northwards_doors_left_hall2_right_and_a_junction_at_the_end() -> None:
    g = graph_for("house")
    leg = g.leg(0.6, 0.6, 1)
    assert _x(g, leg, leg.start_m) == pytest.approx(0.6, abs=0.01)  # the hall's middle
    left, right = leg.side("left"), leg.side("right")
    assert _sig(left) == [("door", "A"), ("door", "B")]
    assert _y(g, leg, left[0].near_m) == pytest.approx(2.6, abs=TOL_M)
    assert _y(g, leg, left[0].far_m) == pytest.approx(3.5, abs=TOL_M)
    assert _y(g, leg, left[1].near_m) == pytest.approx(6.6, abs=TOL_M)
    assert _sig(right) == [("hall", "hall2")]
    assert _y(g, leg, right[0].near_m) == pytest.approx(6.5, abs=TOL_M)
    assert _y(g, leg, right[0].far_m) == pytest.approx(7.7, abs=TOL_M)
    assert right[0].at_end and not left[1].at_end
    assert _y(g, leg, leg.end_m) == pytest.approx(7.7, abs=0.03)
    assert leg.end == "junction"  # B's door on the left, hall2 on the right
    for o in left + right:
        assert o.wall_m == pytest.approx(0.6, abs=0.03)


def test_house_hall2_bends_and_a_doorway_ends_it_westwards() -> None:
    g = graph_for("house")
    east = g.leg(2.0, 7.1, 0)
    assert east.end == "bend_right" and not east.openings[:-1]
    assert _x(g, east, east.end_m) == pytest.approx(8.0, abs=0.03)
    west = g.leg(7.4, 7.1, 2)
    assert west.end == "door"  # B's door straight across hall1
    assert _x(g, west, west.end_m) == pytest.approx(0.0, abs=0.03)
    assert _sig(west.side("left")) == [("hall", "hall1")]
    south_leg = g.leg(7.4, 6.0, 3)
    assert south_leg.end == "dead_end" and _sig(south_leg.side("left")) == [("door", "C")]


def test_office_corridor_five_doors_each_side_and_a_t() -> None:
    g = graph_for("office")
    leg = g.leg(0.75, 0.6, 1)
    left, right = leg.side("left"), leg.side("right")
    assert _sig(left) == [("door", f"L{i}") for i in range(1, 6)] + [("hall", "north_hall")]
    assert _sig(right) == [("door", f"R{i}") for i in range(1, 6)] + [("hall", "north_hall")]
    nears = [_y(g, leg, o.near_m) for o in left[:5]]
    assert nears == pytest.approx([2.55, 6.05, 9.55, 13.05, 16.55], abs=TOL_M)
    assert leg.end == "T"


def test_a_four_way_crossing_is_mid_leg_and_the_leg_goes_on() -> None:
    g = graph_for(str(WORLDS / "cross.world"))
    leg = g.leg(0.7, 0.5, 1)
    assert _sig(leg.side("left")) == [("door", "r1"), ("hall", "west")]
    assert _sig(leg.side("right")) == [("door", "r2"), ("hall", "east")]
    west, east = leg.side("left")[1], leg.side("right")[1]
    assert _y(g, leg, west.near_m) == pytest.approx(6.0, abs=TOL_M)
    assert _y(g, leg, east.far_m) == pytest.approx(7.4, abs=TOL_M)
    assert not west.at_end and leg.end == "dead_end"
    assert _y(g, leg, leg.end_m) == pytest.approx(13.0, abs=0.03)


def test_a_t_junction_and_a_door_off_its_arm() -> None:
    g = graph_for(str(WORLDS / "tee.world"))
    stem = g.leg(0.6, 0.5, 1)
    assert stem.end == "T" and _sig(stem.openings) == [("hall", "bar"), ("hall", "bar")]
    arm = g.leg(-4.8, 6.6, 0)
    assert _sig(arm.side("left")) == [("door", "den")]
    assert _sig(arm.side("right")) == [("hall", "stem")]


def test_an_l_bend_a_room_with_two_doors_and_a_wide_opening() -> None:
    g = graph_for(str(WORLDS / "ell.world"))
    leg = g.leg(0.5, 0.4, 1)
    assert _x(g, leg, leg.start_m) == pytest.approx(0.5, abs=0.01)  # a 1.0 m hall's middle
    assert _sig(leg.side("left")) == [("door", "study"), ("door", "study")]
    assert _sig(leg.side("right")) == [("wide", "lounge"), ("hall", "hall")]
    wide = leg.side("right")[0]
    assert wide.width_m == pytest.approx(2.0, abs=TOL_M)
    assert leg.end == "bend_right"
    rooms = g.rooms()
    assert [k for k, _ in rooms["study"]] == ["door", "door"]
    assert rooms["lounge"] == [("wide", pytest.approx(2.0, abs=0.01))]


@pytest.mark.parametrize(
    "world",
    [*shipped_worlds(), *(str(p) for p in sorted(WORLDS.glob("*.world")))],
)
def test_every_leg_of_every_world_is_well_formed(world: str) -> None:
    g = graph_for(world)
    legs = g.hall_legs()
    assert legs
    for _, leg in legs:
        nears = [o.near_m for o in leg.openings]
        assert nears == sorted(nears)
        assert leg.end in {"dead_end", "bend_left", "bend_right", "T", "junction", "door"}
        for o in leg.openings:
            assert o.kind in KINDS and o.side in ("left", "right")
            assert o.width_m >= g.params.min_opening_m
            assert leg.start_m - 0.61 <= o.near_m < o.far_m <= leg.lane_end_m + 0.03


def test_what_turning_into_each_opening_leads_to() -> None:
    from nlnav_cli.eval.graph.symbolic import turn_into

    g = graph_for("house")
    leg = g.leg(0.6, 0.6, 1)
    to_hall2 = turn_into(g, leg, leg.side("right")[0])
    assert to_hall2.region == "hall2"
    assert to_hall2.pose.yaw_rad == pytest.approx(0.0, abs=1e-9)  # facing east
    assert to_hall2.leg.end == "bend_right"  # hall2's east arm bends south
    to_b = turn_into(g, leg, leg.side("left")[1])
    assert to_b.region == "B" and to_b.pose.x_m == pytest.approx(-0.75, abs=0.03)
