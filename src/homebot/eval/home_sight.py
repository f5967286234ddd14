"""Generated homes whose objects the camera can see: move what a taller object hides.

The home generator places each object where the arm reaches it; whether the
camera sees it depends on what else stands on the same top. After the
objects are placed, :func:`unhide` asks ``world check``'s own test
(:func:`homebot.sim.feasible.sight_test`) which objects no sweep from any
free side of their furniture shows, and moves each to the first free spot on
a 0.1 m grid — its own top first, then the others in order — where the arm
still reaches it and nothing on that top is hidden. No random draw is used,
so the generator's other draws (and every seed's rooms and furniture) stay
as they were.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator, Sequence
from dataclasses import replace

import numpy as np

from homebot.world.model import Location, Object, Rect, World

__all__ = ["unhide"]

_ROUNDS = 3


def _box(loc: Location, o: Object, at: tuple[float, float] | None = None) -> Rect:
    dx, dy = o.offset if at is None else at
    w, d, _ = o.size
    return Rect(dx - w / 2, dy - d / 2, dx + w / 2, dy + d / 2)


def _spots(loc: Location, o: Object) -> Iterator[tuple[float, float]]:
    w, d, _ = o.size
    # a hair inside the edge (world check wants the object on the top), on a 5 mm grid
    free_x = math.floor((loc.rect.width / 2 - w / 2 - 0.01) / 0.005) * 0.005
    free_y = math.floor((loc.rect.depth / 2 - d / 2 - 0.01) / 0.005) * 0.005
    if free_x < 0 or free_y < 0:
        return
    for dx in np.arange(-free_x, free_x + 1e-9, 0.1):
        for dy in np.arange(-free_y, free_y + 1e-9, 0.1):
            yield round(float(dx), 3), round(float(dy), 3)


def _move(
    world: World,
    name: str,
    placements: Sequence[Location],
    reach: Callable[[Location, float, float, float], bool],
    hidden: Callable[[World, str], list[str]],
) -> World | None:
    o = world.object(name)
    rest = tuple(x for x in world.objects if x.name != name)
    order = sorted(placements, key=lambda loc: loc.name != o.location)
    for loc in order:
        others = [_box(loc, x) for x in rest if x.location == loc.name]
        for at in _spots(loc, o):
            if at == o.offset and loc.name == o.location:
                continue
            if any(_box(loc, o, at).intersects(b, margin=0.01) for b in others):
                continue
            moved = replace(o, location=loc.name, offset=at)
            variant = replace(world, objects=(*rest, moved))
            if not hidden(variant, loc.name) and reach(loc, at[0], at[1], o.size[2]):
                # keep the world's object order (names and order are what seeds give)
                objects = tuple(moved if x.name == name else x for x in world.objects)
                return replace(world, objects=objects)
    return None


def unhide(
    world: World,
    placements: Sequence[Location],
    reach: Callable[[Location, float, float, float], bool],
    hidden: Callable[[World, str], list[str]],
) -> World:
    """``world`` with every object that ``hidden`` reports moved to where it is seen.

    ``reach(location, offset x, offset y, object height)`` is the generator's reach
    test; ``hidden(world, location)`` names the hidden objects on a top. An object
    with no such spot anywhere stays where it is (``world check`` then reports it).
    """
    for _ in range(_ROUNDS):
        bad = [n for loc in placements for n in hidden(world, loc.name)]
        if not bad:
            return world
        for name in bad:
            loc = world.object(name).location
            if name not in hidden(world, loc):
                continue  # moving an earlier one freed its view
            moved = _move(world, name, placements, reach, hidden)
            if moved is not None:
                world = moved
    return world
