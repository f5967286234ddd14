"""Physical feasibility of a world for the 2D body: what ``world check`` adds to plausibility.

:func:`homebot.world.check.check_world` asks whether a world makes sense as
a home; :func:`physical_problems` asks whether *this robot* can work in it,
with the very geometry the kinematic body uses (the map rasterised with
every door open, the costmap's inflation, the standoff and stance searches
of :mod:`homebot.nav.standoff` and :mod:`homebot.skills.stance`, the arm's
IK). Each problem names the thing, gives coordinates and says what would
fix it:

* **errors** (the robot cannot move through the home as the map says):
  a door narrower than the footprint with its inflation; a door with no free
  point to stop at on one side; the robot's start in collision.
* **warnings** (a task that needs this thing is physically impossible, and
  the body will fail it with the same reason): a placement surface no free
  base pose reaches the top of; an object out of reach from every free base
  pose; an object no sweep of the camera from any free side of its furniture
  shows (hidden behind a taller one); a piece of furniture with no free place
  to stand at; a person no one can hand things to from a free pose in their
  own room with a clear line; the robot starting within its inflation of an
  obstacle.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator
from dataclasses import replace
from functools import lru_cache

import numpy as np

from homebot.body.sight import clear_line
from homebot.maps.grid import rasterise
from homebot.nav.costmap import Costmap
from homebot.nav.footprint import Footprint
from homebot.nav.standoff import (
    STANDOFF_MARGIN,
    door_passage,
    door_point_free,
    door_points,
    furniture_standoff,
    person_standoff,
)
from homebot.robot.spec import DEFAULT_SPEC, KejiaSpec
from homebot.sim.body import PERSON_RADIUS, NavConfig
from homebot.sim.camera import camera_pose
from homebot.sim.lookout import hidden_objects, view_poses
from homebot.skills.geometry import Vec3, object_point
from homebot.skills.stance import first_reaching
from homebot.world.check import Problem, check_world
from homebot.world.model import DoorState, Location, Pose, World

__all__ = ["physical_problems", "check_all", "reach_test", "sight_test", "viewpoints", "RESOLUTION"]

RESOLUTION = 0.05
"""Grid resolution (m) of the check: the body's."""


def _maps(world: World, spec: KejiaSpec) -> tuple[Costmap, Footprint]:
    """The robot's map (every door open) and its costmap: walls and furniture only, so
    worlds that differ in objects and people share them."""
    bare = World(
        "",
        world.rooms,
        tuple(replace(d, state=DoorState.OPEN) for d in world.doors),
        world.locations,
        (),
        (),
        "",
        Pose(0.0, 0.0, 0.0),
        world.categories,
    )
    return _bare_maps(bare, spec)


@lru_cache(maxsize=8)
def _bare_maps(bare: World, spec: KejiaSpec) -> tuple[Costmap, Footprint]:
    grid = rasterise(bare, RESOLUTION)
    return Costmap(grid, spec.base), Footprint(spec.base, RESOLUTION / 2.0)


def _people(world: World) -> np.ndarray:
    rows = [(p.pose.x, p.pose.y, PERSON_RADIUS) for p in world.people]
    return np.array(rows, dtype=np.float64).reshape(-1, 3)


def _near_person(costmap: Costmap, people: np.ndarray) -> Callable[[float, float], bool]:
    """Whether a point lies within a person's circle plus the inflation (where the
    laser's marks of that person make the costmap lethal)."""

    def near(x: float, y: float) -> bool:
        if people.shape[0] == 0:
            return False
        d = np.hypot(people[:, 0] - x, people[:, 1] - y)
        return bool(np.any(d < people[:, 2] + costmap.inflation))

    return near


def _free(costmap: Costmap, people: np.ndarray) -> Callable[[Pose], bool]:
    """The stance test: off the lethal zone, people's marks included."""
    near = _near_person(costmap, people)

    def free(pose: Pose) -> bool:
        if not (math.isfinite(pose.x) and math.isfinite(pose.y)):
            return False
        return not costmap.is_lethal(pose.x, pose.y) and not near(pose.x, pose.y)

    return free


