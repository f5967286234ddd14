"""The map editor in a real headless Chromium (Playwright): load, draw, save, check the file.

Skipped only when /usr/bin/chromium is absent and not in CI; with CI=true a
missing browser is a failure.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import pytest

from homebot.maps.editor_format import read_map_text
from homebot.maps.grid import rasterise, save_map
from homebot.world.io import load_world


@pytest.fixture()
def server(tmp_path: Path, free_port: Callable[[], int]) -> Iterator[tuple[str, Path]]:
    import uvicorn

    from homebot.viz.editor import create_app

    world = load_world("kejia_home")
    save_map(rasterise(world, 0.05), tmp_path / "home.yaml")
    text = tmp_path / "home.txt"
    port = free_port()
    app = create_app(tmp_path / "home.yaml", text, port=port)
    config = uvicorn.Config(app, host="127.0.0.1", port=port, log_level="warning")
    srv = uvicorn.Server(config)
    thread = threading.Thread(target=srv.run, daemon=True)
    thread.start()
    deadline = time.monotonic() + 20
    while not srv.started:
        if time.monotonic() > deadline or not thread.is_alive():
            raise RuntimeError("the editor server did not start")
        time.sleep(0.05)
    yield f"http://127.0.0.1:{port}", text
    srv.should_exit = True
    thread.join(timeout=10)


def test_draw_two_rooms_and_a_door_then_save(
    server: tuple[str, Path], browser: Any, artifacts: Path
) -> None:
    url, text = server
    page = browser.new_page(viewport={"width": 1280, "height": 720})
    page.goto(url)
    page.wait_for_selector("body[data-ready='1']", timeout=15000)

    def drag(x1: float, y1: float, x2: float, y2: float) -> None:
        box = page.locator("#canvas").bounding_box()
        assert box is not None
        a = page.evaluate(f"editor.toScreen({x1}, {y1})")
        b = page.evaluate(f"editor.toScreen({x2}, {y2})")
        page.mouse.move(box["x"] + a[0], box["y"] + a[1])
        page.mouse.down()
        page.mouse.move(box["x"] + (a[0] + b[0]) / 2, box["y"] + (a[1] + b[1]) / 2)
        page.mouse.move(box["x"] + b[0], box["y"] + b[1])
        page.mouse.up()

    def validated_after(n: int) -> None:
        page.wait_for_function(f"Number(document.body.dataset.validations) > {n}")

    def problems_show(test: str) -> None:
        """Wait (15 s at most) until the problem list ``p`` passes ``test``."""
        js = "() => { const p = [...document.querySelectorAll('#problems li')]"
        js += f".map(li => li.textContent.trim()); return {test}; }}"
        try:
            page.wait_for_function(js, timeout=15000)
        except Exception as exc:  # noqa: BLE001 - say what the page showed instead
            shown = page.locator("#problems li").all_inner_texts()
            raise AssertionError(f"problems never passed {test!r}: {shown}") from exc

    # the kitchen as the study shows: draw, then name it
    page.click("#tool-room")
    drag(-8.5, -1.3, -5.5, 4.35)
    page.fill("#prop-name", "kitchen")
    drag(-5.5, -1.3, 0.0, 4.35)
    n = int(page.evaluate("editor.validations"))
    page.fill("#prop-name", "living_room")
    validated_after(n)
    # a door across their wall: its rooms are filled in from what it touches
    page.click("#tool-door")
    n = int(page.evaluate("editor.validations"))
    drag(-5.6, 0.8, -5.35, 2.05)
    validated_after(n)
    # a validation already running when the door was drawn may answer first (the
    # physical checks take a while): wait for the answer about the drawn door
    problems_show("p.some(t => t.includes('unnamed door'))")
    assert page.locator("#prop-room-a").input_value() == "kitchen"
    assert page.locator("#prop-room-b").input_value() == "living_room"
    n = int(page.evaluate("editor.validations"))
    page.fill("#prop-name", "living_room_kitchen")
    validated_after(n)
    problems_show("p.length === 1 && p[0] === 'no problems'")
    # a furniture drawn and deleted again
    page.click("#tool-furniture")
    drag(-8.45, 2.95, -7.75, 4.1)
    page.click("#delete")
    page.click("#tool-select")

    page.click("#save")
    page.wait_for_selector("body[data-saved='200']", timeout=10000)
    assert "saved" in page.locator("#status").inner_text()
    page.screenshot(path=str(artifacts / "editor.png"))

    saved = read_map_text(text)
    assert saved.room_names == ("kitchen", "living_room")
    assert saved.rooms[0].rect.as_tuple() == (-8.5, -1.3, -5.5, 4.35)
    assert saved.rooms[1].rect.as_tuple() == (-5.5, -1.3, 0.0, 4.35)
    (door,) = saved.doors
    assert door.name == "living_room_kitchen"
    assert door.rooms == ("kitchen", "living_room")
    assert door.rect.as_tuple() == (-5.6, 0.8, -5.35, 2.05)
    assert saved.furniture == ()
    assert (artifacts / "editor.png").stat().st_size > 10_000


def test_accept_proposal_add_move_and_resize_furniture_then_save_world(
    server: tuple[str, Path], browser: Any
) -> None:
    from homebot.world.check import check_world

    url, text = server
    page = browser.new_page(viewport={"width": 1280, "height": 720})
    page.goto(url)
    page.wait_for_selector("body[data-ready='1']", timeout=15000)
    box = page.locator("#canvas").bounding_box()
    assert box is not None

    def at(x: float, y: float) -> tuple[float, float]:
        sx, sy = page.evaluate(f"editor.toScreen({x}, {y})")
        return box["x"] + sx, box["y"] + sy

    def drag(a: tuple[float, float], b: tuple[float, float]) -> None:
        page.mouse.move(*at(*a))
        page.mouse.down()
        page.mouse.move(*at((a[0] + b[0]) / 2, (a[1] + b[1]) / 2))
        page.mouse.move(*at(*b))
        page.mouse.up()

    page.click("#propose")
    page.wait_for_function("editor.entities.filter(e => e.type === 'room').length === 7")
    page.click("#tool-furniture")
    drag((-7.5, -0.5), (-6.5, 0.3))
    page.fill("#prop-name", "kitchen_table")
    page.fill("#prop-height", "0.75")
    page.click("#tool-select")
    drag((-7.0, -0.1), (-6.8, 0.1))  # move by (+0.2, +0.2)
    drag((-6.3, 0.5), (-6.0, 0.6))  # resize by the top-right corner handle
    rect = page.evaluate("editor.entities.find(e => e.name === 'kitchen_table').rect")
    assert rect == [-7.3, -0.3, -6.0, 0.6]
    page.click("#save-world")
    page.wait_for_selector("body[data-saved='200']", timeout=15000)

    world = load_world(text.with_name("home.world.yaml"))
    assert len(world.rooms) == 7 and len(world.doors) == 7
    table = world.location("kitchen_table")
    assert table.rect.as_tuple() == (-7.3, -0.3, -6.0, 0.6)
    assert table.height == 0.75
    assert world.room(table.room).rect.contains(*table.rect.center)
    assert check_world(world) == []
    assert read_map_text(text).furniture[0].name == "kitchen_table"
