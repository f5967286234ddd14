"""Pictures of whole runs from their JSON trace, and what the kinematic demo's trace carries."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from PIL import Image

from homebot.errors import InputError
from homebot.nav.costmap import Costmap
from homebot.robot.spec import DEFAULT_SPEC
from homebot.session import DEMO_COMMAND, Episode, run_episode
from homebot.sim.backend import Backend
from homebot.viz.animate import animate_trace
from homebot.viz.render import render_trace
from homebot.viz.runs import read_run
from homebot.world.io import load_world
from homebot.world.model import World


@pytest.fixture(scope="module")
def home() -> World:
    return load_world("kejia_home")


@pytest.fixture(scope="module")
def demo(home: World) -> tuple[dict[str, Any], Backend]:
    """``homebot demo --backend kinematic --json``: the trace (through JSON) and the backend."""
    result, backend = run_episode(Episode(world=home, command=DEMO_COMMAND, backend="kinematic"))
    return json.loads(json.dumps(result.trace.to_json())), backend


@pytest.fixture(scope="module")
def symbolic(home: World) -> dict[str, Any]:
    result, _ = run_episode(Episode(world=home, command=DEMO_COMMAND, backend="symbolic"))
    return json.loads(json.dumps(result.trace.to_json()))


def _gray(path: Path) -> np.ndarray:
    return np.asarray(Image.open(path).convert("L"), dtype=np.float64)


def test_demo_trace_carries_poses_clear_of_obstacles_and_metrics(
    home: World, demo: tuple[dict[str, Any], Backend]
) -> None:
    trace, backend = demo
    assert trace["outcome"]["status"] == "success"
    moves = [e for e in trace["events"] if e["kind"] == "action_end" and "move" in e["action"]]
    assert len(moves) >= 8
    points: list[list[float]] = []
    for e in moves:
        traj = e["details"]["trajectory"]
        assert len(traj) >= 2 and all(len(p) == 4 for p in traj), e["action"]
        assert traj[-1][0] == pytest.approx(e["t"], abs=1e-3)  # the last sample is at the end
        points += traj
    pts = np.array(points)
    assert np.all(np.diff(pts[:, 0]) >= -1e-9)  # one clock, in order across steps
    # while navigating, never inside an inflated obstacle cell of the truth grid: the
    # trace's samples and every control tick of the drives (a grasp's base approach,
    # which moves closer to the furniture on purpose, is not navigation)
    body = backend.body  # type: ignore[attr-defined]
    truth = Costmap(body.truth_grid, DEFAULT_SPEC.base)
    ticks = np.array(backend.trajectory)  # type: ignore[attr-defined]
    starts = [e["t"] for e in trace["events"] if e["kind"] == "action_start"]
    ends = [e for e in trace["events"] if e["kind"] == "action_end"]
    driving = np.zeros(ticks.shape[0], dtype=bool)
    for t0, e in zip(starts, ends, strict=True):
        if e["action"].startswith("move"):
            driving |= (ticks[:, 0] >= t0 - 1e-9) & (ticks[:, 0] <= e["t"] + 1e-9)
    assert driving.sum() > 500
    for sample in (pts, ticks[driving]):
        rows, cols = body.truth_grid.world_to_cells(sample[:, 1], sample[:, 2])
        assert truth.static_dist[rows, cols].min() >= truth.inflation
    # path length and sim time in the metrics, consistent with the poses
    m = trace["metrics"]
    steps = np.hypot(np.diff(ticks[:, 1]), np.diff(ticks[:, 2]))
    assert m["distance"] == pytest.approx(float(steps.sum()), abs=2e-3)
    assert m["sim_time"] == pytest.approx(trace["events"][-1]["t"], abs=1e-3)
    assert m["sim_time"] >= pts[-1, 0] > 60.0
    assert "scan" in moves[-1]["details"]


def test_read_run_steps_failures_and_scan(demo: tuple[dict[str, Any], Backend]) -> None:
    trace, _ = demo
    run = read_run(trace)
    ends = [e for e in trace["events"] if e["kind"] == "action_end"]
    assert [s.action for s in run.steps] == [e["action"] for e in ends]
    assert [s.failed for s in run.steps] == [e["status"] != "success" for e in ends]
    assert any(s.failed for s in run.steps)  # the demo's first search finds no beer
    assert run.has_poses and run.scan is not None
    hits = run.scan.hits()
    assert hits.shape[0] > 50 and np.isfinite(hits).all()
    assert run.samples().shape[1] == 4


def test_render_trace_png(
    home: World, demo: tuple[dict[str, Any], Backend], tmp_path: Path
) -> None:
    trace, _ = demo
    out = render_trace(home, trace, tmp_path / "pics" / "run.png", size=(8.0, 5.0), dpi=100)
    assert out == tmp_path / "pics" / "run.png"
    assert not [p for p in out.parent.iterdir() if p.name.startswith(".")]  # atomic: no temp left
    img = Image.open(out)
    assert img.format == "PNG" and img.size == (800, 500)
    px = np.asarray(img.convert("RGB"), dtype=np.float64)
    assert px.std() > 20
    # the trajectory and the failure cross add colour a bare map does not have
    bare = render_trace(home, {"events": []}, tmp_path / "bare.png", size=(8.0, 5.0), dpi=100)
    red = (px[:, :, 0] > 200) & (px[:, :, 1] < 60) & (px[:, :, 2] < 60)
    bpx = np.asarray(Image.open(bare).convert("RGB"), dtype=np.float64)
    bred = (bpx[:, :, 0] > 200) & (bpx[:, :, 1] < 60) & (bpx[:, :, 2] < 60)
    assert red.sum() > bred.sum() + 20


def test_render_symbolic_trace_notes_missing_poses(
    home: World, symbolic: dict[str, Any], tmp_path: Path
) -> None:
    assert not read_run(symbolic).has_poses
    out = render_trace(home, symbolic, tmp_path / "sym.png", size=(6.0, 4.0), dpi=50)
    assert Image.open(out).size == (300, 200) and _gray(out).std() > 20


def test_pose_only_steps_become_straight_segments() -> None:
    trace = {
        "events": [
            {"t": 1.0, "kind": "action_end", "action": "a", "status": "success",
             "details": {"pose": [1.0, 0.0]}},
            {"t": 2.0, "kind": "action_end", "action": "b", "status": "blocked",
             "details": {"pose": [1.0, 1.0, 0.5]}},
        ]
    }  # fmt: skip
    run = read_run(trace)
    assert run.steps[0].samples == ((1.0, 1.0, 0.0, 0.0),)
    assert run.steps[1].samples == ((1.0, 1.0, 0.0, 0.0), (2.0, 1.0, 1.0, 0.5))
    assert run.steps[1].failed and run.steps[1].label == "2. b"


@pytest.mark.parametrize(
    ("trace", "where"),
    [
        ({"events": 3}, "trace"),
        ([], "trace"),
        (
            {"events": [{"kind": "action_end", "details": {"trajectory": [[0, 1, 2]]}}]},
            "trace: events[0].details.trajectory[0]",
        ),
        (
            {"events": [{}, {"kind": "action_end", "details": {"pose": ["x", 1]}}]},
            "trace: events[1].details.pose",
        ),
        (
            {"events": [{"kind": "action_end", "details": {"scan": {"pose": [0, 0, 0]}}}]},
            "trace: events[0].details.scan",
        ),
    ],
)
def test_bad_traces_name_the_place(trace: Any, where: str, home: World, tmp_path: Path) -> None:
    with pytest.raises(InputError) as err:
        render_trace(home, trace, tmp_path / "x.png")
    assert err.value.where == where
    assert not list(tmp_path.iterdir())


def test_animate_trace_gif(
    home: World, demo: tuple[dict[str, Any], Backend], tmp_path: Path
) -> None:
    trace, _ = demo
    out = animate_trace(home, trace, tmp_path / "run.gif", max_frames=10, size=(6.0, 4.0), dpi=40)
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]
    img = Image.open(out)
    assert img.format == "GIF" and img.size == (240, 160)
    assert getattr(img, "n_frames", 1) == 10
    first = np.asarray(img.convert("L"), dtype=np.float64)
    img.seek(9)
    last = np.asarray(img.convert("L"), dtype=np.float64)
    assert first.std() > 10 and np.abs(first - last).sum() > 0  # the robot moved


def test_animate_symbolic_trace_is_one_frame(
    home: World, symbolic: dict[str, Any], tmp_path: Path
) -> None:
    out = animate_trace(home, symbolic, tmp_path / "sym.gif", size=(4.0, 3.0), dpi=40)
    img = Image.open(out)
    assert img.size == (160, 120) and getattr(img, "n_frames", 1) == 1
    assert _gray(out).std() > 10


def test_pictures_are_readable_by_others(home: World, tmp_path: Path) -> None:
    png = render_trace(home, {"events": []}, tmp_path / "a.png", size=(3.0, 2.0), dpi=30)
    gif = animate_trace(home, {"events": []}, tmp_path / "a.gif", size=(3.0, 2.0), dpi=30)
    assert png.stat().st_mode & 0o777 == 0o644 and gif.stat().st_mode & 0o777 == 0o644
