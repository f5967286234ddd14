"""The viewer's server and replay documents, in process (no browser)."""

from __future__ import annotations

import json
import tomllib
from fnmatch import fnmatch
from pathlib import Path
from typing import Any

import pytest

from homebot.errors import InputError
from homebot.session import DEMO_COMMAND, Episode, run_episode
from homebot.viz.replay import replay_document
from homebot.world.io import load_world

pytest.importorskip("fastapi")

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def demo(tmp_path_factory: pytest.TempPathFactory) -> tuple[dict[str, Any], Path]:
    world = load_world("kejia_home")
    result, _ = run_episode(Episode(world=world, command=DEMO_COMMAND))
    trace = json.loads(json.dumps(result.trace.to_json()))
    path = tmp_path_factory.mktemp("v") / "demo.json"
    path.write_text(json.dumps(trace), encoding="utf-8")
    return trace, path


def _client(source: Any, hosts: frozenset[str] | None) -> Any:
    from fastapi.testclient import TestClient

    from homebot.viz.viewer.app import create_viewer_app

    return TestClient(create_viewer_app(source, hosts=hosts), base_url="http://127.0.0.1:8010")


def test_truth_is_recorded_and_the_replay_follows_the_beer(
    demo: tuple[dict[str, Any], Path],
) -> None:
    trace, _ = demo
    assert trace["world"] == "kejia_home"
    assert trace["truth"][0]["objects"]["beer1"][0] == "cupboard"
    doc = replay_document(trace, load_world("kejia_home"))
    held = [r for r in doc["truth"] if "beer1" in (r.get("objects") or {})]
    assert [r["objects"]["beer1"][0] for r in held] == ["cupboard", "held:robot", "held:jamie"]
    failed = [s for s in doc["steps"] if s["status"] == "not_found"]
    assert [s["action"] for s in failed] == ["findObj(o_a3_1,kitchen_table)"]
    assert failed[0]["plan"] == 0 and failed[0]["step"] == 4
    assert [p["cause"] != "" for p in doc["plans"]] == [False, True]
    assert doc["looks"][0]["seen"] == ["bottle1", "bowl1", "cup1"]
    # the symbolic backend has no trajectories: poses come from the recorded truth
    moved = [r for r in trace["truth"] if "robot" in r]
    assert len(doc["poses"]) == 1 + len(moved)
    assert doc["poses"][-1][1:3] == moved[-1]["robot"]["pose"][:2]
    assert doc["duration"] == pytest.approx(trace["metrics"]["sim_time"])


def test_recording_the_truth_changes_nothing_else(demo: tuple[dict[str, Any], Path]) -> None:
    trace, _ = demo
    from homebot.executive.loop import Executive
    from homebot.executive.trace import Trace
    from homebot.knowledge.policies import make_beliefs
    from homebot.language import parse_command
    from homebot.planning.domain import load_domain
    from homebot.planning.planner import get_planner
    from homebot.session import make_backend
    from homebot.tasks.goals import make_task

    world = load_world("kejia_home")
    frames = parse_command(DEMO_COMMAND, world)
    task, beliefs = make_task(frames, make_beliefs(world, "map_and_people"))
    bare = Trace(command=DEMO_COMMAND, frames=[str(f) for f in frames])
    Executive(load_domain("kejia"), get_planner("asp"), make_backend("symbolic", world)).run(
        task, beliefs, bare
    )
    plain = bare.comparable()
    recorded = dict(trace)
    for key in ("truth", "world"):
        recorded.pop(key)
    recorded["metrics"] = {k: v for k, v in recorded["metrics"].items() if k in plain["metrics"]}
    for k in ("wall_time", "planning_time", "planning_times"):
        recorded["metrics"].pop(k, None)
    for e in recorded["events"]:
        e.pop("planning_time", None)
    assert recorded == plain


