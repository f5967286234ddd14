"""Room segmentation from an occupancy grid: the measured target on kejia_home and edge cases."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from homebot.errors import InputError
from homebot.maps.editor_format import parse_map_text
from homebot.maps.grid import OccupancyGrid, load_map, rasterise, save_map
from homebot.maps.import_world import world_from_semantic
from homebot.maps.segment import SegmentParams, propose_semantic_map, segment_rooms
from homebot.maps.semantic import validate
from homebot.world.io import load_world
from homebot.world.model import World

HOME = Path(__file__).with_name("test_semantic_home.txt")


def _room_of_region(world: World, rect_center: tuple[float, float]) -> str | None:
    return world.room_at(*rect_center)


def _check_finds_every_room_and_door(world: World, furniture: bool) -> None:
    seg = segment_rooms(rasterise(world, 0.05, include_furniture=furniture))
    assert len(seg.rooms) == len(world.rooms)
    # each region lies in one true room, and the true rooms are all covered
    region_room = {r.name: _room_of_region(world, r.centroid) for r in seg.rooms}
    assert sorted(n for n in region_room.values() if n) == sorted(r.name for r in world.rooms)
    for door in world.doors:
        near = [d for d in seg.doors if math.dist(d.center, door.rect.center) <= 0.3]
        assert len(near) == 1, door.name
        assert {region_room[n] for n in near[0].rooms} == set(door.rooms)
    assert len(seg.doors) == len(world.doors)


@pytest.mark.parametrize("furniture", [True, False])
def test_kejia_home_rooms_and_doors(furniture: bool) -> None:
    _check_finds_every_room_and_door(load_world("kejia_home"), furniture)


def test_fixture_home_with_tables_in_the_way() -> None:
    # the dining table stands right below a door and splits the room without decluttering
    _check_finds_every_room_and_door(world_from_semantic(parse_map_text(HOME.read_text())), True)


def test_proposal_is_a_valid_semantic_map_with_provisional_names(tmp_path: Path) -> None:
    world = load_world("kejia_home")
    save_map(rasterise(world, 0.05), tmp_path / "home.yaml")
    grid = load_map(tmp_path / "home.yaml")  # through PGM + YAML, as a user's map arrives
    smap = propose_semantic_map(grid)
    assert validate(smap) == []
    assert smap.room_names == tuple(f"room_{i}" for i in range(1, 8))
    assert [d.name for d in smap.doors] == [f"door_{i}" for i in range(1, 8)]
    assert smap.furniture == () and smap.ways == ()
    for d in smap.doors:  # each door touches both of its rooms
        assert set(d.rooms) <= set(smap.rooms_touching(d.rect))


def _grid(text_rows: list[str], res: float = 0.1) -> OccupancyGrid:
    """A grid from ASCII art, first row = highest y; '#' occupied, '?' unknown."""
    rows = text_rows[::-1]
    occ = np.array([[ch == "#" for ch in row] for row in rows])
    unk = np.array([[ch == "?" for ch in row] for row in rows])
    return OccupancyGrid(occ, res, (0.0, 0.0, 0.0), unk)


def _two_rooms(gap_rows: int, corridor: bool = False) -> list[str]:
    width, height = 41, 30
    rows = []
    for y in range(height):
        if y in (0, height - 1):
            rows.append("#" * width)
            continue
        row = ["."] * width
        row[0] = row[-1] = "#"
        row[20] = "#"
        if 12 <= y < 12 + gap_rows:
            row[20] = "."
        rows.append("".join(row))
    return rows


def test_two_rooms_one_door() -> None:
    seg = segment_rooms(_grid(_two_rooms(9)))  # 0.9 m door in a wall at x = 2.0..2.1, y = 0.9..1.8
    assert len(seg.rooms) == 2 and len(seg.doors) == 1
    d = seg.doors[0]
    assert d.center == pytest.approx((2.05, 1.35), abs=0.06)
    assert d.width == pytest.approx(0.9, abs=0.11)


def test_an_opening_wider_than_a_door_is_one_room() -> None:
    seg = segment_rooms(_grid(_two_rooms(16)))  # 1.6 m opening
    assert len(seg.rooms) == 1 and seg.doors == ()
    strict = segment_rooms(_grid(_two_rooms(9)), SegmentParams(door_max_width=0.8))
    assert len(strict.rooms) == 1 and strict.doors == ()


@pytest.mark.parametrize("seed", range(4))
def test_kejia_home_as_a_noisy_scan(seed: int) -> None:
    """Speckles and ragged wall edges narrow the corridor below a door's width in places."""
    from scipy import ndimage

    world = load_world("kejia_home")
    g = rasterise(world, 0.05)
    rng = np.random.default_rng(seed)
    free = ~g.occupied
    occ = g.occupied | ((rng.random(free.shape) < 0.01) & free)
    ragged = ndimage.binary_dilation(g.occupied) & free & (rng.random(free.shape) < 0.3)
    seg = segment_rooms(OccupancyGrid(occ | ragged, g.resolution, g.origin))
    assert len(seg.rooms) == 7
    assert len(seg.doors) == 7
    for door in world.doors:
        assert min(math.dist(d.center, door.rect.center) for d in seg.doors) <= 0.3


def test_unknown_cells_are_not_free_and_islands_are_ignored() -> None:
    rows = _two_rooms(9)
    rows = [r[:5] + "?" * 5 + r[10:] if 3 <= i < 8 else r for i, r in enumerate(rows)]
    rows = [r[:28] + "#" * 6 + r[34:] if 20 <= i < 26 else r for i, r in enumerate(rows)]
    seg = segment_rooms(_grid(rows))
    assert len(seg.rooms) == 2 and len(seg.doors) == 1
    assert not seg.labels[_grid(rows).unknown].any()


def test_bad_parameters_and_rotated_maps() -> None:
    g = _grid(_two_rooms(9))
    with pytest.raises(InputError, match="door_max_width"):
        segment_rooms(g, SegmentParams(door_max_width=0))
    rotated = OccupancyGrid(g.occupied, g.resolution, (0.0, 0.0, 0.3))
    with pytest.raises(InputError, match="yaw"):
        segment_rooms(rotated)
    empty = OccupancyGrid(np.ones((5, 5), dtype=bool), 0.1)
    assert segment_rooms(empty).rooms == ()
