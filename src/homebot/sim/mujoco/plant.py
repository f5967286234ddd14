"""The compiled home stepped in time: commands in, the robot's and the objects' state out.

A :class:`Plant` owns one ``MjData`` of a :class:`~homebot.sim.mujoco.scene.Scene`
and is the only thing that steps it. What the controllers give it is what the
robot's drivers take: wheel speeds (from a ``(v, w)`` command through the
differential-drive kinematics), joint position targets (the timed joint
trajectories of the skills), a gripper opening. What it gives back is the
true base pose and twist (from the free joint), the wheel angles (odometry),
contacts, and where every object is. Resting bodies sleep (MuJoCo's island
sleeping), so a home full of objects costs little while nothing touches them.
"""

from __future__ import annotations

import math
import time
from typing import Any

import numpy as np

from homebot.sim.mujoco.mj import mujoco_module
from homebot.sim.mujoco.scene import (
    FINGER_JOINTS,
    GROUP_HOME,
    POSITION_JOINTS,
    WHEEL_JOINTS,
    Scene,
    door_angle,
)
from homebot.world.model import DoorState, Pose

__all__ = ["Plant", "quat_yaw"]

# the skills' joint names (homebot.robot.joints) → the URDF's
_SKILL_TO_URDF = {
    "elevator": "elevator_joint",
    "neck_pan": "neck_pan_joint",
    "neck_tilt": "neck_tilt_joint",
}


def quat_yaw(q: np.ndarray) -> float:
    """The heading of a ``(w, x, y, z)`` quaternion."""
    w, x, y, z = (float(v) for v in q)
    return math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))


