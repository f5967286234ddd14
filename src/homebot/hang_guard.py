"""The episode's hang guard: a wall-clock deadline checked at safe points, never a signal.

An evaluation episode gets a wall-clock guard (a scenario's ``wall_time``)
against a bug that makes it run for ever. The guard is *cooperative*: it
is a deadline that code checks where stopping is safe, and nothing is ever
raised from a signal handler. A ``SIGALRM`` that raises lands wherever
the main thread happens to be, and that is most often inside a clingo
solve: the exception is then lost in clingo's C++ frames, or clingo
aborts the whole process ("SolveEventHandler::on_statistics … going to
terminate").

Where the guard is checked:

* by the executive before every planning call and every action, and after
  every planning call (:mod:`homebot.executive.loop`), and by the agent
  loop before every action (:func:`homebot.agents.run_agent`);
* by every planner: :meth:`homebot.planning.planner.Planner.plan` hands
  the time left to the planner as its wall-clock ``Limits.timeout`` (the
  smaller of the two when the caller asked for one). The ASP planner checks
  it between solves and stops a running solve with clingo's own
  ``Control.interrupt`` from its timer thread; Fast Downward's process is
  killed at it.

:func:`check` raises :class:`HangGuardHit` (in Python code, at those
points); the executive turns it into a run that ends ``cancelled`` with
the guard's reason, and the evaluator into a ``hang`` row. A hung action
that never returns (a loop in Python inside one action) is not stopped
here; the bench's worker pool ends such a worker at ``wall_time`` + 30 s.

The guard reads ``time.monotonic``. Wall time decides nothing else: a run
that finishes within its guard gives the same row on any machine.
"""

from __future__ import annotations

import time
from collections.abc import Iterator
from contextlib import contextmanager
from contextvars import ContextVar
from dataclasses import dataclass

from homebot.errors import HomebotError

__all__ = ["Guard", "HangGuardHit", "hang_guard", "remaining", "check", "current"]


class HangGuardHit(HomebotError):
    """The episode's wall-clock guard passed (raised by :func:`check` only)."""

    def __init__(self, guard: Guard) -> None:
        super().__init__(guard.reason)
        self.guard = guard


@dataclass
class Guard:
    """One guard: its length, its deadline (``time.monotonic``) and whether it was hit."""

    seconds: float
    deadline: float
    hit: bool = False

    @property
    def reason(self) -> str:
        """The reason a run ended by this guard gives."""
        return f"wall-clock guard of {self.seconds:g} s hit"

    def remaining(self) -> float:
        """Seconds left before the deadline (negative once it passed)."""
        return self.deadline - time.monotonic()


_CURRENT: ContextVar[Guard | None] = ContextVar("homebot_hang_guard", default=None)


def current() -> Guard | None:
    """The guard of the running episode (this thread or task), if any."""
    return _CURRENT.get()


@contextmanager
def hang_guard(seconds: float | None) -> Iterator[Guard | None]:
    """Guard the block: :func:`check` inside it raises once ``seconds`` passed.

    ``None`` guards nothing. Inside an enclosing guard the deadline is the
    earlier one (the reason names this guard's length).
    """
    if seconds is None:
        yield None
        return
    deadline = time.monotonic() + max(0.0, seconds)
    outer = _CURRENT.get()
    if outer is not None:
        deadline = min(deadline, outer.deadline)
    guard = Guard(float(seconds), deadline)
    token = _CURRENT.set(guard)
    try:
        yield guard
    finally:
        _CURRENT.reset(token)


def remaining() -> float | None:
    """Seconds left of the current guard (``None`` without one; at least 0)."""
    guard = _CURRENT.get()
    return None if guard is None else max(0.0, guard.remaining())


def check() -> None:
    """Raise :class:`HangGuardHit` when the current guard's deadline has passed.

    Call it only where stopping is safe: in Python code, never from a
    callback that a C or C++ library (clingo) calls.
    """
    guard = _CURRENT.get()
    if guard is not None and guard.remaining() <= 0.0:
        guard.hit = True
        raise HangGuardHit(guard)
