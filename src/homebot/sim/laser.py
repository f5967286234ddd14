"""The planar laser scanner, ray-cast against an occupancy grid and round people.

Ray casting is *sphere tracing* on the grid's Euclidean distance transform:
every beam advances by the distance to the nearest occupied cell (minus a cell's
half-diagonal, so no cell is skipped), all beams at once with NumPy, dropping
beams as they finish; the last step is refined to the exact entry point of the
occupied cell's square. People are circles, intersected analytically. The
distance transform is computed once per grid (:meth:`Laser.set_grid` when a
door changes), so a scan costs a few dozen vector operations.

Noise is Gaussian (``LaserSpec.noise_sigma``) drawn from the numpy Generator
passed to :meth:`Laser.scan`, and only when :attr:`LaserScan.ranges` is first
read; :attr:`LaserScan.true_ranges` are the noiseless distances. Given the
same seed and the same sequence of reads, scans are identical.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np
from scipy import ndimage

from homebot.maps.grid import OccupancyGrid
from homebot.robot.spec import LaserSpec
from homebot.world.model import Pose

__all__ = ["Laser", "LaserScan", "mount_pose", "no_people"]

_MAX_ITER = 400
_MIN_STEP = 0.3  # smallest sphere-tracing step, in cells
_MARCH_STRIDE = 0.5  # fixed-march sample spacing, in cells
_MARCH_BUDGET = 12000  # beams x samples below which the fixed march is used


def no_people() -> np.ndarray:
    """An empty ``(0, 3)`` array of circles ``(x, y, radius)``."""
    return np.zeros((0, 3))


def mount_pose(base: Pose, spec: LaserSpec) -> Pose:
    """The laser's pose in the map frame for the robot base at ``base``."""
    c, s = math.cos(base.yaw), math.sin(base.yaw)
    mx, my, _ = spec.xyz
    return Pose(base.x + c * mx - s * my, base.y + s * mx + c * my, base.yaw)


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


class Laser:
    """A laser scanner of a given spec looking at one occupancy grid.

    Args:
        spec: the laser's spec (mount, beams, ranges, noise).
        grid: the grid the beams hit (the truth, including closed doors).
    """

    def __init__(self, spec: LaserSpec, grid: OccupancyGrid) -> None:
        self.spec = spec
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
        edt = ndimage.distance_transform_edt(~occ)
        self._edt = edt
        step = np.maximum((edt - math.sqrt(2.0)) * res, res * _MIN_STEP)
        step[occ] = 0.0
        self._step = step.ravel()
        self._cols = occ.shape[1]
        self._border = np.zeros_like(occ)
        self._border[0, :] = self._border[-1, :] = True
        self._border[:, 0] = self._border[:, -1] = True
        self._border = self._border.ravel()
        self._inv = 1.0 / res
        self._res = res
        self._rot = (math.cos(grid.origin[2]), math.sin(grid.origin[2]))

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
        a = rel + (yaw - g.origin[2])
        ux, uy = np.cos(a), np.sin(a)
        cap = sp.range_max if max_range is None else min(max_range, sp.range_max)
        if rel.shape[0] * cap / (res * _MARCH_STRIDE) <= _MARCH_BUDGET:
            t = self._march(gx, gy, ux, uy, cap)
        else:
            t = self._trace(gx, gy, ux, uy, cap)
        if cap < sp.range_max:
            t[t >= cap] = sp.range_max
        if people is not None and len(people):
            t = np.minimum(t, _circle_hits(x, y, rel + yaw, people, sp.range_max))
        out: np.ndarray = np.clip(t, sp.range_min, sp.range_max)
        return out

    def clearance(self, x: float, y: float) -> float:
        """Distance (m) from ``(x, y)``'s cell to the nearest occupied cell (0 off the grid)."""
        g = self.grid
        r, c = g.world_to_cell(x, y)
        if not g.in_bounds(r, c):
            return 0.0
        return float(self._edt[r + 1, c + 1]) * self._res

    def _march(
        self, gx: float, gy: float, ux: np.ndarray, uy: np.ndarray, rmax: float
    ) -> np.ndarray:
        """Fixed-stride march of a few short beams at once (one 2D array, no Python loop)."""
        cols, inv, res = self._cols, self._inv, self._res
        stride = res * _MARCH_STRIDE
        tk = (np.arange(math.ceil(rmax / stride)) + 1.0) * stride
        px = gx + ux[:, None] * tk[None, :]
        py = gy + uy[:, None] * tk[None, :]
        ci = (py * inv).astype(np.intp) * cols + (px * inv).astype(np.intp)
        hit = np.take(self._step, ci, mode="clip") == 0.0
        first = hit.argmax(axis=1)
        rows = np.arange(ux.shape[0])
        found = hit[rows, first]
        t_end = np.where(found, tk[first], rmax)
        hx, hy = gx + t_end * ux, gy + t_end * uy
        out = _cell_entry(gx, gy, ux, uy, t_end, hx, hy, res, inv)
        # the entry lies after the last free sample
        out = np.asarray(np.maximum(out, np.where(first > 0, tk[np.maximum(first - 1, 0)], 0.0)))
        cj = (hy * inv).astype(np.intp) * cols + (hx * inv).astype(np.intp)
        out[~found | np.take(self._border, cj, mode="clip")] = rmax
        return out

    def _trace(
        self, gx: float, gy: float, ux: np.ndarray, uy: np.ndarray, rmax: float
    ) -> np.ndarray:
        """Sphere-trace every beam from grid point ``(gx, gy)`` (metres, padded grid)."""
        cols, inv, res = self._cols, self._inv, self._res
        step = self._step
        n = ux.shape[0]
        t_end = np.empty(n)
        idx = np.arange(n)
        t = np.zeros(n)
        cx, cy = gx * inv, gy * inv  # cell units
        vx, vy = ux * inv, uy * inv
        for it in range(_MAX_ITER):
            ci = (cy + t * vy).astype(np.intp) * cols + (cx + t * vx).astype(np.intp)
            s = step[ci]
            if it % 4 == 3:  # drop finished beams now and then (cheaper than every time)
                done = (s == 0.0) | (t >= rmax)
                if done.any():
                    t_end[idx[done]] = t[done]
                    keep = ~done
                    idx, t, vx, vy, s = idx[keep], t[keep], vx[keep], vy[keep], s[keep]
                    if idx.shape[0] == 0:
                        break
            elif not s.any():
                t_end[idx] = t
                break
            t += s
        else:
            t_end[idx] = rmax
        hx, hy = gx + t_end * ux, gy + t_end * uy
        ci = (hy * inv).astype(np.intp) * cols + (hx * inv).astype(np.intp)
        out = _cell_entry(gx, gy, ux, uy, t_end, hx, hy, res, inv)
        out[self._border[ci] | (t_end >= rmax)] = rmax
        return out

