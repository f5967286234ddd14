"""The simulated clock: fixed steps of simulated time, never wall-clock sleeps.

Time is kept as an integer count of steps, so ``t`` never drifts however long a
run is (``0.1 * 3`` is not ``0.3`` in floating point; ``3 * 0.1`` computed fresh
each time is as close as it gets). An optional real-time pacing flag makes
:meth:`SimClock.tick` wait until wall time catches up, for watching a run; tests
and batch runs leave it off.

>>> c = SimClock(0.1)
>>> _ = c.tick(3)
>>> c.steps, round(c.t, 10)
(3, 0.3)
>>> c.due(0.25, last=0.0)
True
"""

from __future__ import annotations

import math
import time

from homebot.errors import InputError

__all__ = ["SimClock"]


class SimClock:
    """A fixed-step simulated clock.

    Args:
        dt: seconds per step.
        start: simulated time of step 0.
        real_time: when true, :meth:`tick` sleeps so that simulated time does not
            run ahead of wall time (scaled by ``speed``). Off by default.
        speed: real-time factor to pace at when ``real_time`` is on.
    """

    def __init__(
        self, dt: float, *, start: float = 0.0, real_time: bool = False, speed: float = 1.0
    ) -> None:
        if not (math.isfinite(dt) and dt > 0):
            raise InputError("SimClock: dt", f"must be positive, got {dt}")
        if not (math.isfinite(speed) and speed > 0):
            raise InputError("SimClock: speed", f"must be positive, got {speed}")
        self.dt = float(dt)
        self.start = float(start)
        self.steps = 0
        self.offset = 0.0
        self.real_time = real_time
        self.speed = speed
        self._wall0: float | None = None

    @property
    def t(self) -> float:
        """Simulated seconds: ``start + offset + steps * dt``."""
        return self.start + self.offset + self.steps * self.dt

    def tick(self, n: int = 1) -> float:
        """Advance by ``n`` steps and return the new time (paced when ``real_time``)."""
        if n < 0:
            raise InputError("SimClock.tick: n", f"cannot go back in time ({n} steps)")
        self.steps += n
        if self.real_time:
            self._pace()
        return self.t

    def advance(self, seconds: float) -> float:
        """Advance by an arbitrary duration (e.g. a timed joint motion), not a whole step."""
        if not (math.isfinite(seconds) and seconds >= 0):
            raise InputError("SimClock.advance: seconds", f"must be >= 0, got {seconds}")
        self.offset += seconds
        if self.real_time:
            self._pace()
        return self.t

    def due(self, period: float, last: float | None) -> bool:
        """True when an event with ``period`` that last fired at ``last`` is due now."""
        return last is None or self.t - last >= period - 1e-9

    def _pace(self) -> None:
        now = time.perf_counter()
        if self._wall0 is None:
            self._wall0 = now - (self.t - self.start) / self.speed
        ahead = (self.t - self.start) / self.speed - (now - self._wall0)
        if ahead > 0:
            time.sleep(ahead)
