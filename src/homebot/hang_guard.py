"""The episode's hang guard: a CPU-time budget checked at safe points, never a signal.

An evaluation episode gets a guard (a scenario's ``cpu_time``, formerly
spelled ``wall_time``) against a bug that makes it run for ever. The guard
counts **CPU time** (:mod:`homebot.cpu_clock`): the CPU seconds of the
thread that runs the episode, plus those of the child processes it waited
for (Fast Downward). A loaded machine slows an episode down in wall time
but gives it the same CPU seconds, so the guard decides the same way at any
load, and an episode that waits (sleeps, blocks on a pipe) uses none of it.

The guard is *cooperative*: code checks it where stopping is safe, and
nothing is ever raised from a signal handler. A ``SIGALRM`` that raises
lands wherever the main thread happens to be, and that is most often inside
a clingo solve: the exception is then lost in clingo's C++ frames, or
clingo aborts the whole process ("SolveEventHandler::on_statistics …
going to terminate").

Where the guard is checked:

* by the executive before every planning call and every action, and after
  every planning call (:mod:`homebot.executive.loop`), and by the agent
  loop before every action (:func:`homebot.agents.run_agent`);
* by every planner: :meth:`homebot.planning.planner.Planner.plan` hands
  the CPU time left to the planner as its ``Limits.timeout`` (CPU seconds;
  the smaller of the two when the caller asked for one). The ASP planner
  checks it between solves and stops a running solve with clingo's own
  ``Control.interrupt`` from its watchdog thread, which reads the solving
  thread's CPU clock; Fast Downward runs under its own CPU-time limit.

:func:`check` raises :class:`HangGuardHit` (in Python code, at those
points); the executive turns it into a run that ends ``cancelled`` with
the guard's reason, and the evaluator into a ``hang`` row. A hung action
that never returns (a loop in Python inside one action) is not stopped
here; the bench's worker pool and the Ray runner end such a worker when
*its* CPU time passes the guard plus a grace period (``hang``), or, if it
is stuck without using CPU, at a wall-clock backstop ten times that
(``stalled``, an infrastructure failure, not a verdict).
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from contextlib import contextmanager
from contextvars import ContextVar
from dataclasses import dataclass

from homebot.cpu_clock import reaped_children_cpu, thread_clock
from homebot.errors import HomebotError

__all__ = ["Guard", "HangGuardHit", "hang_guard", "remaining", "check", "current"]


class HangGuardHit(HomebotError):
    """The episode's CPU-time guard passed (raised by :func:`check` only)."""

    def __init__(self, guard: Guard) -> None:
        super().__init__(guard.reason)
        self.guard = guard


def _episode_cpu(clock: Callable[[], float]) -> float:
    return clock() + reaped_children_cpu()


@dataclass
class Guard:
    """One guard: its length in CPU seconds, the clock it reads, and whether it was hit.

    Attributes:
        seconds: the guard's length (CPU seconds).
        clock: the guarded thread's CPU clock.
        start: ``clock`` plus the reaped children's CPU when the guard began.
        outer: the enclosing guard, whose time left bounds this one's.
        hit: set when :func:`check` found it passed.
    """

    seconds: float
    clock: Callable[[], float]
    start: float
    outer: Guard | None = None
    hit: bool = False

    @property
    def reason(self) -> str:
        """The reason a run ended by this guard gives."""
        return f"CPU-time guard of {self.seconds:g} s hit"

    def used(self) -> float:
        """CPU seconds used since the guard began."""
        return _episode_cpu(self.clock) - self.start

    def remaining(self) -> float:
        """CPU seconds left (negative once passed); never more than an enclosing guard's."""
        left = self.seconds - self.used()
        return left if self.outer is None else min(left, self.outer.remaining())


_CURRENT: ContextVar[Guard | None] = ContextVar("homebot_hang_guard", default=None)


def current() -> Guard | None:
    """The guard of the running episode (this thread or task), if any."""
    return _CURRENT.get()


@contextmanager
def hang_guard(seconds: float | None) -> Iterator[Guard | None]:
    """Guard the block: :func:`check` inside it raises once ``seconds`` of CPU were used.

    ``None`` guards nothing. Inside an enclosing guard the earlier end counts
    (the reason names this guard's length). The CPU counted is the calling
    thread's plus that of child processes reaped meanwhile.
    """
    if seconds is None:
        yield None
        return
    clock = thread_clock()
    guard = Guard(max(0.0, float(seconds)), clock, _episode_cpu(clock), _CURRENT.get())
    token = _CURRENT.set(guard)
    try:
        yield guard
    finally:
        _CURRENT.reset(token)


def remaining() -> float | None:
    """CPU seconds left of the current guard (``None`` without one; at least 0)."""
    guard = _CURRENT.get()
    return None if guard is None else max(0.0, guard.remaining())


def check() -> None:
    """Raise :class:`HangGuardHit` when the current guard's CPU time is spent.

    Call it only where stopping is safe: in Python code, never from a
    callback that a C or C++ library (clingo) calls.
    """
    guard = _CURRENT.get()
    if guard is not None and guard.remaining() <= 0.0:
        guard.hit = True
        raise HangGuardHit(guard)
