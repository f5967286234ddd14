"""The navigation body in physics: the same Dijkstra + DWA, driving wheel actuators.

:class:`MujocoBody` is a :class:`~homebot.sim.body.KinematicBody` whose motion
comes from MuJoCo. Its control loop (:class:`PhysicalDriveLoop`) is the
kinematic body's Python loop — global plan, laser marks, doors seen closed,
DWA, re-plans, stall and blocked bookkeeping — except for the one step that
moves the robot: the tick's ``(v, w)`` becomes the two wheels' speeds, the
physics runs for the tick, and the pose is read back from the simulation. A
collision is a contact of the robot's links with a wall, a door leaf, a piece
of furniture or a person, and it stops the robot physically.

The laser is :class:`~homebot.sim.mujoco.laser3d.Laser3D` (rays in the scene)
and every beam is cast each tick (which beams matter is not known without the
truth). Odometry integrates the wheel joints: :attr:`MujocoBody.odometer` is
the wheels' travelled distance and :attr:`MujocoBody.dead_reckoning` the pose
they imply, which drifts from the true pose when the wheels slip. The
navigator localises on the true pose, as the real robot's AMCL does on its
map (the paper's navigation stack).
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from homebot.body.result import NavResult
from homebot.nav.drive import DriveLoop
from homebot.outcome import Status
from homebot.robot.joints import JointTrajectory
from homebot.robot.spec import DEFAULT_SPEC, KejiaSpec
from homebot.sim.body import PERSON_RADIUS, KinematicBody, NavConfig
from homebot.sim.laser import LaserScan
from homebot.sim.mujoco.laser3d import Laser3D
from homebot.sim.mujoco.plant import Plant
from homebot.world.model import DoorState, Pose, World

__all__ = ["MujocoBody", "PhysicalDriveLoop", "JOINT_TICK"]

_RAMP = 4
"""Sub-steps of a control tick over which the wheel command ramps to the new one."""

JOINT_TICK = 0.02
"""Seconds between joint targets sent to the position actuators (50 Hz, as ros_control)."""


class MujocoBody(KinematicBody):
    """The robot base in a running :class:`Plant`.

    Args:
        world: the world's truth at the start.
        rng: the seeded generator for sensor noise.
        plant: the physics.
        spec: the robot.
        config: navigation behaviour (the control loop always runs in Python here).
    """

    def __init__(
        self,
        world: World,
        rng: np.random.Generator,
        plant: Plant,
        *,
        spec: KejiaSpec = DEFAULT_SPEC,
        config: NavConfig | None = None,
    ) -> None:
        config = replace(config or NavConfig(), compiled=False)
        super().__init__(world, rng, spec=spec, config=config)
        self.plant = plant
        self.laser = Laser3D(spec.laser, self.truth_grid, plant)
        self.dead_reckoning = world.robot_pose
        self._read_at = plant.t
        self.measured = (0.0, 0.0)
        """The base's measured forward speed and yaw rate over the last tick."""
        self._all_beams = np.arange(spec.laser.beams, dtype=np.intp)

    # ---- physics in step with the clock ----------------------------------------------
    def catch_up(self, trajectory: JointTrajectory | None = None) -> None:
        """Run the physics up to the clock, the joints following ``trajectory`` if given."""
        p = self.plant
        n = p.steps_for(self.clock.t - p.t)
        if n <= 0:
            return
        p.drive(0.0, 0.0)
        if trajectory is None:
            p.step(n)
        else:
            chunk = max(1, p.steps_for(JOINT_TICK))
            done = 0
            while done < n:
                k = min(chunk, n - done)
                tq = min(p.t + k * p.model.opt.timestep, trajectory.end_time)
                p.set_joints(trajectory.at(max(tq, trajectory.start_time)))
                p.step(k)
                done += k
        self.read_physics()

    def read_physics(self) -> None:
        """Take the pose, speeds and odometry from the simulation."""
        p = self.plant
        before, t0 = self.pose, self._read_at
        self.pose = p.base_pose()
        self._read_at = p.t
        if p.t - t0 > 1e-9:  # the tick's mean twist (the instantaneous one chatters on contacts)
            dt = p.t - t0
            dx, dy = self.pose.x - before.x, self.pose.y - before.y
            dyaw = math.atan2(
                math.sin(self.pose.yaw - before.yaw), math.cos(self.pose.yaw - before.yaw)
            )
            self.v = (dx * math.cos(before.yaw) + dy * math.sin(before.yaw)) / dt
            self.w = dyaw / dt
        dist, turn = p.odometry_step()
        self.odometer += abs(dist)
        dr = self.dead_reckoning
        mid = dr.yaw + turn / 2.0
        yaw = math.atan2(math.sin(dr.yaw + turn), math.cos(dr.yaw + turn))
        self.dead_reckoning = Pose(dr.x + dist * math.cos(mid), dr.y + dist * math.sin(mid), yaw)

    # ---- the world changing -----------------------------------------------------------
    def set_door(self, name: str, state: DoorState) -> None:
        """Swing a door's leaf (and keep the truth grid for the skills' clearance checks)."""
        super().set_door(name, state)
        self.plant.set_door(name, state)

    def set_person(self, name: str, x: float, y: float, radius: float = PERSON_RADIUS) -> None:
        """Put a person at ``(x, y)``: their capsule moves there, facing the robot."""
        super().set_person(name, x, y, radius)
        if name in self.plant.scene.people:
            yaw = math.atan2(self.pose.y - y, self.pose.x - x)
            self.plant.set_person(name, x, y, yaw)
            self.plant.forward()

    # ---- sensing ------------------------------------------------------------------------
    def scan(self) -> LaserScan:
        """Cast a full scan in the scene now."""
        s = self.laser.scan(self.pose, self.clock.t, self.rng)
        self.last_scan = s
        return s

    def _beams_that_matter(self, lp: Pose) -> np.ndarray:
        """Every beam: which ones could see something new is not known without the truth."""
        return self._all_beams

    # ---- navigation -----------------------------------------------------------------------
    def go_to(
        self,
        goal: Pose,
        *,
        tolerance: float | None = None,
        yaw_tolerance: float | None = None,
        timeout: float | None = None,
        local: float | None = None,
    ) -> NavResult:
        """Drive to ``goal``: Dijkstra + DWA, each tick's command through the wheels."""
        self.catch_up()
        return PhysicalDriveLoop(self, goal, tolerance, yaw_tolerance, timeout, local).run()


