"""The map editor's server: state, validation, proposal, checked atomic saves, bad requests."""

from __future__ import annotations

import threading
from pathlib import Path
from typing import Any

import pytest
import yaml

pytest.importorskip("fastapi")
from fastapi.testclient import TestClient  # noqa: E402

from homebot.errors import InputError  # noqa: E402
from homebot.maps.editor_format import read_map_text  # noqa: E402
from homebot.maps.grid import rasterise, save_map  # noqa: E402
from homebot.maps.import_world import facts_from_world  # noqa: E402
from homebot.viz.editor import create_app  # noqa: E402
from homebot.viz.editor.model import entities_to_map, map_to_entities  # noqa: E402
from homebot.world.check import check_world  # noqa: E402
from homebot.world.io import load_world  # noqa: E402

ROOMS = [
    {"type": "room", "name": "hall", "rect": [0, 0, 3, 3]},
    {"type": "room", "name": "den", "rect": [3, 0, 6, 3]},
    {"type": "door", "name": "d1", "rect": [2.875, 1, 3.125, 2], "rooms": ["hall", "den"]},
    {"type": "furniture", "name": "den_table", "rect": [4, 1, 5, 2], "height": 0.7},
]


@pytest.fixture()
def home(tmp_path: Path) -> dict[str, Path]:
    world = load_world("kejia_home")
    save_map(rasterise(world, 0.05), tmp_path / "home.yaml")
    facts = facts_from_world(world)
    (tmp_path / "facts.yaml").write_text(yaml.safe_dump(facts))
    return {
        "grid": tmp_path / "home.yaml",
        "text": tmp_path / "home.txt",
        "facts": tmp_path / "facts.yaml",
        "dir": tmp_path,
    }


def page_client(app: Any) -> TestClient:
    """A client that talks to ``app`` as its own page does: served address and session token."""
    return TestClient(
        app, base_url="http://127.0.0.1:8000", headers={"X-Homebot-Token": app.state.token}
    )


def _client(home: dict[str, Path], **kw: Any) -> TestClient:
    return page_client(create_app(home["grid"], home["text"], **kw))


def test_page_state_and_grid_image(home: dict[str, Path]) -> None:
    c = _client(home)
    assert "<canvas" in c.get("/").text
    assert "validateNow" in c.get("/static/editor.js").text
    state = c.get("/api/state").json()
    assert state["entities"] == []
    assert state["grid"]["rows"] == 173 and state["grid"]["resolution"] == 0.05
    png = c.get("/api/grid.png")
    assert png.headers["content-type"] == "image/png" and png.content[:4] == b"\x89PNG"


def test_validate_reports_problems_with_the_browsers_indices(home: dict[str, Path]) -> None:
    c = _client(home)
    ents = ROOMS + [
        {"type": "room", "name": "", "rect": [0, 3, 1, 4]},
        {"type": "door", "name": "d2", "rect": [10, 10, 11, 11], "rooms": ["", ""]},
        {"type": "way", "name": "hall", "rect": [1, 1, 2, 2]},
    ]
    problems = c.post("/api/validate", json={"entities": ents}).json()["problems"]
    by_entity = {(p["entity"], p["message"].split(" ")[0]) for p in problems}
    assert (4, "unnamed") in by_entity
    assert any(p["entity"] == 5 and "two rooms" in p["message"] for p in problems)
    assert any(p["entity"] == 6 and "duplicate" in p["message"] for p in problems)
    assert c.post("/api/validate", json={"entities": ROOMS}).json()["problems"] == []


def test_proposal_from_the_grid(home: dict[str, Path]) -> None:
    ents = _client(home).get("/api/proposal").json()["entities"]
    assert sum(e["type"] == "room" for e in ents) == 7
    assert sum(e["type"] == "door" for e in ents) == 7
    no_grid = page_client(create_app(None, home["text"]))
    assert no_grid.get("/api/proposal").status_code == 409
    assert no_grid.get("/api/state").json()["grid"] is None


def test_save_text_and_world(home: dict[str, Path]) -> None:
    c = _client(home, facts_path=home["facts"])
    r = c.post("/api/save", json={"entities": ROOMS})
    assert r.status_code == 200, r.text
    assert read_map_text(home["text"]).room_names == ("hall", "den")
    assert c.get("/api/state").json()["entities"] == map_to_entities(read_map_text(home["text"]))
    # the kejia facts name furniture this map lacks: refused, nothing written
    r = c.post("/api/save", json={"entities": ROOMS, "world": True})
    assert r.status_code == 400 and "unknown furniture" in r.json()["error"]
    assert not (home["dir"] / "home.world.yaml").exists()
    plain = _client(home)
    r = plain.post("/api/save", json={"entities": ROOMS, "world": True})
    assert r.status_code == 200, r.text
    world = load_world(home["dir"] / "home.world.yaml")
    assert [room.name for room in world.rooms] == ["hall", "den"]
    assert world.location("den_table").room == "den"
    assert check_world(world) == []


