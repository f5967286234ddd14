"""One laser scan as a value: what the laser (:mod:`homebot.sim.laser`) gives and the
costmap (:mod:`homebot.nav.costmap`) reads.

It lives below both so that navigation needs nothing of the simulator: the
scan's noise is drawn from the generator it carries, only when
:attr:`LaserScan.ranges` is first read.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from homebot.robot.spec import LaserSpec
from homebot.world.model import Pose

__all__ = ["LaserScan", "trace_record"]


@dataclass(frozen=True, eq=False)
class LaserScan:
    """One laser scan.

    Attributes:
        t: simulated time of the scan.
        pose: the laser's pose in the map frame.
        angles: beam angles relative to the laser's heading.
        true_ranges: noiseless ranges, clipped to ``[range_min, range_max]``.
        spec: the laser's spec.
        rng: the generator noise is drawn from (when ``ranges`` is first read).
    """

    t: float
    pose: Pose
    angles: np.ndarray
    true_ranges: np.ndarray
    spec: LaserSpec
    rng: np.random.Generator | None = field(default=None, repr=False)

    @cached_property
    def ranges(self) -> np.ndarray:
        """Measured ranges: true ranges plus Gaussian noise, clipped; ``range_max`` = no hit."""
        sp = self.spec
        out = self.true_ranges
        if self.rng is not None and sp.noise_sigma > 0:
            hit = out < sp.range_max
            out = out + self.rng.standard_normal(out.shape[0]) * sp.noise_sigma
            out = np.where(hit, np.clip(out, sp.range_min, sp.range_max), sp.range_max)
        out.flags.writeable = False
        return out

    def hits(self, *, noisy: bool = True) -> np.ndarray:
        """Beam hit points in the map frame, ``(n, 2)``, for beams that hit something."""
        r = self.ranges if noisy else self.true_ranges
        keep = r < self.spec.range_max
        a = self.angles[keep] + self.pose.yaw
        rk = r[keep]
        return np.column_stack((self.pose.x + rk * np.cos(a), self.pose.y + rk * np.sin(a)))

    def to_dict(self) -> dict[str, object]:
        """A JSON-able picture: time, pose, angle range and the measured ranges."""
        return {
            "t": self.t,
            "pose": [self.pose.x, self.pose.y, self.pose.yaw],
            "angle_min": float(self.angles[0]),
            "angle_increment": self.spec.angle_increment,
            "ranges": [round(float(v), 4) for v in self.ranges],
        }

    def to_trace(self, every: int = 3) -> dict[str, object]:
        """A compact JSON-able record for a trace: every ``every``-th noiseless range (mm).

        Uses :attr:`true_ranges`, so recording a scan draws nothing from the
        generator (the rest of the run is the same with or without it). Read back by
        :func:`homebot.viz.runs.read_run`.
        """
        return trace_record(self.t, self.pose, self.spec, self.true_ranges[::every], every)


def trace_record(
    t: float, pose: Pose, spec: LaserSpec, ranges: np.ndarray, every: int
) -> dict[str, object]:
    """The trace's record of a scan whose every ``every``-th range is ``ranges``."""
    return {
        "t": round(t, 4),
        "pose": [round(pose.x, 4), round(pose.y, 4), round(pose.yaw, 4)],
        "angle_min": round(float(spec.angle_min), 6),
        "angle_increment": round(spec.angle_increment * every, 6),
        "range_max": spec.range_max,
        # to the millimetre, rounded by NumPy (one call, not 683 round()s; it may differ
        # from Python's correctly rounded round() in the last digit of a half-way case)
        "ranges": np.round(ranges, 3).tolist(),
    }
