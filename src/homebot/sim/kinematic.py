"""The kinematic backend: the robot's body in 2D under the same actions as the symbolic one.

Navigation is real: ``moveIn`` and ``moveTo`` drive the
:class:`~homebot.sim.body.KinematicBody` (Dijkstra + DWA on the occupancy
grid, the laser watching for closed doors and people, accelerations limited,
collisions reported), so durations, distances and failures come out of the
geometry: a door that closes while the robot is on its way is seen by the laser
and the action is *blocked* with a :class:`DoorObserved`. ``findObj`` uses the
camera model (:func:`homebot.sim.camera.search_location`: view frustum, line of
sight, misses) from where the robot really stands; ``findPerson`` the camera's
people detector, with the pan/tilt neck moved at its speed. ``pickup``,
``putdown`` and ``give`` are the skills of :mod:`homebot.skills.manipulate`
run on this body (the backend is their :class:`~homebot.body.rig.Rig`):
camera confirmation, small base translations checked against the true
grid, the paper's arm IK with the elevator, timed joint motions, a gripper
that holds what it closes on. A held object moves with the hand (its pose is
in the details of every action while it is held, and in :meth:`object_pose`);
the symbolic backend's ``holders`` and ``truth`` keep their meaning.

Everything random comes from one generator seeded by ``seed`` (laser noise,
camera misses, injected faults), so one seed gives one trace. Door events of
:class:`~homebot.sim.faults.Faults` happen at their sim time, also in the
middle of a drive or an arm motion.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import replace
from typing import Any

import numpy as np

from homebot.body.result import NavResult
from homebot.body.rig import Camera
from homebot.knowledge.observations import (
    DoorObserved,
    LocationSearched,
    ObjectSeen,
    Observation,
    PersonAbsent,
    PersonSeen,
    RobotAt,
)
from homebot.nav.standoff import STANDOFF_MARGIN
from homebot.outcome import Outcome, Status
from homebot.planning.plan import GroundAction
from homebot.robot.joints import JointTrajectory
from homebot.robot.spec import DEFAULT_SPEC, KejiaSpec
from homebot.sim import camera as geometric_camera
from homebot.sim.backend import ActionContext
from homebot.sim.body import KinematicBody, NavConfig
from homebot.sim.camera import camera_pose, people_seen
from homebot.sim.faults import DoorEvent, Faults, PersonMove, apply_person_moves
from homebot.sim.lookout import look_around
from homebot.sim.symbolic import Durations, SymbolicBackend
from homebot.skills import SKILLS
from homebot.skills.geometry import object_point
from homebot.skills.motion import Motion, UpperBody
from homebot.skills.perceive import look_at_location, look_for_person
from homebot.skills.reach import APPROACH_SPEED
from homebot.world.model import DoorState, Object, Pose, World

__all__ = ["KinematicBackend"]


class KinematicBackend(SymbolicBackend):
    """Executes ground actions with a simulated 2D body, laser and camera.

    Args:
        world: the world's truth at the start.
        seed: seeds the one generator everything random draws from.
        faults: injected failures, misses and door events.
        durations: fixed times of what is not simulated (opening a door, an injected
            failure); every other action takes the time its motions take.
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
        for mv in sorted(self.faults.person_moves, key=lambda m: (m.t, m.person)):
            self.body.schedule(mv.t, self._person_action(mv))
        # door events and people's walks are the body's to run, at their time (also
        # mid-drive): the base class must not apply them again
        self._events_done = len(self.faults.door_events)
        self._moves_done = len(self.faults.person_moves)
        self.upper = UpperBody.rest(spec)
        self.camera: Camera = geometric_camera
        self._lead_cache: dict[tuple[int, bool], tuple[np.ndarray, np.ndarray]] = {}
        self._world_now: tuple[World, dict[str, tuple[float, float, float]], World] | None = None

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
        snap["upper_body"] = {k: round(v, 4) for k, v in self.upper.positions().items()}
        snap["held"] = {
            name: [round(v, 4) for v in pose]
            for name in sorted(self.holders)
            if (pose := self.object_pose(name)) is not None
        }
        return snap

    def can_execute(self, name: str) -> bool:
        """True when this body has a skill for action ``name`` (checked before a run)."""
        return callable(getattr(self, f"_do_{name}", None))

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

    def _person_action(self, mv: PersonMove) -> Callable[[KinematicBody], None]:
        def act(body: KinematicBody) -> None:
            self._world = apply_person_moves(self._world, (mv,))
            body.set_person(mv.person, mv.pose.x, mv.pose.y)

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
        return Outcome(r.status, r.reason, obs, r.duration, {**r.details(), **self._carried()})

    def _carried(self) -> dict[str, Any]:
        """Where the objects the robot holds are now (they move with the hand)."""
        held = {
            name: [round(v, 4) for v in self.upper.hand(self.body.pose, self.spec)]
            for name, holder in sorted(self.holders.items())
            if holder == "robot"
        }
        return {"held": held} if held else {}

    def _people(self) -> list[Observation]:
        """People the camera sees from here, looking ahead."""
        return list(
            people_seen(
                self.world_now(),
                self.body.pose,
                0.0,
                0.2,
                rng=self.rng,
                miss_prob=self.faults.miss_prob,
                t=self.body.t,
                spec=self.spec,
            )
        )

    def world_now(self) -> World:
        """The truth with the people where the body has them (they may have moved).

        Kept until the truth or a person's position changes (skills ask for it
        at every look).
        """
        w = self._world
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
            truth = self.world_now().person(target)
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
        self.body.door_opened(door)
        return Outcome(Status.SUCCESS, "", (DoorObserved(self._t(dt), door, DoorState.OPEN),), dt)

    # ---- the Rig the skills drive ------------------------------------------------------
    @property
    def pose(self) -> Pose:
        """The base pose."""
        return self.body.pose

    @property
    def miss_prob(self) -> float:
        """The camera's miss probability (from the faults)."""
        return self.faults.miss_prob

    def advance_to(self, t: float, trajectory: JointTrajectory | None = None) -> None:
        """Run the body's clock up to ``t`` (a timed joint motion), with due door events.

        A kinematic body needs only the time: ``trajectory`` is not read.
        """
        if t > self.body.t:
            self.body.clock.advance(t - self.body.t)
            self.body.run_due_events()

    def _collides(self, pose: Pose) -> bool:
        return bool(self._hits([pose], np.zeros(1))[0, 0])

    def _first_collision(self, p0: Pose, shifts: np.ndarray) -> int:
        """Index of the first shift along the heading whose footprint hits something, or -1.

        One vectorised look-up for all shifts: the true grid (walls, furniture,
        closed doors) and the people's circles.
        """
        idx = np.flatnonzero(self._hits([p0], shifts)[0])
        return int(idx[0]) if idx.size else -1

    def _lead_points(self, forward: bool) -> np.ndarray:
        """The footprint's samples on its leading edge (front when ``forward``, else back)."""
        fp = self.body.footprint
        key = (id(fp.points), forward)
        hit = self._lead_cache.get(key)
        if hit is None or hit[0] is not fp.points:
            pts = fp.points
            lead = pts[:, 0].max() if forward else pts[:, 0].min()
            hit = (pts, pts[np.isclose(pts[:, 0], lead)])
            self._lead_cache[key] = hit
        return hit[1]

    def _hits(self, poses: list[Pose], shifts: np.ndarray) -> np.ndarray:
        """Whether the footprint at each pose, shifted, hits something: ``(poses, shifts)``.

        The arithmetic is element for element that of one pose at a time (the
        same operations in the same order, sines and cosines from :mod:`math`),
        so batching poses changes no answer, only the number of NumPy calls.
        """
        fp = self.body.footprint
        pts = fp.points
        if shifts.size > 1 and (np.all(shifts > 0) or np.all(shifts < 0)):
            # a straight move from a free pose sweeps only what its leading edge crosses
            pts = self._lead_points(bool(shifts[0] > 0))
        n = len(poses)
        if n == 1:  # plain floats: the same numbers as (1, 1) arrays, with less overhead
            p = poses[0]
            c: float | np.ndarray = math.cos(p.yaw)
            s: float | np.ndarray = math.sin(p.yaw)
            x0: float | np.ndarray = p.x
            y0: float | np.ndarray = p.y
        else:  # (n, 1): one row per pose
            c = np.array([[math.cos(p.yaw)] for p in poses])
            s = np.array([[math.sin(p.yaw)] for p in poses])
            x0 = np.array([[p.x] for p in poses])
            y0 = np.array([[p.y] for p in poses])
        grid = self.body.truth_grid
        if self._clear_around(c, s, x0, y0, pts, shifts):
            bad = np.zeros((n, shifts.size), dtype=bool)
        else:
            px = (pts[None, :, 0] + shifts[:, None]).ravel()  # (S * P,)
            py = np.broadcast_to(pts[None, :, 1], (shifts.size, pts.shape[0])).ravel()
            xs, ys = x0 + c * px - s * py, y0 + s * px + c * py  # (n, S * P), or (S * P,)
            rows, cols = grid.world_to_cells(np.ravel(xs), np.ravel(ys))
            inside = (rows >= 0) & (cols >= 0) & (rows < grid.rows) & (cols < grid.cols)
            hit = ~inside
            hit[inside] = grid.blocked[rows[inside], cols[inside]]
            bad = np.asarray(hit.reshape(n, shifts.size, -1).any(axis=2))  # (n, S)
        hx, hy = fp.half
        for cx, cy, r in self.body.people_circles():
            lx = c * (cx - x0) + s * (cy - y0) - shifts  # (S,), or (n, S)
            ly = -s * (cx - x0) + c * (cy - y0)  # a float, or (n, 1)
            ex = np.maximum(np.abs(lx) - hx, 0.0)
            ey = max(abs(ly) - hy, 0.0) if n == 1 else np.maximum(np.abs(ly) - hy, 0.0)
            bad |= np.hypot(ex, ey) < r
        return bad

    def _clear_around(
        self,
        c: float | np.ndarray,
        s: float | np.ndarray,
        x0: float | np.ndarray,
        y0: float | np.ndarray,
        pts: np.ndarray,
        shifts: np.ndarray,
    ) -> bool:
        """True when no sample of the footprint (at any pose and shift) can be in a blocked cell.

        Every sample lies in the rectangle of the samples' extremes (shifted
        by the extreme shifts), whose cells lie between those of its corners;
        one cell more on every side covers rounding. When all those cells are
        on the map and free, every sample's cell is free: the exact answer
        without placing the samples. Otherwise the caller places them.
        """
        bx = (pts[:, 0].min() + shifts.min(), pts[:, 0].max() + shifts.max())
        by = (pts[:, 1].min(), pts[:, 1].max())
        px = np.array([bx[0], bx[0], bx[1], bx[1]])
        py = np.array([by[0], by[1], by[0], by[1]])
        xs, ys = x0 + c * px - s * py, y0 + s * px + c * py
        grid = self.body.truth_grid
        rows, cols = grid.world_to_cells(np.ravel(xs), np.ravel(ys))
        r0, r1 = int(rows.min()) - 1, int(rows.max()) + 1
        c0, c1 = int(cols.min()) - 1, int(cols.max()) + 1
        if r0 < 0 or c0 < 0 or r1 >= grid.rows or c1 >= grid.cols:
            return False
        return not bool(grid.blocked[r0 : r1 + 1, c0 : c1 + 1].any())

    def _ahead(self, pose: Pose, d: float) -> Pose:
        return Pose(pose.x + d * math.cos(pose.yaw), pose.y + d * math.sin(pose.yaw), pose.yaw)

    def translate(self, distance: float, speed: float | None = None) -> str:
        """Drive straight by ``distance``, stopping before a collision.

        ``speed`` defaults to the approach speed; it is capped by the base's top speed
        (half of it backwards), with the base's acceleration at both ends.
        """
        if not math.isfinite(distance):
            return f"bad translation {distance}"
        p0 = self.body.pose
        n = int(abs(distance) / 0.01)
        steps = np.append(np.arange(1, n + 1) * 0.01, abs(distance)) * math.copysign(1.0, distance)
        first = self._first_collision(p0, steps)
        done, why = distance, ""
        if first >= 0:
            done = float(steps[first - 1]) if first > 0 else 0.0
            why = f"stopped after {abs(done):.2f} of {abs(distance):.2f} m: in the way"
        a = self.spec.base.max_linear_accel
        top = self.spec.base.max_linear_speed * (1.0 if distance >= 0 else 0.5)
        v = min(APPROACH_SPEED if speed is None else max(float(speed), 1e-3), top)
        dt = abs(done) / v + v / a if abs(done) > 1e-6 else 0.0
        self.body.pose = self._ahead(p0, done)
        self.body.odometer += abs(done)
        self.advance_to(self.body.t + dt)
        self._sync_pose()
        return why

    def turn(self, angle: float) -> str:
        """Turn in place by ``angle`` (rad), unless the footprint would hit something."""
        if not math.isfinite(angle):
            return f"bad turn {angle}"
        p0 = self.body.pose
        sweep = [Pose(p0.x, p0.y, p0.yaw + angle * k / 8) for k in range(1, 9)]
        if self._hits(sweep, np.zeros(1)).any():
            return "no room to turn"
        w = 0.8 * self.spec.base.max_angular_speed
        dt = abs(angle) / w + w / self.spec.base.max_angular_accel
        yaw = math.atan2(math.sin(p0.yaw + angle), math.cos(p0.yaw + angle))
        self.body.pose = Pose(p0.x, p0.y, yaw)
        self.advance_to(self.body.t + dt)
        self._sync_pose()
        return ""

    def go_to(self, goal: Pose) -> NavResult:
        """Navigate with the body (Dijkstra + DWA), keeping the trajectory and odometer."""
        r = self.body.go_to(goal)
        self.trajectory.extend(r.trajectory[1:])
        p = self.body.pose
        self.pos = (p.x, p.y)
        self.distance = self.body.odometer
        return r

    def free_to_stand(self, pose: Pose) -> bool:
        """Whether ``pose`` is navigable (not in the costmap's lethal zone) and collision-free."""
        if not (math.isfinite(pose.x) and math.isfinite(pose.y)):
            return False
        return not self.body.costmap.is_lethal(pose.x, pose.y) and not self._collides(pose)

    def forward_room(self, gap: float, limit: float = 0.6) -> float:
        """Metres the base can drive ahead and stay ``gap`` clear of walls, furniture, people."""
        steps = np.arange(1, int(limit / 0.01) + 1) * 0.01
        first = self._first_collision(self.body.pose, steps + gap)
        if first < 0:
            return float(steps[-1])
        return float(steps[first - 1]) if first > 0 else 0.0

    def held_object(self, name: str) -> Object:
        """The held object ``name``."""
        return self._held_objects[name]

    def attach(self, name: str) -> None:
        """``name`` leaves its location and is fixed to the hand."""
        o = self._world.object(name)
        self._world = self._world.without_object(name)
        self.holders[name] = "robot"
        self._held_objects[name] = o

    def place(self, name: str, location: str, offset: tuple[float, float]) -> None:
        """The held ``name`` stands on ``location`` at ``offset`` (where the hand let go)."""
        o = self._held_objects.pop(name)
        placed = replace(o, location=location, offset=(float(offset[0]), float(offset[1])))
        self._world = replace(self._world, objects=self._world.objects + (placed,))
        del self.holders[name]

    def hand_to(self, name: str, person: str) -> None:
        """``person`` now holds ``name``."""
        self.holders[name] = person

    def object_pose(self, name: str) -> tuple[float, float, float] | None:
        """Where object ``name`` truly is (map frame): on a location, in the hand, with a person.

        ``None`` for an unknown name.
        """
        holder = self.holders.get(name)
        if holder == "robot":
            return self.upper.hand(self.body.pose, self.spec)
        if holder is not None:
            x, y, _ = self.body.people.get(holder, (math.nan, math.nan, 0.0))
            return (x, y, 1.0)
        try:
            o = self._world.object(name)
        except Exception:  # noqa: BLE001 - an unknown name is no pose, not an error
            return None
        return object_point(self._world, o)

    # ---- perception ----------------------------------------------------------------------
    def _motion(self) -> Motion:
        return Motion(self.upper, t0=self.body.t, spec=self.spec)

    def _do_findObj(self, obj: str, loc: str, *, context: ActionContext) -> Outcome:
        w = self._world
        if self.near != loc:
            return Outcome(Status.PRECONDITION_FAILED, f"the robot is not near {loc}")
        w.location(loc)
        motion = self._motion()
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
            self, motion, loc, looked_for=obj, until=lambda seen: bool(matching(seen)), looks=9
        )
        moves: list[dict[str, object]] = []
        eye = camera_pose(
            self.body.pose, 0.0, 0.0, elevator=motion.body.elevator, spec=self.spec
        ).position[2]
        top = w.location(loc).height
        if not matching(list(look.objects)) and top < eye:
            # part of the top may lie hidden behind something from this side: look from
            # the other sides (where the robot ends up is still beside loc)
            look, moves = look_around(
                self,
                motion,
                loc,
                obj,
                look,
                lambda seen: bool(matching(seen)),
                self.body.costmap.inflation + STANDOFF_MARGIN,
            )
        self.upper = motion.body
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
            match, obs = self._mistake([s.obj for s in seen if s.obj not in taken], obs, kind)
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

    def _do_findPerson(self, person: str, loc: str, *, context: ActionContext) -> Outcome:
        w = self.world_now()
        w.person(person)
        target = w.location(loc).rect.center
        motion = self._motion()
        look = look_for_person(self, motion, person, (target[0], target[1], 1.2))
        self.upper = motion.body
        dt = motion.duration
        details: dict[str, Any] = {"motion": look.motion}
        hit = [s for s in look.people if s.person == person]
        if hit:
            p = w.person(person).pose
            if math.hypot(p.x - target[0], p.y - target[1]) < 2.5:
                seen = PersonSeen(self._t(dt), person, hit[0].room, loc, hit[0].pose)
                return Outcome(Status.SUCCESS, "", (seen,), dt, details)
        return Outcome(
            Status.NOT_FOUND,
            f"{person} is not near {loc}",
            (PersonAbsent(self._t(dt), person, loc), *look.people),
            dt,
            details,
        )

    # ---- manipulation --------------------------------------------------------------------
    def _do_pickup(self, obj: str, loc: str, gripper: str, *, context: ActionContext) -> Outcome:
        w = self._world
        real = context.resolve(obj)
        if "robot" in self.holders.values():
            return Outcome(Status.PRECONDITION_FAILED, "the gripper is not empty")
        if self.near != loc:
            return Outcome(Status.PRECONDITION_FAILED, f"the robot is not near {loc}")
        if real not in {o.name for o in w.objects_on(loc)}:
            motion = self._motion()
            look = look_at_location(self, motion, loc, looked_for=obj)
            self.upper = motion.body
            obs = (*look.objects, *((look.searched,) if look.searched else ()))
            return Outcome(
                Status.NOT_FOUND,
                f"{real} is not seen on {loc}",
                obs,
                motion.duration,
                {"motion": look.motion},
            )
        return SKILLS["pickup"](self, real, loc, gripper)

    def _do_putdown(self, obj: str, loc: str, gripper: str, *, context: ActionContext) -> Outcome:
        real = context.resolve(obj)
        if self.holders.get(real) != "robot":
            return Outcome(Status.PRECONDITION_FAILED, f"the robot does not hold {real}")
        if self.near != loc:
            return Outcome(Status.PRECONDITION_FAILED, f"the robot is not near {loc}")
        if not self._world.location(loc).placement:
            return Outcome(Status.PRECONDITION_FAILED, f"nothing can be put on {loc}")
        return SKILLS["putdown"](self, real, loc, gripper)

    def _do_give(self, obj: str, person: str, gripper: str, *, context: ActionContext) -> Outcome:
        real = context.resolve(obj)
        if self.holders.get(real) != "robot":
            return Outcome(Status.PRECONDITION_FAILED, f"the robot does not hold {real}")
        if self.near != person:
            return Outcome(Status.PRECONDITION_FAILED, f"the robot is not near {person}")
        return SKILLS["give"](self, real, person, gripper)
