"""The JSON trace of one run: plans, events with sim time, outcome, metrics.

The trace is what the CLI prints with ``--json``, what the timeline figure
and the viewer draw, and what the evaluator stores. It holds no wall-clock
values except under ``metrics`` (``wall_time``, ``planning_time``), so two
runs with one seed give identical traces apart from those.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from typing import Any

__all__ = ["Event", "Trace", "TIMING_KEYS", "comparable"]

TIMING_KEYS = ("wall_time", "planning_time", "planning_times")


@dataclass(frozen=True)
class Event:
    """One thing that happened at sim time ``t``."""

    t: float
    kind: str
    data: dict[str, Any]

    def to_json(self) -> dict[str, Any]:
        """``{"t": ..., "kind": ..., **data}``."""
        return {"t": round(self.t, 3), "kind": self.kind, **self.data}


@dataclass
class Trace:
    """A run's record, built up by the executive."""

    command: str = ""
    plans: list[list[str]] = field(default_factory=list)
    events: list[Event] = field(default_factory=list)
    status: str = ""
    reason: str = ""
    metrics: dict[str, Any] = field(default_factory=dict)
    frames: list[str] = field(default_factory=list)
    goals: list[str] = field(default_factory=list)
    world: str = ""
    """The world's name (a bundled world, or a world file kept beside the trace)."""
    truth: list[dict[str, Any]] = field(default_factory=list)
    """What truly changed after each action (:mod:`homebot.sim.recording`); the
    viewer and the ROS 2 recordings draw objects, people and doors from it."""

    def add(self, t: float, kind: str, **data: Any) -> None:
        """Append an event."""
        self.events.append(Event(t, kind, data))

    def to_json(self) -> dict[str, Any]:
        """The trace as a JSON-able dict."""
        return {
            "command": self.command,
            "frames": self.frames,
            "goals": self.goals,
            "plans": self.plans,
            "events": [e.to_json() for e in self.events],
            "outcome": {"status": self.status, "reason": self.reason},
            "metrics": self.metrics,
            **({"world": self.world} if self.world else {}),
            **({"truth": self.truth} if self.truth else {}),
        }

    def dumps(self) -> str:
        """The trace as indented JSON text."""
        return json.dumps(self.to_json(), indent=2, sort_keys=False)

    def comparable(self) -> dict[str, Any]:
        """The trace without wall-clock figures (for determinism checks)."""
        return comparable(self.to_json())


def comparable(data: dict[str, Any]) -> dict[str, Any]:
    """A trace's JSON (``Trace.to_json()`` or a trace file) without wall-clock figures.

    Numbers are compared as JSON gives them back, so a trace compared with
    its own file is equal.
    """
    d: dict[str, Any] = json.loads(json.dumps(data))
    d["metrics"] = {k: v for k, v in d.get("metrics", {}).items() if k not in TIMING_KEYS}
    for e in d.get("events", []):
        for k in TIMING_KEYS:
            e.pop(k, None)
    return d