def test_live_problems_and_the_world_save_include_the_robots_feasibility(
    home: dict[str, Path],
) -> None:
    # a 0.4 m door: a plausible map, but the robot cannot pass (world check's physics, #11)
    narrow = [dict(e) for e in ROOMS]
    narrow[2]["rect"] = [2.875, 1.3, 3.125, 1.7]
    c = _client(home)
    problems = c.post("/api/validate", json={"entities": narrow}).json()["problems"]
    door = [p for p in problems if p["name"] == "door d1"]
    assert door and door[0]["type"] == "error" and "widen it" in door[0]["message"]
    r = c.post("/api/save", json={"entities": narrow, "world": True})
    assert r.status_code == 422 and "door d1" in r.text
    assert not (home["dir"] / "home.world.yaml").exists()
    assert c.post("/api/validate", json={"entities": ROOMS}).json()["problems"] == []


def test_save_the_kejia_home_through_the_editor(home: dict[str, Path]) -> None:
    world = load_world("kejia_home")
    from homebot.maps.semantic import semantic_from_world

    c = _client(home, facts_path=home["facts"], world_path=home["dir"] / "out.yaml")
    ents = map_to_entities(semantic_from_world(world))
    r = c.post("/api/save", json={"entities": ents, "world": True})
    assert r.status_code == 200, r.text
    assert load_world(home["dir"] / "out.yaml") == world


@pytest.mark.parametrize(
    ("body", "status", "words"),
    [
        (b"not json", 400, "not JSON"),
        (b"[1]", 400, "entities"),
        (b'{"entities": 3}', 400, "expected a list"),
        (b'{"entities": [{"type": "sofa", "name": "a", "rect": [0,0,1,1]}]}', 400, "sofa"),
        (b'{"entities": [{"type": "room", "name": "a", "rect": [0,0,1]}]}', 400, "rect"),
        (b'{"entities": [{"type": "room", "name": "a", "rect": [0,0,"x",1]}]}', 400, "rect[2]"),
        (b'{"entities": [{"type": "room", "name": "a", "rect": [0,0,1,1], "z": 1}]}', 400, "z"),
        (
            b'{"entities": [{"type": "door", "name": "d", "rect": [0,0,1,1], "rooms": "ab"}]}',
            400,
            "rooms",
        ),
        (b'{"entities": [], "world": "yes"}', 400, "world"),
        (b'{"entities": [{"type": "room", "name": "A b", "rect": [0,0,1,1]}]}', 422, "problem"),
        (b'{"entities": [{"type": "room", "name": "a", "rect": [1,0,0,1]}]}', 422, "problem"),
    ],
)
def test_bad_saves_change_nothing(
    home: dict[str, Path], body: bytes, status: int, words: str
) -> None:
    c = _client(home)
    assert c.post("/api/save", json={"entities": ROOMS}).status_code == 200
    before = home["text"].read_bytes()
    r = c.post("/api/save", content=body, headers={"content-type": "application/json"})
    assert r.status_code == status
    assert words in r.json()["error"]
    assert home["text"].read_bytes() == before
    assert sorted(p.name for p in home["dir"].iterdir()) == [
        "facts.yaml",
        "home.pgm",
        "home.txt",
        "home.yaml",
    ]


def test_too_large_request_is_refused(home: dict[str, Path]) -> None:
    r = _client(home).post(
        "/api/save", content=b" " * 5_000_001, headers={"Content-Type": "application/json"}
    )
    assert r.status_code == 413


def test_concurrent_saves_leave_one_whole_file(home: dict[str, Path]) -> None:
    c = _client(home)
    variants = []
    for k in range(8):
        ents = [dict(e) for e in ROOMS] + [
            {"type": "way", "name": f"way_{k}", "rect": [0.5, 0.5, 0.5 + 0.1 * (k + 1), 1]}
        ]
        variants.append(ents)
    codes: list[int] = []

    def go(ents: list[dict[str, Any]]) -> None:
        for _ in range(5):
            codes.append(c.post("/api/save", json={"entities": ents}).status_code)

    threads = [threading.Thread(target=go, args=(v,)) for v in variants]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert codes == [200] * 40
    saved = read_map_text(home["text"])
    assert len(saved.ways) == 1 and saved.ways[0].name in {f"way_{k}" for k in range(8)}
    assert not [p for p in home["dir"].iterdir() if p.name.startswith(".")]


def test_entities_json_round_trip_and_errors() -> None:
    smap, index = entities_to_map(ROOMS)
    assert map_to_entities(smap)[0] == {"type": "room", "name": "hall", "rect": [0, 0, 3, 3]}
    assert index[("door", 0)] == 2 and index[("furniture", 0)] == 3
    with pytest.raises(InputError, match=r"entities\[0\]\.height"):
        entities_to_map([{"type": "furniture", "name": "f", "rect": [0, 0, 1, 1], "height": True}])


def test_bad_files_at_start(home: dict[str, Path]) -> None:
    home["text"].write_text("room.a\t0 0 1\n")
    with pytest.raises(InputError, match="home.txt:1"):
        create_app(home["grid"], home["text"])
    with pytest.raises(InputError, match="folder does not exist"):
        create_app(None, home["dir"] / "nope" / "x.txt")
