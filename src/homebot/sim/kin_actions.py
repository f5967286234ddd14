"""The kinematic backend's actions: their preconditions, then the body or a skill runs them.

One job: each planning action (``moveIn``, ``moveTo``, ``open``, ``pickup``,
``putdown``, ``give``) checked against the truth, then carried out by the
body's navigation or by a skill of :mod:`homebot.skills` on the rig, and
turned into an :class:`~homebot.outcome.Outcome` with its observations. The
perception actions are :class:`~homebot.sim.kin_perception.Perception`'s.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from homebot.body.result import NavResult
from homebot.knowledge.observations import (
    DoorObserved,
    Observation,
    PersonAbsent,
    PersonSeen,
    RobotAt,
)
from homebot.outcome import Outcome, Status
from homebot.sim.backend import ActionContext
from homebot.sim.body import KinematicBody
from homebot.sim.kin_motion import BaseMotion
from homebot.sim.kin_perception import Perception
from homebot.sim.kin_truth import Truth
from homebot.skills import SKILLS
from homebot.skills.perceive import look_at_location
from homebot.world.model import DoorState

if TYPE_CHECKING:
    from homebot.sim.kinematic import KinematicBackend

__all__ = ["BodyActions"]


class BodyActions:
    """The non-perception actions of the kinematic backend.

    Args:
        rig: the backend the skills drive (its durations, upper body, last drive).
        body: the simulated base.
        truth: the world now.
        base: the base's motions (its trajectory).
        perception: who is in view, and the people where they are.
    """

    def __init__(
        self,
        rig: KinematicBackend,
        body: KinematicBody,
        truth: Truth,
        base: BaseMotion,
        perception: Perception,
    ) -> None:
        self.rig = rig
        self.body = body
        self.truth = truth
        self.base = base
        self.perception = perception

    def nav_outcome(self, r: NavResult, extra: tuple[Observation, ...] = ()) -> Outcome:
        """A drive's outcome: its status, door observations plus ``extra``, what is held."""
        self.rig.last_nav = r
        self.base.trajectory.extend(r.trajectory[1:])
        p = self.body.pose
        self.truth.pos = (p.x, p.y)
        self.truth.distance = self.body.odometer
        obs = r.door_observations() + extra
        return Outcome(r.status, r.reason, obs, r.duration, {**r.details(), **self.carried()})

    def carried(self) -> dict[str, Any]:
        """Where the objects the robot holds are now (they move with the hand)."""
        held = {
            name: [round(v, 4) for v in self.rig.upper.hand(self.body.pose, self.rig.spec)]
            for name, holder in sorted(self.truth.holders.items())
            if holder == "robot"
        }
        return {"held": held} if held else {}

    def move_in(self, r2: str, r1: str, door: str, *, context: ActionContext) -> Outcome:
        """``moveIn(r2, r1, door)``: drive through ``door`` from ``r1`` into ``r2``."""
        w = self.truth.world
        d = w.door(door)
        if self.truth.room != r1 or set(d.rooms) != {r1, r2}:
            return Outcome(Status.PRECONDITION_FAILED, f"the robot is not in {r1} at {door}")
        r = self.body.move_in(door, r1, r2)
        if not r.ok:
            return self.nav_outcome(r)
        self.truth.room = r2
        self.truth.near = ""
        extra: tuple[Observation, ...] = (RobotAt(self.body.t, r2, ""),)
        return self.nav_outcome(r, extra + tuple(self.perception.people()))

    def move_to(self, target: str, room: str, *, context: ActionContext) -> Outcome:
        """``moveTo(target, room)``: drive to the standoff of a location or person in ``room``."""
        w = self.truth.world
        if self.truth.room != room:
            return Outcome(Status.PRECONDITION_FAILED, f"the robot is not in {room}")
        if target in {p.name for p in w.people}:
            truth = self.perception.world_now().person(target)
            if truth.room != room:
                obs = (PersonAbsent(self.body.t, target, room),) + tuple(self.perception.people())
                return Outcome(
                    Status.NOT_FOUND, f"{target} is not in {room}", obs, self.rig.durations.turn
                )
        else:
            loc = w.location(target)
            if loc.room != room:
                return Outcome(Status.PRECONDITION_FAILED, f"{target} is not in {room}")
        try:
            goal = self.body.standoff(target)
        except Exception as exc:  # noqa: BLE001 - no place to stand is an ordinary failure
            return Outcome(Status.UNREACHABLE, f"no place to stand at {target}: {exc}")
        r = self.body.go_to(goal)
        if not r.ok:
            return self.nav_outcome(r)
        self.truth.near = target
        extra: list[Observation] = [RobotAt(self.body.t, self.truth.room, target)]
        if target in {p.name for p in w.people}:
            seen = [o for o in self.perception.people() if isinstance(o, PersonSeen)]
            extra += (
                seen
                if any(s.person == target for s in seen)
                else [PersonSeen(self.body.t, target, room)]
            )
        return self.nav_outcome(r, tuple(extra))

    def open(self, door: str, *, context: ActionContext) -> Outcome:
        """``open(door)``: open a door beside the robot (a locked one fails and is seen locked)."""
        d = self.truth.world.door(door)
        dt = self.rig.durations.open_door
        if self.truth.room not in d.rooms:
            return Outcome(Status.PRECONDITION_FAILED, f"the robot is not beside {door}", (), dt)
        if d.state is DoorState.LOCKED:
            obs = (DoorObserved(self.body.t + dt, door, DoorState.LOCKED),)
            return Outcome(Status.EXECUTION_FAILED, f"door {door} is locked", obs, dt)
        self.truth.world = self.truth.world.with_door_state(door, DoorState.OPEN)
        self.body.set_door(door, DoorState.OPEN)
        self.body.door_opened(door)
        return Outcome(
            Status.SUCCESS, "", (DoorObserved(self.body.t + dt, door, DoorState.OPEN),), dt
        )

    def pickup(self, obj: str, loc: str, gripper: str, *, context: ActionContext) -> Outcome:
        """``pickup(obj, loc, gripper)``: the pickup skill, if the object is truly there."""
        w = self.truth.world
        real = context.resolve(obj)
        if "robot" in self.truth.holders.values():
            return Outcome(Status.PRECONDITION_FAILED, "the gripper is not empty")
        if self.truth.near != loc:
            return Outcome(Status.PRECONDITION_FAILED, f"the robot is not near {loc}")
        if real not in {o.name for o in w.objects_on(loc)}:
            motion = self.rig._motion()
            look = look_at_location(self.rig, motion, loc, looked_for=obj)
            self.rig.upper = motion.body
            obs = (*look.objects, *((look.searched,) if look.searched else ()))
            return Outcome(
                Status.NOT_FOUND,
                f"{real} is not seen on {loc}",
                obs,
                motion.duration,
                {"motion": look.motion},
            )
        return SKILLS["pickup"](self.rig, real, loc, gripper)

    def putdown(self, obj: str, loc: str, gripper: str, *, context: ActionContext) -> Outcome:
        """``putdown(obj, loc, gripper)``: the putdown skill on a location that takes objects."""
        real = context.resolve(obj)
        if self.truth.holders.get(real) != "robot":
            return Outcome(Status.PRECONDITION_FAILED, f"the robot does not hold {real}")
        if self.truth.near != loc:
            return Outcome(Status.PRECONDITION_FAILED, f"the robot is not near {loc}")
        if not self.truth.world.location(loc).placement:
            return Outcome(Status.PRECONDITION_FAILED, f"nothing can be put on {loc}")
        return SKILLS["putdown"](self.rig, real, loc, gripper)

    def give(self, obj: str, person: str, gripper: str, *, context: ActionContext) -> Outcome:
        """``give(obj, person, gripper)``: the hand-over skill to the person the robot is near."""
        real = context.resolve(obj)
        if self.truth.holders.get(real) != "robot":
            return Outcome(Status.PRECONDITION_FAILED, f"the robot does not hold {real}")
        if self.truth.near != person:
            return Outcome(Status.PRECONDITION_FAILED, f"the robot is not near {person}")
        return SKILLS["give"](self.rig, real, person, gripper)
