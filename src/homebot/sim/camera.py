"""The RGBD camera on the pan/tilt neck: what the robot sees of objects and people.

Perception is geometric and seeded. An object is seen when its centre (top
of its location's surface plus half its height) lies inside the view frustum
(57° horizontal field of view, the vertical one from the 640 × 480 aspect
ratio, depth 0.01–5 m along the optical axis) and the 3D line of sight to it
is clear (:mod:`homebot.body.sight`): no wall (closed doors are walls), no
furniture box (footprint × [0, surface height]) and no other object's box in
between — so a small object behind a taller one is not seen. A seen object is
then missed with probability ``miss_prob``; with probability ``false_prob``
per visible placement surface, an object that is elsewhere is wrongly
reported there (a false detection the beliefs must later revise). All draws
come from the numpy Generator passed in, in world order.

Angles: ``pan`` is counter-clockwise from the base's heading, ``tilt`` is
positive looking down (ROS pitch), both limited by
:class:`homebot.robot.spec.NeckSpec`.

>>> import numpy as np
>>> from homebot.world.model import Pose
>>> pan, tilt = look_at(Pose(0.0, 0.0, 0.0), (1.5, 0.0, 0.8))
>>> round(pan, 3), round(tilt, 2)
(0.0, 0.45)
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from homebot.body.sight import (
    boxes_block,
    furniture_boxes,
    object_boxes,
    object_centres,
    surface_point,
    walls_block,
    world_walls,
)
from homebot.errors import InputError
from homebot.knowledge.observations import LocationSearched, ObjectSeen, PersonSeen
from homebot.robot.head import CameraPose, camera_pose, look_at
from homebot.robot.spec import DEFAULT_SPEC, KejiaSpec
from homebot.world.model import Location, Pose, World

__all__ = [
    "PERSON_HEIGHT",
    "PERSON_POINTS",
    "CameraPose",
    "camera_pose",
    "in_view",
    "line_of_sight",
    "look_at",
    "surface_point",
    "location_visible",
    "observe",
    "people_seen",
    "search_location",
]

PERSON_HEIGHT = 1.7
"""A person is a cylinder this tall (metres)."""
PERSON_POINTS = (0.9, 1.3, 1.6)
"""Heights on a person's axis; the person is seen when any of them is."""

Vec3 = tuple[float, float, float]
FloatArray = NDArray[np.float64]


def in_view(
    cam: CameraPose, points: FloatArray, spec: KejiaSpec = DEFAULT_SPEC
) -> NDArray[np.bool_]:
    """For ``(N, 3)`` points, whether each lies in the view frustum and depth range."""
    pts = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    v = pts - np.asarray(cam.position)
    depth = v @ np.asarray(cam.forward)
    side = v @ np.asarray(cam.left)
    high = v @ np.asarray(cam.up)
    c = spec.camera
    th, tv = math.tan(c.hfov / 2.0), math.tan(c.vfov / 2.0)
    ok = (
        (depth >= c.near)
        & (depth <= c.far)
        & (np.abs(side) <= depth * th)
        & (np.abs(high) <= depth * tv)
    )
    return np.asarray(ok & np.isfinite(pts).all(axis=1), dtype=bool)


def line_of_sight(
    world: World,
    origin: Vec3,
    points: FloatArray,
    *,
    own_object: NDArray[np.intp] | None = None,
    objects: bool = True,
) -> NDArray[np.bool_]:
    """For ``(N, 3)`` points, whether the straight line from ``origin`` to each is clear.

    Args:
        world: the world (walls, furniture, objects).
        origin: the eye.
        points: the targets.
        own_object: per point, the index (into ``world.objects``) of the object
            the point belongs to, or -1; that object does not hide itself.
        objects: whether objects can block the view (people are not hidden by them).
    """
    pts = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    n = pts.shape[0]
    start = np.tile(np.asarray(origin, dtype=np.float64), (n, 1))
    blocked = walls_block(world_walls(world), start, pts)
    furniture = furniture_boxes(world)
    idx, boxes = object_boxes(world) if objects else ([], furniture[:0])
    if idx:
        # one slab test for furniture and objects (pairs are independent: the same answers)
        exclude = None
        if own_object is not None:
            exclude = np.zeros((n, furniture.shape[0] + len(idx)), dtype=bool)
            exclude[:, furniture.shape[0] :] = (
                np.asarray(own_object)[:, None] == np.asarray(idx)[None, :]
            )
        blocked |= boxes_block(start, pts, np.concatenate([furniture, boxes]), exclude=exclude)
    else:
        blocked |= boxes_block(start, pts, furniture)
    return ~blocked


