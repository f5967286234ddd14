"""Calls a function when a CPU-time deadline passes, from one shared daemon thread.

The ASP planner stops a running clingo solve with ``Control.interrupt``
when its CPU limit is spent (:class:`homebot.cpu_clock.CpuDeadline` on the
solving thread's clock). The solve runs in the caller's thread, so the
deadline is watched from another one: this module's single timer thread,
shared by every solve (starting a thread per solve cost a planning call
about 0.2 ms of CPU).

Why polling is cheap and never late by much: a thread's CPU clock runs no
faster than the wall clock, so the timer sleeps for the CPU time left (in
wall seconds) and looks again; a solve that gets only part of a core under
load simply makes the timer look a few more times. A deadline is never
reached by waiting: a solving thread that does not run uses no CPU.
"""

from __future__ import annotations

import os
import threading
from collections.abc import Callable

from homebot.cpu_clock import CpuDeadline

__all__ = ["CpuTimer", "TIMER"]

_MIN_WAIT = 0.001
"""Shortest sleep between looks at a clock (seconds), so a nearly spent deadline does not spin."""


class CpuTimer:
    """Calls functions when their CPU deadlines pass, from one daemon thread.

    Functions run with the lock held, so :meth:`remove` returns only when
    the function has run or never will. A forked child starts its own
    thread. A deadline whose clock can no longer be read (its thread ended)
    is dropped without a call.
    """

    def __init__(self) -> None:
        self._reset()
        if hasattr(os, "register_at_fork"):
            os.register_at_fork(after_in_child=self._reset)

    def _reset(self) -> None:
        self._cond = threading.Condition()
        self._due: dict[int, tuple[CpuDeadline, Callable[[], object]]] = {}
        self._count = 0
        self._thread: threading.Thread | None = None

    def add(self, deadline: CpuDeadline, fn: Callable[[], object]) -> int:
        """Call ``fn`` once ``deadline`` passed (soon, if it has); a key for :meth:`remove`."""
        with self._cond:
            if self._thread is None or not self._thread.is_alive():
                self._thread = threading.Thread(
                    target=self._run, args=(self._cond,), name="cpu-watchdog", daemon=True
                )
                self._thread.start()
            self._count += 1
            self._due[self._count] = (deadline, fn)
            self._cond.notify()
            return self._count

    def remove(self, key: int) -> None:
        """Do not call the function of ``key`` (nothing when it has run)."""
        with self._cond:
            self._due.pop(key, None)

    def _run(self, cond: threading.Condition) -> None:
        with cond:
            while cond is self._cond:
                wait: float | None = None
                for key, (deadline, fn) in list(self._due.items()):
                    try:
                        left = deadline.left()
                    except OSError:  # the thread whose clock this is has ended
                        self._due.pop(key)
                        continue
                    if left <= 0:
                        self._due.pop(key)
                        fn()
                    else:
                        wait = left if wait is None else min(wait, left)
                cond.wait(None if wait is None else max(_MIN_WAIT, wait))


TIMER = CpuTimer()
"""The process's one CPU timer."""
