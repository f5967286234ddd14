"""What the kinematic backend's robot perceives: findObj, findPerson, people in view.

One job: perception from where the body really stands, with the rig's camera
(the geometric model, or a rendered one), the neck moved at its speed, and
the seeded misses and false detections of the faults. ``findObj`` sweeps the
top and walks round it while part of it stayed hidden
(:func:`homebot.sim.lookout.look_around`); the truth of people is where the
body has them (they may have walked).
"""

from __future__ import annotations

import math
from dataclasses import replace
from typing import TYPE_CHECKING, Any

from homebot.knowledge.observations import (
    LocationSearched,
    ObjectSeen,
    Observation,
    PersonAbsent,
    PersonSeen,
)
from homebot.nav.standoff import STANDOFF_MARGIN
from homebot.outcome import Outcome, Status
from homebot.robot.head import camera_pose
from homebot.sim.backend import ActionContext
from homebot.sim.body import KinematicBody
from homebot.sim.kin_truth import Truth
from homebot.sim.lookout import look_around
from homebot.skills.perceive import look_at_location, look_for_person
from homebot.world.model import Pose, World

if TYPE_CHECKING:
    from homebot.sim.kinematic import KinematicBackend

__all__ = ["Perception"]


class Perception:
    """The robot's looks, run on ``rig`` (the backend the skills drive).

    Args:
        rig: the backend: its camera, generator, faults, upper body and motions.
        body: the simulated base (where the robot stands, the people).
        truth: the world now.
    """

    def __init__(self, rig: KinematicBackend, body: KinematicBody, truth: Truth) -> None:
        self.rig = rig
        self.body = body
        self.truth = truth
        self._world_now: tuple[World, dict[str, tuple[float, float, float]], World] | None = None

    def people(self) -> list[Observation]:
        """People the camera sees from here, looking ahead."""
        return list(
            self.rig.camera.people_seen(
                self.world_now(),
                self.body.pose,
                0.0,
                0.2,
                rng=self.rig.rng,
                miss_prob=self.rig.faults.miss_prob,
                t=self.body.t,
                spec=self.rig.spec,
            )
        )

    def world_now(self) -> World:
        """The truth with the people where the body has them (they may have moved).

        Kept until the truth or a person's position changes (skills ask for it
        at every look).
        """
        w = self.truth.world
        hit = self._world_now
        if hit is not None and hit[0] is w and hit[1] == self.body.people:
            return hit[2]
        people = []
        for p in w.people:
            if p.name in self.body.people:
                x, y, _ = self.body.people[p.name]
                p = replace(p, room=w.room_at(x, y) or p.room, pose=Pose(x, y, p.pose.yaw))
            people.append(p)
        now = replace(w, people=tuple(people))
        self._world_now = (w, dict(self.body.people), now)
        return now

    def find_obj(self, obj: str, loc: str, *, context: ActionContext) -> Outcome:
        """``findObj(obj, loc)``: sweep the top of ``loc`` (and walk round it) for ``obj``."""
        w = self.truth.world
        if self.truth.near != loc:
            return Outcome(Status.PRECONDITION_FAILED, f"the robot is not near {loc}")
        w.location(loc)
        motion = self.rig._motion()
        target = context.resolve(obj)
        kind = context.kinds.get(obj)
        taken = set(context.bindings.values())

        def matching(seen: list[ObjectSeen]) -> str:
            if kind is not None and obj not in context.bindings:
                cands = [
                    s.obj
                    for s in seen
                    if w.categories.is_a(s.category, kind) and s.obj not in taken
                ]
                return cands[0] if cands else ""
            return target if any(s.obj == target for s in seen) else ""

        # sweep the top until what is looked for is seen (a wide top is not one view)
        look = look_at_location(
            self.rig, motion, loc, looked_for=obj, until=lambda seen: bool(matching(seen)), looks=9
        )
        moves: list[dict[str, object]] = []
        eye = camera_pose(
            self.body.pose, 0.0, 0.0, elevator=motion.body.elevator, spec=self.rig.spec
        ).position[2]
        top = w.location(loc).height
        if not matching(list(look.objects)) and top < eye:
            # part of the top may lie hidden behind something from this side: look from
            # the other sides (where the robot ends up is still beside loc)
            look, moves = look_around(
                self.rig,
                motion,
                loc,
                obj,
                look,
                lambda seen: bool(matching(seen)),
                self.body.costmap.inflation + STANDOFF_MARGIN,
            )
        self.rig.upper = motion.body
        dt = motion.duration
        now = motion.t  # the drives round the furniture already ran the body's clock
        obs: list[Observation] = list(look.objects)
        searched = look.searched
        if searched is None and look.objects:
            # the centre of the top was hidden (by an object on it), but seeing what stands
            # there means the camera saw the top: the search counts
            searched = LocationSearched(now, loc, tuple(o.obj for o in look.objects), obj)
        if searched is not None:
            obs.append(searched)
        seen: list[ObjectSeen] = list(look.objects)
        match = matching(seen)
        if not match and kind is not None and obj not in context.bindings:
            match, obs = self.mistake([s.obj for s in seen if s.obj not in taken], obs, kind)
        details: dict[str, Any] = {"motion": look.motion}
        if moves:
            details["base"] = moves
        if not match:
            what = kind or target
            if searched is not None:
                return Outcome(
                    Status.NOT_FOUND, f"no {what} seen on {loc}", tuple(obs), dt, details
                )
            if top >= eye:
                # no looking again from anywhere helps: as far as the robot can ever tell,
                # nothing is there, so the search counts (and the executive looks elsewhere)
                why = f"cannot see the top of {loc}: it is {top:.2f} m high, the camera {eye:.2f} m"
                obs.append(LocationSearched(now, loc, (), obj))
                return Outcome(Status.NOT_FOUND, why, tuple(obs), dt, details)
            return Outcome(
                Status.NOT_FOUND, f"cannot see the top of {loc}", tuple(obs), dt, details
            )
        return Outcome(Status.SUCCESS, "", tuple(obs), dt, {"bound": match, **details})

    def find_person(self, person: str, loc: str, *, context: ActionContext) -> Outcome:
        """``findPerson(person, loc)``: look for ``person`` near ``loc`` with the neck."""
        w = self.world_now()
        w.person(person)
        target = w.location(loc).rect.center
        motion = self.rig._motion()
        look = look_for_person(self.rig, motion, person, (target[0], target[1], 1.2))
        self.rig.upper = motion.body
        dt = motion.duration
        details: dict[str, Any] = {"motion": look.motion}
        hit = [s for s in look.people if s.person == person]
        if hit:
            p = w.person(person).pose
            if math.hypot(p.x - target[0], p.y - target[1]) < 2.5:
                seen = PersonSeen(self.body.t + dt, person, hit[0].room, loc, hit[0].pose)
                return Outcome(Status.SUCCESS, "", (seen,), dt, details)
        return Outcome(
            Status.NOT_FOUND,
            f"{person} is not near {loc}",
            (PersonAbsent(self.body.t + dt, person, loc), *look.people),
            dt,
            details,
        )

    def mistake(
        self, others: list[str], obs: list[Observation], kind: str
    ) -> tuple[str, list[Observation]]:
        """Fault hook: a false detection takes another object seen here for the ``kind`` sought.

        Returns the object mistaken (or ``""``) and the observations as the robot reports them.
        """
        if not others or not self.rig.faults.falsely_detects(self.rig.rng):
            return "", obs
        wrong = others[0]
        reported = [
            replace(ob, category=kind) if isinstance(ob, ObjectSeen) and ob.obj == wrong else ob
            for ob in obs
        ]
        return wrong, reported
