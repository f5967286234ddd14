"""The editor server refuses writes from anyone but its own page, and bounds what it reads.

A cross-origin POST, a wrong Host and a missing token are 403 and change
nothing; a 50 MB body is refused before it is read; deep JSON is 422;
validation runs off the event loop (a GET is answered while a big validate
runs); temporary files left by a killed save are removed at start. The app
is the real one, through Starlette's test client and a real uvicorn on
127.0.0.1.
"""

from __future__ import annotations

import asyncio
import json
import socket
import threading
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

pytest.importorskip("fastapi")
import httpx  # noqa: E402
from fastapi.testclient import TestClient  # noqa: E402

from homebot.viz.editor import create_app  # noqa: E402
from homebot.viz.editor.guard import MAX_JSON_DEPTH, Gate  # noqa: E402

ROOMS = [
    {"type": "room", "name": "hall", "rect": [0, 0, 3, 3]},
    {"type": "room", "name": "den", "rect": [3, 0, 6, 3]},
]
SAVE = json.dumps({"entities": ROOMS})
LOCAL = "http://127.0.0.1:8000"


@pytest.fixture()
def app_and_file(tmp_path: Path) -> tuple[Any, Path]:
    text = tmp_path / "home.txt"
    return create_app(None, text, port=8000), text


def _post(c: TestClient, body: str = SAVE, **headers: str) -> httpx.Response:
    return c.post("/api/save", content=body.encode(), headers=headers)


def test_the_page_carries_the_token_and_its_own_writes_pass(app_and_file: Any) -> None:
    app, text = app_and_file
    c = TestClient(app, base_url="http://127.0.0.1:8000")
    page = c.get("/").text
    token = app.state.token
    assert len(token) >= 32 and f'content="{token}"' in page
    r = _post(c, **{"Content-Type": "application/json", "X-Homebot-Token": token,
                    "Origin": "http://127.0.0.1:8000"})  # fmt: skip
    assert r.status_code == 200, r.text
    assert text.exists()
    # a second app has another token
    assert create_app(None, text).state.token != token


@pytest.mark.parametrize(
    ("base", "headers", "status"),
    [
        # a cross-site form or fetch: text/plain needs no CORS preflight
        (LOCAL, {"Origin": "http://evil.example", "Content-Type": "text/plain"}, 403),
        ("http://127.0.0.1:8000", {"Origin": "http://evil.example", "TOKEN": ""}, 403),
        ("http://127.0.0.1:8000", {"Origin": "http://127.0.0.1:9999", "TOKEN": ""}, 403),
        # DNS rebinding: the right origin's page, a foreign Host
        ("http://evil.example:8000", {"TOKEN": ""}, 403),
        ("http://127.0.0.1:8001", {"TOKEN": ""}, 403),
        # no token, a wrong token
        ("http://127.0.0.1:8000", {"Content-Type": "application/json"}, 403),
        (LOCAL, {"Content-Type": "application/json", "X-Homebot-Token": "x"}, 403),
        # the right token, but not JSON
        ("http://127.0.0.1:8000", {"Content-Type": "text/plain", "TOKEN": ""}, 415),
    ],
)  # fmt: skip
def test_foreign_writes_are_refused_and_change_nothing(
    app_and_file: Any, base: str, headers: dict[str, str], status: int
) -> None:
    app, text = app_and_file
    if "TOKEN" in headers:
        del headers["TOKEN"]
        headers["X-Homebot-Token"] = app.state.token
        headers.setdefault("Content-Type", "application/json")
    c = TestClient(app, base_url=base)
    r = _post(c, **headers)
    assert r.status_code == status, r.text
    assert not text.exists()
    assert not list(text.parent.iterdir())


def test_a_wrong_host_cannot_read_the_state(app_and_file: Any) -> None:
    app, _text = app_and_file
    r = TestClient(app, base_url="http://rebound.example:8000").get("/api/state")
    assert r.status_code == 403 and "semantic_path" not in r.text
    assert TestClient(app, base_url="http://localhost:8000").get("/api/state").status_code == 200


def test_deep_json_is_422_not_500(app_and_file: Any) -> None:
    app, text = app_and_file
    headers = {"X-Homebot-Token": app.state.token, "Content-Type": "application/json"}
    c = TestClient(app, base_url=LOCAL, headers=headers)
    deep = '{"entities": ' + "[" * 100_000 + "]" * 100_000 + "}"
    for url in ("/api/save", "/api/validate"):
        r = c.post(url, content=deep.encode())
        assert r.status_code == 422, r.text[:200]
        assert "nested deeper" in r.json()["error"]
    shallow = '{"entities": ' + "[" * (MAX_JSON_DEPTH - 1) + "]" * (MAX_JSON_DEPTH - 1) + "}"
    assert c.post("/api/validate", content=shallow.encode()).status_code == 400
    assert not text.exists()


