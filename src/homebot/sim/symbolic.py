"""The symbolic backend: actions change the world's truth directly.

Observation semantics are honest: findObj reports what really is on that
location and only there; pickup fails if the object is not there; moveIn
fails at a closed door. Durations come from straight-line distances between
door centres, furniture and people at nominal speeds, so traces carry a
plausible sim time. This is the backend for planner evaluation at scale.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from homebot.knowledge.observations import (
    DoorObserved,
    LocationSearched,
    ObjectHeld,
    ObjectPlaced,
    ObjectSeen,
    Observation,
    PersonAbsent,
    PersonSeen,
    RobotAt,
)
from homebot.outcome import Outcome, Status
from homebot.planning.lang.ast import Domain
from homebot.planning.plan import GroundAction
from homebot.sim.backend import ActionContext
from homebot.sim.domain_actions import DomainActions, unsupported_actions
from homebot.sim.faults import Faults, apply_door_events, apply_person_moves
from homebot.world.model import DoorState, Object, World

__all__ = ["SymbolicBackend", "Durations"]

GRIPPER_OPENING = 0.16  # metres, the paper's fully open gripper


@dataclass(frozen=True)
class Durations:
    """Nominal speeds and fixed action times of the symbolic backend."""

    speed: float = 0.5  # m/s
    turn: float = 2.0  # s per moveTo/moveIn for turning in place
    find: float = 4.0
    pickup: float = 18.0
    putdown: float = 14.0
    give: float = 8.0
    open_door: float = 10.0


class SymbolicBackend:
    """Executes ground actions against a world's truth.

    The held objects are kept apart from the world's placements:
    ``holders`` maps an object to ``"robot"`` or the person who holds it.
    """

    name = "symbolic"

    def __init__(
        self,
        world: World,
        *,
        seed: int = 0,
        faults: Faults | None = None,
        durations: Durations | None = None,
    ) -> None:
        self._world = world
        self._time = 0.0
        self.rng = np.random.default_rng(seed)
        self.faults = faults or Faults()
        self.durations = durations or Durations()
        self.room = world.robot_room
        self.pos = (world.robot_pose.x, world.robot_pose.y)
        self.near = ""
        self.holders: dict[str, str] = {}
        self._held_objects: dict[str, Object] = {}
        self.distance = 0.0
        self._events_done = 0
        self._moves_done = 0
        self._generic: DomainActions | None = None

    # ---- the domain's own actions ----------------------------------------------------
    def bind_domain(self, domain: Domain) -> list[tuple[str, str]]:
        """Run ``domain``'s actions that have no handler by its semantics.

        Returns ``(action, why)`` for the actions that cannot run here at all
        (see :func:`homebot.sim.domain_actions.unsupported_actions`).
        """
        self._generic = DomainActions(domain)
        handled = [n[4:] for n in dir(self) if n.startswith("_do_")]
        return unsupported_actions(domain, handled)

    # ---- Backend protocol --------------------------------------------------------
    @property
    def time(self) -> float:
        """Simulated seconds since the start."""
        return self._time

    @property
    def truth(self) -> World:
        """The world as it is now (objects held are not on any location)."""
        return self._world

    def snapshot(self) -> dict[str, Any]:
        """Robot room, position, what it is near and who holds what."""
        return {
            "t": round(self._time, 3),
            "room": self.room,
            "pose": [round(self.pos[0], 3), round(self.pos[1], 3)],
            "near": self.near,
            "holders": dict(sorted(self.holders.items())),
        }

    def execute(self, action: GroundAction, context: ActionContext) -> Outcome:
        """Run one action; failures are outcomes with a reason."""
        due = self.faults.due(self._time, self._events_done)
        self._events_done += len(due)
        self._world = apply_door_events(self._world, due)
        moves = self.faults.moves_due(self._time, self._moves_done)  # fault hook: people walk
        self._moves_done += len(moves)
        self._world = apply_person_moves(self._world, moves)
        handler = getattr(self, f"_do_{action.name}", None)
        if handler is None and self._generic is not None and self._generic.handles(action.name):
            generic = self._generic
            args = tuple(context.resolve(a) for a in action.args)

            def handler(*_args: str, context: ActionContext) -> Outcome:
                return generic.execute(
                    action.name, args, self._world, self.room, self.near, self.holders
                )

        if handler is None:
            return Outcome(Status.EXECUTION_FAILED, f"the symbolic backend cannot do {action.name}")
        failed = self.faults.action_fails(action.name, self.rng)
        if failed is not None:
            out = Outcome(Status.EXECUTION_FAILED, failed, duration=self.durations.turn)
        else:
            out = handler(*action.args, context=context)
        self._time += out.duration
        return out

    # ---- helpers -----------------------------------------------------------------
    def _drive(self, x: float, y: float) -> float:
        d = math.hypot(x - self.pos[0], y - self.pos[1])
        self.distance += d
        self.pos = (x, y)
        return d / self.durations.speed + self.durations.turn

    def _t(self, extra: float = 0.0) -> float:
        return self._time + extra

    def _robot_at(self, dt: float) -> RobotAt:
        return RobotAt(self._t(dt), self.room, self.near)

    # ---- actions -------------------------------------------------------------------
    def _do_moveIn(self, r2: str, r1: str, door: str, *, context: ActionContext) -> Outcome:
        w = self._world
        d = w.door(door)
        if self.room != r1 or set(d.rooms) != {r1, r2}:
            return Outcome(Status.PRECONDITION_FAILED, f"the robot is not in {r1} at {door}")
        cx, cy = d.rect.center
        dt = self._drive(cx, cy)
        if d.state is not DoorState.OPEN:
            obs: list[Observation] = [DoorObserved(self._t(dt), door, d.state)]
            return Outcome(Status.BLOCKED, f"door {door} is {d.state}", tuple(obs), dt)
        rx, ry = w.room(r2).rect.center
        # step 1 m into the new room towards its centre
        vx, vy = rx - cx, ry - cy
        n = math.hypot(vx, vy) or 1.0
        dt += self._drive(cx + vx / n, cy + vy / n)
        self.room = r2
        self.near = ""
        obs = [DoorObserved(self._t(dt), door, DoorState.OPEN), self._robot_at(dt)]
        obs += self._people_in_view(dt)
        return Outcome(Status.SUCCESS, "", tuple(obs), dt)

    def _do_moveTo(self, target: str, room: str, *, context: ActionContext) -> Outcome:
        w = self._world
        if self.room != room:
            return Outcome(Status.PRECONDITION_FAILED, f"the robot is not in {room}")
        if target in {p.name for p in w.people}:
            p = w.person(target)
            if p.room != room:
                obs = (PersonAbsent(self._t(), target, room),) + tuple(self._people_in_view(0.0))
                return Outcome(
                    Status.NOT_FOUND, f"{target} is not in {room}", obs, self.durations.turn
                )
            # stand about 1.2 m in front of the person, facing them
            dt = self._drive(
                p.pose.x + 1.2 * math.cos(p.pose.yaw), p.pose.y + 1.2 * math.sin(p.pose.yaw)
            )
            self.near = target
            return Outcome(
                Status.SUCCESS, "", (self._robot_at(dt), PersonSeen(self._t(dt), target, room)), dt
            )
        loc = w.location(target)
        if loc.room != room:
            return Outcome(Status.PRECONDITION_FAILED, f"{target} is not in {room}")
        cx, cy = loc.rect.center
        dt = self._drive(cx, cy)
        self.near = target
        return Outcome(Status.SUCCESS, "", (self._robot_at(dt),), dt)

    def _do_findObj(self, obj: str, loc: str, *, context: ActionContext) -> Outcome:
        w = self._world
        dt = self.durations.find
        if self.near != loc:
            return Outcome(Status.PRECONDITION_FAILED, f"the robot is not near {loc}", (), dt)
        truly = [o for o in w.objects_on(loc)]
        seen = [o for o in truly if not self.faults.misses(self.rng)]
        obs: list[Observation] = [ObjectSeen(self._t(dt), o.name, o.category, loc) for o in seen]
        obs.append(LocationSearched(self._t(dt), loc, tuple(o.name for o in seen), obj))
        target = context.resolve(obj)
        kind = context.kinds.get(obj)
        taken = set(context.bindings.values())
        match = ""
        if kind is not None and obj not in context.bindings:
            cands = [
                o.name for o in seen if w.categories.is_a(o.category, kind) and o.name not in taken
            ]
            match = cands[0] if cands else ""
        elif any(o.name == target for o in seen):
            match = target
        if not match and kind is not None and obj not in context.bindings:
            match, obs = self._mistake([o.name for o in seen if o.name not in taken], obs, kind)
        if not match:
            what = kind or target
            return Outcome(Status.NOT_FOUND, f"no {what} seen on {loc}", tuple(obs), dt)
        return Outcome(Status.SUCCESS, "", tuple(obs), dt, {"bound": match})

    def _mistake(
        self, others: list[str], obs: list[Observation], kind: str
    ) -> tuple[str, list[Observation]]:
        """Fault hook: a false detection takes another object seen here for the ``kind`` sought.

        Returns the object mistaken (or ``""``) and the observations as the robot reports them.
        """
        if not others or not self.faults.falsely_detects(self.rng):
            return "", obs
        wrong = others[0]
        reported = [
            replace(ob, category=kind) if isinstance(ob, ObjectSeen) and ob.obj == wrong else ob
            for ob in obs
        ]
        return wrong, reported

    def _do_findPerson(self, person: str, loc: str, *, context: ActionContext) -> Outcome:
        w = self._world
        dt = self.durations.find
        p = w.person(person)
        lx, ly = w.location(loc).rect.center
        if p.room == self.room and math.hypot(p.pose.x - lx, p.pose.y - ly) < 2.5:
            return Outcome(Status.SUCCESS, "", (PersonSeen(self._t(dt), person, p.room, loc),), dt)
        return Outcome(
            Status.NOT_FOUND,
            f"{person} is not near {loc}",
            (PersonAbsent(self._t(dt), person, loc),),
            dt,
        )

    def _do_pickup(self, obj: str, loc: str, gripper: str, *, context: ActionContext) -> Outcome:
        w = self._world
        real = context.resolve(obj)
        dt = self.durations.pickup
        if "robot" in self.holders.values():
            return Outcome(Status.PRECONDITION_FAILED, "the gripper is not empty", (), dt)
        if self.near != loc:
            return Outcome(Status.PRECONDITION_FAILED, f"the robot is not near {loc}", (), dt)
        on = {o.name: o for o in w.objects_on(loc)}
        if real not in on:
            seen = tuple(on)
            obs = (LocationSearched(self._t(dt), loc, seen, obj),)
            return Outcome(Status.NOT_FOUND, f"{real} is not on {loc}", obs, dt)
        o = on[real]
        if not w.categories.graspable(o.category):
            return Outcome(Status.EXECUTION_FAILED, f"{real} cannot be grasped", (), dt)
        if min(o.size[0], o.size[1]) > GRIPPER_OPENING:
            return Outcome(
                Status.EXECUTION_FAILED,
                f"{real} is wider than the gripper opens ({GRIPPER_OPENING} m)",
                (),
                dt,
            )
        self._world = w.without_object(real)
        self.holders[real] = "robot"
        self._held_objects[real] = o
        return Outcome(Status.SUCCESS, "", (ObjectHeld(self._t(dt), real, "robot", gripper),), dt)

    def _do_putdown(self, obj: str, loc: str, gripper: str, *, context: ActionContext) -> Outcome:
        real = context.resolve(obj)
        dt = self.durations.putdown
        if self.holders.get(real) != "robot":
            return Outcome(Status.PRECONDITION_FAILED, f"the robot does not hold {real}", (), dt)
        if self.near != loc:
            return Outcome(Status.PRECONDITION_FAILED, f"the robot is not near {loc}", (), dt)
        location = self._world.location(loc)
        if not location.placement:
            return Outcome(Status.PRECONDITION_FAILED, f"nothing can be put on {loc}", (), dt)
        o = self._held_objects.pop(real)
        self._world = replace(
            self._world,
            objects=self._world.objects + (replace(o, location=loc, offset=(0.0, 0.0)),),
        )
        del self.holders[real]
        return Outcome(Status.SUCCESS, "", (ObjectPlaced(self._t(dt), real, loc),), dt)

    def _do_give(self, obj: str, person: str, gripper: str, *, context: ActionContext) -> Outcome:
        real = context.resolve(obj)
        dt = self.durations.give
        if self.holders.get(real) != "robot":
            return Outcome(Status.PRECONDITION_FAILED, f"the robot does not hold {real}", (), dt)
        if self.near != person:
            return Outcome(Status.PRECONDITION_FAILED, f"the robot is not near {person}", (), dt)
        self.holders[real] = person
        return Outcome(Status.SUCCESS, "", (ObjectHeld(self._t(dt), real, person, gripper),), dt)

    def _do_open(self, door: str, *, context: ActionContext) -> Outcome:
        d = self._world.door(door)
        dt = self.durations.open_door
        if self.room not in d.rooms:
            return Outcome(Status.PRECONDITION_FAILED, f"the robot is not beside {door}", (), dt)
        if d.state is DoorState.LOCKED:
            return Outcome(
                Status.EXECUTION_FAILED,
                f"door {door} is locked",
                (DoorObserved(self._t(dt), door, DoorState.LOCKED),),
                dt,
            )
        cx, cy = d.rect.center
        dt += self._drive(cx, cy)
        self._world = self._world.with_door_state(door, DoorState.OPEN)
        return Outcome(Status.SUCCESS, "", (DoorObserved(self._t(dt), door, DoorState.OPEN),), dt)

    def _people_in_view(self, dt: float) -> list[Observation]:
        return [
            PersonSeen(self._t(dt), p.name, p.room)
            for p in self._world.people
            if p.room == self.room
        ]