def _check_prob(name: str, p: float) -> float:
    if not (math.isfinite(p) and 0.0 <= p <= 1.0):
        raise InputError(f"camera {name}", f"{p!r} is not a probability", "use a value in [0, 1]")
    return float(p)


def location_visible(
    world: World,
    location: str,
    cam: CameraPose,
    *,
    spec: KejiaSpec = DEFAULT_SPEC,
) -> bool:
    """Whether the centre of ``location``'s top is in view and in sight from ``cam``."""
    pt = np.asarray([surface_point(world.location(location))])
    return bool(in_view(cam, pt, spec)[0] and line_of_sight(world, cam.position, pt)[0])


def observe(
    world: World,
    base_pose: Pose,
    pan: float,
    tilt: float,
    *,
    rng: np.random.Generator,
    camera_height: float | None = None,
    elevator: float | None = None,
    miss_prob: float = 0.0,
    false_prob: float = 0.0,
    t: float = 0.0,
    spec: KejiaSpec = DEFAULT_SPEC,
) -> list[ObjectSeen]:
    """The objects the camera sees from ``base_pose`` with the neck at ``(pan, tilt)``.

    Args:
        world: the true world.
        base_pose: the robot's base.
        pan: neck pan (rad).
        tilt: neck tilt (rad, positive down).
        rng: the seeded generator for misses and false detections.
        camera_height: optical-centre height, overriding the spec and ``elevator``.
        elevator: elevator position (0 = bottom), ``None`` for the top.
        miss_prob: probability that a visible object is not detected.
        false_prob: probability, per visible placement surface, of reporting
            an object that is elsewhere as standing there.
        t: simulated time stamped on the observations.
        spec: the robot.

    Returns:
        One :class:`ObjectSeen` per detection, in world order (true
        detections first, then false ones), with the measured ``pose``.

    Raises:
        InputError: a probability outside [0, 1].
    """
    miss = _check_prob("miss_prob", miss_prob)
    false = _check_prob("false_prob", false_prob)
    cam = camera_pose(
        base_pose, pan, tilt, elevator=elevator, camera_height=camera_height, spec=spec
    )
    return _observe(world, cam, rng, miss, false, t, spec, None)[0]


def _observe(
    world: World,
    cam: CameraPose,
    rng: np.random.Generator,
    miss: float,
    false: float,
    t: float,
    spec: KejiaSpec,
    extra: NDArray[np.float64] | None,
) -> tuple[list[ObjectSeen], bool | None]:
    """:func:`observe` from ``cam``; also whether the point ``extra`` is in sight.

    ``extra`` joins the objects' sight test (sight lines are independent), so
    a search learns whether the location's top is in sight without a second
    test; ``None`` comes back when no object was in view (nothing was tested).
    """
    idx, centres = object_centres(world)
    visible = in_view(cam, centres, spec)
    extra_clear: bool | None = None
    if visible.any():
        sel = np.flatnonzero(visible)
        own = np.asarray(idx, dtype=np.intp)[sel]
        pts = centres[sel]
        if extra is not None:
            pts = np.concatenate([pts, extra.reshape(1, 3)])
            own = np.append(own, -1)  # no object's own point
        clear = line_of_sight(world, cam.position, pts, own_object=own)
        if extra is not None:
            extra_clear, clear = bool(clear[-1]), clear[:-1]
        visible[sel[~clear]] = False
    out: list[ObjectSeen] = []
    for k in np.flatnonzero(visible):
        if miss > 0.0 and rng.random() < miss:
            continue
        o = world.objects[idx[int(k)]]
        x, y, z = (float(v) for v in centres[k])
        out.append(ObjectSeen(t, o.name, o.category, o.location, (x, y, z)))
    if false > 0.0:
        out.extend(_false_detections(world, cam, idx, visible, rng, false, t, spec))
    return out, extra_clear


def _false_detections(
    world: World,
    cam: CameraPose,
    idx: list[int],
    visible: NDArray[np.bool_],
    rng: np.random.Generator,
    prob: float,
    t: float,
    spec: KejiaSpec,
) -> list[ObjectSeen]:
    surfaces = [loc for loc in world.locations if loc.placement]
    if not surfaces:
        return []
    pts = np.asarray([surface_point(loc) for loc in surfaces])
    seen_here = {world.objects[idx[int(k)]].name for k in np.flatnonzero(visible)}
    ok = in_view(cam, pts, spec)
    ok[ok] = line_of_sight(world, cam.position, pts[ok])
    out = []
    for j in np.flatnonzero(ok):
        loc = surfaces[int(j)]
        if rng.random() >= prob:
            continue
        others = [
            world.objects[i]
            for i in idx
            if world.objects[i].location != loc.name and world.objects[i].name not in seen_here
        ]
        if not others:
            continue
        o = others[int(rng.integers(len(others)))]
        out.append(ObjectSeen(t, o.name, o.category, loc.name, surface_point(loc, 0.0)))
    return out


