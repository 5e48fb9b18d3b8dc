"""Small worlds drawn for the controller's failure classes of issue 10 (worlds/README.md format).

Each is a few spaces, so a physics run in it takes seconds. Regions are for the
checks only; the controller sees the lidar and odometry, as always.
"""

from __future__ import annotations

from nlnav_cli.sim.world import World, parse_world

# A hall running north with, on the right, two rooms, a side corridor between them, a third
# room; on the left one room. "The third door on the right" is R3, "the first corridor on
# the right" is side, the plain third right is R2.
DOORS_AND_HALLS = """
name doors_and_halls
space hall 0 0 1.2 12
space R1 1.3 1.6 4.3 4.4
space side 1.2 5.0 7.0 6.2
space R2 1.3 6.8 4.3 9.0
space R3 1.3 9.1 4.3 11.9
space W -3.0 3.0 -0.1 6.0
door 1.2 2.3 1.3 3.2
door 1.2 7.4 1.3 8.3
door 1.2 10.2 1.3 11.1
door -0.1 4.0 0 4.9
pose start 0.6 0.5 90
"""

# An L-shaped hall (north, then east at its end) with a room door on the east leg's north
# wall right after the bend, and a dead end.
L_BEND = """
name l_bend
space hall 0 0 1.2 6.0
space hall 1.2 4.8 8.0 6.0
space N 1.3 6.1 4.0 8.5
door 1.6 6.0 2.5 6.1
pose start 0.6 0.5 90
"""

# A 4-way crossing of two 1.2 m halls.
CROSSING = """
name crossing
space south 0 0 1.2 4.0
space junction 0 4.0 1.2 5.2
space north 0 5.2 1.2 10.0
space west -4.0 4.0 0 5.2
space east 1.2 4.0 5.2 5.2
pose start 0.6 0.5 90
"""


def world(text: str) -> World:
    return parse_world(text, f"<{text.split()[1]}>")

# A room off a 1.0 m hall, with a 1.0 m corridor going on east opposite its door.
NARROW = """
name narrow
space hall 0 -3.0 1.0 6.0
space R -3.1 0 -0.1 3.0
space corr 1.0 1.0 5.0 2.0
door -0.1 1.0 0 1.9
pose start -1.5 1.45 0
pose facing_away -1.5 2.2 180
"""

# A room left through a 2 m doorless opening onto a hall, with a plain door room beyond.
WIDE = """
name wide
space hall 0 0 1.2 9.0
space R -3.1 2.0 -0.1 5.5
space S -3.1 5.6 -0.1 8.6
door -0.1 2.5 0 4.5
door -0.1 6.5 0 7.4
pose start 0.6 0.5 90
pose in_R -1.8 3.2 180
"""

# A 1.4 m hall with a bench (a 0.6 m box) against its east wall, half across the way,
# and two rooms on the west.
BENCH = """
name bench
space hall 0 0 1.4 10.0
space L1 -3.1 1.5 -0.1 4.5
space L2 -3.1 6.0 -0.1 9.0
door -0.1 2.5 0 3.4
door -0.1 7.0 0 7.9
box 1.1 5.0 0.6
pose start 0.7 0.5 90
"""

# A 4-way crossing of two 1.8 m halls with a door on the left 0.2 m past its far corner
# (cross_junction stops beside it: too little wall runs on behind the robot to read), a
# second one on the left further on, and one on the right 1.8 m past the corner.
CROSSING_DOORS = """
name crossing_doors
space south 0 0 1.8 4.0
space junction 0 4.0 1.8 5.8
space north 0 5.8 1.8 12.0
space west -4.0 4.0 0 5.8
space east 1.8 4.0 5.8 5.8
space NW -3.1 5.9 -0.1 8.4
space NW2 -3.1 8.5 -0.1 11.9
space NE 1.9 5.9 4.9 9.5
door -0.1 6.0 0 6.9
door -0.1 9.0 0 9.9
door 1.8 7.6 1.9 8.5
pose start 0.9 0.5 90
"""
