"""The occupancy map a world may keep: a ROS map_server map referenced by the world file.

A world file may say ``map: home.yaml`` (a map_server YAML, relative to the
world file). The world then keeps that grid as the truth of walls and of
everything nobody drew as furniture: the kinematic body's collisions, laser
and costmap use it, with furniture, closed doors and people on top (see
:func:`homebot.maps.grid.draw_grid`), and :mod:`homebot.world.check_grid`
reports where the semantic map and the grid disagree.

A :class:`WorldMap` is a value: two are equal when their grids hold the same
cells (a digest of the arrays), wherever the files lie.
"""

from __future__ import annotations

import hashlib
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

from homebot.errors import InputError

if TYPE_CHECKING:
    from homebot.maps.grid import OccupancyGrid

__all__ = ["WorldMap", "load_world_map", "grid_digest"]


def grid_digest(grid: OccupancyGrid) -> str:
    """A digest of the grid's cells, resolution and origin."""
    h = hashlib.sha256()
    h.update(repr((grid.occupied.shape, grid.resolution, grid.origin)).encode())
    h.update(grid.occupied.tobytes())
    if grid.unknown is not None:
        h.update(grid.unknown.tobytes())
    return h.hexdigest()[:16]


@dataclass(frozen=True)
class WorldMap:
    """A world's occupancy map.

    Attributes:
        path: the map_server YAML as the world file names it (relative to that file).
        digest: :func:`grid_digest` of the grid (what equality compares).
        grid: the grid itself.
        source: the YAML's absolute path (so a world written elsewhere can name it).
    """

    path: str = field(compare=False)
    digest: str
    grid: OccupancyGrid = field(compare=False, repr=False)
    source: str = field(default="", compare=False)

    def relative_to(self, folder: str | os.PathLike[str]) -> WorldMap:
        """The same map, its path written relative to ``folder`` (where a world file goes)."""
        if not self.source:
            return self
        rel = os.path.relpath(self.source, os.path.abspath(folder))
        return WorldMap(Path(rel).as_posix(), self.digest, self.grid, self.source)


def load_world_map(path: str, base: str | os.PathLike[str], where: str) -> WorldMap:
    """Load the map a world file names, ``path`` relative to the folder ``base``.

    Raises:
        InputError: naming ``where`` (the world file's ``map`` key) and the problem.
    """
    from homebot.maps.grid import load_map

    full = Path(path) if os.path.isabs(path) else Path(base) / path
    try:
        grid = load_map(full)
    except InputError as exc:
        raise InputError(where, f"cannot load the map {path!r}: {exc}") from None
    if abs(grid.origin[2]) > 1e-9:
        raise InputError(
            where,
            f"the map {path!r} has a rotated origin (yaw {grid.origin[2]:g})",
            "a world's map needs origin yaw 0: rotate the image instead",
        )
    return WorldMap(path, grid_digest(grid), grid, str(full.resolve()))