def search_location(
    world: World,
    location: str,
    base_pose: Pose,
    pan: float | None = None,
    tilt: float | None = None,
    *,
    rng: np.random.Generator,
    looked_for: str = "",
    camera_height: float | None = None,
    elevator: float | None = None,
    miss_prob: float = 0.0,
    false_prob: float = 0.0,
    t: float = 0.0,
    spec: KejiaSpec = DEFAULT_SPEC,
) -> tuple[list[ObjectSeen], LocationSearched | None]:
    """Look at ``location`` and report what is on it (the core of ``findObj``).

    When ``pan``/``tilt`` are not given the neck is aimed at the centre of the
    location's top (:func:`look_at`). The :class:`LocationSearched` names
    every object seen on it and what was looked for, so the beliefs can
    record "looked for and not seen"; it is ``None`` when the location's top
    itself cannot be seen from here (out of view or hidden), since then
    nothing can be concluded about what is not on it.

    Returns:
        The detections on ``location`` (see :func:`observe`) and the search record.
    """
    loc = world.location(location)
    if pan is None or tilt is None:
        aim = look_at(base_pose, surface_point(loc), camera_height, elevator=elevator, spec=spec)
        pan = aim[0] if pan is None else pan
        tilt = aim[1] if tilt is None else tilt
    miss = _check_prob("miss_prob", miss_prob)
    false = _check_prob("false_prob", false_prob)
    cam = camera_pose(
        base_pose, pan, tilt, elevator=elevator, camera_height=camera_height, spec=spec
    )
    # what observe() sees; the top's centre rides along in its sight test when in view
    top = np.asarray([surface_point(loc)])
    top_in_view = bool(in_view(cam, top, spec)[0])
    seen, top_clear = _observe(
        world, cam, rng, miss, false, t, spec, top[0] if top_in_view else None
    )
    here = [s for s in seen if s.location == location]
    if top_in_view and top_clear is None:  # no object was in view: test the top alone
        top_clear = bool(line_of_sight(world, cam.position, top)[0])
    if not (top_in_view and top_clear):  # as location_visible(world, location, cam)
        return here, None
    return here, LocationSearched(t, location, tuple(s.obj for s in here), looked_for)


def _distance_to_rect(loc: Location, x: float, y: float) -> float:
    r = loc.rect
    dx = max(r.x1 - x, 0.0, x - r.x2)
    dy = max(r.y1 - y, 0.0, y - r.y2)
    return math.hypot(dx, dy)


def people_seen(
    world: World,
    base_pose: Pose,
    pan: float,
    tilt: float,
    *,
    rng: np.random.Generator,
    camera_height: float | None = None,
    elevator: float | None = None,
    miss_prob: float = 0.0,
    near_radius: float = 1.5,
    t: float = 0.0,
    spec: KejiaSpec = DEFAULT_SPEC,
) -> list[PersonSeen]:
    """The people the camera sees (a person is a 1.7 m cylinder).

    A person is seen when any of the points :data:`PERSON_POINTS` on their
    axis is in view with a clear line of sight (walls and furniture; objects
    are too small to hide a person). Each seen person is missed with
    probability ``miss_prob``. ``location`` is the nearest location in the
    person's room within ``near_radius`` metres, or ``""``.
    """
    miss = _check_prob("miss_prob", miss_prob)
    cam = camera_pose(
        base_pose, pan, tilt, elevator=elevator, camera_height=camera_height, spec=spec
    )
    # the points in view, person by person; then one sight test for all of them
    in_sight: list[NDArray[np.float64]] = []
    for person in world.people:
        px, py = person.pose.x, person.pose.y
        pts = np.asarray([(px, py, h) for h in PERSON_POINTS])
        in_sight.append(pts[in_view(cam, pts, spec)])
    counts = [len(p) for p in in_sight]
    clear = (
        line_of_sight(world, cam.position, np.concatenate(in_sight), objects=False)
        if sum(counts)
        else np.zeros(0, dtype=bool)
    )
    ends = np.cumsum(counts)
    out: list[PersonSeen] = []
    for k, person in enumerate(world.people):
        px, py = person.pose.x, person.pose.y
        if not counts[k] or not clear[ends[k] - counts[k] : ends[k]].any():
            continue
        if miss > 0.0 and rng.random() < miss:
            continue
        near = [
            (_distance_to_rect(loc, px, py), loc.name) for loc in world.locations_in(person.room)
        ]
        near = [(d, n) for d, n in near if d <= near_radius]
        location = min(near)[1] if near else ""
        out.append(PersonSeen(t, person.name, person.room, location, (px, py)))
    return out
