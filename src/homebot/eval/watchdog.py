"""The batch runners' watchdog over one running episode: CPU time decides, wall time backstops.

Inside the episode the cooperative hang guard (:mod:`homebot.hang_guard`)
ends almost every runaway episode with a ``hang`` row and a trace. The
worker pool (:mod:`homebot.eval.runner`) and the Ray runner
(:mod:`homebot.eval.ray_runner`) watch from outside for what the guard
cannot reach (a Python loop inside one action, a C library that never
returns). What they read, and why:

* the worker's **CPU time** since it started the episode (its own plus its
  reaped children's): past the episode's guard plus a grace period the
  episode is ``hang``. Load does not change this, so the same episode is
  ``hang`` on a busy machine exactly when it is on a quiet one;
* the **wall time** since the start, only as a backstop: past
  :func:`homebot.cpu_clock.wall_backstop` of that CPU limit (ten times it)
  the worker is stuck without using CPU (a deadlock, a lost pipe, a
  suspended process), and the row is ``stalled``: an infrastructure
  failure, not a verdict on the episode, which ``homebot replay`` runs
  again. Where the worker's CPU cannot be read at all, only the backstop
  applies.

:class:`Watch` holds one episode's start readings; :meth:`Watch.verdict`
is a pure function of the readings, so the rule is tested without waiting.
"""

from __future__ import annotations

from dataclasses import dataclass

from homebot.cpu_clock import wall_backstop

__all__ = ["INFRASTRUCTURE_STATUSES", "Watch", "Verdict"]

INFRASTRUCTURE_STATUSES = ("stalled",)
"""Row statuses that record a failure of the machine, not a verdict on the episode.

``homebot replay`` runs such a row again instead of comparing it (the row it
recorded says nothing about the episode)."""


@dataclass(frozen=True)
class Verdict:
    """What the watchdog decided: ``status`` (``hang`` or ``stalled``) and the row's reason."""

    status: str
    reason: str


@dataclass(frozen=True)
class Watch:
    """One running episode as a watchdog sees it.

    Attributes:
        cpu_limit: CPU seconds the worker may use on it (its guard plus grace).
        cpu0: the worker's CPU seconds when it started (``None``: unreadable).
        wall0: the watcher's monotonic clock when it started.
    """

    cpu_limit: float
    cpu0: float | None
    wall0: float

    @property
    def backstop(self) -> float:
        """Wall seconds after which the worker counts as stuck."""
        return wall_backstop(self.cpu_limit)

    def verdict(self, cpu: float | None, wall: float, where: str = "worker") -> Verdict | None:
        """``hang``, ``stalled`` or ``None`` (still running) for the readings ``cpu`` and ``wall``.

        Args:
            cpu: the worker's CPU seconds now (``None``: unreadable).
            wall: the watcher's monotonic clock now.
            where: what ran the episode, for the reason ("worker", "Ray task").
        """
        used = None if cpu is None or self.cpu0 is None else cpu - self.cpu0
        if used is not None and used > self.cpu_limit:
            why = f"no result within {self.cpu_limit:g} s of the {where}'s CPU time"
            return Verdict("hang", why)
        if wall - self.wall0 > self.backstop:
            spent = "unknown CPU" if used is None else f"{used:.1f} s of CPU"
            return Verdict(
                "stalled",
                f"infrastructure: the {where} gave no result within the wall-clock backstop of "
                f"{self.backstop:g} s and used {spent} (CPU limit {self.cpu_limit:g} s): "
                "stuck, not a verdict",
            )
        return None
