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
``holders`` and ``truth`` mean what they mean in the symbolic backend.

The backend is composed of parts with one job each, and is the
:class:`~homebot.body.rig.Rig` the skills drive (its motions are the parts'):

* :class:`~homebot.sim.kin_truth.Truth`: the world now, the robot's room and
  what it stands near, who holds what;
* :mod:`~homebot.sim.kin_events`: door events and people's walks on the body's
  clock, at their sim time (also mid-drive);
* :class:`~homebot.sim.kin_motion.BaseMotion`: translations, turns, navigation
  and the footprint's collision checks;
* :class:`~homebot.sim.kin_perception.Perception`: findObj, findPerson, people
  in view;
* :class:`~homebot.sim.kin_actions.BodyActions`: the other actions'
  preconditions and the skills they run;
* this class: the dispatch of an action to its handler (injected failures
  first), the clock, the snapshot.

Everything random comes from one generator seeded by ``seed`` (laser noise,
camera misses, injected faults), so one seed gives one trace.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np

from homebot.body.result import NavResult
from homebot.body.rig import Camera
from homebot.outcome import Outcome, Status
from homebot.planning.plan import GroundAction
from homebot.robot.joints import JointTrajectory
from homebot.robot.spec import DEFAULT_SPEC, KejiaSpec
from homebot.robot.upper import UpperBody
from homebot.sim import camera as geometric_camera
from homebot.sim.backend import ActionContext
from homebot.sim.body import KinematicBody, NavConfig
from homebot.sim.faults import DoorEvent, Faults, PersonMove
from homebot.sim.kin_actions import BodyActions
from homebot.sim.kin_events import EventAction, door_action, person_action, schedule_events
from homebot.sim.kin_motion import BaseMotion
from homebot.sim.kin_perception import Perception
from homebot.sim.kin_truth import Truth
from homebot.sim.symbolic import Durations
from homebot.skills.geometry import object_point
from homebot.skills.motion import Motion
from homebot.world.model import Object, Pose, World

__all__ = ["KinematicBackend", "Handler"]

Handler = Callable[..., Outcome]
"""An action's handler: called with the action's arguments and ``context=``."""


class KinematicBackend:
    """Executes ground actions with a simulated 2D body, laser and camera.

    Args:
        world: the world's truth at the start.
        seed: seeds the one generator everything random draws from.
        faults: injected failures, misses and door events.
        durations: fixed times of what is not simulated (opening a door, an injected
            failure); every other action takes the time its motions take.
        spec: the robot.
        nav: navigation behaviour (control rate, tolerances, blocked time).

    Attributes:
        handlers: action name → its handler (what this body can do).
    """

    name = "kinematic"
    body: KinematicBody
    camera: Camera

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
        self._start(world, seed, faults, durations, spec)
        body = KinematicBody(world, self.rng, spec=spec, config=nav)
        self._compose(body, geometric_camera)

    def _start(
        self,
        world: World,
        seed: int,
        faults: Faults | None,
        durations: Durations | None,
        spec: KejiaSpec,
    ) -> None:
        """What comes before the body: the truth, the generator, the faults, the upper body."""
        self.state = Truth(world)
        self.rng = np.random.default_rng(seed)
        self.faults = faults or Faults()
        self.durations = durations or Durations()
        self.spec = spec
        self.upper = UpperBody.rest(spec)
        self.last_nav: NavResult | None = None

    def _compose(self, body: KinematicBody, camera: Camera) -> None:
        """The parts on ``body``, looking with ``camera``; the world's events scheduled."""
        self.body = body
        self.camera = camera
        self.base = BaseMotion(body, self.spec, self.state)
        self.perception = Perception(self, body, self.state)
        self.actions = BodyActions(self, body, self.state, self.base, self.perception)
        a, p = self.actions, self.perception
        self.handlers: dict[str, Handler] = {
            "moveIn": a.move_in,
            "moveTo": a.move_to,
            "open": a.open,
            "findObj": p.find_obj,
            "findPerson": p.find_person,
            "pickup": a.pickup,
            "putdown": a.putdown,
            "give": a.give,
        }
        schedule_events(body, self.faults, self._door_action, self._person_action)

    # ---- Backend protocol ------------------------------------------------------------
    @property
    def time(self) -> float:
        """Simulated seconds since the start (the body's clock)."""
        return self.body.t

    @property
    def truth(self) -> World:
        """The world as it is now (objects held are not on any location)."""
        return self.state.world

    def snapshot(self) -> dict[str, Any]:
        """Room, position, what it is near, holders; the body's pose, speeds and laser."""
        snap = self.state.snapshot()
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
        return name in self.handlers

    def execute(self, action: GroundAction, context: ActionContext) -> Outcome:
        """Run one action; navigation advances the clock tick by tick, others by their time."""
        self.body.run_due_events()
        handler = self.handlers.get(action.name)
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
        self.state.t = self.body.t
        return out

    # ---- the truth, as the symbolic backend names it ------------------------------------
    @property
    def _world(self) -> World:
        return self.state.world

    @_world.setter
    def _world(self, world: World) -> None:
        self.state.world = world

    @property
    def holders(self) -> dict[str, str]:
        """Object → ``"robot"`` or the person who holds it."""
        return self.state.holders

    @property
    def _held_objects(self) -> dict[str, Object]:
        return self.state.held

    @property
    def room(self) -> str:
        """The room the robot is in."""
        return self.state.room

    @room.setter
    def room(self, room: str) -> None:
        self.state.room = room

    @property
    def near(self) -> str:
        """What the robot stands near (``""``: nothing)."""
        return self.state.near

    @near.setter
    def near(self, near: str) -> None:
        self.state.near = near

    @property
    def pos(self) -> tuple[float, float]:
        """The robot's position after the last motion."""
        return self.state.pos

    @pos.setter
    def pos(self, pos: tuple[float, float]) -> None:
        self.state.pos = pos

    @property
    def distance(self) -> float:
        """Metres driven."""
        return self.state.distance

    @property
    def trajectory(self) -> list[tuple[float, float, float, float]]:
        """``(t, x, y, yaw)`` of every pose the base passed."""
        return self.base.trajectory

    # ---- the world changing (hooks a body with more to move extends) --------------------
    def _door_action(self, ev: DoorEvent) -> EventAction:
        return door_action(self.state, ev)

    def _person_action(self, mv: PersonMove) -> EventAction:
        return person_action(self.state, mv)

    def world_now(self) -> World:
        """The truth with the people where the body has them (they may have moved)."""
        return self.perception.world_now()

    # ---- the Rig the skills drive ------------------------------------------------------
    @property
    def pose(self) -> Pose:
        """The base pose."""
        return self.body.pose

    @property
    def miss_prob(self) -> float:
        """The camera's miss probability (from the faults)."""
        return self.faults.miss_prob

    def _motion(self) -> Motion:
        """A new timed motion of the upper body, starting now."""
        return Motion(self.upper, t0=self.body.t, spec=self.spec)

    def advance_to(self, t: float, trajectory: JointTrajectory | None = None) -> None:
        """Run the body's clock up to ``t`` (a timed joint motion), with due door events.

        A kinematic body needs only the time: ``trajectory`` is not read.
        """
        self.base.advance_to(t, trajectory)

    def translate(self, distance: float, speed: float | None = None) -> str:
        """Drive straight by ``distance``, stopping before a collision (see BaseMotion)."""
        return self.base.translate(distance, speed)

    def turn(self, angle: float) -> str:
        """Turn in place by ``angle`` (rad), unless the footprint would hit something."""
        return self.base.turn(angle)

    def go_to(self, goal: Pose) -> NavResult:
        """Navigate with the body (Dijkstra + DWA), keeping the trajectory and odometer."""
        return self.base.go_to(goal)

    def free_to_stand(self, pose: Pose) -> bool:
        """Whether ``pose`` is navigable (not in the costmap's lethal zone) and collision-free."""
        return self.base.free_to_stand(pose)

    def forward_room(self, gap: float, limit: float = 0.6) -> float:
        """Metres the base can drive ahead and stay ``gap`` clear of walls, furniture, people."""
        return self.base.forward_room(gap, limit)

    def _hits(self, poses: list[Pose], shifts: np.ndarray) -> np.ndarray:
        return self.base.hits(poses, shifts)

    def _first_collision(self, p0: Pose, shifts: np.ndarray) -> int:
        return self.base.first_collision(p0, shifts)

    def _sync_pose(self) -> None:
        self.base.sync_pose()

    def held_object(self, name: str) -> Object:
        """The held object ``name``."""
        return self.state.held[name]

    def attach(self, name: str) -> None:
        """``name`` leaves its location and is fixed to the hand."""
        self.state.attach(name)

    def place(self, name: str, location: str, offset: tuple[float, float]) -> None:
        """The held ``name`` stands on ``location`` at ``offset`` (where the hand let go)."""
        self.state.place(name, location, offset)

    def hand_to(self, name: str, person: str) -> None:
        """``person`` now holds ``name``."""
        self.state.hand_to(name, person)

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
            o = self.state.world.object(name)
        except Exception:  # noqa: BLE001 - an unknown name is no pose, not an error
            return None
        return object_point(self.state.world, o)
