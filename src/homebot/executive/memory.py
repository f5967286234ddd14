"""What the executive learns from failures: an action that failed for a physical reason
is not tried again from the very state it failed from.

An ``unreachable`` failure (no place to stand, an object out of the arm's
reach, a hand-over across a wall) is a fact about the world, not bad luck:
tried again from the same beliefs it fails the same way. A ``blocked`` drive
may clear (a person walks off), so it gets one more try from the same state.
Chance failures (``execution_failed``, injected faults; ``not_found``, which
the search revises) are not remembered here. When the plan would run such a
step again from the same state, the task ends with the step's own reason
(:meth:`FailureMemory.refuse`), so the robot never loops on what it cannot do.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from homebot.outcome import Outcome, Status
from homebot.planning.atoms import Atom
from homebot.planning.plan import GroundAction

__all__ = ["FailureMemory", "ATTEMPTS"]

ATTEMPTS: dict[Status, int] = {Status.UNREACHABLE: 1, Status.BLOCKED: 2}
"""How many times one action may fail with this status from one believed state."""


@dataclass
class FailureMemory:
    """Failed (action, state) pairs with their status, reason and count."""

    seen: dict[tuple[str, frozenset[Atom]], tuple[Status, str, int]] = field(default_factory=dict)

    def record(self, step: GroundAction, state: frozenset[Atom], out: Outcome) -> None:
        """Remember that ``step`` failed from ``state`` (only statuses in :data:`ATTEMPTS`)."""
        if out.status not in ATTEMPTS:
            return
        key = (str(step), state)
        _status, _reason, n = self.seen.get(key, (out.status, out.reason, 0))
        self.seen[key] = (out.status, out.reason, n + 1)

    def refuse(self, step: GroundAction, state: frozenset[Atom]) -> tuple[Status, str] | None:
        """``(status, reason)`` when ``step`` must not run from ``state`` again, else ``None``."""
        hit = self.seen.get((str(step), state))
        if hit is None:
            return None
        status, reason, n = hit
        if n < ATTEMPTS[status]:
            return None
        times = "once" if n == 1 else f"{n} times"
        return status, f"{step} failed {times} from this state and would fail again: {reason}"
