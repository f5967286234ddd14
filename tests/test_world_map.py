"""Worlds that keep their occupancy map: the grid is the truth of walls and of what nobody drew.

The map here is kejia_home as a robot would have mapped it (walls and furniture) plus a
pillar that the semantic map does not know: only the grid has it.
"""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from homebot.cli import main
from homebot.maps.grid import OccupancyGrid, load_map, rasterise, save_map
from homebot.maps.import_world import export_map, import_map_to_file
from homebot.sim.body import KinematicBody
from homebot.world.check import check_world
from homebot.world.io import load_world, write_world
from homebot.world.model import Pose, Rect

PILLAR = Rect(-1.8, 1.3, -1.4, 1.7)  # in the living room, between its two doors


def _real_map(tmp_path: Path) -> Path:
    home = load_world("kejia_home")
    g = rasterise(home, 0.05)
    occ = np.array(g.occupied)
    rs, cs = g.rect_slices(PILLAR)
    occ[rs, cs] = True
    save_map(OccupancyGrid(occ, g.resolution, g.origin), tmp_path / "maps" / "home.yaml")
    return tmp_path / "maps" / "home.yaml"


def _imported(tmp_path: Path) -> Path:
    grid = _real_map(tmp_path)
    home = load_world("kejia_home")
    export_map(home, tmp_path / "home.txt", tmp_path / "facts.yaml")
    out = tmp_path / "worlds" / "home.yaml"
    out.parent.mkdir()
    import_map_to_file(
        tmp_path / "home.txt", out, grid_yaml=grid, facts_yaml=tmp_path / "facts.yaml"
    )
    return out


def test_import_keeps_the_map_and_the_world_file_names_it(tmp_path: Path) -> None:
    out = _imported(tmp_path)
    assert "map: ../maps/home.yaml" in out.read_text()
    world = load_world(out)
    assert world.grid_map is not None and world.grid_map.path == "../maps/home.yaml"
    again = tmp_path / "elsewhere" / "copy.yaml"
    again.parent.mkdir()
    write_world(world, again)  # written elsewhere, the path follows
    assert "map: ../maps/home.yaml" in again.read_text()
    assert load_world(again) == world
    assert check_world(world) == []


def test_an_obstacle_only_in_the_grid_is_seen_by_the_laser_and_avoided(tmp_path: Path) -> None:
    world = load_world(_imported(tmp_path))
    plain = load_world("kejia_home")
    start = Pose(-0.6, 1.5, math.pi)  # in the living room, facing the pillar 0.8 m ahead
    rng = np.random.default_rng(0)
    seen = KinematicBody(replace(world, robot_pose=start), rng).scan()
    blind = KinematicBody(replace(plain, robot_pose=start), np.random.default_rng(0)).scan()
    ahead = int(np.argmin(np.abs(seen.angles)))
    assert seen.true_ranges[ahead] < 1.0 < blind.true_ranges[ahead]
    body = KinematicBody(replace(world, robot_pose=start), rng)
    result = body.go_to(Pose(-3.0, 1.0, math.pi))
    assert result.status.value == "success", result
    grid = world.grid_map.grid if world.grid_map else None
    assert grid is not None
    path = np.array(result.trajectory)[:, 1:3]
    near = np.maximum(
        np.maximum(PILLAR.x1 - path[:, 0], path[:, 0] - PILLAR.x2),
        np.maximum(PILLAR.y1 - path[:, 1], path[:, 1] - PILLAR.y2),
    )
    assert near.min() > 0.25  # never closer to the pillar than the base's half width


def test_a_door_drawn_on_a_wall_is_rejected_by_world_check(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = _imported(tmp_path)
    text = out.read_text()
    # the wall between kitchen and bathroom (y = -1.3) is solid on the map
    bad = text.replace(
        "doors:\n",
        "doors:\n- {name: fake_door, rooms: [kitchen, bathroom],"
        " rect: [-7.6, -1.425, -6.4, -1.175], state: open}\n",
        1,
    )
    assert bad != text
    out.write_text(bad)
    problems = check_world(load_world(out))
    assert [p.where for p in problems] == ["door fake_door"]
    assert "wall of the map at (-7.00, -1.30)" in problems[0].message
    assert main(["world", "check", str(out)]) == 1
    assert "fake_door" in capsys.readouterr().out


def test_import_check_and_a_kinematic_fetch_stay_in_free_cells(tmp_path: Path) -> None:
    from homebot.session import Episode, run_episode

    out = _imported(tmp_path)
    assert main(["world", "check", str(out)]) == 0
    world = load_world(out)
    result, backend = run_episode(
        Episode(world=world, command="Bring a beer from the kitchen for me", backend="kinematic")
    )
    assert result.status == "success", result.reason
    grid = load_map(tmp_path / "maps" / "home.yaml")  # the real map, as the user gave it
    traj = np.array(backend.trajectory)  # type: ignore[attr-defined]
    assert len(traj) > 100
    rows, cols = grid.world_to_cells(traj[:, 1], traj[:, 2])
    assert not grid.blocked[rows, cols].any()
    # it went round the pillar, which only the grid knows
    inside = (traj[:, 1] > PILLAR.x1) & (traj[:, 1] < PILLAR.x2)
    assert not (inside & (traj[:, 2] > PILLAR.y1) & (traj[:, 2] < PILLAR.y2)).any()


def test_a_map_the_world_cannot_load_is_a_clear_error(tmp_path: Path) -> None:
    from homebot.errors import InputError

    text = load_world("kejia_home")
    path = tmp_path / "w.yaml"
    write_world(text, path)
    path.write_text(path.read_text() + "map: nowhere.yaml\n")
    with pytest.raises(InputError, match=r"w\.yaml:\d+: map.*nowhere\.yaml"):
        load_world(path)


def test_the_viewer_and_the_recording_draw_the_real_map(tmp_path: Path) -> None:
    import base64
    import io

    from PIL import Image

    from homebot.viz.replay import scene_json, world_grid

    world = load_world(_imported(tmp_path))
    grid = world_grid(world)
    assert grid is not None and bool(grid.occupied[grid.rect_slices(PILLAR)].all())
    png = scene_json(world)["grid"]["png"]
    img = np.array(Image.open(io.BytesIO(base64.b64decode(png.split(",", 1)[1]))))
    assert img.shape == grid.occupied.shape
    # the pillar (only in the grid) is dark in the page's map image
    rs, cs = grid.rect_slices(PILLAR)
    flipped = np.flipud(img)
    assert flipped[rs, cs].max() < 100
    # the rectangle-only world has no map to draw
    assert scene_json(load_world("kejia_home"))["grid"] is None
