"""The planar laser scanner, ray-cast against an occupancy grid and round people.

Ray casting is exact grid traversal (Amanatides–Woo, compiled with numba in
:mod:`homebot.nav.raycast`): each beam is followed cell by cell to the face of
the first occupied cell it enters, so every range is the exact distance to the
grid's obstacles. People are circles, intersected analytically. A full
683-beam scan takes ~0.1 ms; the navigator casts only the beams that can
matter, and only up to its obstacle range.

Noise is Gaussian (``LaserSpec.noise_sigma``) drawn from the numpy Generator
passed to :meth:`Laser.scan`, and only when :attr:`LaserScan.ranges` is first
read; :attr:`LaserScan.true_ranges` are the noiseless distances. Given the
same seed and the same sequence of reads, scans are identical.
"""

from __future__ import annotations

import math

import numpy as np

from homebot.body.scan import LaserScan, trace_record
from homebot.maps.grid import OccupancyGrid
from homebot.nav.edt import distance_transform
from homebot.nav.raycast import scan_kernel
from homebot.robot.spec import LaserSpec
from homebot.world.model import Pose

__all__ = ["Laser", "LaserScan", "mount_pose", "no_people", "trace_record"]

_NO_CIRCLES = np.zeros((0, 3))


def no_people() -> np.ndarray:
    """An empty ``(0, 3)`` array of circles ``(x, y, radius)``."""
    return np.zeros((0, 3))


def mount_pose(base: Pose, spec: LaserSpec) -> Pose:
    """The laser's pose in the map frame for the robot base at ``base``."""
    c, s = math.cos(base.yaw), math.sin(base.yaw)
    mx, my, _ = spec.xyz
    return Pose(base.x + c * mx - s * my, base.y + s * mx + c * my, base.yaw)


class Laser:
    """A laser scanner of a given spec looking at one occupancy grid.

    Args:
        spec: the laser's spec (mount, beams, ranges, noise).
        grid: the grid the beams hit (the truth, including closed doors).
    """

    def __init__(self, spec: LaserSpec, grid: OccupancyGrid) -> None:
        self.spec = spec
        self.casts = 0
        """How many times beams were cast (a scan nobody reads is never cast)."""
        self.beams_cast = 0
        """How many beams were cast in all."""
        self.angles = spec.angle_min + np.arange(spec.beams) * spec.angle_increment
        self.angles.flags.writeable = False
        self.set_grid(grid)

    def set_grid(self, grid: OccupancyGrid) -> None:
        """Look at another grid (recomputes the distance transform: ~1 ms)."""
        self.grid = grid
        res = grid.resolution
        # pad by one occupied cell so that every beam ends on an occupied cell
        occ = np.pad(grid.occupied, 1, constant_values=True)
        # distance (cells) from each cell centre to the nearest occupied cell centre; a
        # point anywhere in its cell is then at least (d - sqrt 2) cells from any occupied square
        self._occ = np.ascontiguousarray(occ)
        # distance (cells) from each cell centre to the nearest occupied cell centre
        self._edt = distance_transform(~occ)
        self._inv = 1.0 / res
        self._res = res
        self._rot = (math.cos(grid.origin[2]), math.sin(grid.origin[2]))
        # for clearance(), asked every tick: the cell of an unrotated grid directly
        self._aligned = grid.origin[2] == 0.0
        self._o = (float(grid.origin[0]), float(grid.origin[1]))
        self._shape = (grid.rows, grid.cols)

    def scan(
        self,
        base: Pose,
        t: float = 0.0,
        rng: np.random.Generator | None = None,
        people: np.ndarray | None = None,
    ) -> LaserScan:
        """A scan from the robot base at ``base`` (the mount offset is applied).

        Args:
            base: the robot base's pose in the map frame.
            t: the simulated time stamped on the scan.
            rng: generator for the range noise (``None``: noiseless).
            people: circles ``(n, 3)`` of ``(x, y, radius)``.
        """
        lp = mount_pose(base, self.spec)
        ranges = self.cast_from(lp.x, lp.y, lp.yaw, people)
        ranges.flags.writeable = False
        return LaserScan(t, lp, self.angles, ranges, self.spec, rng)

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
        """Noiseless ranges from a laser at map pose ``(x, y, yaw)``.

        Args:
            x: laser x in the map frame.
            y: laser y.
            yaw: laser heading.
            people: circles ``(n, 3)`` of ``(x, y, radius)`` the beams also hit.
            beams: indices of the beams to cast (default: all); the result has one
                range per index.
            max_range: stop tracing here (a beam with nothing closer reads
                ``range_max``); saves time when only near obstacles matter.

        Returns:
            Ranges clipped to ``[range_min, range_max]`` (``range_max`` means no hit).
        """
        sp = self.spec
        g = self.grid
        c0, s0 = self._rot
        # work in grid coordinates (metres from the grid's lower-left corner, grid axes)
        dx, dy = x - g.origin[0], y - g.origin[1]
        res = self._res
        gx, gy = c0 * dx + s0 * dy + res, -s0 * dx + c0 * dy + res  # +1 cell: the padding
        rel = self.angles if beams is None else self.angles[beams]
        if not (0.0 <= gx < (g.cols + 2) * res and 0.0 <= gy < (g.rows + 2) * res):
            return np.full(rel.shape[0], sp.range_min)  # off the map: inside a wall
        self.casts += 1
        self.beams_cast += rel.shape[0]
        cap = sp.range_max if max_range is None else min(max_range, sp.range_max)
        out = np.empty(rel.shape[0])
        circles = _NO_CIRCLES if people is None or not len(people) else people
        scan_kernel(
            self._occ,
            gx * self._inv,
            gy * self._inv,
            np.ascontiguousarray(rel),
            yaw - g.origin[2],
            cap,
            cap * self._inv,
            res,
            x,
            y,
            yaw,
            # a fresh writable copy: one compiled variant whatever the caller passes
            np.array(circles, dtype=np.float64).reshape(-1, 3),
            sp.range_min,
            sp.range_max,
            out,
        )
        return out

    def trace_scan(
        self, base: Pose, t: float, people: np.ndarray | None = None, every: int = 3
    ) -> dict[str, object]:
        """``self.scan(base, t, None, people).to_trace(every)``, casting only the beams kept.

        The same record (each beam is traced on its own), a third of the work.
        """
        lp = mount_pose(base, self.spec)
        beams = np.arange(0, self.spec.beams, every)
        ranges = self.cast_from(lp.x, lp.y, lp.yaw, people, beams=beams)
        return trace_record(t, lp, self.spec, ranges, every)

    def clearance(self, x: float, y: float) -> float:
        """Distance (m) from ``(x, y)``'s cell to the nearest occupied cell (0 off the grid)."""
        if self._aligned:
            r = math.floor((y - self._o[1]) / self._res)
            c = math.floor((x - self._o[0]) / self._res)
        else:
            r, c = self.grid.world_to_cell(x, y)
        if not (0 <= r < self._shape[0] and 0 <= c < self._shape[1]):
            return 0.0
        return float(self._edt[r + 1, c + 1]) * self._res
