"""Uncertainty injected on purpose: action failures, perception misses, door events.

All draws use the backend's seeded generator, so one seed gives one trace.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np

from homebot.world.model import DoorState, World

__all__ = ["Faults", "DoorEvent", "apply_door_events"]


@dataclass(frozen=True)
class DoorEvent:
    """At sim time ``t`` door ``door`` becomes ``state``."""

    t: float
    door: str
    state: DoorState


@dataclass(frozen=True)
class Faults:
    """What can go wrong, with probabilities.

    Attributes:
        action_failure: action name → probability that one execution fails.
        miss_prob: probability that the camera misses an object it should see.
        door_events: doors that close or open during the run.
    """

    action_failure: Mapping[str, float] = field(default_factory=dict)
    miss_prob: float = 0.0
    door_events: tuple[DoorEvent, ...] = ()

    def action_fails(self, action: str, rng: np.random.Generator) -> str | None:
        """A failure reason when this execution of ``action`` fails, else ``None``."""
        p = self.action_failure.get(action, 0.0)
        if p > 0.0 and rng.random() < p:
            return f"{action} failed (injected failure, p={p:g})"
        return None

    def misses(self, rng: np.random.Generator) -> bool:
        """True when a detection is missed."""
        return self.miss_prob > 0.0 and bool(rng.random() < self.miss_prob)

    def due(self, t: float, done: int) -> tuple[DoorEvent, ...]:
        """Door events with time ``<= t`` after the first ``done`` ones (in time order)."""
        events = sorted(self.door_events, key=lambda e: e.t)
        return tuple(e for e in events[done:] if e.t <= t)


def apply_door_events(world: World, events: tuple[DoorEvent, ...]) -> World:
    """``world`` with each event's door state set."""
    for ev in events:
        world = world.with_door_state(ev.door, ev.state)
    return world
