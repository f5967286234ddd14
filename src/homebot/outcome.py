"""Outcomes of actions and tasks: values with a failure taxonomy, never exceptions."""

from __future__ import annotations

from dataclasses import dataclass, field
from enum import StrEnum
from typing import Any

__all__ = ["Status", "Outcome"]


class Status(StrEnum):
    """Why an action or a task ended."""

    SUCCESS = "success"
    PRECONDITION_FAILED = "precondition_failed"
    NOT_FOUND = "not_found"
    BLOCKED = "blocked"
    UNREACHABLE = "unreachable"
    TIMEOUT = "timeout"
    EXECUTION_FAILED = "execution_failed"
    CANCELLED = "cancelled"


@dataclass(frozen=True)
class Outcome:
    """The result of executing one action (or a whole task).

    Attributes:
        status: the status.
        reason: a human-readable reason ("" on success).
        observations: what was perceived while acting (see ``homebot.knowledge``).
        duration: simulated seconds the action took.
        details: JSON-able extra data (poses, joint trajectories, ...).
    """

    status: Status
    reason: str = ""
    observations: tuple[Any, ...] = ()
    duration: float = 0.0
    details: dict[str, Any] = field(default_factory=dict)

    @property
    def ok(self) -> bool:
        """True when the status is success."""
        return self.status is Status.SUCCESS
