"""CPU-time clocks: what every limit that can decide an episode's outcome reads.

homebot's standard: the same seed gives the same trace on any machine at
any load, and wall-clock time is measured and reported, never decides an
outcome. The primary limits are deterministic (clingo's conflict budget,
the horizon, Fast Downward's memory, simulated time). The guards against
runaway work (the episode's hang guard, a planning time limit a scenario
asks for, the worker pool's and Ray's watchdogs) count **CPU time of the
thread or process doing the work**: a busy machine slows the work down in
wall time but gives it the same CPU seconds, so those guards do not fire
earlier under load.

What CPU time does not make exact: a faster CPU does the same work in fewer
CPU seconds, so a guard set just above a run's need could still decide it
on a slower machine. That is why the guards are set far above any real
need, and why the deterministic budgets come first.

* :func:`thread_clock` is the calling thread's CPU clock, readable from any
  thread (a watchdog thread reads the solving thread's clock);
* :func:`reaped_children_cpu` is the CPU time of the child processes this
  process has waited for (Fast Downward runs as one);
* :func:`process_cpu` reads another process's CPU time (a pool worker's)
  from ``/proc/PID/stat``: its own plus its reaped children's;
* :class:`CpuDeadline` is a point on one CPU clock.

A wall-clock period survives only as a backstop against a process that is
stuck without using CPU (a deadlock, a lost pipe): :func:`wall_backstop`,
:data:`BACKSTOP_FACTOR` times the CPU limit. What such a backstop ends is an
infrastructure failure, not a verdict (the row status ``stalled``).
"""

from __future__ import annotations

import os
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass

from homebot.errors import HomebotError

__all__ = [
    "BACKSTOP_FACTOR",
    "CpuDeadline",
    "Stalled",
    "process_cpu",
    "reaped_children_cpu",
    "thread_clock",
    "wall_backstop",
]

BACKSTOP_FACTOR = 10.0
"""A wall-clock backstop is this many times the CPU limit it stands behind.

A process that uses its CPU limit's worth of CPU in less than a tenth of the
wall time still gets its full CPU limit even at a load of ten busy processes
per core; only a process that is truly stuck (no CPU at all) is ended by the
backstop first."""


def thread_clock() -> Callable[[], float]:
    """The calling thread's CPU clock (seconds), readable from any thread of this process.

    Where threads have no clock of their own that another thread can read
    (no ``pthread_getcpuclockid``), the process's CPU clock, which counts
    this thread too (a guard can then only end earlier, never later).
    """
    getid = getattr(time, "pthread_getcpuclockid", None)
    if getid is None:  # pragma: no cover - not Linux/BSD/macOS
        return time.process_time
    clock_id = getid(threading.get_ident())

    def read() -> float:
        return time.clock_gettime(clock_id)

    return read


def reaped_children_cpu() -> float:
    """CPU seconds (user + system) of the child processes this process has waited for."""
    t = os.times()
    return t.children_user + t.children_system


_TICK = os.sysconf("SC_CLK_TCK") if hasattr(os, "sysconf") else 100


def process_cpu(pid: int) -> float | None:
    """CPU seconds of process ``pid``: its own and its reaped children's (``/proc/PID/stat``).

    ``None`` when it cannot be read (the process is gone, or there is no
    ``/proc``); the caller then knows nothing about the process's CPU.
    """
    try:
        with open(f"/proc/{pid}/stat", "rb") as f:
            stat = f.read()
    except OSError:
        return None
    # fields after the command name (which may hold spaces and parentheses)
    rest = stat[stat.rfind(b")") + 2 :].split()
    try:  # utime, stime, cutime, cstime: fields 14-17 of proc(5), 12-15 after the name
        ticks = sum(int(x) for x in rest[11:15])
    except (ValueError, IndexError):
        return None
    return ticks / _TICK


def wall_backstop(cpu_limit: float) -> float:
    """The wall seconds after which work with ``cpu_limit`` CPU seconds counts as stuck."""
    return BACKSTOP_FACTOR * max(cpu_limit, 0.0)


@dataclass(frozen=True)
class CpuDeadline:
    """A deadline on one CPU clock: ``seconds`` of that clock from when it was made.

    Attributes:
        clock: the CPU clock (seconds; e.g. :func:`thread_clock`).
        at: the clock's reading at the deadline.
        seconds: the limit it was made from (for messages).
    """

    clock: Callable[[], float]
    at: float
    seconds: float

    @classmethod
    def after(cls, seconds: float, clock: Callable[[], float] | None = None) -> CpuDeadline:
        """``seconds`` of CPU from now on ``clock`` (default: the calling thread's)."""
        clock = clock or thread_clock()
        return cls(clock, clock() + max(0.0, seconds), seconds)

    def left(self) -> float:
        """CPU seconds left (negative once passed)."""
        return self.at - self.clock()


class Stalled(HomebotError):
    """Work was ended by a wall-clock backstop: stuck without using CPU, not a verdict.

    The evaluator records it as the row status ``stalled`` (an
    infrastructure failure, like ``crashed``), which ``homebot replay``
    runs again rather than compares.
    """
