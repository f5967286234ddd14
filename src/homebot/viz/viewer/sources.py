"""What the viewer shows: one trace file, a bench folder, or a run in progress.

A source answers three questions the web app asks: what kind it is, the
replay document of a run (:func:`homebot.viz.replay.replay_document`), and —
for a bench folder — the table of episodes. It reads files only; it never
changes them.

Bench folders are what ``homebot bench --out DIR`` writes: ``results.csv``
(one row per episode), ``summary.json``, and the kept traces under
``traces/`` (:func:`homebot.eval.episode.trace_file`), and the worlds the
bench generated under ``worlds/`` (:mod:`homebot.eval.folder`).
"""

from __future__ import annotations

import json
import threading
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from homebot.errors import InputError
from homebot.eval.episode import row_id as replay_id
from homebot.eval.episode import trace_file
from homebot.eval.folder import TRACES_DIR, WORLDS_DIR
from homebot.viz.replay import replay_document
from homebot.world.model import World

__all__ = ["TraceSource", "BenchSource", "LiveSource", "open_source", "resolve_world"]


def resolve_world(name: str, folders: tuple[Path, ...] = ()) -> World:
    """The world a trace names: a file in ``folders``, a bundled world, or a generated home.

    Raises:
        InputError: no such world could be found (the message says where it looked).
    """
    from homebot.world.io import load_world

    for folder in folders:
        for cand in (folder / f"{name}.yaml", folder / WORLDS_DIR / f"{name}.yaml"):
            if cand.is_file():
                return load_world(cand)
    from homebot.eval.scenario import home_by_name

    home = home_by_name(name)
    if home is not None:
        return home
    try:
        return load_world(name)
    except InputError:
        where = ", ".join(str(f) for f in folders) or "no folder"
        raise InputError(
            name or "trace: world",
            f"world {name!r} is neither bundled nor a file in {where}",
            "pass --world NAME_OR_FILE",
        ) from None


def _read_trace(path: Path) -> dict[str, Any]:
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as exc:
        raise InputError(str(path), f"cannot read the trace ({exc.strerror})") from None
    try:
        data = json.loads(text)
    except ValueError as exc:
        raise InputError(
            str(path), f"not JSON: {str(exc)[:120]}", "pass a trace written by --json"
        ) from None
    if not isinstance(data, dict) or not isinstance(data.get("events"), list):
        raise InputError(
            str(path), "not a trace (no 'events' list)", "pass a trace written by --json"
        )
    return data


@dataclass
class TraceSource:
    """One saved trace (the JSON ``homebot run --json`` prints)."""

    path: Path
    world: World | None = None
    kind: str = "run"
    _doc: dict[str, Any] | None = field(default=None, repr=False)

    def trace_data(self) -> dict[str, Any]:
        """The trace as read from the file.

        Raises:
            InputError: unreadable, not JSON, or not a trace.
        """
        return _read_trace(self.path)

    def document(self) -> dict[str, Any]:
        """The replay document (built once)."""
        if self._doc is None:
            trace = _read_trace(self.path)
            world = self.world or resolve_world(
                str(trace.get("world", "kejia_home")), (self.path.parent,)
            )
            self._doc = replay_document(trace, world)
        return self._doc


@dataclass
class BenchSource:
    """A bench folder: the episode table, and a replay for every row with a kept trace."""

    folder: Path
    world: World | None = None
    kind: str = "bench"
    _rows: list[dict[str, Any]] | None = field(default=None, repr=False)
    _docs: dict[str, dict[str, Any]] = field(default_factory=dict, repr=False)

    def rows(self) -> list[dict[str, Any]]:
        """Every row of ``results.csv`` plus ``id`` and ``has_trace``."""
        if self._rows is None:
            import csv

            path = self.folder / "results.csv"
            try:
                text = path.read_text(encoding="utf-8")
            except OSError as exc:
                raise InputError(
                    str(path),
                    f"cannot read the results ({exc.strerror})",
                    "pass a folder written by bench --out",
                ) from None
            kept = {p.stem for p in (self.folder / TRACES_DIR).glob("*.json")}
            rows = []
            for rec in csv.DictReader(text.splitlines()):
                key = (rec.get("scenario", ""), rec.get("planner", ""), rec.get("seed", ""))
                rid = trace_file(*key)[: -len(".json")]  # type: ignore[arg-type]
                rows.append(
                    {**rec, "id": rid, "replay": replay_id(*key), "has_trace": rid in kept}  # type: ignore[arg-type]
                )
            self._rows = rows
        return self._rows

    def summary(self) -> dict[str, Any]:
        """``summary.json`` when present, else ``{}``."""
        path = self.folder / "summary.json"
        try:
            data = json.loads(path.read_text(encoding="utf-8"))
        except (OSError, ValueError):
            return {}
        return data if isinstance(data, dict) else {}

    def document(self, rid: str) -> dict[str, Any]:
        """The replay document of row ``rid``.

        Raises:
            InputError: no such row, or its trace was not kept.
        """
        if rid not in self._docs:
            if not any(r["id"] == rid for r in self.rows()):
                raise InputError(rid, "no such episode in this bench folder")
            path = self.folder / TRACES_DIR / f"{rid}.json"
            if not path.is_file():
                raise InputError(rid, "its trace was not kept", "rerun the bench with --traces all")
            trace = _read_trace(path)
            world = self.world or resolve_world(
                str(trace.get("world", "")), (self.folder, path.parent)
            )
            self._docs[rid] = replay_document(trace, world)
        return self._docs[rid]


@dataclass
class LiveSource:
    """A run in progress: the trace the executive is filling, read as it grows.

    ``version`` changes whenever the trace gained events or the run ended; the
    page's event stream (``/api/live``) watches it.
    """

    world: World
    pace: float | None = None
    kind: str = "live"
    trace: Any = None
    done: bool = False
    lock: threading.Lock = field(default_factory=threading.Lock, repr=False)

    def attach(self, trace: Any, recorder: Any) -> None:
        """Called by the session before the first action (``run_episode(follow=...)``)."""
        with self.lock:
            self.trace = trace

    def finish(self) -> None:
        """The run has ended."""
        with self.lock:
            self.done = True

    @property
    def version(self) -> int:
        """A number that grows with every event and once more at the end."""
        trace = self.trace
        n = len(trace.events) + len(trace.truth) if trace is not None else 0
        return 2 * n + (1 if self.done else 0)

    def document(self) -> dict[str, Any]:
        """The replay document of the run so far (``live`` and ``done`` added)."""
        with self.lock:
            trace = self.trace
            done = self.done
        if trace is None:
            data: dict[str, Any] = {"command": "", "events": [], "world": self.world.name}
        else:
            data = trace.to_json()
        doc = replay_document(data, self.world, scans=False)
        doc["live"] = not done
        doc["done"] = done
        return doc


def open_source(path: str | Path, world: World | None = None) -> TraceSource | BenchSource:
    """A trace file or a bench folder, by what ``path`` is.

    Raises:
        InputError: the path does not exist, or is a folder without ``results.csv``.
    """
    p = Path(path)
    if p.is_dir():
        if not (p / "results.csv").is_file():
            raise InputError(
                str(p),
                "a folder without results.csv",
                "pass a trace JSON or a folder written by bench --out",
            )
        return BenchSource(p, world)
    if not p.is_file():
        raise InputError(str(p), "no such file or folder", "pass a trace JSON or a bench folder")
    return TraceSource(p, world)
