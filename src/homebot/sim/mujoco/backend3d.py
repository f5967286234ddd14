"""The MuJoCo backend: the kinematic backend's actions, carried out in physics.

:class:`MujocoBackend` keeps what the kinematic backend decides — which
action, which standoff, which skill, which observation to report — and
replaces how the robot moves and senses:

* navigation is :class:`~homebot.sim.mujoco.body3d.MujocoBody`'s loop: the
  Dijkstra + DWA commands drive the wheel actuators, the ray-cast laser
  watches for closed doors and people;
* the skills (:mod:`homebot.skills.manipulate`) run unchanged on this
  backend as their :class:`~homebot.body.rig.Rig`: base translations and
  turns drive the wheels (a velocity profile within the base's limits,
  stopped by contact), timed joint trajectories become position targets of
  the elevator, neck, arm and finger actuators;
* the grasp is a weld of the object to the hand, made when the fingers have
  closed on it (``grasp="weld"``, the paper's gripper plugin); with
  ``grasp="contact"`` no weld is made and the fingers' friction must hold it;
  a put-down object is released and comes to rest where physics puts it (its
  location and offset in the truth are read back from the simulation), a
  handed-over object is welded to the person;
* looking renders the camera (:class:`~homebot.sim.mujoco.camera3d.Camera3D`)
  and detects from the frame, never from the truth.

The world's truth (``truth``) follows the simulation: doors as the faults
set them, objects where they rest, people where they walked.
"""

from __future__ import annotations

import math
from dataclasses import replace
from typing import Any

import numpy as np

from homebot.knowledge.observations import ObjectHeld
from homebot.outcome import Outcome, Status
from homebot.planning.plan import GroundAction
from homebot.robot.joints import JointTrajectory
from homebot.robot.spec import DEFAULT_SPEC, KejiaSpec
from homebot.sim.backend import ActionContext
from homebot.sim.body import NavConfig
from homebot.sim.faults import Faults, PersonMove, apply_person_moves
from homebot.sim.kinematic import KinematicBackend
from homebot.sim.mujoco.body3d import JOINT_TICK, MujocoBody
from homebot.sim.mujoco.camera3d import Camera3D
from homebot.sim.mujoco.plant import Plant
from homebot.sim.mujoco.scene import build_scene
from homebot.sim.symbolic import Durations
from homebot.skills.motion import Motion
from homebot.skills.reach import APPROACH_SPEED
from homebot.world.model import Object, Pose, World

__all__ = ["MujocoBackend", "GRASPS"]

GRASPS = ("weld", "contact")
"""How a grasp holds: a weld made when the fingers close, or the fingers' contact only."""

_IN_HAND = 0.06
"""A grasp welds the object only when its centre is this close (m) to the gripper centre."""
_HELD = 0.08
"""After a pickup the object must be this close (m) to the gripper centre, or it slipped."""
_SQUEEZE = 0.02
"""A contact grasp drives the fingers this far (m, in all) past the object's width."""


