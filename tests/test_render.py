"""Pictures: a PNG of the map and a run, and a GIF replay; sizes, content, labels."""

from __future__ import annotations

from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import pytest
from PIL import Image

from homebot.maps.grid import rasterise
from homebot.sim.body import KinematicBody
from homebot.viz.animate import animate_run
from homebot.viz.render import render_world
from homebot.world.io import load_world
from homebot.world.model import World


@pytest.fixture(scope="module")
def home() -> World:
    return load_world("kejia_home")


@pytest.fixture(scope="module")
def run(home: World) -> tuple[KinematicBody, list[tuple[str, list[tuple[float, ...]]]]]:
    b = KinematicBody(home, np.random.default_rng(0))
    segs = []
    r = b.move_in("study_corridor1", "study", "corridor1")
    segs.append(("moveIn(corridor1,study,study_corridor1)", list(r.trajectory)))
    r = b.go_to(b.standoff("shoe_cabinet"), timeout=3.0)  # cut short: a failed step
    segs.append(("moveTo(shoe_cabinet,corridor1)", list(r.trajectory)))
    b.scan()
    return b, segs


def test_png_has_size_content_and_labels(home: World, run, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    body, segs = run
    out = tmp_path / "pics" / "run.png"
    fig = render_world(
        home,
        rasterise(home),
        trajectory_segments=segs,
        failed=[segs[1][0]],
        scan=body.last_scan,
        out=out,
        size=(8.0, 5.0),
        dpi=100,
    )
    texts = {t.get_text() for t in fig.axes[0].texts}
    plt.close(fig)
    assert out.exists() and not list(out.parent.glob(".*"))
    img = Image.open(out)
    assert img.size == (800, 500)
    px = np.asarray(img.convert("L"), dtype=np.float64)
    assert px.std() > 20  # not blank
    for name in [r.name for r in home.rooms] + [loc.name for loc in home.locations]:
        assert name in texts, name
    assert "jamie" in texts and "study_corridor1" in texts
    assert any(o.name in texts for o in home.objects) or not home.objects
    assert f"failed: {segs[1][0]}" in texts
    legend = [t.get_text() for t in fig.legends[0].get_texts()]
    assert segs[0][0] in legend and "laser" in legend


def test_png_of_a_bare_world(home: World, tmp_path: Path) -> None:
    out = tmp_path / "bare.png"
    fig = render_world(home, out=out, size=(4.0, 3.0), dpi=50)
    plt.close(fig)
    assert Image.open(out).size == (200, 150)


def test_gif_replays_the_trajectory(home: World, run, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    _, segs = run
    traj = segs[0][1] + segs[1][1]
    out = animate_run(home, traj, tmp_path / "run.gif", max_frames=12, dpi=40, title="demo")
    img = Image.open(out)
    assert img.format == "GIF"
    assert getattr(img, "n_frames", 1) == 12
    first = np.asarray(img.convert("L"), dtype=np.float64)
    img.seek(11)
    last = np.asarray(img.convert("L"), dtype=np.float64)
    assert first.std() > 10 and np.abs(first - last).sum() > 0  # the robot moved
    with pytest.raises(ValueError):
        animate_run(home, [], tmp_path / "empty.gif")
