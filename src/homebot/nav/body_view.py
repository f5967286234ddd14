"""What the control loop reads and moves of a robot body: the seam between nav and sim.

:class:`~homebot.nav.drive.DriveLoop` (and its compiled twin,
:mod:`homebot.nav.drive_compiled`) drive any body that has these members;
:class:`homebot.sim.body.KinematicBody` is one (the 3D backend's
``MujocoBody`` another). Navigation so imports nothing of :mod:`homebot.sim`:
the grids, costmap, planners and footprint it names are its own or the
maps'; the clock is :class:`homebot.body.clock.SimClock`; the laser and the
body's event and sensing hooks are described here by what the loop uses.
Members whose names start with ``_`` are the body's internals the compiled
loop reads directly (its arrays), named as the body has them.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Protocol

import numpy as np

from homebot.body.clock import SimClock
from homebot.maps.grid import OccupancyGrid
from homebot.nav.config import NavConfig
from homebot.nav.costmap import Costmap
from homebot.nav.dwa import DWA
from homebot.nav.footprint import Footprint
from homebot.nav.planner import GlobalPlanner
from homebot.robot.spec import KejiaSpec
from homebot.world.model import DoorState, Pose, World

__all__ = ["DriveBody", "DriveLaser"]


class DriveLaser(Protocol):
    """The body's laser as the control loop uses it (:class:`homebot.sim.laser.Laser`)."""

    angles: np.ndarray
    casts: int
    beams_cast: int
    _occ: np.ndarray
    _edt: np.ndarray

    def trace_scan(
        self, base: Pose, t: float, people: np.ndarray | None = None, every: int = 3
    ) -> dict[str, object]:
        """The trace's record of a scan from ``base`` at ``t``."""
        ...

    def clearance(self, x: float, y: float) -> float:
        """Distance (m) from ``(x, y)`` to the nearest occupied cell of the truth."""
        ...


class DriveBody(Protocol):
    """A robot base the control loop drives: its state, grids, sensors and clock.

    Attributes:
        pose: the base pose (the loop moves it).
        v: linear speed (m/s).
        w: angular speed (rad/s).
        odometer: metres driven.
        doors_seen: doors the laser has seen, by name (the loop records closed ones).
        kernel_buffers: the compiled loop's arrays, kept between drives.
    """

    pose: Pose
    v: float
    w: float
    odometer: float
    doors_seen: dict[str, DoorState]
    kernel_buffers: object | None

    @property
    def spec(self) -> KejiaSpec:
        """The robot."""
        ...

    @property
    def config(self) -> NavConfig:
        """Navigation behaviour."""
        ...

    @property
    def rng(self) -> np.random.Generator:
        """The seeded generator laser noise is drawn from."""
        ...

    @property
    def resolution(self) -> float:
        """Grid resolution (m)."""
        ...

    @property
    def clock(self) -> SimClock:
        """The sim clock the loop ticks."""
        ...

    @property
    def world(self) -> World:
        """The world's truth (its doors)."""
        ...

    @property
    def truth_grid(self) -> OccupancyGrid:
        """The world as it is (closed doors shut): collisions."""
        ...

    @property
    def map_grid(self) -> OccupancyGrid:
        """The robot's map (every door open): planning."""
        ...

    @property
    def costmap(self) -> Costmap:
        """The inflated map with the laser's marks."""
        ...

    @property
    def planner(self) -> GlobalPlanner:
        """Dijkstra on the costmap."""
        ...

    @property
    def dwa(self) -> DWA:
        """The local planner."""
        ...

    @property
    def footprint(self) -> Footprint:
        """The base's outline."""
        ...

    @property
    def laser(self) -> DriveLaser:
        """The laser on the truth grid."""
        ...

    @property
    def people(self) -> dict[str, tuple[float, float, float]]:
        """People as circles ``(x, y, radius)`` by name."""
        ...

    @property
    def t(self) -> float:
        """Simulated seconds."""
        ...

    @property
    def _events(self) -> Sequence[tuple[float, int, object]]:
        """Scheduled events, soonest first (their time first)."""
        ...

    @property
    def _diff_pts(self) -> np.ndarray:
        """Cells where the truth differs from the map, as points ``(n, 2)``."""
        ...

    def people_circles(self) -> np.ndarray:
        """The people as an ``(n, 3)`` array of circles."""
        ...

    def _run_events(self) -> None:
        """Run the events that are due."""
        ...

    def _sense(self) -> list[str]:
        """Read the laser for navigation; the doors newly seen closed."""
        ...

    def _door_leaves(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Per door: centre, padded leaf, runs-along-x, width."""
        ...

    def close_doors(self, indices: np.ndarray) -> list[str]:
        """Record the doors at ``indices`` of ``world.doors`` as seen closed; their names."""
        ...
