"""A generator of plausible homes, for evaluating planners over many worlds.

``generate_home(n_rooms, n_objects, seed)`` tiles rectangular rooms on a grid
(column widths and row heights drawn per house), joins them with doors — a
random spanning tree of adjacent rooms plus a few extra doors for loops —
furnishes each room with 2–4 pieces from :data:`FURNITURE` against its walls
(clear of doors, 0.9 m apart, free floor in front), puts objects on placement
furniture, and places one or two people and the robot (in room 0) on free
floor. Everything random comes from one ``numpy.random.Generator`` seeded by
``seed``, so a seed always gives the same world.

The object category catalogue is not repeated here: it is read from the
bundled ``kejia_home.yaml`` (categories, their priors, object sizes), and the
kinds of furniture kejia_home's priors point at become the kinds the
generated priors point at.
"""

from __future__ import annotations

import bisect
import itertools
import math
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass, replace
from functools import lru_cache

import numpy as np

from homebot.errors import InputError
from homebot.world.check import shared_wall
from homebot.world.io import load_world
from homebot.world.model import (
    Category,
    CategoryTree,
    Door,
    Location,
    Object,
    Person,
    Pose,
    Rect,
    Room,
    World,
)

__all__ = [
    "FurnitureKind",
    "FURNITURE",
    "ROOM_FURNITURE",
    "Catalogue",
    "catalogue",
    "generate_home",
    "MIN_ROOMS",
    "MAX_ROOMS",
]

MIN_ROOMS = 4
MAX_ROOMS = 100

_WALL_GAP = 0.05  # furniture stands this far off the wall
_PIECE_GAP = 0.9  # clear corridor between two pieces
_DOOR_SIDE = 0.35  # clear wall beside a door opening
_DOOR_APPROACH = 0.9  # clear floor in front of a door opening, on both sides
_DOOR_WIDTH = 1.0
_DOOR_THICKNESS = 0.25
_BODY = 0.45  # clearance radius of a person or the robot
_PRIOR_HIT = 0.7  # chance an object stands where its category's priors say
_LAYOUT_TRIES = 20  # draws of the robot's and the people's places before keeping the last


@dataclass(frozen=True)
class FurnitureKind:
    """A type of furniture the generator can place.

    Attributes:
        kind: the furniture type, used as :attr:`Location.kind`.
        width: range of the extent along the wall it stands against (m).
        depth: range of the extent away from that wall (m).
        height: height of its top (m).
        placement: whether objects may stand on it.
    """

    kind: str
    width: tuple[float, float]
    depth: tuple[float, float]
    height: float
    placement: bool


def _kinds(*items: FurnitureKind) -> Mapping[str, FurnitureKind]:
    return {f.kind: f for f in items}


#: The furniture catalogue (real sizes, metres).
FURNITURE: Mapping[str, FurnitureKind] = _kinds(
    FurnitureKind("table", (1.0, 1.6), (0.7, 0.9), 0.75, True),
    FurnitureKind("cupboard", (0.6, 1.2), (0.4, 0.6), 0.9, True),
    FurnitureKind("counter", (1.2, 2.0), (0.6, 0.65), 0.9, True),
    FurnitureKind("refrigerator", (0.6, 0.8), (0.65, 0.75), 1.3, True),
    FurnitureKind("oven", (0.6, 0.6), (0.6, 0.65), 0.9, False),
    FurnitureKind("sink", (0.5, 0.8), (0.45, 0.55), 0.85, True),
    FurnitureKind("sofa", (1.6, 2.2), (0.8, 0.95), 0.45, False),
    FurnitureKind("tea_table", (0.8, 1.2), (0.5, 0.7), 0.45, True),
    FurnitureKind("cabinet", (1.0, 1.6), (0.4, 0.5), 0.5, True),
    FurnitureKind("desk", (1.0, 1.4), (0.6, 0.7), 0.75, True),
    FurnitureKind("shelf", (0.8, 1.2), (0.3, 0.4), 1.3, True),
    FurnitureKind("bed", (1.4, 1.8), (2.0, 2.1), 0.5, True),
    FurnitureKind("wardrobe", (1.0, 1.6), (0.6, 0.6), 2.0, False),
    FurnitureKind("nightstand", (0.4, 0.5), (0.4, 0.45), 0.5, True),
    FurnitureKind("bathtub", (1.6, 1.7), (0.7, 0.8), 0.55, False),
    FurnitureKind("washing_machine", (0.6, 0.6), (0.6, 0.6), 0.85, True),
)

