"""A world built through import → editor → save runs the paper's command to success."""

from __future__ import annotations

from pathlib import Path

import pytest

pytest.importorskip("fastapi")

from fastapi.testclient import TestClient  # noqa: E402

from homebot.maps.grid import rasterise, save_map  # noqa: E402
from homebot.maps.import_world import export_map, import_map  # noqa: E402
from homebot.session import Episode, run_episode  # noqa: E402
from homebot.viz.editor.app import create_app  # noqa: E402
from homebot.world.io import load_world  # noqa: E402


def test_import_edit_save_run(tmp_path: Path) -> None:
    home = load_world("kejia_home")
    map_txt, facts, grid = tmp_path / "home.txt", tmp_path / "facts.yaml", tmp_path / "home.yaml"
    export_map(home, map_txt, facts)  # the text format and facts, as a user would bring
    save_map(rasterise(home, 0.05), grid)
    imported = import_map(map_txt, grid_yaml=grid, facts_yaml=facts)
    assert {r.name for r in imported.rooms} == {r.name for r in home.rooms}
    out = tmp_path / "edited.yaml"
    app = create_app(grid, map_txt, facts_path=facts, world_path=out)
    client = TestClient(
        app, base_url="http://127.0.0.1:8000", headers={"X-Homebot-Token": app.state.token}
    )
    entities = client.get("/api/state").json()["entities"]
    assert len(entities) == len(home.rooms) + len(home.doors) + len(home.locations)
    r = client.post("/api/save", json={"entities": entities, "world": True})
    assert r.status_code == 200, r.text
    world = load_world(out)
    result, backend = run_episode(
        Episode(world=world, command="Bring a beer from the kitchen for me")
    )
    assert result.status == "success", result.reason
    assert len(result.trace.plans[0]) == 11
    assert "jamie" in backend.snapshot()["holders"].values()
