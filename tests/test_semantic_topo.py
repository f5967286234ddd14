"""The topological map (figure 4) and its drawing."""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import pytest

from homebot.errors import InputError, UnknownNameError
from homebot.maps.editor_format import read_map_text
from homebot.maps.grid import rasterise
from homebot.maps.import_world import world_from_semantic
from homebot.maps.semantic import MapDoor, SemanticMap
from homebot.maps.topo import build_topology, topology_from_world
from homebot.viz.topo_draw import draw_topology, draw_world_topology
from homebot.world.model import DoorState, Rect

HOME = Path(__file__).with_name("test_semantic_home.txt")


@pytest.fixture(scope="module")
def smap() -> SemanticMap:
    return read_map_text(HOME)


def test_nodes_and_edges(smap: SemanticMap) -> None:
    t = build_topology(smap)
    assert {n.room for n in t.nodes} == set(smap.room_names)
    assert len(t.edges) == 7
    assert t.node("kitchen").center == pytest.approx((-7.0, 1.525))
    assert set(t.neighbours("corridor1")) == {
        ("living_room_corridor1", "living_room"),
        ("study_corridor1", "study"),
        ("bedroom_corridor1", "bedroom"),
        ("dining_room_corridor1", "dining_room"),
    }
    e = t.edge("kitchen_living_room")
    assert e.center == pytest.approx((-5.5, 1.4))
    assert e.width == pytest.approx(1.2)


def test_approach_points_stand_in_front_of_the_door_on_each_side(smap: SemanticMap) -> None:
    t = build_topology(smap, approach_distance=0.6)
    for e in t.edges:
        for room, point in e.approach:
            assert smap.room(room).rect.contains(*point), (e.door, room)
            assert math.dist(point, e.center) == pytest.approx(0.6)
    e = t.edge("living_room_dining_room")  # a door in a horizontal wall
    assert e.approach_for("living_room") == pytest.approx((-2.9, -0.7))
    assert e.approach_for("dining_room") == pytest.approx((-2.9, -1.9))
    with pytest.raises(UnknownNameError):
        e.approach_for("study")


def test_route_is_metric_shortest_and_skips_closed_doors(smap: SemanticMap) -> None:
    world = world_from_semantic(smap)
    t = topology_from_world(world)
    assert t.route("kitchen", "study") == (
        "kitchen_living_room",
        "living_room_corridor1",
        "study_corridor1",
    )
    assert t.route("kitchen", "kitchen") == ()
    closed = topology_from_world(world.with_door_state("living_room_corridor1", DoorState.CLOSED))
    assert closed.route("kitchen", "study") == (
        "kitchen_living_room",
        "living_room_dining_room",
        "dining_room_corridor1",
        "study_corridor1",
    )
    assert closed.route("kitchen", "study", passable_only=False)[1] == "living_room_corridor1"
    cut = world.with_door_state("study_corridor1", DoorState.LOCKED)
    assert topology_from_world(cut).route("kitchen", "study") is None


def test_bad_input(smap: SemanticMap) -> None:
    with pytest.raises(InputError, match="approach_distance"):
        build_topology(smap, approach_distance=0)
    broken = replace(smap, doors=(MapDoor("d", Rect(0, 0, 1, 1), ("kitchen", "attic")),))
    with pytest.raises(UnknownNameError, match="attic"):
        build_topology(broken)
    with pytest.raises(UnknownNameError, match="did you mean 'study'"):
        build_topology(smap).node("stduy")


def test_json_is_plain(smap: SemanticMap) -> None:
    import json

    data = build_topology(smap).to_json()
    assert json.loads(json.dumps(data)) == data
    assert data["edges"][0]["approach"].keys() == {"kitchen", "living_room"}  # type: ignore[index]


def test_draw_png_and_svg(smap: SemanticMap, tmp_path: Path) -> None:
    world = world_from_semantic(smap).with_door_state("study_corridor1", DoorState.CLOSED)
    t = topology_from_world(world)
    png = draw_topology(t, tmp_path / "graph.png", grid=rasterise(world, 0.1), title="home")
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    svg = draw_topology(t, tmp_path / "graph.svg").read_text()
    for name in ("kitchen", "corridor1", "study_corridor1"):
        assert name in svg
    assert sorted(p.name for p in tmp_path.iterdir()) == ["graph.png", "graph.svg"]
    with pytest.raises(InputError, match="unknown image format"):
        draw_topology(t, tmp_path / "graph.gif")
    with pytest.raises(InputError, match="folder does not exist"):
        draw_topology(t, tmp_path / "nope" / "graph.png")


def test_draw_kejia_home(tmp_path: Path) -> None:
    from homebot.world.io import load_world

    out = draw_world_topology(load_world("kejia_home"), tmp_path / "kejia.png")
    assert out.stat().st_size > 10_000