class MujocoBackend(KinematicBackend):
    """Executes ground actions with Kejia in a MuJoCo home.

    Args:
        world: the world's truth at the start.
        seed: seeds the one generator everything random draws from.
        faults: injected failures, misses and door events.
        durations: fixed times of what is not simulated (opening a door, an injected failure).
        spec: the robot.
        nav: navigation behaviour.
        grasp: ``"weld"`` or ``"contact"`` (see the module docstring).
        rgb: render the colour image at every look too (pictures of what the robot saw).
        record_every: keep the physics state every this many sim seconds for a video
            (``0``: keep none; a kept state is a copy of ``qpos``).
    """

    name = "mujoco"
    body: MujocoBody
    camera: Camera3D

    def __init__(
        self,
        world: World,
        *,
        seed: int = 0,
        faults: Faults | None = None,
        durations: Durations | None = None,
        spec: KejiaSpec = DEFAULT_SPEC,
        nav: NavConfig | None = None,
        grasp: str = "weld",
        rgb: bool = False,
        record_every: float = 0.25,
    ) -> None:
        if grasp not in GRASPS:
            from homebot.errors import UnknownNameError

            raise UnknownNameError("grasp", "grasp mode", grasp, GRASPS)
        self._start(world, seed, faults, durations, spec)
        self.grasp = grasp
        self.scene = build_scene(world, spec)
        self.plant = Plant(
            self.scene, self.upper.positions(), {d.name: d.state for d in world.doors}
        )
        body = MujocoBody(world, self.rng, self.plant, spec=spec, config=nav)
        self._compose(body, Camera3D(self.plant, spec, rgb=rgb))
        self.handlers["pickup"] = self._pickup_in_physics
        self._motion_open: Motion | None = None
        self.missed_grasps: list[str] = []
        """Objects the gripper closed beside (no weld was made)."""
        self.plant.record_every = float(record_every)
        self.body.catch_up()

    # ---- Backend protocol --------------------------------------------------------------
    def execute(self, action: GroundAction, context: ActionContext) -> Outcome:
        """Run one action; the physics runs through it (joint motions follow their trajectory)."""
        self._motion_open = None
        out = super().execute(action, context)
        traj = self._motion_open.trajectory if self._motion_open is not None else None
        self.body.catch_up(traj)
        self._motion_open = None
        return out

    def snapshot(self) -> dict[str, Any]:
        """The kinematic snapshot plus odometry, physics figures and where objects rest."""
        snap = super().snapshot()
        dr = self.body.dead_reckoning
        snap["odometry_pose"] = [round(dr.x, 4), round(dr.y, 4), round(dr.yaw, 4)]
        snap["physics"] = {
            "steps": self.plant.steps,
            "frames_rendered": self.camera.frames,
        }
        return snap

    def place_robot(self, pose: Pose, room: str, near: str = "") -> None:
        """Stand the robot at ``pose`` in ``room`` (near ``near``), at rest: a scenario's start."""
        self.plant.set_base(pose)
        self.body.pose = pose
        self.body.read_physics()
        self.body.v = self.body.w = 0.0
        self.room, self.near = room, near
        self.pos = (pose.x, pose.y)

    # ---- the world changing ------------------------------------------------------------
    def _person_action(self, mv: PersonMove) -> Any:
        def act(body: Any) -> None:
            self._world = apply_person_moves(self._world, (mv,))
            body.set_person(mv.person, mv.pose.x, mv.pose.y)
            self.plant.set_person(mv.person, mv.pose.x, mv.pose.y, mv.pose.yaw)
            self.plant.forward()

        return act

    def _motion(self) -> Motion:
        m = Motion(self.upper, t0=self.body.t, spec=self.spec)
        self._motion_open = m
        return m

    def _pickup_in_physics(
        self, obj: str, loc: str, gripper: str, *, context: ActionContext
    ) -> Outcome:
        """The pickup skill, then the physics' verdict: is the object really in the hand?"""
        out = self.actions.pickup(obj, loc, gripper, context=context)
        real = context.resolve(obj)
        if out.status is not Status.SUCCESS:
            return out
        self.body.catch_up()
        if math.dist(self.plant.object_position(real), self.plant.gripper_point()) <= _HELD:
            return out
        # it slipped (or the fingers closed beside it): it stays where physics left it
        self.plant.release(real)
        self.plant.squeeze = 0.0
        o = self._held_objects.pop(real)
        del self.holders[real]
        x, y, _ = self.plant.object_position(real)
        where = self.resting_on(real) or o.location
        cx, cy = self._world.location(where).rect.center
        back = replace(o, location=where, offset=(x - cx, y - cy))
        self._world = replace(self._world, objects=self._world.objects + (back,))
        return Outcome(
            Status.EXECUTION_FAILED,
            f"grasp failed: {real} is not in the gripper after the pickup",
            tuple(o2 for o2 in out.observations if not isinstance(o2, ObjectHeld)),
            out.duration,
            out.details,
        )

    # ---- the Rig -------------------------------------------------------------------------
    def advance_to(self, t: float, trajectory: JointTrajectory | None = None) -> None:
        """Run clock and physics up to ``t``, the joints following ``trajectory``."""
        if t > self.body.t:
            self.body.clock.advance(t - self.body.t)
            self.body.catch_up(trajectory)
            self.body.run_due_events()

    def _drive_profile(self, target: float, top: float, turning: bool) -> str:
        """Drive straight (or turn) by ``target`` metres (radians) on the wheels.

        A trapezoidal speed profile within the base's limits, braking into the
        target; stops early on a contact with anything but the floor (and a
        grasped object). Returns ``""`` or why it stopped short.
        """
        body, p = self.body, self.plant
        base = self.spec.base
        acc = base.max_angular_accel if turning else base.max_linear_accel
        p0 = p.base_pose()
        sign = 1.0 if target >= 0 else -1.0
        goal = abs(target)
        dt = JOINT_TICK
        steps = p.steps_for(dt)
        speed = 0.0
        t_end = body.clock.t + 4.0 * goal / max(top, 1e-3) + 3.0
        why = ""
        while body.clock.t < t_end:
            now = p.base_pose()
            if turning:
                d = math.atan2(math.sin(now.yaw - p0.yaw), math.cos(now.yaw - p0.yaw))
                done = d * sign
            else:
                done = (
                    (now.x - p0.x) * math.cos(p0.yaw) + (now.y - p0.y) * math.sin(p0.yaw)
                ) * sign
            left = goal - done
            if left <= (0.01 if turning else 0.003):
                break
            want = min(top, math.sqrt(2.0 * acc * left), speed + acc * dt)
            speed = max(want, 0.02)
            if turning:
                p.drive(0.0, sign * speed)
            else:
                p.drive(sign * speed, 0.0)
            p.step(steps)
            body.clock.advance(steps * p.model.opt.timestep)
            hits = [h for h in p.robot_contacts() if not h.startswith("obj:")]
            if hits:
                why = f"stopped after {abs(done):.2f} of {goal:.2f}: touched {hits[0]}"
                break
        p.drive(0.0, 0.0)
        p.step(p.steps_for(0.2))
        body.clock.advance(p.steps_for(0.2) * p.model.opt.timestep)
        body.read_physics()
        body.run_due_events()
        self._sync_pose()
        return why

    def translate(self, distance: float, speed: float | None = None) -> str:
        """Drive straight by ``distance`` on the wheels, stopping before a collision.

        The footprint is checked against the map first (as the kinematic body does),
        so the base is never driven into furniture it knows; physics stops it at
        anything else it touches.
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
        top = self.spec.base.max_linear_speed * (1.0 if distance >= 0 else 0.5)
        v = min(APPROACH_SPEED if speed is None else max(float(speed), 1e-3), top)
        if abs(done) > 1e-4:
            why = self._drive_profile(done, v, False) or why
        return why

    def turn(self, angle: float) -> str:
        """Turn in place by ``angle`` on the wheels, unless the footprint would hit something."""
        if not math.isfinite(angle):
            return f"bad turn {angle}"
        p0 = self.body.pose
        sweep = [Pose(p0.x, p0.y, p0.yaw + angle * k / 8) for k in range(1, 9)]
        if self._hits(sweep, np.zeros(1)).any():
            return "no room to turn"
        return self._drive_profile(angle, 0.8 * self.spec.base.max_angular_speed, True)

    def held_object(self, name: str) -> Object:
        """The held object ``name``."""
        return self._held_objects[name]

    def attach(self, name: str) -> None:
        """The fingers have closed on ``name``: weld it to the hand (or rely on contact)."""
        self.body.catch_up()
        super().attach(name)
        x, y, z = self.plant.object_position(name)
        gx, gy, gz = self.plant.gripper_point()
        if math.dist((x, y, z), (gx, gy, gz)) > _IN_HAND:
            self.missed_grasps.append(name)  # the fingers closed beside it: nothing holds it
        elif self.grasp == "weld":
            self.plant.weld(name, "robot")
        else:  # contact only: the fingers squeeze it and friction must hold it
            self.plant.squeeze = _SQUEEZE
            self.plant.set_joints({"gripper": self.upper.gripper.opening})

    def place(self, name: str, location: str, offset: tuple[float, float]) -> None:
        """Let go of ``name`` over ``location``: the weld is undone where the hand is, and
        the truth records where it stands in the simulation (it settles as the arm
        retracts)."""
        self.body.catch_up()
        self.plant.release(name)
        self.plant.squeeze = 0.0
        x, y, _ = self.plant.object_position(name)
        loc = self._world.location(location)
        cx, cy = loc.rect.center
        super().place(name, location, (x - cx, y - cy))

    def hand_to(self, name: str, person: str) -> None:
        """``person`` takes ``name``: it is welded to them where the hand released it."""
        self.body.catch_up()
        super().hand_to(name, person)
        self.plant.weld(name, person)
        self.plant.squeeze = 0.0

    def object_pose(self, name: str) -> tuple[float, float, float] | None:
        """Where object ``name`` is in the simulation (``None`` for an unknown name)."""
        if name not in self.scene.objects:
            return None
        return self.plant.object_position(name)

    def resting_on(self, name: str) -> str:
        """The location whose top object ``name`` rests on now (``""``: none)."""
        x, y, z = self.plant.object_position(name)
        o = self.scene.world.object(name)
        for loc in self._world.locations:
            if loc.rect.contains(x, y) and abs(z - (loc.height + o.size[2] / 2.0)) < 0.03:
                return loc.name
        return ""

    # ---- pictures --------------------------------------------------------------------------
    def render_views(self, path: Any) -> None:
        """Save a 3D picture: a view from behind the robot beside what its camera saw last."""
        from homebot.sim.mujoco.views import save_views

        save_views(self, path)

    def render_video(self, path: Any) -> None:
        """Save a video of the run (the kept states, seen from behind the robot)."""
        from homebot.sim.mujoco.views import save_video

        save_video(self, path)

    def world_after(self) -> World:
        """The truth now, with each object's offset as it rests in the simulation."""
        w = self._world
        objs = []
        for o in w.objects:
            x, y, _ = self.plant.object_position(o.name)
            cx, cy = w.location(o.location).rect.center
            objs.append(replace(o, offset=(x - cx, y - cy)))
        return replace(w, objects=tuple(objs))
