"""The map editor's web server (FastAPI): serves the page, validates and saves.

Endpoints (all JSON unless noted):

* ``GET /`` — the editor page (``static/index.html``); ``GET /static/...`` its script.
* ``GET /api/state`` — the grid's geometry (or ``null``), the entities, file paths.
* ``GET /api/grid.png`` — the occupancy grid as a PNG (top row = highest y).
* ``POST /api/validate`` ``{"entities": [...]}`` — ``{"problems": [...]}``.
* ``GET /api/proposal`` — rooms and doors segmented from the grid
  (:func:`homebot.maps.segment.propose_semantic_map`).
* ``POST /api/save`` ``{"entities": [...], "world": bool}`` — checks everything
  first, then writes the text file (and, with ``world``, the world file)
  atomically under a lock. A malformed request is a 400, an invalid map a
  422, each with ``{"error": ..., "problems": [...]}``, and nothing on disk
  changes.

The server holds no state besides the paths: the browser's list is the
working copy, and the files are the saved one.

Every request passes :class:`~homebot.viz.editor.guard.Gate` first: the
``Host`` must be the served address, and every POST must come from the page
itself (its ``Origin``, the per-session token the page carries, JSON) with a
body of at most :data:`MAX_BODY_BYTES`, counted while it is read. Validation
and saving run in a worker thread, so the event loop keeps answering while
a big map is checked. Temporary files that a killed save left beside the
edited files are removed at start.
"""

import io
import json
import secrets
import threading
from pathlib import Path
from typing import Any

import numpy as np

from homebot.errors import HomebotError, InputError
from homebot.maps.editor_format import format_map_text, read_map_text
from homebot.maps.grid import OccupancyGrid, load_map
from homebot.maps.import_world import read_facts, world_from_semantic
from homebot.maps.semantic import SemanticMap, validate
from homebot.sim.feasible import check_all
from homebot.viz.editor.guard import Gate, allowed_hosts
from homebot.viz.editor.model import entities_to_map, map_to_entities, problems_json
from homebot.world.io import atomic_write_text, dumps_world
from homebot.world.schema import SourceMap

__all__ = [
    "MAX_BODY_BYTES",
    "TOKEN_PLACEHOLDER",
    "create_app",
    "serve_editor",
    "default_world_path",
    "remove_stale_temp_files",
]

#: Where the page template carries the session token.
TOKEN_PLACEHOLDER = "__HOMEBOT_TOKEN__"

#: Requests larger than this are refused with 413.
MAX_BODY_BYTES = 5_000_000

_STATIC = Path(__file__).with_name("static")


def default_world_path(semantic_path: Path) -> Path:
    """Where "save world" writes by default: ``home.txt`` → ``home.world.yaml``."""
    return semantic_path.with_name(semantic_path.stem + ".world.yaml")


def remove_stale_temp_files(*targets: Path) -> list[Path]:
    """Remove the temporary files an interrupted atomic write of ``targets`` left behind.

    :mod:`homebot.fileio` writes ``.NAME.XXXX.tmp`` beside ``NAME``; a save
    killed between creating and renaming it leaves one. Only those of the
    given targets are touched. Returns what was removed.
    """
    removed: list[Path] = []
    for target in targets:
        if not target.parent.is_dir():
            continue
        for tmp in target.parent.glob(f".{target.name}.*.tmp"):
            try:
                tmp.unlink()
                removed.append(tmp)
            except OSError:
                pass
    return removed


