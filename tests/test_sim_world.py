"""World files: parsing, every error naming file and line, and the walls built from free space."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from nlnav_cli.sim.world import WorldError, load_world, parse_world

GOOD = """\
# a flat
name flat
space hall 0 0 1.2 4
space kitchen -3 0.5 -0.1 3.5
door -0.1 1.5 0 2.4
pose start 0.6 0.5 90
pose sink -2 2 180
box -2.5 3.0 0.5
"""


def _in_wall(world, x: float, y: float) -> bool:
    return any(x0 < x < x1 and y0 < y < y1 for x0, y0, x1, y1 in world.wall_boxes)


def test_house_geometry_as_issue_2_says() -> None:
    w = load_world("house")
    assert w.name == "house"
    assert w.regions == ("entrance", "hall1", "A", "B", "hall2", "C")
    assert (w.poses["start"].x_m, w.poses["start"].y_m) == (0.6, 0.6)
    assert w.poses["start"].yaw_rad == pytest.approx(math.pi / 2)
    assert w.poses["in_B"].yaw_rad == pytest.approx(math.pi)
    assert w.poses["in_C"].yaw_rad == pytest.approx(0.0)
    cases = {
        (0.6, 0.6): "entrance",
        (0.6, 4.0): "hall1",
        (-2.0, 3.0): "A",
        (-1.2, 7.05): "B",
        (4.0, 7.0): "hall2",
        (7.4, 2.5): "hall2",
        (9.2, 3.45): "C",
        (-0.05, 3.0): None,  # in A's door
        (8.05, 3.45): None,  # in C's door
        (-0.05, 4.0): None,  # inside the wall between hall1 and A
        (20.0, 20.0): None,
    }
    for (x, y), region in cases.items():
        assert w.region_at(x, y) == region, (x, y)
    np.testing.assert_allclose(w.bounds, (-3.7, -0.1, 11.6, 8.7), atol=1e-9)


def test_office_geometry_as_issue_2_says() -> None:
    w = load_world("office")
    assert w.regions == (
        "corridor",
        *(f"L{k}" for k in range(1, 6)),
        *(f"R{k}" for k in range(1, 6)),
        "north_hall",
    )
    assert len(w.doors) == 10
    for y in (3.0, 6.5, 10.0, 13.5, 17.0):
        assert not _in_wall(w, -0.05, y) and _in_wall(w, -0.05, y + 0.5)
        assert w.region_at(-1.0, y) is not None and w.region_at(-1.0, y).startswith("L")
    for y in (4.5, 8.0, 11.5, 15.0, 18.3):
        assert not _in_wall(w, 1.55, y) and _in_wall(w, 1.55, y + 0.5)
    assert w.region_at(0.75, 20.5) == "north_hall"
    assert w.region_at(0.75, 19.9) == "corridor"


@pytest.mark.parametrize("name", ["house", "office"])
def test_doors_open_walls_closed(name: str) -> None:
    """Every door's middle is clear of wall; just outside every other stretch of a space's
    edge there is wall or more free space, never a gap to the outside."""
    w = load_world(name)
    free = w.free_rects()

    def is_free(x: float, y: float) -> bool:
        return any(r[0] < x < r[2] and r[1] < y < r[3] for r in free)

    for x0, y0, x1, y1 in w.doors:
        xs = np.linspace(x0 + 0.01, x1 - 0.01, 5)
        ys = np.linspace(y0 + 0.01, y1 - 0.01, 5)
        assert not any(_in_wall(w, x, y) for x in xs for y in ys)
    for _, x0, y0, x1, y1 in w.spaces:
        for t in np.linspace(0.02, 0.98, 40):
            x, y = x0 + t * (x1 - x0), y0 + t * (y1 - y0)
            for px, py in ((x, y0 - 0.05), (x, y1 + 0.05), (x0 - 0.05, y), (x1 + 0.05, y)):
                assert _in_wall(w, px, py) or is_free(px, py), (px, py)


def test_house_walls_where_the_thesis_map_has_them() -> None:
    w = load_world("house")
    assert _in_wall(w, 0.6, 7.75)  # hall1's north end
    assert _in_wall(w, 7.4, 1.95)  # the south leg's dead end
    assert not _in_wall(w, 1.2, 7.0)  # hall1 open to hall2
    assert _in_wall(w, -0.05, 5.05)  # between A and B at hall1's wall
    assert _in_wall(w, -2.0, 5.05)  # the wall A and B share
    assert _in_wall(w, 8.05, 4.5) and not _in_wall(w, 8.05, 3.45)  # C's door


def test_custom_world_from_a_file(tmp_path: Path) -> None:
    path = tmp_path / "flat.world"
    path.write_text(GOOD)
    w = load_world(path)
    assert w.name == "flat" and w.path == path
    assert w.regions == ("hall", "kitchen")
    assert w.region_at(-2, 2) == "kitchen"
    assert [(f.kind, f.x_m, f.y_m, f.size_m) for f in w.furniture] == [("box", -2.5, 3.0, 0.5)]
    assert not _in_wall(w, -0.05, 2.0) and _in_wall(w, -0.05, 3.0)
    assert load_world(str(path)).regions == w.regions


@pytest.mark.parametrize(
    ("line", "lineno", "words"),
    [
        ("space hall 0 0 1.2", 3, "takes 5 values"),
        ("space hall 0 0 1.2 4x", 3, "'4x' is not a number"),
        ("space hall 0 0 nan 4", 3, "'nan' is not a number"),
        ("space hall 1 0 0 4", 3, "x1 > x0"),
        ("wall 0 0 1 1", 3, "'wall' is not a world keyword"),
        ("space kitchen 0.5 0.5 2 2", 3, "overlaps the 'hall' space on line 2"),
        ("door 5 5 5.1 6", 3, "does not join two spaces"),
        ("pose start 1 1 0", 4, "already named on line 3"),
        ("pose far 9 9 0", 3, "pose 'far' is not inside a space"),
        ("box 9 9 0.5", 3, "not inside a space"),
        ("cylinder 0.6 2 7", 3, "not between 0.05 and 3"),
        ("pose p 1 1", 3, "takes 4 values"),
        ("name", 3, "takes 1 values"),
    ],
)
def test_errors_name_file_and_line(tmp_path: Path, line: str, lineno: int, words: str) -> None:
    text = f"name t\nspace hall 0 0 1.2 4\n{line}\npose start 0.6 0.5 90\n"
    path = tmp_path / "bad.world"
    path.write_text(text)
    with pytest.raises(WorldError) as err:
        load_world(path)
    msg = str(err.value)
    assert msg.startswith(f"{path}, line {lineno}: "), msg
    assert words in msg
    assert err.value.line == lineno and err.value.path == str(path)


def test_missing_start_and_empty_world_name_the_file(tmp_path: Path) -> None:
    with pytest.raises(WorldError, match=r"x\.world: the world has no 'pose start"):
        parse_world("space hall 0 0 1 1\n", tmp_path / "x.world")
    with pytest.raises(WorldError, match=r"y\.world: the world has no 'space' lines"):
        parse_world("# nothing\n\n", tmp_path / "y.world")


def test_unknown_world_and_unreadable_files(tmp_path: Path) -> None:
    with pytest.raises(WorldError, match=r"There is no world called 'castle'.*house.*office"):
        load_world("castle")
    with pytest.raises(WorldError, match="There is no world called"):
        load_world(tmp_path / "missing.world")
    with pytest.raises(WorldError, match="is a folder"):
        load_world(tmp_path)
    binary = tmp_path / "bin.world"
    binary.write_bytes(b"\xff\xfe\x00garbage")
    with pytest.raises(WorldError, match="could not read the world file"):
        load_world(binary)


def test_byte_order_mark_and_crlf_are_fine(tmp_path: Path) -> None:
    path = tmp_path / "win.world"
    path.write_bytes(b"\xef\xbb\xbf" + GOOD.replace("\n", "\r\n").encode())
    assert load_world(path).regions == ("hall", "kitchen")


def test_a_world_too_big_to_build_is_refused(tmp_path: Path) -> None:
    text = "space a 0 0 1 1\nspace b 150 0 151 1\npose start 0.5 0.5 0\n"
    with pytest.raises(WorldError, match=r"big\.world: the world is 151 x 1 m"):
        parse_world(text, tmp_path / "big.world")


_WORDS = st.sampled_from(
    ["space", "door", "pose", "box", "cylinder", "name", "start", "hall", "#", "x", "-1", "1e9"]
)
_NUMBERS = st.one_of(st.floats(-5, 5), st.floats(allow_nan=True)).map(lambda v: f"{v:.2f}")
_LINE = st.lists(st.one_of(_WORDS, _NUMBERS, st.text(max_size=6)), max_size=7).map(" ".join)


@settings(max_examples=60, deadline=None)
@given(st.lists(_LINE, max_size=12))
def test_any_text_loads_or_names_its_line(lines: list[str]) -> None:
    """Hostile or random world files never crash the loader: a World or a WorldError."""
    text = "\n".join(["space hall 0 0 1.2 4", "pose start 0.6 0.6 90", *lines])
    try:
        world = parse_world(text, "fuzz.world")
    except WorldError as err:
        assert str(err).startswith("fuzz.world")
    else:
        assert world.wall_boxes and "start" in world.poses


def test_odd_world_names() -> None:
    assert load_world("house.world").name == "house"
    for bad in ("", "   ", "a\x00b", "x" * 5000, "../house"):
        with pytest.raises(WorldError, match="There is no world called"):
            load_world(bad)
