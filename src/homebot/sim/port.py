"""The executive's handle on a backend: actions in, outcomes and observations out.

A backend owns the world's truth (``backend.truth``, ``backend.snapshot()``)
for the harness, the metrics and the pictures. The executive needs none of
it: it sends ground actions and reads what the robot observed. So the
executive is handed a :class:`RobotPort`, which exposes exactly that — the
backend's name, its clock, the distance driven (a metric) and
:meth:`RobotPort.execute` — and keeps the backend in a private, name-mangled
slot. ``port.truth`` is an :class:`AttributeError`, and a walk over the
public attributes of everything the planner, the beliefs and the executive
hold reaches no world (``tests/test_truth_guard.py`` checks both at run time).
"""

from __future__ import annotations

from typing import Any

from homebot.outcome import Outcome
from homebot.sim.backend import ActionContext, Backend, GroundAction

__all__ = ["RobotPort"]


class RobotPort:
    """Only the actions and observations of a :class:`~homebot.sim.backend.Backend`.

    Attributes:
        name: the backend's registry name (``symbolic``, ``kinematic``).
    """

    __slots__ = ("__backend", "name")

    def __init__(self, backend: Backend) -> None:
        self.__backend = backend
        self.name = str(backend.name)

    @property
    def time(self) -> float:
        """Simulated seconds since the episode started."""
        return float(self.__backend.time)

    @property
    def distance(self) -> float:
        """Metres driven so far (0 for a backend that does not drive)."""
        return float(getattr(self.__backend, "distance", 0.0))

    def execute(self, action: GroundAction, context: ActionContext) -> Outcome:
        """Carry out one action; the outcome carries what the robot observed."""
        return self.__backend.execute(action, context)

    def __reduce__(self) -> Any:  # never pickled into another process with its backend
        raise TypeError("a RobotPort stays in the process of its backend")

    def __repr__(self) -> str:
        return f"RobotPort({self.name})"
