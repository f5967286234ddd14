"""Looking: point the camera with the pan/tilt neck and report what is seen.

``findObj(O,L)`` points the camera at the top of L from where the robot
stands (:func:`look_at_location`); ``findPerson(H,L)`` looks towards L and
around it (:func:`look_for_person`). The neck moves at its speed limit and
each look then takes :data:`LOOK_TIME` for the camera frames, so looking
costs sim time; the joint trajectory goes into the outcome's details.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

from homebot.body.rig import Rig, camera_of
from homebot.body.sight import surface_point
from homebot.knowledge.observations import LocationSearched, ObjectSeen, PersonSeen
from homebot.robot.head import look_at
from homebot.robot.joints import NECK_PAN, NECK_TILT
from homebot.skills.geometry import Vec3
from homebot.skills.motion import Motion
from homebot.world.model import Location, Pose

__all__ = [
    "LOOK_TIME",
    "PERSON_SWEEP",
    "Look",
    "aim",
    "look_at_location",
    "look_for_object",
    "look_for_person",
    "sweep_points",
]

LOOK_TIME = 0.5
"""Seconds the camera needs per look (ten frames at 20 Hz to detect and settle)."""
PERSON_SWEEP = (0.0, 0.6, -0.6)
"""Pan offsets (rad) around the direction of a location when looking for a person."""


@dataclass(frozen=True)
class Look:
    """What one or more looks produced.

    Attributes:
        objects: objects seen (with the measured pose).
        searched: the search record of a location, ``None`` when its top was out of sight.
        people: people seen.
        motion: the neck motion and waits (``Motion.record()``).
    """

    objects: tuple[ObjectSeen, ...] = ()
    searched: LocationSearched | None = None
    people: tuple[PersonSeen, ...] = ()
    motion: dict[str, Any] = field(default_factory=dict)


def aim(rig: Rig, motion: Motion, point: Vec3, phase: str = "look") -> tuple[float, float]:
    """Turn the neck so the camera looks at ``point`` (map frame); returns ``(pan, tilt)``."""
    pan, tilt = look_at(rig.pose, point, elevator=motion.body.elevator, spec=rig.spec)
    motion.move(phase, {NECK_PAN: pan, NECK_TILT: tilt})
    return pan, tilt


def look_at_location(
    rig: Rig,
    motion: Motion,
    location: str,
    looked_for: str = "",
    *,
    until: Callable[[list[ObjectSeen]], bool] | None = None,
    looks: int = 1,
) -> Look:
    """Point the camera at the top of ``location`` and search it (the core of findObj).

    The first look aims at the top's centre. With ``until`` and ``looks`` > 1 the
    camera then sweeps the top (:func:`sweep_points`: a wide top does not fit in
    one view from its standoff) until ``until(seen so far)`` holds; what every
    look saw is merged, and the search counts when any look saw the top.
    """
    world = rig.world_now()
    loc = world.location(location)
    points = sweep_points(loc, rig.pose, n=looks) if until is not None else [surface_point(loc)]
    merged: dict[str, ObjectSeen] = {}
    searched: LocationSearched | None = None
    done = 0
    for point in points:
        done += 1
        pan, tilt = aim(rig, motion, point)
        motion.wait("observe", LOOK_TIME)
        seen, found = camera_of(rig).search_location(
            world,
            location,
            rig.pose,
            pan,
            tilt,
            rng=rig.rng,
            looked_for=looked_for,
            elevator=motion.body.elevator,
            miss_prob=rig.miss_prob,
            t=motion.t,
            spec=rig.spec,
        )
        for s in seen:
            merged[s.obj] = s
        searched = found or searched
        if until is None or until(list(merged.values())):
            break
    objects = tuple(merged.values())
    if searched is not None and done > 1:
        searched = LocationSearched(motion.t, location, tuple(o.obj for o in objects), looked_for)
    return Look(objects, searched, (), motion.record())


def sweep_points(location: Location, base: Pose, n: int = 5) -> list[Vec3]:
    """Where to point the camera to cover ``location``'s top: its centre, then the nearest
    points of a 3 × 3 grid over it (a near object can lie below the view of the centre)."""
    r = location.rect
    z = location.height + 0.02
    grid = [
        (r.x1 + fx * r.width, r.y1 + fy * r.depth, z)
        for fy in (0.25, 0.5, 0.75)
        for fx in (0.25, 0.5, 0.75)
        if (fx, fy) != (0.5, 0.5)
    ]
    grid.sort(key=lambda p: (math.hypot(p[0] - base.x, p[1] - base.y), p))
    return [surface_point(location), *grid][: max(1, n)]


def look_for_object(
    rig: Rig, motion: Motion, obj: str, points: Sequence[Vec3], *, looks: int = 3
) -> ObjectSeen | None:
    """Look at ``points`` in turn (``looks`` looks in all) until ``obj`` is seen.

    Returns its detection or ``None``. This is pickup's "confirm its
    position": the search is not reported as a search of the location (a miss
    here says nothing about the beliefs).
    """
    for k in range(max(1, looks)):
        pan, tilt = aim(rig, motion, points[k % len(points)])
        motion.wait("observe", LOOK_TIME)
        seen: list[ObjectSeen] = camera_of(rig).observe(
            rig.world_now(),
            rig.pose,
            pan,
            tilt,
            rng=rig.rng,
            elevator=motion.body.elevator,
            miss_prob=rig.miss_prob,
            t=motion.t,
            spec=rig.spec,
        )
        hit = [s for s in seen if s.obj == obj]
        if hit:
            return hit[0]
    return None


def look_for_person(rig: Rig, motion: Motion, person: str, point: Vec3) -> Look:
    """Look towards ``point`` and around it (:data:`PERSON_SWEEP`) until ``person`` is seen."""
    lo, hi = rig.spec.neck.pan_limits
    seen: list[PersonSeen] = []
    for dpan in PERSON_SWEEP:
        pan, _ = look_at(rig.pose, point, elevator=motion.body.elevator, spec=rig.spec)
        pan = min(max(pan + dpan, lo), hi)
        motion.move("look", {NECK_PAN: pan, NECK_TILT: 0.1})
        motion.wait("observe", LOOK_TIME)
        seen = camera_of(rig).people_seen(
            rig.world_now(),
            rig.pose,
            pan,
            0.1,
            rng=rig.rng,
            elevator=motion.body.elevator,
            miss_prob=rig.miss_prob,
            t=motion.t,
            spec=rig.spec,
        )
        if any(s.person == person for s in seen):
            break
    return Look((), None, tuple(seen), motion.record())
