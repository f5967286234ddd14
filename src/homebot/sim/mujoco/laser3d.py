"""The planar laser by MuJoCo ray casting: 683 beams over ±120° at the mount's height.

:class:`Laser3D` is a :class:`~homebot.sim.laser.Laser` whose beams are cast
in the physics scene (``mj_multiRay``) instead of on an occupancy grid: they
hit the walls, the door leaves as they stand now, the furniture boxes (where
a box reaches the mount's height) and the people's capsules, never the
robot itself. Everything else — the scan value, its Gaussian noise drawn
from the episode's generator when the ranges are first read, the trace
record — is the 2D laser's, so the navigation reads the two the same way.
"""

from __future__ import annotations

import math

import numpy as np

from homebot.maps.grid import OccupancyGrid
from homebot.robot.spec import LaserSpec
from homebot.sim.laser import Laser
from homebot.sim.mujoco.plant import Plant
from homebot.sim.mujoco.scene import GROUP_HOME, GROUP_OBJECT, GROUP_PERSON

__all__ = ["Laser3D"]


class Laser3D(Laser):
    """A laser scanner casting its beams in a running :class:`Plant`.

    Args:
        spec: the laser's spec.
        grid: the truth grid (kept for the 2D clearance look-up the base class offers).
        plant: the physics the beams are cast in.
    """

    def __init__(self, spec: LaserSpec, grid: OccupancyGrid, plant: Plant) -> None:
        super().__init__(spec, grid)
        self.plant = plant
        self._groups = np.zeros(6, dtype=np.uint8)
        for g in (GROUP_HOME, GROUP_OBJECT, GROUP_PERSON):
            self._groups[g] = 1
        self.ray_seconds = 0.0
        """Process time spent casting rays (for the benchmark)."""

    def cast_from(
        self,
        x: float,
        y: float,
        yaw: float,
        people: np.ndarray | None = None,
        *,
        beams: np.ndarray | None = None,
        max_range: float | None = None,
    ) -> np.ndarray:
        """Noiseless ranges of the beams from a laser at ``(x, y, yaw)`` at the mount height.

        ``people`` is ignored: the people are capsules in the scene and the beams hit
        them there. Ranges are clipped to ``[range_min, range_max]``; no hit within
        ``max_range`` reads ``range_max``.
        """
        import time

        t0 = time.process_time()
        sp = self.spec
        rel = self.angles if beams is None else self.angles[beams]
        n = int(rel.shape[0])
        self.casts += 1
        self.beams_cast += n
        a = rel + yaw
        vec = np.zeros((n, 3))
        vec[:, 0] = np.cos(a)
        vec[:, 1] = np.sin(a)
        geomid = np.full(n, -1, dtype=np.int32)
        dist = np.full(n, -1.0)
        cap = sp.range_max if max_range is None else min(max_range, sp.range_max)
        pnt = np.array([x, y, sp.xyz[2]])
        p = self.plant
        p.mj.mj_multiRay(
            p.model,
            p.data,
            pnt,
            vec.ravel(),
            self._groups,
            1,
            -1,
            geomid,
            dist,
            None,
            n,
            float(cap),
        )
        out = np.where((geomid >= 0) & (dist >= 0.0) & (dist <= cap), dist, sp.range_max)
        out = np.minimum(np.maximum(out, sp.range_min), sp.range_max)
        self.ray_seconds += time.process_time() - t0
        return out

    def angle_of(self, beam: int) -> float:
        """The angle of beam ``beam`` relative to the heading."""
        return float(self.spec.angle_min + beam * self.spec.angle_increment) % (2 * math.pi)
