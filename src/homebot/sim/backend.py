"""The backend interface every simulator implements (symbolic, kinematic, ...).

The executive drives a backend one ground action at a time and never knows
which backend it is. A backend owns the world's truth, the simulated clock
and the seeded random generator; it reports what happened as an
:class:`~homebot.outcome.Outcome` whose ``observations`` are
:mod:`homebot.knowledge.observations` values.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any, Protocol, runtime_checkable

from homebot.outcome import Outcome
from homebot.planning.plan import GroundAction
from homebot.world.model import World

__all__ = ["GroundAction", "ActionContext", "Backend", "Robot"]


@dataclass(frozen=True)
class ActionContext:
    """What the executive tells a backend besides the action itself.

    Attributes:
        bindings: hypothetical object of the plan (``o_a3_1``) → the real object it
            was matched with, once seen.
        kinds: hypothetical object → the category it stands for (``beer``), so that
            findObj on an unbound hypothesis looks for any thing of that category.
    """

    bindings: Mapping[str, str] = field(default_factory=dict)
    kinds: Mapping[str, str] = field(default_factory=dict)

    def resolve(self, name: str) -> str:
        """The real name behind ``name`` (itself when it is not a bound hypothesis)."""
        return self.bindings.get(name, name)


@runtime_checkable
class Backend(Protocol):
    """What the executive needs from a simulator."""

    name: str

    @property
    def time(self) -> float:
        """Simulated seconds since the episode started."""
        ...

    @property
    def truth(self) -> World:
        """The world as it truly is now (for the harness and metrics, never the planner)."""
        ...

    def execute(self, action: GroundAction, context: ActionContext) -> Outcome:
        """Carry out one action and report its outcome and observations.

        Ordinary failures (door closed, object not there) are outcomes, never
        exceptions.
        """
        ...

    def snapshot(self) -> dict[str, Any]:
        """A JSON-able picture of the current state (robot pose, held objects)."""
        ...


@runtime_checkable
class Robot(Protocol):
    """What the executive may use of a backend: its name, clock and actions (no truth).

    :class:`homebot.sim.port.RobotPort` is the one implementation handed to
    the executive in episodes and sessions.
    """

    name: str

    @property
    def time(self) -> float:
        """Simulated seconds since the episode started."""
        ...

    def execute(self, action: GroundAction, context: ActionContext) -> Outcome:
        """Carry out one action and report its outcome and observations."""
        ...
