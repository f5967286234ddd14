"""Where a bench folder keeps traces and worlds, and how a row names its files.

``homebot bench --out DIR`` writes ``DIR/results.csv`` and, for the episodes
whose traces are kept, ``DIR/traces/<row id>.json``; the viewer
(``homebot view DIR``) opens a row's replay from there.

>>> row_id("g001_get_none", "asp", 3)
'g001_get_none__asp__3'
"""

from __future__ import annotations

import re
from pathlib import Path

__all__ = ["TRACES_DIR", "WORLDS_DIR", "row_id", "trace_path"]

TRACES_DIR = "traces"
WORLDS_DIR = "worlds"

_UNSAFE = re.compile(r"[^A-Za-z0-9_.-]")


def row_id(scenario: str, planner: str, seed: int | str) -> str:
    """A row's file-safe name: ``<scenario>__<planner>__<seed>``."""
    return "__".join(_UNSAFE.sub("_", str(part)) for part in (scenario, planner, seed))


def trace_path(folder: Path, scenario: str, planner: str, seed: int | str) -> Path:
    """Where the trace of that row is kept in a bench folder."""
    return folder / TRACES_DIR / f"{row_id(scenario, planner, seed)}.json"