class PhysicalDriveLoop(DriveLoop):
    """The drive loop of a :class:`MujocoBody`: each command drives the wheel actuators."""

    b: MujocoBody

    def advance(self, v: float, w: float, dt: float) -> NavResult | None:
        """Command the wheels, run the physics for one tick, read the pose back."""
        b = self.b
        p = b.plant
        # the wheels' controller ramps to the new command within the tick (a velocity
        # smoother: a step in wheel speed would make the base skid)
        n = p.steps_for(dt)
        v0, w0 = b.v, b.w
        for k in range(1, _RAMP + 1):
            f = k / _RAMP
            p.drive(v0 + f * (v - v0), w0 + f * (w - w0))
            p.step(n * k // _RAMP - n * (k - 1) // _RAMP)
        b.clock.tick()
        b.read_physics()
        # the controller's state is the command it sent (as move_base's velocity smoother
        # keeps it); the measured twist is kept beside it
        b.measured = (b.v, b.w)
        b.v, b.w = v, w
        self.traj.append(self._sample())
        hits = [h for h in p.robot_contacts() if not h.startswith("obj:")]
        if hits:
            p.drive(0.0, 0.0)
            return self._end(
                Status.EXECUTION_FAILED, f"collision with {hits[0]} ({p.last_contact[0]})"
            )
        return None

    def _end(self, status: Status, reason: str = "", door: str = "") -> NavResult:
        self.b.plant.drive(0.0, 0.0)
        return super()._end(status, reason, door)