def create_app(
    grid_path: str | Path | None,
    semantic_path: str | Path,
    *,
    world_path: str | Path | None = None,
    facts_path: str | Path | None = None,
    host: str = "127.0.0.1",
    port: int = 8000,
    token: str | None = None,
) -> Any:
    """Build the editor app.

    Args:
        grid_path: a ROS map_server YAML to show and segment, or ``None``.
        semantic_path: the map-editor text file to edit; read when it exists,
            written on save.
        world_path: where "save world" writes; default :func:`default_world_path`.
        facts_path: a facts file (see :mod:`homebot.maps.import_world`) used when
            saving a world, or ``None`` for an empty home.
        host: the address the server is reached at (its ``Host`` header).
        port: the port it listens on.
        token: the session token (default: a fresh random one, ``app.state.token``).

    Returns:
        A :class:`fastapi.FastAPI` application.

    Raises:
        InputError: an unreadable grid, text file or facts file.
    """
    from fastapi import FastAPI, Request
    from fastapi.responses import HTMLResponse, JSONResponse, Response
    from fastapi.staticfiles import StaticFiles
    from starlette.concurrency import run_in_threadpool

    sem = Path(semantic_path)
    world_out = Path(world_path) if world_path is not None else default_world_path(sem)
    grid = load_map(grid_path) if grid_path is not None else None
    initial = read_map_text(sem) if sem.exists() else SemanticMap()
    facts: dict[str, Any] = {}
    facts_src: SourceMap | None = None
    if facts_path is not None:
        facts, facts_src = read_facts(facts_path)
    if not sem.parent.is_dir():
        raise InputError(str(sem), "its folder does not exist")
    lock = threading.Lock()
    png = _grid_png(grid) if grid is not None else b""
    remove_stale_temp_files(sem, world_out)
    session = token or secrets.token_urlsafe(32)
    page = (_STATIC / "index.html").read_text(encoding="utf-8").replace(TOKEN_PLACEHOLDER, session)

    app = FastAPI(title="homebot map editor", docs_url=None, redoc_url=None, openapi_url=None)
    app.state.token = session
    app.add_middleware(
        Gate, hosts=allowed_hosts(host, port), token=session, max_body=MAX_BODY_BYTES
    )
    app.mount("/static", StaticFiles(directory=_STATIC), name="static")

    def fail(status: int, error: str, problems: list[dict[str, Any]] | None = None) -> Any:
        return JSONResponse({"error": error, "problems": problems or []}, status_code=status)

    async def body(request: Request) -> Any:
        raw = await request.body()  # bounded and depth-checked by the Gate
        if len(raw) > MAX_BODY_BYTES:
            raise _Refused(413, f"request larger than {MAX_BODY_BYTES} bytes")
        try:
            data = json.loads(raw)
        except (ValueError, UnicodeDecodeError):
            raise _Refused(400, "the request is not JSON") from None
        except RecursionError:
            raise _Refused(422, "the JSON nests too deep") from None
        if not isinstance(data, dict) or "entities" not in data:
            raise _Refused(400, 'expected {"entities": [...]}')
        return data

    @app.exception_handler(_Refused)
    async def refused(request: Request, exc: _Refused) -> Any:
        return fail(exc.status, exc.message)

    @app.exception_handler(InputError)
    async def bad_input(request: Request, exc: InputError) -> Any:
        return fail(400, str(exc))

    @app.get("/")
    def index() -> Any:
        return HTMLResponse(page, headers={"Cache-Control": "no-store"})

    @app.get("/api/state")
    def state() -> Any:
        current = read_map_text(sem) if sem.exists() else initial
        return {
            "grid": _grid_json(grid) if grid is not None else None,
            "entities": map_to_entities(current),
            "semantic_path": str(sem),
            "world_path": str(world_out),
        }

    @app.get("/api/grid.png")
    def grid_png() -> Any:
        if grid is None:
            return fail(404, "no grid was given")
        return Response(png, media_type="image/png")

    @app.get("/api/proposal")
    def proposal() -> Any:
        if grid is None:
            return fail(409, "no grid was given, so there is nothing to segment")
        from homebot.maps.segment import propose_semantic_map

        return {"entities": map_to_entities(propose_semantic_map(grid))}

    def problems_of(entities: Any) -> Any:
        smap, index = entities_to_map(entities)
        problems = problems_json(validate(smap), index)
        if not problems:  # a usable map: what would the robot make of the world?
            problems = world_problems(smap)
        return {"problems": problems}

    @app.post("/api/validate")
    async def check(request: Request) -> Any:
        data = await body(request)
        return await run_in_threadpool(problems_of, data["entities"])

    def world_problems(smap: SemanticMap) -> list[dict[str, Any]]:
        """The world's plausibility and physical problems (world check), as live problems."""
        try:
            world = world_from_semantic(smap, facts, name=_name(sem), source=facts_src)
        except HomebotError:
            return []  # the save reports what the facts lack
        return [
            {
                "entity": -1,
                "type": p.severity,
                "name": p.where,
                "message": p.message,
                "hint": "",
            }
            for p in check_all(world)
        ]

    @app.post("/api/save")
    async def save(request: Request) -> Any:
        data = await body(request)
        want_world = data.get("world", False)
        if not isinstance(want_world, bool):
            return fail(400, "world: expected true or false")
        return await run_in_threadpool(save_checked, data["entities"], want_world)

    def save_checked(entities: Any, want_world: bool) -> Any:
        smap, index = entities_to_map(entities)
        problems = problems_json(validate(smap), index)
        if problems:
            return fail(422, f"{len(problems)} problem(s); nothing saved", problems)
        text = format_map_text(smap)
        world_text = ""
        if want_world:
            world = world_from_semantic(smap, facts, name=_name(sem), source=facts_src)
            bad = [p for p in check_all(world) if p.severity == "error"]
            if bad:
                listed = [
                    {"entity": -1, "type": "", "name": p.where, "message": p.message, "hint": ""}
                    for p in bad
                ]
                return fail(422, f"the world has {len(bad)} problem(s); nothing saved", listed)
            world_text = dumps_world(world)
        with lock:
            atomic_write_text(sem, text)
            saved = [str(sem)]
            if want_world:
                atomic_write_text(world_out, world_text)
                saved.append(str(world_out))
        return {"saved": saved}

    return app


class _Refused(Exception):
    def __init__(self, status: int, message: str) -> None:
        super().__init__(message)
        self.status = status
        self.message = message


def _name(sem: Path) -> str:
    import re

    stem = re.sub(r"[^a-z0-9_]", "_", sem.stem.lower())
    return stem if stem[:1].isalpha() else f"home_{stem}"


def _grid_json(grid: OccupancyGrid) -> dict[str, Any]:
    b = grid.bounds
    return {
        "rows": grid.rows,
        "cols": grid.cols,
        "resolution": grid.resolution,
        "origin": list(grid.origin),
        "bounds": [b.x1, b.y1, b.x2, b.y2],
    }


def _grid_png(grid: OccupancyGrid) -> bytes:
    from PIL import Image

    pixels = np.where(grid.occupied, 0, 254).astype(np.uint8)
    if grid.unknown is not None:
        pixels = np.where(grid.unknown, 205, pixels).astype(np.uint8)
    buf = io.BytesIO()
    Image.fromarray(np.ascontiguousarray(np.flipud(pixels))).save(buf, format="PNG")
    return buf.getvalue()


def serve_editor(
    grid_path: str | Path | None,
    semantic_path: str | Path,
    host: str = "127.0.0.1",
    port: int = 8000,
    *,
    world_path: str | Path | None = None,
    facts_path: str | Path | None = None,
) -> None:
    """Serve the editor until interrupted (``homebot edit [MAP.yaml] --semantic FILE``)."""
    import uvicorn

    app = create_app(
        grid_path, semantic_path, world_path=world_path, facts_path=facts_path, host=host, port=port
    )
    uvicorn.run(app, host=host, port=port, log_level="warning")