def _doors(
    world: World, costmap: Costmap, people: np.ndarray, door_pass: float
) -> Iterator[Problem]:
    need = 2.0 * costmap.inflation
    for door in world.doors:
        where = f"door {door.name}"
        if any(r not in {room.name for room in world.rooms} for r in door.rooms):
            continue  # check_world reports it
        cx, cy = door.rect.center
        opening = max(door.rect.width, door.rect.depth)
        if costmap.is_lethal(cx, cy):
            yield Problem(
                where,
                f"at ({cx:.2f}, {cy:.2f}) is {opening:.2f} m wide: the robot needs "
                f"{need:.2f} m to pass (its {DEFAULT_SPEC.base.width:.2f} m footprint and "
                f"{costmap.inflation:.2f} m inflation each side of its centre); widen it to "
                f"at least {need:.2f} m or move what stands beside it",
            )
            continue
        a, b = door.rooms
        for here, there in ((a, b), (b, a)):
            from_rect = world.room(here).rect
            to_rect = world.room(there).rect
            paper = door_passage(door, from_rect, door_pass)[0]
            before, _ = door_points(costmap, door, from_rect, to_rect, door_pass, people)
            if not door_point_free(costmap, from_rect, before, people):
                yield Problem(
                    where,
                    f"no free point to stop at in {here} before it: its approach point "
                    f"({paper.x:.2f}, {paper.y:.2f}) and every point near it lie in furniture, "
                    f"within {costmap.inflation:.2f} m of a wall or beside a person; clear the "
                    f"floor within {door_pass + 0.3:.1f} m of the door",
                )


def _start(world: World, costmap: Costmap, footprint: Footprint) -> Iterator[Problem]:
    p = world.robot_pose
    grid = costmap.grid
    if footprint.hits_grid(grid, p):
        yield Problem(
            "robot",
            f"starts at ({p.x:.2f}, {p.y:.2f}) with its footprint in a wall or furniture; "
            "move the start to free floor",
        )
    elif costmap.is_lethal(p.x, p.y):
        yield Problem(
            "robot",
            f"starts at ({p.x:.2f}, {p.y:.2f}), within {costmap.inflation:.2f} m of a wall or "
            "furniture; move the start further from it",
            "warning",
        )


def _top_points(loc: Location) -> list[tuple[float, float, float]]:
    """Points of a top to reach: the middle, and 0.1 m inside the middle of each side."""
    r = loc.rect
    cx, cy = r.center
    z = loc.height + 0.05
    inset_x = min(0.1, r.width / 2)
    inset_y = min(0.1, r.depth / 2)
    return [
        (cx, r.y1 + inset_y, z),
        (cx, r.y2 - inset_y, z),
        (r.x1 + inset_x, cy, z),
        (r.x2 - inset_x, cy, z),
        (cx, cy, z),
    ]


def _locations(
    world: World,
    costmap: Costmap,
    free: Callable[[Pose], bool],
    near: Callable[[float, float], bool],
    spec: KejiaSpec,
) -> Iterator[Problem]:
    d = costmap.inflation + STANDOFF_MARGIN
    reach_top = spec.arm.shoulder_xyz[2] + spec.arm.l1 + spec.arm.l2
    for loc in world.locations:
        where = f"location {loc.name}"
        if furniture_standoff(costmap, loc, near) is None:
            x1, y1, x2, y2 = loc.rect.as_tuple()
            yield Problem(
                where,
                f"at ({x1:.2f}, {y1:.2f})-({x2:.2f}, {y2:.2f}) has no free place to stand "
                f"beside it: every side is within {costmap.inflation:.2f} m of a wall, other "
                f"furniture or a person; leave {2 * d:.2f} m of floor in front of one side",
                "warning",
            )
            continue
        if not loc.placement:
            continue
        if not any(first_reaching(loc.rect, t, d, free, spec=spec) for t in _top_points(loc)):
            x1, y1, x2, y2 = loc.rect.as_tuple()
            yield Problem(
                where,
                f"at ({x1:.2f}, {y1:.2f})-({x2:.2f}, {y2:.2f}): "
                f"no free base pose reaches its top at {loc.height:.2f} m (the arm reaches "
                f"up to about {reach_top - 0.1:.2f} m and about 0.4 m beyond the chassis); "
                "lower the top or free a side of it",
                "warning",
            )


def _objects(
    world: World, costmap: Costmap, free: Callable[[Pose], bool], spec: KejiaSpec
) -> Iterator[Problem]:
    d = costmap.inflation + STANDOFF_MARGIN
    locs = {loc.name: loc for loc in world.locations}
    for obj in world.objects:
        loc = locs.get(obj.location)
        if loc is None:
            continue  # check_world reports it
        p = object_point(world, obj)
        if first_reaching(loc.rect, p, d, free, spec=spec) is None:
            yield Problem(
                f"object {obj.name}",
                f"at ({p[0]:.2f}, {p[1]:.2f}, {p[2]:.2f}) on {loc.name} is out of reach from "
                "every free base pose; move it nearer a free side of "
                f"{loc.name} (within about 0.4 m of the edge)",
                "warning",
            )