#: Room type → furniture kinds, the room's signature piece first.
ROOM_FURNITURE: Mapping[str, tuple[str, ...]] = {
    "living_room": ("tea_table", "sofa", "cabinet", "shelf"),
    "kitchen": ("table", "cupboard", "refrigerator", "counter", "oven", "sink"),
    "bedroom": ("bed", "wardrobe", "nightstand", "desk"),
    "bathroom": ("sink", "bathtub", "cabinet"),
    "dining_room": ("table", "cupboard", "cabinet"),
    "study": ("desk", "shelf", "cabinet"),
    "office": ("desk", "shelf", "table"),
    "hall": ("cabinet", "shelf"),
    "storage": ("shelf", "cupboard"),
    "laundry": ("washing_machine", "cupboard", "sink"),
    "playroom": ("table", "shelf", "cabinet"),
}

_FIRST_ROOMS = ("living_room", "kitchen", "bedroom", "bathroom", "dining_room", "study")
_MORE_ROOMS = ("bedroom", "bathroom", "study", "office", "hall", "storage", "laundry", "playroom")
_FILLERS = ("shelf", "nightstand")  # small pieces for a crowded room that has fewer than two
_PEOPLE = ("jamie", "alex", "sam", "robin")


@dataclass(frozen=True)
class Catalogue:
    """The object catalogue the generator draws from (read from kejia_home).

    Attributes:
        categories: the category tree without priors.
        leaves: categories with no children, the ones objects are made of.
        sizes: leaf category → object size ``(w, d, h)``.
        prior_kinds: category → furniture kinds where such things are likely, most likely first.
    """

    categories: tuple[Category, ...]
    leaves: tuple[str, ...]
    sizes: Mapping[str, tuple[float, float, float]]
    prior_kinds: Mapping[str, tuple[str, ...]]


def _catalogue_of(world: World) -> Catalogue:
    tree = world.categories
    parents = {c.parent for c in tree}
    leaves = tuple(c.name for c in tree if c.name not in parents)
    sizes: dict[str, tuple[float, float, float]] = {}
    for obj in world.objects:
        sizes.setdefault(obj.category, obj.size)
    default = Object("x", "x", "x").size
    prior_kinds: dict[str, tuple[str, ...]] = {}
    for cat in tree:
        kinds: list[str] = []
        for loc in cat.priors:
            kind = world.location(loc).kind
            if kind not in kinds:
                kinds.append(kind)
        if kinds:
            prior_kinds[cat.name] = tuple(kinds)
    return Catalogue(
        categories=tuple(replace(c, priors=()) for c in tree),
        leaves=leaves,
        sizes={leaf: sizes.get(leaf, default) for leaf in leaves},
        prior_kinds=prior_kinds,
    )


@lru_cache(maxsize=1)
def catalogue() -> Catalogue:
    """The object catalogue of the bundled kejia_home (read once)."""
    return _catalogue_of(load_world("kejia_home"))


def _r(value: float, step: float = 0.01) -> float:
    return round(round(value / step) * step, 6)


def _room_names(n: int, rng: np.random.Generator) -> list[tuple[str, str]]:
    """``(name, type)`` per room: the six classic rooms first, then random ones."""
    types = list(_FIRST_ROOMS[:n])
    while len(types) < n:
        types.append(_MORE_ROOMS[int(rng.integers(len(_MORE_ROOMS)))])
    counts: dict[str, int] = {}
    out: list[tuple[str, str]] = []
    for t in types:
        counts[t] = counts.get(t, 0) + 1
        out.append((t if counts[t] == 1 else f"{t}{counts[t]}", t))
    return out


def _grid_rooms(n: int, rng: np.random.Generator) -> tuple[list[Rect], list[tuple[int, int]]]:
    """Room rectangles tiled on a grid and the pairs of grid neighbours."""
    cols = math.ceil(math.sqrt(n))
    rows = math.ceil(n / cols)
    xs = np.concatenate([[0.0], np.cumsum([_r(w, 0.05) for w in rng.uniform(3.5, 6.0, cols)])])
    ys = np.concatenate([[0.0], np.cumsum([_r(h, 0.05) for h in rng.uniform(3.5, 5.5, rows)])])
    rects = []
    for i in range(n):
        r, c = divmod(i, cols)
        rects.append(Rect(_r(xs[c]), _r(ys[r]), _r(xs[c + 1]), _r(ys[r + 1])))
    edges = []
    for i in range(n):
        r, c = divmod(i, cols)
        if c + 1 < cols and i + 1 < n:
            edges.append((i, i + 1))
        if i + cols < n:
            edges.append((i, i + cols))
    return rects, edges