def _cell_entry(
    gx: float,
    gy: float,
    ux: np.ndarray,
    uy: np.ndarray,
    t: np.ndarray,
    px: np.ndarray,
    py: np.ndarray,
    res: float,
    inv: float,
) -> np.ndarray:
    """Where each ray enters the occupied cell containing ``(px, py)`` (slab method)."""
    # the near side of the cell along each axis (ray direction decides which side); an
    # axis the ray runs parallel to gives a huge negative time and never wins the max
    x0 = (np.floor(px * inv) + (ux < 0)) * res
    y0 = (np.floor(py * inv) + (uy < 0)) * res
    tx = (x0 - gx) / np.where(np.abs(ux) < 1e-12, 1e-12, ux)
    ty = (y0 - gy) / np.where(np.abs(uy) < 1e-12, 1e-12, uy)
    tx[np.abs(ux) < 1e-12] = -np.inf
    ty[np.abs(uy) < 1e-12] = -np.inf
    entry = np.maximum(tx, ty)
    # the entry lies at most one step behind; never report beyond the sample that hit
    return np.clip(entry, 0.0, t)


def _circle_hits(x: float, y: float, a: np.ndarray, circles: np.ndarray, rmax: float) -> np.ndarray:
    """Distance along each beam to the nearest circle, or ``rmax``."""
    ux, uy = np.cos(a), np.sin(a)
    out = np.full(a.shape[0], rmax)
    for cx, cy, r in np.asarray(circles, dtype=np.float64):
        ox, oy = x - cx, y - cy
        b = ux * ox + uy * oy
        c = ox * ox + oy * oy - r * r
        disc = b * b - c
        ok = disc >= 0.0
        if c <= 0.0:  # the laser is inside the person: everything is blocked at once
            out[:] = 0.0
            continue
        tt = np.where(ok, -b - np.sqrt(np.where(ok, disc, 0.0)), rmax)
        tt = np.where(tt > 0.0, tt, rmax)
        out = np.minimum(out, tt)
    return out
