"""The kinematic backend: the robot's body in 2D under the same actions as the symbolic one.

Navigation is real: ``moveIn`` and ``moveTo`` drive the
:class:`~homebot.sim.body.KinematicBody` (Dijkstra + DWA on the occupancy
grid, the laser watching for closed doors and people, accelerations limited,
collisions reported), so durations, distances and failures come out of the
geometry: a door that closes while the robot is on its way is seen by the laser
and the action is *blocked* with a :class:`DoorObserved`. ``findObj`` uses the
camera model (:func:`homebot.sim.camera.search_location`: view frustum, line of
sight, misses) from where the robot really stands; ``findPerson`` the camera's
people detector. Grasping, placing and handing over keep the symbolic
backend's semantics and durations (the arm engineer's IK and timed joint
motions can replace those durations later without changing the interface).

Everything random comes from one generator seeded by ``seed`` (laser noise,
camera misses, injected faults), so one seed gives one trace. Door events of
:class:`~homebot.sim.faults.Faults` happen at their sim time, also in the
middle of a drive.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import replace
from typing import Any

from homebot.knowledge.observations import (
    DoorObserved,
    ObjectSeen,
    Observation,
    PersonAbsent,
    PersonSeen,
    RobotAt,
)
from homebot.nav.result import NavResult
from homebot.outcome import Outcome, Status
from homebot.planning.plan import GroundAction
from homebot.robot.spec import DEFAULT_SPEC, KejiaSpec
from homebot.sim.backend import ActionContext
from homebot.sim.body import KinematicBody, NavConfig
from homebot.sim.camera import look_at, people_seen, search_location, surface_point
from homebot.sim.faults import DoorEvent, Faults
from homebot.sim.symbolic import Durations, SymbolicBackend
from homebot.world.model import DoorState, Pose, World

__all__ = ["KinematicBackend"]


class KinematicBackend(SymbolicBackend):
    """Executes ground actions with a simulated 2D body, laser and camera.

    Args:
        world: the world's truth at the start.
        seed: seeds the one generator everything random draws from.
        faults: injected failures, misses and door events.
        durations: fixed times of the actions that are not simulated in 2D.
        spec: the robot.
        nav: navigation behaviour (control rate, tolerances, blocked time).
    """

    name = "kinematic"

    def __init__(
        self,
        world: World,
        *,
        seed: int = 0,
        faults: Faults | None = None,
        durations: Durations | None = None,
        spec: KejiaSpec = DEFAULT_SPEC,
        nav: NavConfig | None = None,
    ) -> None:
        super().__init__(world, seed=seed, faults=faults, durations=durations)
        self.spec = spec
        self.body = KinematicBody(world, self.rng, spec=spec, config=nav)
        self.last_nav: NavResult | None = None
        self.trajectory: list[tuple[float, float, float, float]] = [
            (0.0, world.robot_pose.x, world.robot_pose.y, world.robot_pose.yaw)
        ]
        for ev in sorted(self.faults.door_events, key=lambda e: e.t):
            self.body.schedule(ev.t, self._door_action(ev))
        # the door events are the body's to run, at their time: the base class must not
        self._events_done = len(self.faults.door_events)

    # ---- Backend protocol ------------------------------------------------------------
    @property
    def time(self) -> float:
        """Simulated seconds since the start (the body's clock)."""
        return self.body.t

    def snapshot(self) -> dict[str, Any]:
        """The symbolic snapshot plus the body's pose, speeds and what its laser saw."""
        snap = super().snapshot()
        snap.update(self.body.snapshot())
        snap["room"] = self.room
        return snap

    def execute(self, action: GroundAction, context: ActionContext) -> Outcome:
        """Run one action; navigation advances the clock tick by tick, others by their time."""
        self.body.run_due_events()
        handler = getattr(self, f"_do_{action.name}", None)
        if handler is None:
            return Outcome(
                Status.EXECUTION_FAILED, f"the kinematic backend cannot do {action.name}"
            )
        t0 = self.body.t
        failed = self.faults.action_fails(action.name, self.rng)
        if failed is not None:
            out = Outcome(Status.EXECUTION_FAILED, failed, duration=self.durations.turn)
        else:
            out = handler(*action.args, context=context)
        spent = self.body.t - t0
        if out.duration > spent + 1e-9:  # a timed (not driven) action
            self.body.clock.advance(out.duration - spent)
            self.body.run_due_events()
        self._time = self.body.t
        return out

    # ---- the world changing ------------------------------------------------------------
    def _door_action(self, ev: DoorEvent) -> Callable[[KinematicBody], None]:
        def act(body: KinematicBody) -> None:
            self._world = self._world.with_door_state(ev.door, ev.state)
            body.set_door(ev.door, ev.state)

        return act

    def _sync_pose(self) -> None:
        p = self.body.pose
        self.distance = self.body.odometer
        self.pos = (p.x, p.y)
        self.trajectory.append((self.body.t, p.x, p.y, p.yaw))

    def _t(self, extra: float = 0.0) -> float:
        return self.body.t + extra

    def _nav_outcome(self, r: NavResult, extra: tuple[Observation, ...] = ()) -> Outcome:
        self.last_nav = r
        self.trajectory.extend(r.trajectory[1:])
        p = self.body.pose
        self.pos = (p.x, p.y)
        self.distance = self.body.odometer
        obs = r.door_observations() + extra
        return Outcome(r.status, r.reason, obs, r.duration, r.details())

    def _people(self) -> list[Observation]:
        """People the camera sees from here, looking ahead."""
        return list(
            people_seen(
                self._world_now(),
                self.body.pose,
                0.0,
                0.2,
                rng=self.rng,
                miss_prob=self.faults.miss_prob,
                t=self.body.t,
                spec=self.spec,
            )
        )

    def _world_now(self) -> World:
        """The truth with the people where the body has them (they may have moved)."""
        w = self._world
        people = []
        for p in w.people:
            if p.name in self.body.people:
                x, y, _ = self.body.people[p.name]
                p = replace(p, room=w.room_at(x, y) or p.room, pose=Pose(x, y, p.pose.yaw))
            people.append(p)
        return replace(w, people=tuple(people))

    # ---- navigation ----------------------------------------------------------------------
    def _do_moveIn(self, r2: str, r1: str, door: str, *, context: ActionContext) -> Outcome:
        w = self._world
        d = w.door(door)
        if self.room != r1 or set(d.rooms) != {r1, r2}:
            return Outcome(Status.PRECONDITION_FAILED, f"the robot is not in {r1} at {door}")
        r = self.body.move_in(door, r1, r2)
        if not r.ok:
            return self._nav_outcome(r)
        self.room = r2
        self.near = ""
        extra: tuple[Observation, ...] = (RobotAt(self.body.t, r2, ""),)
        return self._nav_outcome(r, extra + tuple(self._people()))

    def _do_moveTo(self, target: str, room: str, *, context: ActionContext) -> Outcome:
        w = self._world
        if self.room != room:
            return Outcome(Status.PRECONDITION_FAILED, f"the robot is not in {room}")
        if target in {p.name for p in w.people}:
            truth = self._world_now().person(target)
            if truth.room != room:
                obs = (PersonAbsent(self._t(), target, room),) + tuple(self._people())
                return Outcome(
                    Status.NOT_FOUND, f"{target} is not in {room}", obs, self.durations.turn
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
            return self._nav_outcome(r)
        self.near = target
        extra: list[Observation] = [RobotAt(self.body.t, self.room, target)]
        if target in {p.name for p in w.people}:
            seen = [o for o in self._people() if isinstance(o, PersonSeen)]
            extra += (
                seen
                if any(s.person == target for s in seen)
                else [PersonSeen(self.body.t, target, room)]
            )
        return self._nav_outcome(r, tuple(extra))

    def _do_open(self, door: str, *, context: ActionContext) -> Outcome:
        d = self._world.door(door)
        dt = self.durations.open_door
        if self.room not in d.rooms:
            return Outcome(Status.PRECONDITION_FAILED, f"the robot is not beside {door}", (), dt)
        if d.state is DoorState.LOCKED:
            obs = (DoorObserved(self._t(dt), door, DoorState.LOCKED),)
            return Outcome(Status.EXECUTION_FAILED, f"door {door} is locked", obs, dt)
        self._world = self._world.with_door_state(door, DoorState.OPEN)
        self.body.set_door(door, DoorState.OPEN)
        self.body.doors_seen[door] = DoorState.OPEN
        return Outcome(Status.SUCCESS, "", (DoorObserved(self._t(dt), door, DoorState.OPEN),), dt)

    # ---- perception ----------------------------------------------------------------------
    def _do_findObj(self, obj: str, loc: str, *, context: ActionContext) -> Outcome:
        w = self._world
        dt = self.durations.find
        if self.near != loc:
            return Outcome(Status.PRECONDITION_FAILED, f"the robot is not near {loc}", (), dt)
        location = w.location(loc)
        pan, tilt = look_at(self.body.pose, surface_point(location), spec=self.spec)
        seen_here, searched = search_location(
            w,
            loc,
            self.body.pose,
            pan,
            tilt,
            rng=self.rng,
            looked_for=obj,
            miss_prob=self.faults.miss_prob,
            t=self._t(dt),
            spec=self.spec,
        )
        obs: list[Observation] = list(seen_here)
        if searched is not None:
            obs.append(searched)
        target = context.resolve(obj)
        kind = context.kinds.get(obj)
        taken = set(context.bindings.values())
        match = ""
        seen: list[ObjectSeen] = list(seen_here)
        if kind is not None and obj not in context.bindings:
            cands = [
                s.obj for s in seen if w.categories.is_a(s.category, kind) and s.obj not in taken
            ]
            match = cands[0] if cands else ""
        elif any(s.obj == target for s in seen):
            match = target
        if not match:
            what = kind or target
            why = (
                f"no {what} seen on {loc}"
                if searched is not None
                else f"cannot see the top of {loc}"
            )
            return Outcome(Status.NOT_FOUND, why, tuple(obs), dt)
        return Outcome(Status.SUCCESS, "", tuple(obs), dt, {"bound": match})

    def _do_findPerson(self, person: str, loc: str, *, context: ActionContext) -> Outcome:
        dt = self.durations.find
        w = self._world_now()
        w.person(person)
        target = w.location(loc).rect.center
        # look towards the location, then around it
        seen: list[PersonSeen] = []
        for dpan in (0.0, 0.6, -0.6):
            aim = look_at(self.body.pose, (target[0], target[1], 1.2), spec=self.spec)
            lo, hi = self.spec.neck.pan_limits
            pan = min(max(aim[0] + dpan, lo), hi)
            seen = people_seen(
                w,
                self.body.pose,
                pan,
                0.1,
                rng=self.rng,
                miss_prob=self.faults.miss_prob,
                t=self._t(dt),
                spec=self.spec,
            )
            hit = [s for s in seen if s.person == person]
            if hit:
                p = w.person(person).pose
                if math.hypot(p.x - target[0], p.y - target[1]) < 2.5:
                    return Outcome(
                        Status.SUCCESS,
                        "",
                        (PersonSeen(self._t(dt), person, hit[0].room, loc, hit[0].pose),),
                        dt,
                    )
        return Outcome(
            Status.NOT_FOUND,
            f"{person} is not near {loc}",
            (PersonAbsent(self._t(dt), person, loc), *seen),
            dt,
        )
