"""The result of one navigation: a value with a status, a reason and the trajectory."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from homebot.knowledge.observations import DoorObserved
from homebot.outcome import Status
from homebot.world.model import DoorState

__all__ = ["NavResult"]


@dataclass(frozen=True)
class NavResult:
    """How a ``go_to`` / ``move_in`` ended.

    Attributes:
        status: success, unreachable ("no path", goal inside an obstacle), blocked
            (a closed door or an obstacle that did not go away), timeout, or
            execution_failed (a collision).
        reason: human-readable reason, "" on success.
        trajectory: ``(t, x, y, yaw)`` samples, one per control tick, start included.
        distance: metres driven.
        duration: simulated seconds spent.
        door: the door that blocked the way, or "".
        doors: doors whose state the laser observed on the way, in order, with the time.
        replans: how many times the global path was re-planned.
        scan: the full laser scan at the end, as a trace record
            (:meth:`homebot.sim.laser.LaserScan.to_trace`), or ``None``.
    """

    status: Status
    reason: str = ""
    trajectory: tuple[tuple[float, float, float, float], ...] = ()
    distance: float = 0.0
    duration: float = 0.0
    door: str = ""
    doors: tuple[tuple[float, str, DoorState], ...] = field(default=())
    replans: int = 0
    scan: dict[str, Any] | None = field(default=None, compare=False)

    @property
    def ok(self) -> bool:
        """True on success."""
        return self.status is Status.SUCCESS

    def door_observations(self) -> tuple[DoorObserved, ...]:
        """The door observations as :mod:`homebot.knowledge.observations` values."""
        return tuple(DoorObserved(t, name, state) for t, name, state in self.doors)

    def details(self, every: int = 5) -> dict[str, Any]:
        """JSON-able details for an :class:`~homebot.outcome.Outcome`.

        The trajectory keeps every ``every``-th sample and the last (enough to draw);
        the scan at the end is included when there is one.
        """
        traj = list(self.trajectory[::every])
        if self.trajectory and (len(self.trajectory) - 1) % every:
            traj.append(self.trajectory[-1])
        return {
            "distance": round(self.distance, 4),
            "duration": round(self.duration, 4),
            "door": self.door,
            "replans": self.replans,
            # rounded by NumPy in one call (as the scan record): the same as round()
            # but in the last digit of an exact half-way case
            "trajectory": np.round(np.array(traj, dtype=np.float64).reshape(-1, 4), 4).tolist(),
            **({"scan": self.scan} if self.scan is not None else {}),
        }
