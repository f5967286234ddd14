"""The viewer's web server (FastAPI): a replay page for a run, a table for a bench.

Endpoints (read-only; every other method is refused):

* ``GET /`` — the page (``static/index.html``); ``GET /static/...`` its script and style.
* ``GET /api/info`` — ``{"kind": "run" | "bench" | "live"}``.
* ``GET /api/replay`` — the replay document of the run (a trace file or the live run).
* ``GET /api/bench`` — ``{"rows": [...], "summary": {...}}`` of a bench folder.
* ``GET /api/replay/{row}`` — the replay document of one bench row with a kept trace.
* ``GET /api/live`` — server-sent events: ``{"version": n, "done": bool}`` whenever the
  live run changed; the page then fetches ``/api/replay``.

The server binds 127.0.0.1 by default and answers only requests whose
``Host`` is the address it serves (so a page of another site cannot reach it
through DNS rebinding). It never writes: the viewer only observes.
"""

from __future__ import annotations

import asyncio
import json
from pathlib import Path
from typing import Any

from homebot.errors import HomebotError, InputError
from homebot.viz.viewer.sources import BenchSource, LiveSource, TraceSource

__all__ = ["create_viewer_app", "serve_viewer", "allowed_hosts"]

_STATIC = Path(__file__).with_name("static")

Source = TraceSource | BenchSource | LiveSource


def allowed_hosts(host: str, port: int) -> frozenset[str]:
    """The ``Host`` header values the server answers: its address, with and without port."""
    names = {host, "127.0.0.1", "localhost"} if host in ("127.0.0.1", "localhost") else {host}
    return frozenset({*names, *(f"{n}:{port}" for n in names)})


def create_viewer_app(source: Source, *, hosts: frozenset[str] | None = None) -> Any:
    """Build the viewer app for ``source``.

    Args:
        source: a trace, a bench folder or a live run.
        hosts: the ``Host`` values to answer (:func:`allowed_hosts`); ``None``
            answers any (only for tests that call the app in process).
    """
    from fastapi import FastAPI, Request
    from fastapi.responses import FileResponse, JSONResponse, StreamingResponse
    from fastapi.staticfiles import StaticFiles

    app = FastAPI(title="homebot viewer", docs_url=None, redoc_url=None, openapi_url=None)
    app.mount("/static", StaticFiles(directory=_STATIC), name="static")

    @app.middleware("http")
    async def guard(request: Request, call_next: Any) -> Any:
        if request.method not in ("GET", "HEAD"):
            return JSONResponse({"error": "the viewer is read-only"}, status_code=405)
        if hosts is not None and request.headers.get("host", "") not in hosts:
            return JSONResponse({"error": "wrong Host"}, status_code=403)
        return await call_next(request)

    def fail(status: int, error: str) -> Any:
        return JSONResponse({"error": error}, status_code=status)

    @app.exception_handler(HomebotError)
    async def bad(request: Request, exc: HomebotError) -> Any:
        return fail(404 if isinstance(exc, InputError) else 400, str(exc))

    @app.get("/")
    def index() -> Any:
        return FileResponse(_STATIC / "index.html", media_type="text/html")

    @app.get("/api/info")
    def info() -> Any:
        pace = getattr(source, "pace", None)
        return {"kind": source.kind, **({"pace": pace} if pace else {})}

    @app.get("/api/replay")
    def replay() -> Any:
        if isinstance(source, BenchSource):
            return fail(404, "a bench folder: open a row with /api/replay/{row}")
        return source.document()

    @app.get("/api/bench")
    def bench() -> Any:
        if not isinstance(source, BenchSource):
            return fail(404, "not a bench folder")
        return {"rows": source.rows(), "summary": source.summary()}

    @app.get("/api/replay/{row}")
    def replay_row(row: str) -> Any:
        if not isinstance(source, BenchSource):
            return fail(404, "not a bench folder")
        return source.document(row)

    @app.get("/api/live")
    async def live() -> Any:
        if not isinstance(source, LiveSource):
            return fail(404, "not a live run")

        async def stream() -> Any:
            seen = -1
            while True:
                version, done = source.version, source.done
                if version != seen:
                    seen = version
                    yield f"data: {json.dumps({'version': version, 'done': done})}\n\n"
                if done:
                    return
                await asyncio.sleep(0.1)

        return StreamingResponse(stream(), media_type="text/event-stream")

    return app


def serve_viewer(source: Source, host: str = "127.0.0.1", port: int = 8010) -> Any:
    """A uvicorn server for ``source`` (call ``.run()``, or run it in a thread)."""
    import uvicorn

    app = create_viewer_app(source, hosts=allowed_hosts(host, port))
    config = uvicorn.Config(app, host=host, port=port, log_level="warning")
    return uvicorn.Server(config)