def test_a_body_is_cut_off_at_the_limit_while_it_is_read() -> None:
    """The gate pulls chunks only until the limit: a 50 MB stream costs at most the limit."""
    reached: list[str] = []

    async def app(scope: Any, receive: Any, send: Any) -> None:
        reached.append("app")

    pulled = 0

    async def receive() -> dict[str, Any]:
        nonlocal pulled
        pulled += 1
        return {"type": "http.request", "body": b"x" * 1_000_000, "more_body": pulled < 50}

    sent: list[dict[str, Any]] = []

    async def send(message: dict[str, Any]) -> None:
        sent.append(message)

    scope = {"type": "http", "method": "POST", "headers": [
        (b"host", b"127.0.0.1:8000"), (b"x-homebot-token", b"t"),
        (b"content-type", b"application/json")]}  # fmt: skip
    gate = Gate(app, {"127.0.0.1:8000"}, "t", max_body=5_000_000)
    asyncio.run(gate(scope, receive, send))
    assert sent[0]["status"] == 413 and not reached
    assert pulled == 6  # 6 MB read of the 50 MB offered


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port: int = s.getsockname()[1]
        return port


@pytest.fixture()
def server(tmp_path: Path) -> Iterator[tuple[str, Any, Path]]:
    import uvicorn

    port = _free_port()
    text = tmp_path / "home.txt"
    app = create_app(None, text, port=port)
    srv = uvicorn.Server(uvicorn.Config(app, host="127.0.0.1", port=port, log_level="warning"))
    thread = threading.Thread(target=srv.run, daemon=True)
    thread.start()
    deadline = time.monotonic() + 30
    while not srv.started:
        if time.monotonic() > deadline or not thread.is_alive():
            raise RuntimeError("the editor server did not start")
        time.sleep(0.05)
    yield f"127.0.0.1:{port}", app, text
    srv.should_exit = True
    thread.join(timeout=10)


def test_a_50_mb_body_is_refused_before_it_is_read(server: tuple[str, Any, Path]) -> None:
    addr, app, text = server
    host, port = addr.split(":")
    with socket.create_connection((host, int(port)), timeout=30) as s:
        head = (
            f"POST /api/save HTTP/1.1\r\nHost: {addr}\r\nContent-Type: application/json\r\n"
            f"X-Homebot-Token: {app.state.token}\r\nContent-Length: {50 * 1024 * 1024}\r\n\r\n"
        )
        s.sendall(head.encode() + b"{")  # one byte of the 50 MB: the answer comes anyway
        answer = s.recv(4096).decode("latin-1")
    assert answer.startswith("HTTP/1.1 413"), answer[:200]
    assert not text.exists()


def test_a_get_is_answered_while_a_big_validate_runs(
    server: tuple[str, Any, Path], monkeypatch: pytest.MonkeyPatch
) -> None:
    addr, app, _text = server
    import homebot.viz.editor.app as editor_app

    real = editor_app.validate

    def slow_validate(smap: Any) -> Any:  # a validate that surely outlasts the GET
        time.sleep(2.0)
        return real(smap)

    monkeypatch.setattr(editor_app, "validate", slow_validate)
    n = 2400
    ents: list[dict[str, Any]] = []
    for i in range(n):
        ents.append({"type": "room", "name": f"r{i}", "rect": [2 * i, 0, 2 * i + 2, 2]})
    for i in range(n - 1):
        ents.append({"type": "door", "name": f"d{i}", "rect": [2 * i + 1.9, 0.5, 2 * i + 2.1, 1.5],
                     "rooms": [f"r{i}", f"r{i + 1}"]})  # fmt: skip
    headers = {"X-Homebot-Token": app.state.token}
    finished: dict[str, float] = {}

    def validate() -> None:
        with httpx.Client(base_url=f"http://{addr}", timeout=120) as c:
            r = c.post("/api/validate", json={"entities": ents}, headers=headers)
            assert r.status_code == 200, r.text[:200]
        finished["validate"] = time.monotonic()

    worker = threading.Thread(target=validate)
    worker.start()
    time.sleep(0.3)  # the validate is on its way
    with httpx.Client(base_url=f"http://{addr}", timeout=120) as c:
        assert c.get("/api/state").status_code == 200
    finished["get"] = time.monotonic()
    worker.join(timeout=120)
    # on the event loop, the GET would wait for the whole validate
    assert finished["get"] < finished["validate"]


def test_temp_files_of_a_killed_save_are_removed_at_start(tmp_path: Path) -> None:
    text = tmp_path / "home.txt"
    stale = [tmp_path / ".home.txt.abc123.tmp", tmp_path / ".home.world.yaml.x9.tmp"]
    other = tmp_path / ".notes.txt.q.tmp"  # another file's: left alone
    for f in [*stale, other]:
        f.write_text("half a save")
    create_app(None, text)
    assert [f.exists() for f in stale] == [False, False]
    assert other.exists()