def _door_graph(
    n: int, edges: Sequence[tuple[int, int]], rng: np.random.Generator
) -> list[tuple[int, int]]:
    """A random spanning tree of the grid (Kruskal on shuffled edges) plus a few loops."""
    parent = list(range(n))

    def root(i: int) -> int:
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    tree: list[tuple[int, int]] = []
    rest: list[tuple[int, int]] = []
    for k in rng.permutation(len(edges)):
        a, b = edges[int(k)]
        ra, rb = root(a), root(b)
        if ra == rb:
            rest.append((a, b))
        else:
            parent[ra] = rb
            tree.append((a, b))
    n_extra = min(len(rest), max(1, n // 4))
    return tree + rest[:n_extra]


def _door_rect(a: Rect, b: Rect, rng: np.random.Generator) -> Rect:
    wall = shared_wall(a, b)
    if wall is None:  # pragma: no cover - grid neighbours always share a wall
        raise ValueError("rooms share no wall")
    half_t, half_w = _DOOR_THICKNESS / 2, _DOOR_WIDTH / 2
    if wall.x1 == wall.x2:
        c = _r(rng.uniform(wall.y1 + 0.6 + half_w, wall.y2 - 0.6 - half_w))
        return Rect(wall.x1 - half_t, c - half_w, wall.x1 + half_t, c + half_w)
    c = _r(rng.uniform(wall.x1 + 0.6 + half_w, wall.x2 - 0.6 - half_w))
    return Rect(c - half_w, wall.y1 - half_t, c + half_w, wall.y1 + half_t)


def _footprint(room: Rect, side: int, pos: float, width: float, depth: float) -> Rect:
    """The footprint against wall ``side`` (0 south, 1 north, 2 west, 3 east), ``pos`` along it."""
    g = _WALL_GAP
    if side == 0:
        x1, y1, x2, y2 = room.x1 + pos, room.y1 + g, room.x1 + pos + width, room.y1 + g + depth
    elif side == 1:
        x1, y1, x2, y2 = room.x1 + pos, room.y2 - g - depth, room.x1 + pos + width, room.y2 - g
    elif side == 2:
        x1, y1, x2, y2 = room.x1 + g, room.y1 + pos, room.x1 + g + depth, room.y1 + pos + width
    else:
        x1, y1, x2, y2 = room.x2 - g - depth, room.y1 + pos, room.x2 - g, room.y1 + pos + width
    return Rect(_r(x1), _r(y1), _r(x2), _r(y2))


def _slack(room: Rect, side: int, width: float, depth: float) -> float | None:
    """Free length along wall ``side`` for a piece, or ``None`` when it does not fit."""
    along, across = (room.width, room.depth) if side < 2 else (room.depth, room.width)
    slack = along - 2 * _WALL_GAP - width
    if slack < 0 or depth + _WALL_GAP + 0.8 > across:
        return None
    return slack


def _candidates(room: Rect, spec: FurnitureKind, rng: np.random.Generator) -> Iterator[Rect]:
    """Footprints to try: random ones first, then a sweep of the smallest size along every wall."""
    for _attempt in range(30):
        width = _r(rng.uniform(*spec.width))
        depth = _r(rng.uniform(*spec.depth))
        side = int(rng.integers(4))
        slack = _slack(room, side, width, depth)
        if slack is not None:
            yield _footprint(room, side, _r(rng.uniform(0.0, slack) + _WALL_GAP), width, depth)
    width, depth = spec.width[0], spec.depth[0]
    for side in (int(s) for s in rng.permutation(4)):
        slack = _slack(room, side, width, depth)
        if slack is None:
            continue
        for k in range(int(slack / 0.1) + 1):
            yield _footprint(room, side, _r(0.1 * k + _WALL_GAP), width, depth)


def _door_zone(door: Rect) -> Rect:
    """The floor a door needs clear: beside the opening and in front of it on both sides."""
    if door.width <= door.depth:  # in a vertical wall
        return Rect(
            door.x1 - _DOOR_APPROACH,
            door.y1 - _DOOR_SIDE,
            door.x2 + _DOOR_APPROACH,
            door.y2 + _DOOR_SIDE,
        )
    return Rect(
        door.x1 - _DOOR_SIDE,
        door.y1 - _DOOR_APPROACH,
        door.x2 + _DOOR_SIDE,
        door.y2 + _DOOR_APPROACH,
    )


def _gap(a: Rect, b: Rect) -> float:
    dx = max(0.0, b.x1 - a.x2, a.x1 - b.x2)
    dy = max(0.0, b.y1 - a.y2, a.y1 - b.y2)
    return math.hypot(dx, dy)


def _furnish(
    room: Room, room_type: str, doors: Sequence[Door], rng: np.random.Generator
) -> list[Location]:
    """2–4 pieces (at most as many as the room type knows), signature piece first.

    When the room's own kinds do not fit (a small room with four doors), a
    small filler piece keeps it at two.
    """
    kinds = ROOM_FURNITURE[room_type]
    count = min(len(kinds), int(rng.integers(2, 5)))
    order = [kinds[0]] + [kinds[1 + int(k)] for k in rng.permutation(len(kinds) - 1)]
    fillers = [k for k in _FILLERS if k not in order]
    zones = [_door_zone(d.rect) for d in doors]
    placed: list[Location] = []
    for kind in order + fillers:
        if len(placed) == count or (kind in fillers and len(placed) >= 2):
            break
        spec = FURNITURE[kind]
        for rect in _candidates(room.rect, spec, rng):
            if any(_overlaps(rect, z) for z in zones):
                continue
            if any(_gap(rect, p.rect) < _PIECE_GAP for p in placed):
                continue
            base = f"{room.name}_{kind}"
            name = base if all(p.name != base for p in placed) else f"{base}_{len(placed) + 1}"
            placed.append(Location(name, kind, room.name, rect, spec.height, spec.placement))
            break
    return placed


def _overlaps(a: Rect, b: Rect) -> bool:
    return min(a.x2, b.x2) > max(a.x1, b.x1) and min(a.y2, b.y2) > max(a.y1, b.y1)


def _free_spot(
    room: Rect,
    locations: Sequence[Location],
    doors: Sequence[Door],
    taken: Sequence[Pose],
    rng: np.random.Generator,
) -> Pose:
    """A pose on free floor: clear of furniture, door openings and other bodies."""

    zones = [_door_zone(d.rect) for d in doors]

    def free(x: float, y: float, strict: bool = True) -> bool:
        # off the furniture, and out of the floor a door needs (a body standing in a
        # door's approach blocks the way through it); when a small room full of
        # furniture has no such floor, out of the door openings at least
        near_door = (
            any(z.contains(x, y, margin=_BODY) for z in zones)
            if strict
            else any(d.rect.contains(x, y, margin=_BODY) for d in doors)
        )
        return (
            not any(loc.rect.contains(x, y, margin=_BODY) for loc in locations)
            and not near_door
            and all(math.hypot(x - p.x, y - p.y) >= 2 * _BODY for p in taken)
        )

    yaw = _r(float(rng.uniform(-math.pi, math.pi)), 0.001)
    for _attempt in range(100):
        x = _r(rng.uniform(room.x1 + _BODY, room.x2 - _BODY))
        y = _r(rng.uniform(room.y1 + _BODY, room.y2 - _BODY))
        if free(x, y):
            return Pose(x, y, yaw)
    for strict in (True, False):
        for x in np.arange(room.x1 + _BODY, room.x2 - _BODY, 0.1):
            for y in np.arange(room.y1 + _BODY, room.y2 - _BODY, 0.1):
                if free(float(x), float(y), strict):
                    return Pose(_r(float(x)), _r(float(y)), yaw)
    cx, cy = room.center  # pragma: no cover - rooms are at least 3 m wide
    return Pose(cx, cy, yaw)  # pragma: no cover


def _priors(
    cat: Catalogue, placements: Sequence[Location], rng: np.random.Generator
) -> dict[str, tuple[str, ...]]:
    out: dict[str, tuple[str, ...]] = {}
    for name, kinds in cat.prior_kinds.items():
        chosen: list[str] = []
        for kind in kinds:
            of_kind = [loc.name for loc in placements if loc.kind == kind]
            chosen += [of_kind[int(k)] for k in rng.permutation(len(of_kind))]
        if not chosen:
            chosen = [placements[int(k)].name for k in rng.permutation(len(placements))[:3]]
        out[name] = tuple(chosen[:5])
    return out


class _Uniforms:
    """Uniform draws from ``rng`` fetched in blocks: many scalar draws, few numpy calls."""

    def __init__(self, rng: np.random.Generator, block: int = 4096) -> None:
        self._rng = rng
        self._block = block
        self._pool: list[float] = []
        self._next = 0

    def random(self) -> float:
        if self._next == len(self._pool):
            self._pool = self._rng.random(self._block).tolist()
            self._next = 0
        self._next += 1
        return self._pool[self._next - 1]

    def uniform(self, low: float, high: float) -> float:
        return low + (high - low) * self.random()

    def index(self, n: int) -> int:
        return min(n - 1, int(self.random() * n))

    def pick(self, cumulative: Sequence[float]) -> int:
        """An index drawn with the probabilities whose running sums are ``cumulative``."""
        return min(len(cumulative) - 1, bisect.bisect_right(cumulative, self.random()))


def _place_objects(
    n_objects: int,
    cat: Catalogue,
    tree: CategoryTree,
    placements: Sequence[Location],
    rng: np.random.Generator,
    reach: Callable[[Location, float, float, float], bool],
) -> list[Object]:
    """``n_objects`` objects on the placements, clear of each other, each where ``reach``
    (location, offset x, offset y, object height) says the robot can take it."""
    draw = _Uniforms(rng)
    by_name = {loc.name: loc for loc in placements}
    boxes: dict[str, list[Rect]] = {loc.name: [] for loc in placements}
    priors = {leaf: tree.priors(leaf) for leaf in cat.leaves}
    cumulative: dict[str, list[float]] = {}
    for leaf, names in priors.items():  # halving weights: the first prior is the likeliest
        weights = [0.5**k for k in range(len(names))]
        total = sum(weights)
        cumulative[leaf] = list(itertools.accumulate(w / total for w in weights))
    counts: dict[str, int] = {}
    objects: list[Object] = []
    for _ in range(n_objects):
        leaf = cat.leaves[draw.index(len(cat.leaves))]
        w, d, h = cat.sizes[leaf]
        spot: tuple[str, float, float] | None = None
        for attempt in range(8):
            if priors[leaf] and attempt < 4 and draw.random() < _PRIOR_HIT:
                loc = by_name[priors[leaf][draw.pick(cumulative[leaf])]]
            else:
                loc = placements[draw.index(len(placements))]
            free_x = loc.rect.width / 2 - w / 2
            free_y = loc.rect.depth / 2 - d / 2
            if free_x < 0 or free_y < 0:
                continue
            taken = boxes[loc.name]
            for _try in range(6):
                dx = _r(draw.uniform(-free_x, free_x), 0.005)
                dy = _r(draw.uniform(-free_y, free_y), 0.005)
                box = Rect(dx - w / 2, dy - d / 2, dx + w / 2, dy + d / 2)
                if not any(box.intersects(b, margin=0.01) for b in taken) and reach(loc, dx, dy, h):
                    spot = (loc.name, dx, dy)
                    taken.append(box)
                    break
            if spot is not None:
                break
        if spot is None:
            spot = _reachable_spot(placements, boxes, (w, d, h), reach)
        if spot is None:  # every top tried is full: stand it among the others anyway
            loc = placements[draw.index(len(placements))]
            free_x = max(0.0, loc.rect.width / 2 - w / 2)
            free_y = max(0.0, loc.rect.depth / 2 - d / 2)
            dx = _r(draw.uniform(-free_x, free_x), 0.005)
            dy = _r(draw.uniform(-free_y, free_y), 0.005)
            spot = (loc.name, dx, dy)
        counts[leaf] = counts.get(leaf, 0) + 1
        objects.append(
            Object(f"{leaf}{counts[leaf]}", leaf, spot[0], size=(w, d, h), offset=spot[1:])
        )
    return objects


def _reachable_spot(
    placements: Sequence[Location],
    boxes: dict[str, list[Rect]],
    size: tuple[float, float, float],
    reach: Callable[[Location, float, float, float], bool],
) -> tuple[str, float, float] | None:
    """The first free, reachable offset on a 0.1 m grid of the tops (the draws found none)."""
    w, d, h = size
    for loc in placements:
        free_x = loc.rect.width / 2 - w / 2
        free_y = loc.rect.depth / 2 - d / 2
        if free_x < 0 or free_y < 0:
            continue
        for dx in np.arange(-free_x, free_x + 1e-9, 0.1):
            for dy in np.arange(-free_y, free_y + 1e-9, 0.1):
                x, y = _r(float(dx), 0.005), _r(float(dy), 0.005)
                box = Rect(x - w / 2, y - d / 2, x + w / 2, y + d / 2)
                if any(box.intersects(b, margin=0.01) for b in boxes[loc.name]):
                    continue
                if reach(loc, x, y, h):
                    boxes[loc.name].append(box)
                    return (loc.name, x, y)
    return None


def generate_home(n_rooms: int, n_objects: int, seed: int, *, name: str | None = None) -> World:
    """Generate a plausible home on a grid of rooms.

    Args:
        n_rooms: number of rooms, ``MIN_ROOMS`` (4) to ``MAX_ROOMS`` (100).
        n_objects: number of objects to put on placement furniture (0 or more).
        seed: the seed of the one random generator; the same seed gives the same world.
        name: the world's name (default ``home_<rooms>r_<objects>o_s<seed>``).

    Returns:
        A world that :func:`homebot.world.check.check_world` finds no problem with.

    Raises:
        InputError: an out-of-range argument.
    """
    if not MIN_ROOMS <= n_rooms <= MAX_ROOMS:
        raise InputError(
            "n_rooms", f"{n_rooms} rooms is out of range", f"use {MIN_ROOMS} to {MAX_ROOMS}"
        )
    if n_objects < 0:
        raise InputError("n_objects", f"{n_objects} objects is negative", "use 0 or more")
    rng = np.random.default_rng(seed)
    cat = catalogue()
    named = _room_names(n_rooms, rng)
    rects, edges = _grid_rooms(n_rooms, rng)
    rooms = [Room(room_name, rect) for (room_name, _t), rect in zip(named, rects, strict=True)]

    doors: list[Door] = []
    for i, j in sorted(_door_graph(n_rooms, edges, rng)):
        a, b = sorted((rooms[i].name, rooms[j].name))
        doors.append(Door(f"{a}_{b}", _door_rect(rects[i], rects[j], rng), (a, b)))

    locations: list[Location] = []
    for room, (_n, room_type) in zip(rooms, named, strict=True):
        locations += _furnish(room, room_type, [d for d in doors if room.name in d.rooms], rng)
    from homebot.eval.home_sight import unhide
    from homebot.sim.feasible import physical_problems, reach_test, sight_test  # body geometry

    def spot(i: int, taken: list[Pose]) -> Pose:
        here = rooms[i].name
        pose = _free_spot(
            rooms[i].rect,
            [loc for loc in locations if loc.room == here],
            [d for d in doors if here in d.rooms],
            taken,
            rng,
        )
        taken.append(pose)
        return pose

    # the robot and the people where world check accepts them: a person standing in
    # front of the only free side of a piece of furniture is drawn again
    problems: list[str] = []
    for _layout in range(_LAYOUT_TRIES):
        taken: list[Pose] = []
        robot_pose = spot(0, taken)
        n_people = int(rng.integers(1, 3))
        people = []
        for k, i in enumerate(rng.permutation(n_rooms)[:n_people]):
            people.append(Person(_PEOPLE[k], rooms[int(i)].name, spot(int(i), taken)))
        home = World(
            name=name or f"home_{n_rooms}r_{n_objects}o_s{seed}",
            rooms=tuple(rooms),
            doors=tuple(doors),
            locations=tuple(locations),
            objects=(),
            people=tuple(people),
            robot_room=rooms[0].name,
            robot_pose=robot_pose,
            categories=CategoryTree(cat.categories),
            speaker=people[0].name,
        )
        problems = [p.where for p in physical_problems(home)]
        if not problems:
            break
    # what no draw of the people mends is the furniture's own place: leave such pieces out
    locations = [loc for loc in locations if f"location {loc.name}" not in problems]
    placements = [loc for loc in locations if loc.placement]
    priors = _priors(cat, placements, rng) if placements else {}
    tree = CategoryTree(tuple(replace(c, priors=priors.get(c.name, ())) for c in cat.categories))
    home = replace(home, locations=tuple(locations), categories=tree)
    if not (placements and n_objects):
        return home
    # objects last, each where the robot's arm reaches it from a free base pose
    test = reach_test(home)

    def reach(loc: Location, dx: float, dy: float, h: float) -> bool:
        cx, cy = loc.rect.center
        return test(loc, (cx + dx, cy + dy, loc.height + h / 2.0))

    home = replace(
        home, objects=tuple(_place_objects(n_objects, cat, tree, placements, rng, reach))
    )
    # and where the camera sees them: what a taller object hides from every side moves
    return unhide(home, placements, reach, sight_test(home))