class Plant:
    """One running simulation of a scene.

    Args:
        scene: the compiled home and robot.
        upper: initial position of every position-controlled joint (skill names).
        doors: initial door states by name.
    """

    def __init__(self, scene: Scene, upper: dict[str, float], doors: dict[str, DoorState]) -> None:
        mj = mujoco_module()
        self.mj = mj
        self.scene = scene
        m = scene.model
        m.opt.enableflags |= mj.mjtEnableBit.mjENBL_SLEEP
        self.model = m
        self.data: Any = mj.MjData(m)
        self.steps = 0
        """Physics steps taken."""
        self.step_seconds = 0.0
        """Process time spent stepping (for the benchmark)."""
        self.squeeze = 0.0
        """Metres the fingers are driven past a gripper opening (a contact grasp's grip)."""
        self.record_every = 0.25
        """Keep the state every this many seconds (for a video; 0: never)."""
        self.recorded: list[tuple[float, np.ndarray, np.ndarray, np.ndarray]] = []
        """Kept states ``(t, qpos, mocap_pos, mocap_quat)``."""
        d = self.data
        self._base_q = scene.joint_qpos("base_free")
        self._base_v = scene.joint_dof("base_free")
        self._wheel_q = [scene.joint_qpos(j) for j in WHEEL_JOINTS]
        self._wheel_a = [scene.actuator(j) for j in WHEEL_JOINTS]
        self._pos_q = {j: scene.joint_qpos(j) for j in (*POSITION_JOINTS, *FINGER_JOINTS)}
        self._pos_a = {j: scene.actuator(j) for j in (*POSITION_JOINTS, *FINGER_JOINTS)}
        self.base_body = scene.body("base_link")
        self.hand_body = scene.body("hand_link")
        self.gripper_site = int(mj.mj_name2id(m, mj.mjtObj.mjOBJ_SITE, "gripper"))
        self.robot_geoms = np.flatnonzero(m.geom_group == 1)
        self.last_contact = ("", "")
        """The robot's link and what it last touched (for messages)."""
        self._robot_geom_set = {int(g) for g in self.robot_geoms}
        for name, state in doors.items():
            self.set_door(name, state, snap=True)
        self.set_joints(upper, snap=True)
        mj.mj_forward(m, d)
        self.wheel_angles = self.read_wheels()

    # ---- stepping --------------------------------------------------------------
    @property
    def t(self) -> float:
        """Physics time (s)."""
        return float(self.data.time)

    def step(self, n: int) -> None:
        """Advance ``n`` physics steps (keeping a state every :attr:`record_every` seconds)."""
        if n <= 0:
            return
        t0 = time.process_time()
        if self.record_every <= 0.0:
            self.mj.mj_step(self.model, self.data, n)
        else:
            chunk = max(1, self.steps_for(self.record_every))
            done = 0
            while done < n:
                k = min(chunk, n - done)
                self.mj.mj_step(self.model, self.data, k)
                done += k
                self._record()
        self.step_seconds += time.process_time() - t0
        self.steps += n

    def _record(self) -> None:
        t = float(self.data.time)
        if self.recorded and t - self.recorded[-1][0] < self.record_every - 1e-9:
            return
        d = self.data
        self.recorded.append((t, d.qpos.copy(), d.mocap_pos.copy(), d.mocap_quat.copy()))

    def restore(self, state: tuple[float, np.ndarray, np.ndarray, np.ndarray]) -> None:
        """Put the scene in a kept state (for pictures; the run is over)."""
        _, qpos, mpos, mquat = state
        self.data.qpos[:] = qpos
        self.data.mocap_pos[:] = mpos
        self.data.mocap_quat[:] = mquat
        self.mj.mj_forward(self.model, self.data)

    def steps_for(self, seconds: float) -> int:
        """The number of physics steps in ``seconds``."""
        return max(0, round(seconds / float(self.model.opt.timestep)))

    # ---- the base ----------------------------------------------------------------
    def base_pose(self) -> Pose:
        """The true base pose (from the free joint)."""
        q = self.data.qpos
        a = self._base_q
        return Pose(float(q[a]), float(q[a + 1]), quat_yaw(q[a + 3 : a + 7]))

    def set_base(self, pose: Pose) -> None:
        """Put the base at ``pose`` at rest (the start of a scenario)."""
        q, a = self.data.qpos, self._base_q
        q[a : a + 3] = [pose.x, pose.y, float(q[a + 2])]
        q[a + 3 : a + 7] = [math.cos(pose.yaw / 2.0), 0.0, 0.0, math.sin(pose.yaw / 2.0)]
        self.data.qvel[self._base_v : self._base_v + 6] = 0.0
        self.mj.mj_forward(self.model, self.data)

    def base_twist(self) -> tuple[float, float]:
        """The true forward speed and yaw rate."""
        v = self.data.qvel
        a = self._base_v
        yaw = self.base_pose().yaw
        return (
            float(v[a] * math.cos(yaw) + v[a + 1] * math.sin(yaw)),
            float(v[a + 5]),
        )

    def drive(self, v: float, w: float) -> None:
        """Command the wheels' velocity actuators for forward speed ``v`` and yaw rate ``w``."""
        base = self.scene.spec.base
        r, half = base.wheel_radius, base.wheel_separation / 2.0
        self.data.ctrl[self._wheel_a[0]] = (v - w * half) / r
        self.data.ctrl[self._wheel_a[1]] = (v + w * half) / r

    def read_wheels(self) -> tuple[float, float]:
        """The wheel joint angles (rad)."""
        q = self.data.qpos
        return float(q[self._wheel_q[0]]), float(q[self._wheel_q[1]])

    def odometry_step(self) -> tuple[float, float]:
        """Distance and turn (from the wheel joints) since the last call."""
        left, right = self.read_wheels()
        dl = (left - self.wheel_angles[0]) * self.scene.spec.base.wheel_radius
        dr = (right - self.wheel_angles[1]) * self.scene.spec.base.wheel_radius
        self.wheel_angles = (left, right)
        return (dl + dr) / 2.0, (dr - dl) / self.scene.spec.base.wheel_separation

    def robot_contacts(self) -> list[str]:
        """What the robot's links touch now, other than the floor (names of the other geoms)."""
        d = self.data
        hits: list[str] = []
        names = self.scene.geom_names
        for k in range(int(d.ncon)):
            c = d.contact[k]
            g1, g2 = int(c.geom1), int(c.geom2)
            mine1, mine2 = g1 in self._robot_geom_set, g2 in self._robot_geom_set
            if mine1 == mine2:
                continue
            other = g2 if mine1 else g1
            name = names.get(other, "")
            if name == "floor" or self.model.geom_group[other] != GROUP_HOME and not name:
                continue
            if name != "floor":
                mine = int(self.model.geom_bodyid[g1 if mine1 else g2])
                link = self.mj.mj_id2name(self.model, self.mj.mjtObj.mjOBJ_BODY, mine) or ""
                self.last_contact = (link, name)
                hits.append(name)
        return hits

    # ---- the upper body ----------------------------------------------------------
    def set_joints(self, targets: dict[str, float], *, snap: bool = False) -> None:
        """Position targets for joints (skill names or URDF names; the gripper as an opening).

        ``snap`` also puts the joints there at once (the start of a run).
        """
        for name, value in targets.items():
            if name == "gripper":
                half = max(0.0, float(value) - self.squeeze) / 2.0
                for j in FINGER_JOINTS:
                    self.data.ctrl[self._pos_a[j]] = half
                    if snap:
                        self.data.qpos[self._pos_q[j]] = half
                continue
            j = _SKILL_TO_URDF.get(name, name)
            if j not in self._pos_a:
                continue
            self.data.ctrl[self._pos_a[j]] = float(value)
            if snap:
                self.data.qpos[self._pos_q[j]] = float(value)

    def joint(self, name: str) -> float:
        """The position of joint ``name`` (skill or URDF name)."""
        return float(self.data.qpos[self._pos_q[_SKILL_TO_URDF.get(name, name)]])

    def gripper_point(self) -> tuple[float, float, float]:
        """The gripper centre (the paper's point D) in the map frame."""
        p = self.data.site_xpos[self.gripper_site]
        return (float(p[0]), float(p[1]), float(p[2]))

    # ---- doors and people --------------------------------------------------------
    def set_door(self, name: str, state: DoorState, *, snap: bool = False) -> None:
        """Drive a door's leaf shut (closed, locked) or folded open; ``snap``: at once."""
        jid, aid = self.scene.doors[name]
        angle = door_angle(state)
        self.data.ctrl[aid] = angle
        if snap:
            self.data.qpos[self.model.jnt_qposadr[jid]] = angle
            self.data.qvel[self.model.jnt_dofadr[jid]] = 0.0
        else:  # a door swings in a second or so; let it settle before the next look
            self.data.qpos[self.model.jnt_qposadr[jid]] = angle
        self.mj.mj_forward(self.model, self.data)

    def door_angle(self, name: str) -> float:
        """The hinge angle of a door's leaf now."""
        jid, _ = self.scene.doors[name]
        return float(self.data.qpos[self.model.jnt_qposadr[jid]])

    def set_person(self, name: str, x: float, y: float, yaw: float) -> None:
        """Move a person (a mocap body) to ``(x, y)`` facing ``yaw``."""
        k = self.scene.people[name]
        self.data.mocap_pos[k] = [x, y, 0.0]
        self.data.mocap_quat[k] = [math.cos(yaw / 2.0), 0.0, 0.0, math.sin(yaw / 2.0)]

    # ---- objects -----------------------------------------------------------------
    def object_position(self, name: str) -> tuple[float, float, float]:
        """Where object ``name``'s centre is now (map frame)."""
        p = self.data.xpos[self.scene.objects[name]]
        return (float(p[0]), float(p[1]), float(p[2]))

    def object_speed(self, name: str) -> float:
        """Linear speed of object ``name`` (m/s)."""
        bid = self.scene.objects[name]
        jid = int(self.model.body_jntadr[bid])
        a = int(self.model.jnt_dofadr[jid])
        return float(np.linalg.norm(self.data.qvel[a : a + 3]))

    def weld(self, name: str, holder: str) -> None:
        """Fix object ``name`` to ``holder`` (``"robot"``: the hand; or a person) where it is."""
        mj, m, d = self.mj, self.model, self.data
        for (obj, _), eq in self.scene.welds.items():
            if obj == name:
                d.eq_active[eq] = 0
        eq = self.scene.welds[(name, holder)]
        b1 = int(m.eq_obj1id[eq])
        b2 = int(m.eq_obj2id[eq])
        mj.mj_kinematics(m, d)
        r1 = d.xmat[b1].reshape(3, 3)
        rel = r1.T @ (d.xpos[b2] - d.xpos[b1])
        q1inv = np.zeros(4)
        mj.mju_negQuat(q1inv, d.xquat[b1])
        qrel = np.zeros(4)
        mj.mju_mulQuat(qrel, q1inv, d.xquat[b2])
        m.eq_data[eq, 0:3] = 0.0
        m.eq_data[eq, 3:6] = rel
        m.eq_data[eq, 6:10] = qrel
        m.eq_data[eq, 10] = 1.0
        d.eq_active[eq] = 1
        # held by the robot: it no longer collides with the hand holding it
        g = self.scene.object_geoms[name]
        m.geom_contype[g] = 8 if holder == "robot" else 4
        m.geom_conaffinity[g] = 4 if holder == "robot" else 1 | 2 | 4 | 16

    def release(self, name: str) -> None:
        """Let go of object ``name`` (every weld off; it collides with everything again)."""
        for (obj, _), eq in self.scene.welds.items():
            if obj == name:
                self.data.eq_active[eq] = 0
        g = self.scene.object_geoms[name]
        self.model.geom_contype[g] = 4
        self.model.geom_conaffinity[g] = 1 | 2 | 4 | 16

    def holder_of(self, name: str) -> str:
        """Who an object is welded to (``"robot"``, a person) or ``""``."""
        for (obj, holder), eq in self.scene.welds.items():
            if obj == name and self.data.eq_active[eq]:
                return holder
        return ""

    def forward(self) -> None:
        """Recompute positions from the state (after a teleport)."""
        self.mj.mj_forward(self.model, self.data)