def test_the_server_answers_only_its_own_host_and_never_writes(
    demo: tuple[dict[str, Any], Path],
) -> None:
    from homebot.viz.viewer.app import allowed_hosts
    from homebot.viz.viewer.sources import TraceSource

    _, path = demo
    c = _client(TraceSource(path), allowed_hosts("127.0.0.1", 8010))
    assert c.get("/api/info").json() == {"kind": "run"}
    assert c.get("/api/replay").json()["outcome"]["status"] == "success"
    assert c.get("/api/info", headers={"host": "evil.example:8010"}).status_code == 403
    assert c.post("/api/replay", json={}).status_code == 405
    assert c.put("/api/replay", json={}).status_code == 405
    assert c.get("/api/bench").status_code == 404
    page = c.get("/")
    assert page.status_code == 200 and "viewer.js" in page.text
    assert c.get("/static/viewer.js").status_code == 200


def test_a_bench_folder_lists_rows_and_opens_kept_traces(
    demo: tuple[dict[str, Any], Path], tmp_path: Path
) -> None:
    from homebot.viz.viewer.sources import BenchSource, open_source

    trace, _ = demo
    (tmp_path / "traces").mkdir()
    header = "scenario,planner,seed,status,reason,world\n"
    rows = "a,asp,0,success,,kejia_home\nb,asp,1,not_found,no beer,kejia_home\n"
    (tmp_path / "results.csv").write_text(header + rows, encoding="utf-8")
    src = open_source(tmp_path)
    assert isinstance(src, BenchSource)
    rid = src.rows()[1]["id"]
    (tmp_path / "traces" / f"{rid}.json").write_text(json.dumps(trace), encoding="utf-8")
    src = BenchSource(tmp_path)
    c = _client(src, None)
    listed = c.get("/api/bench").json()["rows"]
    assert [r["has_trace"] for r in listed] == [False, True]
    assert c.get(f"/api/replay/{rid}").json()["command"] == DEMO_COMMAND
    missing = c.get(f"/api/replay/{listed[0]['id']}")
    assert missing.status_code == 404 and "not kept" in missing.json()["error"]
    assert c.get("/api/replay/nope").status_code == 404


def test_bad_paths_are_one_line_errors(tmp_path: Path) -> None:
    from homebot.viz.viewer.sources import TraceSource, open_source

    with pytest.raises(InputError, match="no such file"):
        open_source(tmp_path / "nope.json")
    with pytest.raises(InputError, match="without results.csv"):
        open_source(tmp_path)
    bad = tmp_path / "bad.json"
    bad.write_text("{not json", encoding="utf-8")
    with pytest.raises(InputError, match="not JSON"):
        TraceSource(bad).document()
    bad.write_text('{"a": 1}', encoding="utf-8")
    with pytest.raises(InputError, match="not a trace"):
        TraceSource(bad).document()


def test_the_viewer_assets_ship_with_the_package() -> None:
    data = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))
    globs = data["tool"]["setuptools"]["package-data"]["homebot"]
    static = ROOT / "src" / "homebot" / "viz" / "viewer" / "static"
    files = [p.relative_to(ROOT / "src" / "homebot").as_posix() for p in static.iterdir()]
    assert {"viz/viewer/static/index.html", "viz/viewer/static/viewer.js"} <= set(files)
    for f in files:
        assert any(fnmatch(f, g) for g in globs), f"{f} is not shipped (package-data)"


def test_bench_keeps_recordings_beside_failed_traces(tmp_path: Path) -> None:
    from homebot.eval.bench import bench
    from homebot.viz.viewer.sources import BenchSource

    result = bench("smoke", out=tmp_path, limit=30, record=True)
    failed = [r for r in result.rows if r.status != "success"]
    assert failed
    kept = sorted(p.stem for p in (tmp_path / "traces").glob("*.json"))
    recorded = sorted(p.stem for p in (tmp_path / "traces").glob("*.mcap"))
    assert kept == recorded and len(kept) == len(failed)
    rows = BenchSource(tmp_path).rows()
    assert sum(r["has_trace"] for r in rows) == len(failed)
    assert all(r["status"] != "success" for r in rows if r["has_trace"])
