"""The upper body's joints and a recorder of timed basic motions.

The paper builds every action from a few basic motions (3.1): pan/tilt,
base rotation and translation, the elevator, the arm and the gripper. Here
:class:`UpperBody` is the value of every position-controlled joint plus the
gripper (what it holds), and :class:`Motion` strings basic motions together
on the sim clock — each step a :func:`~homebot.robot.joints.plan_motion`
straight line at the joints' speed limits — and keeps a compact record of
the phases and the joint trajectory for the trace.

>>> body = UpperBody.rest()
>>> m = Motion(body, t0=10.0)
>>> m.move("lower", {"elevator": 0.4})
>>> round(m.t, 3), m.body.joints["elevator"]
(11.0, 0.4)
>>> m.record()["phases"][0]
{'phase': 'lower', 't0': 10.0, 't1': 11.0}
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

from homebot.robot.gripper import GripperMotion
from homebot.robot.joints import (
    JointTrajectory,
    joint_limits,
    joint_speeds,
    plan_motion,
    urdf_columns,
)
from homebot.robot.spec import DEFAULT_SPEC, KejiaSpec
from homebot.robot.upper import UpperBody, Vec3

__all__ = ["UpperBody", "Motion", "Vec3"]


@dataclass
class Motion:
    """A sequence of timed basic motions starting at sim time ``t0``.

    Joint steps are planned from where the previous one left the body, so a
    skill writes its motion as waypoints. Base steps (translations, turns)
    are timed by the caller, who moves the base. :meth:`record` is the
    compact JSON the skill puts in ``Outcome.details["motion"]``.
    """

    body: UpperBody
    t0: float = 0.0
    spec: KejiaSpec = DEFAULT_SPEC
    t: float = field(init=False)
    phases: list[dict[str, Any]] = field(default_factory=list, init=False)
    trajectory: JointTrajectory | None = field(default=None, init=False)

    def __post_init__(self) -> None:
        self.t = self.t0

    @property
    def duration(self) -> float:
        """Seconds since ``t0``."""
        return self.t - self.t0

    def _phase(self, name: str, t0: float, **extra: Any) -> None:
        self.phases.append({"phase": name, "t0": round(t0, 3), "t1": round(self.t, 3), **extra})

    def _append(self, traj: JointTrajectory) -> None:
        cur = self.trajectory
        if cur is None:
            self.trajectory = traj
            return
        if traj.start_time > cur.end_time + 1e-12:  # the body stood still in between
            cur = JointTrajectory(
                cur.joints, (*cur.times, traj.start_time), (*cur.positions, cur.positions[-1])
            )
        joined = cur.then(traj)
        keep = [
            k
            for k in range(len(joined.times))
            if k == 0
            or joined.times[k] != joined.times[k - 1]
            or joined.positions[k] != joined.positions[k - 1]
        ]
        self.trajectory = JointTrajectory(
            joined.joints,
            tuple(joined.times[k] for k in keep),
            tuple(joined.positions[k] for k in keep),
        )

    def move(self, phase: str, goal: Mapping[str, float]) -> None:
        """Move the joints of ``goal`` together (synchronised, at their speed limits).

        Raises:
            InputError: a non-finite or out-of-limit goal (a skill checks its
                IK result first, so this means misuse).
        """
        t0 = self.t
        start = self.body.positions()
        todo = {k: float(v) for k, v in goal.items() if not math.isclose(start[k], float(v))}
        if not todo:
            return
        traj = plan_motion(
            start, todo, joint_speeds(self.spec), t0=t0, limits=joint_limits(self.spec)
        )
        self._append(traj)
        self.t = traj.end_time
        self.body = self.body.moved(todo)
        self._phase(phase, t0)

    def grip(self, phase: str, motion: GripperMotion) -> None:
        """Apply a gripper motion (from :mod:`homebot.robot.gripper`) planned at :attr:`t`."""
        t0 = self.t
        traj = motion.trajectory
        if traj.duration > 0.0:
            self._append(traj)
            self.t = t0 + traj.duration
        self.body = UpperBody(self.body.joints, motion.state)
        self._phase(phase, t0, **({"holds": motion.state.attached} if motion.state.holding else {}))

    def wait(self, phase: str, seconds: float, **extra: Any) -> None:
        """Stand still for ``seconds`` (a camera frame, waiting for a person)."""
        t0 = self.t
        self.t += max(0.0, float(seconds))
        self._phase(phase, t0, **extra)

    def base(self, phase: str, seconds: float, **extra: Any) -> None:
        """Record a base motion that took ``seconds`` (the caller moved the base)."""
        self.wait(phase, seconds, **extra)

    def record(self) -> dict[str, Any]:
        """``{"phases": [...], "trajectory": {...}}``: only the joints that moved, rounded."""
        out: dict[str, Any] = {"phases": self.phases}
        traj = self.trajectory
        if traj is not None:
            rows = traj.positions
            moving = [
                j
                for j, name in enumerate(traj.joints)
                if any(abs(r[j] - rows[0][j]) > 1e-9 for r in rows)
            ]
            names, q = urdf_columns(  # the trace speaks the URDF's joint names
                [traj.joints[j] for j in moving], [[r[j] for j in moving] for r in rows]
            )
            out["trajectory"] = {
                "joints": names,
                "t": [round(t, 3) for t in traj.times],
                "q": [[round(v, 4) for v in r] for r in q],
            }
        return out
