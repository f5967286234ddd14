"""The run viewer in a real headless Chromium (Playwright): replay, bench table, live run.

Screenshots go to ``test-artifacts/``. Skipped only when /usr/bin/chromium is
absent and not in CI; with CI=true a missing browser is a failure.
"""

from __future__ import annotations

import json
import threading
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest

from homebot.session import DEMO_COMMAND, Episode, run_episode
from homebot.world.io import load_world


@pytest.fixture(scope="module")
def demo_trace(tmp_path_factory: pytest.TempPathFactory) -> Path:
    world = load_world("kejia_home")
    result, _ = run_episode(Episode(world=world, command=DEMO_COMMAND, backend="kinematic"))
    assert result.status == "success"
    path = tmp_path_factory.mktemp("trace") / "demo.json"
    path.write_text(json.dumps(result.trace.to_json()), encoding="utf-8")
    return path


def _serve(source: Any, port: int) -> tuple[str, Any]:
    from homebot.viz.viewer.live import start_server

    server, _ = start_server(source, "127.0.0.1", port, timeout=30)
    return f"http://127.0.0.1:{port}/", server


def _shot(page: Any, folder: Path, name: str) -> None:
    page.screenshot(path=str(folder / name), full_page=True)


def test_replay_shows_the_failed_findobj_at_the_kitchen_table(
    demo_trace: Path, browser: Any, free_port: Callable[[], int], artifacts: Path
) -> None:
    from homebot.viz.viewer.sources import TraceSource

    url, server = _serve(TraceSource(demo_trace), free_port())
    try:
        page = browser.new_page(viewport={"width": 1400, "height": 1000})
        page.goto(url)
        page.wait_for_function("window.viewer && window.viewer.doc !== null", timeout=60_000)
        # the moment the findObj on the kitchen table ends (not found), chosen with the slider
        t_fail = page.evaluate(
            "viewer.doc.steps.find(s => s.action === 'findObj(o_a3_1,kitchen_table)').t1"
        )
        page.locator("#slider").evaluate(
            "(el, t) => { el.value = String(t); el.dispatchEvent(new Event('input')); }", t_fail
        )
        assert page.locator("#near").inner_text() == "kitchen_table"
        assert page.locator("#room").inner_text() == "kitchen"
        current = page.locator("#plan li.current")
        assert current.count() == 1
        assert current.inner_text().startswith("findObj(o_a3_1,kitchen_table)")
        assert "failed" in (current.get_attribute("class") or "")
        now = page.locator("#timeline div.now").all_inner_texts()
        assert any("dropped assume(isPlaced(o_a3_1,kitchen_table))" in t for t in now), now
        assert "saw bottle1, bowl1, cup1" in page.locator("#camera").inner_text()
        # the kitchen-table assumption is gone, the cupboard one made in its place
        held = page.locator("#assumptions").inner_text()
        assert "assume(isPlaced(o_a3_1,cupboard))" in held and "kitchen_table" not in held
        _shot(page, artifacts, "viewer_failed_findobj.png")
        # a moment earlier the step is still running and nothing was dropped yet
        page.evaluate(f"viewer.seek({t_fail} - 0.3)")
        now = page.locator("#timeline div.now").all_inner_texts()
        assert not any("dropped" in t for t in now)
        assert "assume(isPlaced(o_a3_1,kitchen_table))" in page.locator("#assumptions").inner_text()
        # play moves time forward
        page.evaluate("viewer.seek(0)")
        page.click("#play")
        page.wait_for_function("viewer.t > 5", timeout=30_000)
        page.click("#play")
        assert page.evaluate("viewer.playing") is False
    finally:
        server.should_exit = True


def test_live_run_updates_the_page_as_it_goes(
    browser: Any, free_port: Callable[[], int], artifacts: Path
) -> None:
    from homebot.viz.viewer.live import run_live

    world = load_world("kejia_home")
    ep = Episode(world=world, command=DEMO_COMMAND, backend="symbolic")
    port = free_port()
    box: dict[str, Any] = {}
    seen: list[int] = []

    def go() -> None:
        box["run"] = run_live(ep, pace=8.0, port=port, announce=lambda s: None)

    runner = threading.Thread(target=go, daemon=True)
    runner.start()
    page = browser.new_page(viewport={"width": 1400, "height": 1000})
    import time

    deadline = time.monotonic() + 60
    while True:  # the server comes up with the run
        try:
            page.goto(f"http://127.0.0.1:{port}/")
            break
        except Exception:  # noqa: BLE001 - not listening yet
            if time.monotonic() > deadline:
                raise
            time.sleep(0.2)
    page.wait_for_function("window.viewer && window.viewer.doc !== null", timeout=60_000)
    while runner.is_alive() and time.monotonic() < deadline:
        seen.append(page.evaluate("viewer.doc.steps.length"))
        time.sleep(0.25)
    runner.join(timeout=30)
    page.wait_for_function("viewer.done === true", timeout=30_000)
    result, _, _, server = box["run"]
    try:
        assert result.status == "success"
        steps = page.evaluate("viewer.doc.steps.length")
        assert steps == result.trace.metrics["actions"]
        # the page saw the run grow: more than one distinct count of steps while it ran
        assert len(set(seen)) >= 3, seen
        assert page.locator("#outcome").inner_text().startswith("success")
        _shot(page, artifacts, "viewer_live_end.png")
    finally:
        server.should_exit = True
