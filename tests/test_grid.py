"""Occupancy grid: rasterising worlds and ROS map_server IO (good and malformed files)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from homebot.errors import InputError
from homebot.maps.grid import OccupancyGrid, door_opening, load_map, rasterise, save_map
from homebot.world.model import (
    Category,
    CategoryTree,
    Door,
    DoorState,
    Location,
    Person,
    Pose,
    Rect,
    Room,
    World,
)


def kejia_world() -> World:
    """kejia_home from the loader when it exists, else a hand-built copy of its layout."""
    try:
        from homebot.world.io import load_world  # type: ignore[import-not-found]

        return load_world("kejia_home")  # type: ignore[no-any-return]
    except Exception:  # noqa: BLE001 - the loader may not have landed yet
        return kejia_like_world()


def kejia_like_world() -> World:
    """The layout of kejia_home (rooms, 7 doors, furniture, jamie) built by hand."""
    rooms = (
        Room("kitchen", Rect(-8.5, -1.3, -5.5, 4.35)),
        Room("living_room", Rect(-5.5, -1.3, 0.0, 4.35)),
        Room("corridor1", Rect(0.0, -4.0, 1.5, 4.35)),
        Room("study", Rect(1.5, 0.5, 5.5, 4.35)),
        Room("bedroom", Rect(1.5, -4.0, 5.5, 0.5)),
        Room("dining_room", Rect(-5.5, -4.0, 0.0, -1.3)),
        Room("bathroom", Rect(-8.5, -4.0, -5.5, -1.3)),
    )
    doors = (
        Door("study_corridor1", Rect(1.45, 2.0, 1.55, 3.2), ("study", "corridor1")),
        Door("bedroom_corridor1", Rect(1.45, -2.6, 1.55, -1.4), ("bedroom", "corridor1")),
        Door("living_room_corridor1", Rect(-0.05, 1.5, 0.05, 2.7), ("living_room", "corridor1")),
        Door("dining_room_corridor1", Rect(-0.05, -3.2, 0.05, -2.0), ("dining_room", "corridor1")),
        Door("living_room_kitchen", Rect(-5.55, 1.0, -5.45, 2.2), ("living_room", "kitchen")),
        Door("dining_living", Rect(-3.5, -1.35, -2.3, -1.25), ("dining_room", "living_room")),
        Door("bathroom_dining_room", Rect(-5.55, -3.2, -5.45, -2.0), ("bathroom", "dining_room")),
    )
    L = Location
    locations = (
        L("kitchen_table", "table", "kitchen", Rect(-7.6, 0.8, -6.4, 1.6), 0.75),
        L("cupboard", "cupboard", "kitchen", Rect(-8.4, 3.6, -7.2, 4.25), 1.0),
        L("refrigerator", "refrigerator", "kitchen", Rect(-6.3, 3.6, -5.6, 4.25), 1.8),
        L("sofa", "sofa", "living_room", Rect(-4.5, 3.4, -2.5, 4.25), 0.45),
        L("tea_table", "table", "living_room", Rect(-4.0, 2.0, -3.0, 2.6), 0.45),
        L("tv_cabinet", "cabinet", "living_room", Rect(-4.5, -1.2, -2.5, -0.8), 0.5),
        L("desk", "table", "study", Rect(4.3, 3.2, 5.4, 4.25), 0.75),
        L("bookshelf", "shelf", "study", Rect(5.1, 0.8, 5.45, 2.4), 1.8),
        L("bed", "bed", "bedroom", Rect(3.5, -3.9, 5.4, -1.8), 0.5),
        L("wardrobe", "wardrobe", "bedroom", Rect(1.6, -3.9, 2.6, -3.3), 2.0),
        L("dining_table", "table", "dining_room", Rect(-3.2, -3.2, -1.8, -2.4), 0.75),
        L("bathtub", "bathtub", "bathroom", Rect(-8.4, -3.9, -7.0, -3.1), 0.5),
    )
    people = (Person("jamie", "study", Pose(4.3, 1.5, np.pi)),)
    cats = CategoryTree((Category("object", None),))
    return World("kejia_like", rooms, doors, locations, (), people, "study", Pose(2.5, 3.6), cats)


def box_world(door_state: DoorState = DoorState.OPEN) -> World:
    """Two 2 × 2 rooms side by side with a 1 m door between them."""
    rooms = (Room("a", Rect(0, 0, 2, 2)), Room("b", Rect(2, 0, 4, 2)))
    doors = (Door("a_b", Rect(1.95, 0.5, 2.05, 1.5), ("a", "b"), door_state),)
    locs = (Location("table", "table", "b", Rect(3.0, 1.5, 3.8, 1.9), 0.7),)
    cats = CategoryTree((Category("object", None),))
    return World("box", rooms, doors, locs, (), (), "a", Pose(1, 1), cats)


# ---- grid geometry ----------------------------------------------------------


def test_cell_round_trip_and_row_zero_is_lowest_y() -> None:
    g = OccupancyGrid(np.zeros((10, 20), bool), 0.1, (-1.0, -0.5, 0.0))
    assert g.rows == 10 and g.cols == 20
    assert g.world_to_cell(-0.95, -0.45) == (0, 0)
    assert g.world_to_cell(0.93, 0.44) == (9, 19)
    assert g.cell_to_world(9, 19) == pytest.approx((0.95, 0.45))
    assert g.bounds == Rect(-1.0, -0.5, 1.0, 0.5)
    rows, cols = g.world_to_cells(np.array([-0.95, 0.93]), np.array([-0.45, 0.44]))
    assert rows.tolist() == [0, 9] and cols.tolist() == [0, 19]


def test_rotated_origin_maps_cells_consistently() -> None:
    g = OccupancyGrid(np.zeros((5, 5), bool), 0.2, (1.0, 2.0, np.pi / 2))
    x, y = g.cell_to_world(1, 3)
    assert g.world_to_cell(x, y) == (1, 3)
    # with yaw 90°, the grid's x axis points along map +y
    assert g.cell_to_world(0, 0) == pytest.approx((0.9, 2.1))


def test_arrays_are_copied_and_read_only() -> None:
    src = np.zeros((3, 3), bool)
    g = OccupancyGrid(src, 0.1)
    src[0, 0] = True
    assert not g.occupied[0, 0]
    with pytest.raises(ValueError):
        g.occupied[0, 0] = True


def test_bad_grid_arguments_raise_input_error() -> None:
    with pytest.raises(InputError, match="resolution"):
        OccupancyGrid(np.zeros((3, 3), bool), 0.0)
    with pytest.raises(InputError, match="unknown"):
        OccupancyGrid(np.zeros((3, 3), bool), 0.1, unknown=np.zeros((2, 2), bool))


# ---- rasterising --------------------------------------------------------


def test_rasterise_walls_doors_furniture_outside() -> None:
    g = rasterise(box_world(), 0.05)
    occ = g.occupied
    assert not occ[g.world_to_cell(1.0, 1.0)]  # room a interior
    assert not occ[g.world_to_cell(2.0, 1.0)]  # door opening across the shared wall
    assert occ[g.world_to_cell(2.0, 0.2)]  # shared wall beside the door
    assert occ[g.world_to_cell(0.0, 1.0)]  # outer wall
    assert occ[g.world_to_cell(-0.12, 1.0)]  # outside every room
    assert occ[g.world_to_cell(3.4, 1.7)]  # the table
    assert not rasterise(box_world(), include_furniture=False).occupied[g.world_to_cell(3.4, 1.7)]
    # walls are wall_thickness thick (2 cells at 0.05)
    r, _ = g.world_to_cell(1.0, 0.0)
    col = g.world_to_cell(1.0, 0.0)[1]
    assert occ[r - 1 : r + 1, col].all() and not occ[r + 1, col]


def test_closed_and_locked_doors_are_occupied() -> None:
    for state in (DoorState.CLOSED, DoorState.LOCKED):
        g = rasterise(box_world(state), 0.05)
        assert g.occupied[g.world_to_cell(2.0, 1.0)]
        assert not g.occupied[g.world_to_cell(1.9, 1.0)]  # the leaf is only as thick as the wall


def test_door_opening_grows_across_the_wall() -> None:
    d = Door("d", Rect(1.99, 0.5, 2.01, 1.5), ("a", "b"))
    r = door_opening(d, 0.1)
    assert r.y1 == 0.5 and r.y2 == 1.5 and r.x1 < 1.95 and r.x2 > 2.05


def test_coarse_resolution_walls_have_no_gaps() -> None:
    g = rasterise(box_world(DoorState.CLOSED), 0.13)
    # a flood fill from room a must not reach room b through the closed door
    from scipy import ndimage

    labels, _ = ndimage.label(~g.occupied)
    assert labels[g.world_to_cell(1.0, 1.0)] != labels[g.world_to_cell(3.0, 1.0)]


def test_rasterise_kejia_rooms_connected_through_doors() -> None:
    from scipy import ndimage

    w = kejia_world()
    g = rasterise(w)
    labels, _ = ndimage.label(~g.occupied)
    start = labels[g.world_to_cell(w.robot_pose.x, w.robot_pose.y)]
    assert start != 0
    for room in w.rooms:
        cx, cy = room.rect.center
        # find a free cell near the centre (the centre may be furniture)
        rs, cs = g.rect_slices(room.rect)
        free = ~g.occupied[rs, cs]
        assert free.any(), room.name
        assert (labels[rs, cs][free] == start).any(), room.name


# ---- map_server IO ------------------------------------------------------


def test_save_load_round_trip(tmp_path: Path) -> None:
    occ = np.zeros((4, 6), bool)
    occ[0, 0] = True  # lowest y, lowest x
    unk = np.zeros((4, 6), bool)
    unk[3, 5] = True
    g = OccupancyGrid(occ, 0.05, (-1.0, 2.0, 0.0), unk)
    save_map(g, tmp_path / "m.yaml")
    assert (tmp_path / "m.pgm").exists()
    raw = (tmp_path / "m.pgm").read_bytes()
    assert raw.startswith(b"P5")
    assert raw[-6] == 0  # the bottom-left pixel of the image is cell (0, 0)
    h = load_map(tmp_path / "m.yaml")
    assert np.array_equal(h.occupied, occ)
    assert h.unknown is not None and np.array_equal(h.unknown, unk)
    assert h.resolution == 0.05 and h.origin == (-1.0, 2.0, 0.0)
    assert not list(tmp_path.glob("*.tmp"))


def test_rasterised_world_round_trip(tmp_path: Path) -> None:
    g = rasterise(kejia_world())
    save_map(g, tmp_path / "home.yaml")
    h = load_map(tmp_path / "home.yaml")
    assert np.array_equal(h.occupied, g.occupied) and h.unknown is None
    assert h.origin == pytest.approx(g.origin)


def _write(tmp: Path, yaml_text: str, pgm: bytes | None = None, name: str = "m.pgm") -> Path:
    (tmp / "m.yaml").write_text(yaml_text)
    if pgm is not None:
        (tmp / name).write_bytes(pgm)
    return tmp / "m.yaml"


GOOD_YAML = "image: m.pgm\nresolution: 0.1\norigin: [0.0, 0.0, 0.0]\n"


def test_p2_negate_and_thresholds(tmp_path: Path) -> None:
    # 2 x 3 ASCII PGM, maxval 100: 0 = black, 100 = white, 50 = grey
    pgm = b"P2\n# a comment\n3 2\n100\n0 50 100\n100 100 0\n"
    g = load_map(_write(tmp_path, GOOD_YAML, pgm))
    # image top row is the highest y → grid row 1
    assert g.occupied.tolist() == [[False, False, True], [True, False, False]]
    assert g.unknown is not None and g.unknown.tolist() == [[False] * 3, [False, True, False]]
    neg = load_map(_write(tmp_path, GOOD_YAML + "negate: 1\n", pgm))
    assert neg.occupied.tolist() == [[True, True, False], [False, False, True]]
    loose = load_map(_write(tmp_path, GOOD_YAML + "occupied_thresh: 0.4\n", pgm))
    assert loose.occupied[1, 1]  # grey counts as occupied with a low threshold


def test_png_image_loads(tmp_path: Path) -> None:
    from PIL import Image

    Image.fromarray(np.array([[0, 254], [254, 254]], dtype=np.uint8)).save(tmp_path / "m.png")
    g = load_map(_write(tmp_path, GOOD_YAML.replace("m.pgm", "m.png")))
    assert g.occupied.tolist() == [[False, False], [True, False]]


@pytest.mark.parametrize(
    ("yaml_text", "pgm", "match"),
    [
        ("image: m.pgm\nresolution: [0.1\n", None, r"m\.yaml:\d+: malformed YAML"),
        ("- just\n- a list\n", None, "expected a mapping"),
        ("resolution: 0.1\norigin: [0, 0, 0]\n", None, "m.yaml: image: missing field"),
        ("image: m.pgm\norigin: [0, 0, 0]\n", None, "m.yaml: resolution: missing field"),
        ("image: m.pgm\nresolution: 0.1\n", None, "m.yaml: origin: missing field"),
        ("image: m.pgm\nresolution: -1\norigin: [0, 0, 0]\n", None, "resolution: must be positive"),
        ("image: m.pgm\nresolution: fine\norigin: [0, 0, 0]\n", None, "resolution: expected a num"),
        ("image: m.pgm\nresolution: 0.1\norigin: [0, 0, 0, 0]\n", None, "origin: expected"),
        ("image: m.pgm\nresolution: 0.1\norigin: [0, a, 0]\n", None, r"origin\[1\]"),
        (GOOD_YAML + "negate: 2\n", None, "negate"),
        (GOOD_YAML + "free_thresh: 0.9\n", None, "free_thresh"),
        (GOOD_YAML + "mode: fancy\n", None, "mode: unknown mode"),
        (GOOD_YAML, None, r"m\.pgm: map image not found"),
        (GOOD_YAML, b"P6\n2 2\n255\n\x00\x00\x00\x00", r"m\.pgm: header: bad magic"),
        (GOOD_YAML, b"P5\n2 2\n255\n\x00\x00\x00", r"m\.pgm: data: truncated"),
        (GOOD_YAML, b"P5\n2 2\n255\n\x00\x00\x00\x00\x00", "size mismatch"),
        (GOOD_YAML, b"P5\n2\n", "truncated header: expected height"),
        (GOOD_YAML, b"P5\n2 2 0\n", "bad maxval"),
        (GOOD_YAML, b"P2\n2 2\n255\n0 0 0\n", "found 3"),
        (GOOD_YAML, b"P2\n2 1\n10\n0 11\n", "above maxval"),
    ],
)
def test_malformed_map_files(tmp_path: Path, yaml_text: str, pgm: bytes | None, match: str) -> None:
    with pytest.raises(InputError, match=match):
        load_map(_write(tmp_path, yaml_text, pgm))


def test_missing_yaml_names_the_file(tmp_path: Path) -> None:
    with pytest.raises(InputError, match="nope.yaml: map file not found"):
        load_map(tmp_path / "nope.yaml")


def test_jamie_is_not_in_the_static_grid() -> None:
    w = kejia_world()
    g = rasterise(w)
    p = w.person("jamie").pose
    assert not g.occupied[g.world_to_cell(p.x, p.y)]


def test_rasterise_remembers_worlds_by_value() -> None:
    from homebot.maps.grid import draw_grid
    from homebot.world.io import load_world
    from homebot.world.model import DoorState as _DS

    a, b = load_world("kejia_home"), load_world("kejia_home")
    assert a is not b and a == b
    ga = rasterise(a, 0.05)
    assert rasterise(b, 0.05) is ga  # an equal world from another load hits the cache
    np.testing.assert_array_equal(ga.occupied, draw_grid(a, 0.05).occupied)
    closed = a.with_door_state("study_corridor1", _DS.CLOSED)
    gc = rasterise(closed, 0.05)
    assert gc is not ga and gc.occupied.sum() > ga.occupied.sum()
    assert rasterise(a, 0.1) is not ga
    assert not ga.occupied.flags.writeable  # shared, so read-only
