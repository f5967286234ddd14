"""A bench folder you can open: what ``bench --out DIR`` writes beside the rows.

* ``run.json``: how the batch was asked for (the suite by bundled name or
  absolute path with the SHA-256 of its text, planners, seeds, level,
  backend, limit, which traces were kept), so :mod:`homebot.eval.replay`
  can rebuild any row's episode;
* ``worlds/<home>.yaml``: every generated home as a world file
  (``homebot run --world DIR/worlds/home_6r_12o_s42.yaml``);
* ``traces/<scenario>__<planner>__<seed>.json``: the trace of every failed
  episode (of every episode with ``traces="all"``), written by the process
  that ran it (:func:`homebot.eval.episode.run_one`).
"""

from __future__ import annotations

import hashlib
import json
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from homebot.errors import InputError, UnknownNameError
from homebot.eval.episode import TRACE_POLICIES, EpisodeSpec
from homebot.eval.scenario import HomeSpec, _world_cached
from homebot.fileio import atomic_write_text

__all__ = [
    "RUN_FILE",
    "TRACES_DIR",
    "WORLDS_DIR",
    "RunRecord",
    "suite_ref",
    "write_worlds",
    "write_run",
    "read_run",
    "check_traces",
]

RUN_FILE = "run.json"
TRACES_DIR = "traces"
WORLDS_DIR = "worlds"


@dataclass(frozen=True)
class RunRecord:
    """How a bench folder's batch was asked for (the arguments of ``bench``)."""

    suite: str
    suite_sha256: str
    planners: tuple[str, ...]
    seeds: tuple[int, ...] | None
    level: str | None
    backend: str | None
    limit: int | None
    traces: str
    domain: str | None = None

    def to_json(self) -> dict[str, Any]:
        """The record as JSON."""
        return {
            "suite": self.suite,
            "suite_sha256": self.suite_sha256,
            "planners": list(self.planners),
            "seeds": None if self.seeds is None else list(self.seeds),
            "level": self.level,
            "backend": self.backend,
            "limit": self.limit,
            "traces": self.traces,
            "domain": self.domain,
        }


def check_traces(traces: str) -> str:
    """``traces`` if it is a trace policy (``failed``, ``all``, ``none``)."""
    if traces not in TRACE_POLICIES:
        raise UnknownNameError("--traces", "trace policy", traces, TRACE_POLICIES)
    return traces


def suite_ref(suite: str) -> tuple[str, str]:
    """A suite argument as replay finds it again: (bundled name or absolute path, text SHA-256)."""
    from homebot.eval.suites import _bundled_dir, suite_names

    if suite in suite_names():
        path = _bundled_dir() / f"{suite}.yaml"
        ref = suite
    else:
        path = Path(suite).resolve()
        ref = str(path)
    try:
        text = path.read_bytes()
    except OSError as exc:
        raise InputError(str(path), f"cannot read the suite ({exc.strerror})") from None
    return ref, hashlib.sha256(text).hexdigest()


def write_worlds(folder: Path, episodes: Sequence[EpisodeSpec]) -> list[Path]:
    """Write every generated home of ``episodes`` to ``folder/worlds/<home>.yaml``."""
    from homebot.world.io import write_world

    homes = sorted(
        {e.scenario.world for e in episodes if isinstance(e.scenario.world, HomeSpec)}, key=str
    )
    out: list[Path] = []
    if not homes:
        return out
    (folder / WORLDS_DIR).mkdir(parents=True, exist_ok=True)
    for home in homes:
        path = folder / WORLDS_DIR / f"{home}.yaml"
        write_world(_world_cached(home), path)
        out.append(path)
    return out


def write_run(folder: Path, record: RunRecord) -> Path:
    """Write ``run.json`` (atomically)."""
    path = folder / RUN_FILE
    atomic_write_text(path, json.dumps(record.to_json(), indent=2) + "\n")
    return path


def read_run(folder: Path) -> RunRecord:
    """The ``run.json`` of a bench folder."""
    path = folder / RUN_FILE
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except OSError as exc:
        raise InputError(
            str(path),
            f"cannot read the run record ({exc.strerror})",
            "replay needs a folder written by 'homebot bench SUITE --out DIR'",
        ) from None
    except json.JSONDecodeError as exc:
        raise InputError(f"{path}:{exc.lineno}", f"not JSON: {exc.msg}") from None
    try:
        return RunRecord(
            suite=str(data["suite"]),
            suite_sha256=str(data["suite_sha256"]),
            planners=tuple(str(p) for p in data["planners"]),
            seeds=None if data["seeds"] is None else tuple(int(s) for s in data["seeds"]),
            level=data["level"],
            backend=data["backend"],
            limit=data["limit"],
            traces=str(data["traces"]),
            domain=data.get("domain"),
        )
    except (KeyError, TypeError, ValueError) as exc:
        raise InputError(str(path), f"not a run record ({type(exc).__name__}: {exc})") from None
