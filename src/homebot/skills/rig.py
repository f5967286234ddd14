"""What a skill needs from a simulated robot: its basic motions, sensors and the world.

A backend (the kinematic one) implements :class:`Rig`; the skills in
:mod:`homebot.skills.perceive` and :mod:`homebot.skills.manipulate` are
written against it only, so another body (3D physics) can run them
unchanged. Base motions advance the rig's clock themselves; joint motions
are timed by the skill (:class:`~homebot.skills.motion.Motion`) and the
clock is brought up to date with :meth:`Rig.advance_to`.
"""

from __future__ import annotations

from types import ModuleType
from typing import Any, Protocol

import numpy as np

from homebot.nav.result import NavResult
from homebot.robot.joints import JointTrajectory
from homebot.robot.spec import KejiaSpec
from homebot.skills.motion import UpperBody
from homebot.world.model import Object, Pose, World

__all__ = ["Rig", "camera_of"]


class Rig(Protocol):
    """A robot body the skills can drive.

    Attributes:
        spec: the robot.
        rng: the seeded generator for sensor misses.
        upper: the upper body's joints and gripper (the skills update it).
    """

    spec: KejiaSpec
    rng: np.random.Generator
    upper: UpperBody

    @property
    def pose(self) -> Pose:
        """The base pose in the map frame."""
        ...

    @property
    def time(self) -> float:
        """Simulated seconds."""
        ...

    @property
    def miss_prob(self) -> float:
        """Probability that the camera misses something it could see."""
        ...

    def world_now(self) -> World:
        """The truth as the sensors see it now (people where they are)."""
        ...

    def advance_to(self, t: float, trajectory: JointTrajectory | None = None) -> None:
        """Run the clock up to ``t`` (the end of a timed joint motion), with due events.

        ``trajectory`` is the skill's joint trajectory so far: a body with
        actuators follows it (a kinematic body needs only the time).
        """
        ...

    def translate(self, distance: float, speed: float | None = None) -> str:
        """Drive straight along the heading (negative = back); ``""`` or why it stopped short.

        ``speed`` (m/s) defaults to the slow approach speed near furniture.
        """
        ...

    def turn(self, angle: float) -> str:
        """Turn in place by ``angle`` radians; ``""`` or why it could not."""
        ...

    def go_to(self, goal: Pose) -> NavResult:
        """Navigate to ``goal`` (Dijkstra + DWA)."""
        ...

    def free_to_stand(self, pose: Pose) -> bool:
        """Whether the base may stand at ``pose`` (navigable and collision-free)."""
        ...

    def forward_room(self, gap: float, limit: float = 0.6) -> float:
        """How far the base can drive forward before coming within ``gap`` of anything."""
        ...

    def held_object(self, name: str) -> Object:
        """The object ``name`` that the gripper holds (its size and category)."""
        ...

    def attach(self, name: str) -> None:
        """Object ``name`` is now fixed to the hand (it leaves its location)."""
        ...

    def place(self, name: str, location: str, offset: tuple[float, float]) -> None:
        """The held object ``name`` now stands on ``location`` at ``offset`` from its centre."""
        ...

    def hand_to(self, name: str, person: str) -> None:
        """The held object ``name`` is now held by ``person``."""
        ...


def camera_of(rig: Any) -> Any:
    """The camera a rig perceives with: its ``camera`` (a rendered one), else the geometric
    model :mod:`homebot.sim.camera`; either offers ``observe``, ``search_location`` and
    ``people_seen`` with the same signatures."""
    cam = getattr(rig, "camera", None)
    if cam is not None:
        return cam
    from homebot.sim import camera

    module: ModuleType = camera
    return module