def viewpoints(
    costmap: Costmap,
    loc: Location,
    free: Callable[[Pose], bool],
    near: Callable[[float, float], bool],
) -> list[Pose]:
    """Where findObj looks at ``loc`` from: the standoff moveTo drives to, then one free
    pose on each side (:func:`homebot.sim.lookout.view_poses`)."""
    d = costmap.inflation + STANDOFF_MARGIN
    first = furniture_standoff(costmap, loc, near)
    return ([first] if first is not None else []) + view_poses(loc.rect, d, free)


def _hidden(
    world: World,
    costmap: Costmap,
    free: Callable[[Pose], bool],
    near: Callable[[float, float], bool],
    spec: KejiaSpec,
) -> Iterator[Problem]:
    eye = camera_pose(Pose(0.0, 0.0, 0.0), 0.0, 0.0, spec=spec).position[2]
    for loc in world.locations:
        on = world.objects_on(loc.name)
        if not on:
            continue
        for name in hidden_objects(world, loc.name, viewpoints(costmap, loc, free, near), spec):
            o = world.object(name)
            p = object_point(world, o)
            taller = [x.name for x in on if x.name != name and x.size[2] > o.size[2]]
            if loc.height >= eye:
                behind = f" (its top, {loc.height:.2f} m high, is above the camera at {eye:.2f} m)"
            else:
                behind = f" (behind {', '.join(taller)})" if taller else ""
            yield Problem(
                f"object {name}",
                f"at ({p[0]:.2f}, {p[1]:.2f}, {p[2]:.2f}) on {loc.name} is hidden from the "
                f"camera from every free side of {loc.name}{behind}; move it to where a "
                "free side sees it, or move what stands in front of it",
                "warning",
            )


def _people_problems(world: World, costmap: Costmap) -> Iterator[Problem]:
    for person in world.people:
        p = person.pose
        if person.room not in {r.name for r in world.rooms}:
            continue
        room = world.room(person.room).rect

        def clear(sx: float, sy: float, x: float = p.x, y: float = p.y) -> bool:
            return clear_line(world, (sx, sy), (x, y))

        pose = person_standoff(costmap, p, radius=PERSON_RADIUS, room=room, clear=clear)
        if pose is None:
            yield Problem(
                f"person {person.name}",
                f"at ({p.x:.2f}, {p.y:.2f}) cannot be handed to: no free pose in "
                f"{person.room} within reach has a clear line to them; move them to open floor",
                "warning",
            )


def reach_test(world: World, spec: KejiaSpec = DEFAULT_SPEC) -> Callable[[Location, Vec3], bool]:
    """``test(location, point)``: whether some free base pose beside ``location`` reaches
    ``point`` (map frame) — the test ``world check`` applies to every object, for a
    generator that places objects only where the robot can take them."""
    costmap, _ = _maps(world, spec)
    free = _free(costmap, _people(world))
    d = costmap.inflation + STANDOFF_MARGIN

    def test(loc: Location, point: Vec3) -> bool:
        return first_reaching(loc.rect, point, d, free, spec=spec) is not None

    return test


def sight_test(world: World, spec: KejiaSpec = DEFAULT_SPEC) -> Callable[[World, str], list[str]]:
    """``test(variant, location)``: the objects on ``location`` that no sweep from any of
    its viewpoints shows, in ``variant`` (``world`` with objects moved: the same rooms,
    furniture and people) — :func:`physical_problems`' hidden-object test, for a
    generator that moves hidden objects to where the camera sees them."""
    costmap, _ = _maps(world, spec)
    people = _people(world)
    free = _free(costmap, people)
    near = _near_person(costmap, people)
    views: dict[str, list[Pose]] = {}

    def test(variant: World, location: str) -> list[str]:
        if location not in views:
            views[location] = viewpoints(costmap, variant.location(location), free, near)
        return hidden_objects(variant, location, views[location], spec)

    return test


def physical_problems(world: World, spec: KejiaSpec = DEFAULT_SPEC) -> list[Problem]:
    """Every physical feasibility problem of ``world`` for the robot ``spec``.

    Run on a world :func:`check_world` accepts (names and rooms must resolve).
    """
    costmap, footprint = _maps(world, spec)
    people = _people(world)
    free = _free(costmap, people)
    problems: list[Problem] = []
    problems += _doors(world, costmap, people, NavConfig().door_pass)
    problems += _start(world, costmap, footprint)
    problems += _locations(world, costmap, free, _near_person(costmap, people), spec)
    problems += _objects(world, costmap, free, spec)
    problems += _hidden(world, costmap, free, _near_person(costmap, people), spec)
    problems += _people_problems(world, costmap)
    return problems


def check_all(world: World, spec: KejiaSpec = DEFAULT_SPEC) -> list[Problem]:
    """:func:`check_world`'s problems, then (when there are none) the physical ones."""
    problems = check_world(world)
    if any(p.severity == "error" for p in problems):
        return problems
    return problems + physical_problems(world, spec)
