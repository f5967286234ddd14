"""What a skill needs from a simulated robot: its basic motions, sensors and the world.

The seam between the skills and the bodies: :mod:`homebot.skills` is written
against :class:`Rig` and :class:`Camera` only and imports nothing of
:mod:`homebot.sim`; the backends (the kinematic one, the 3D one) implement
them, so another body (3D physics) runs the skills unchanged. Base motions
advance the rig's clock themselves; joint motions are timed by the skill
(:class:`~homebot.skills.motion.Motion`) and the clock is brought up to date
with :meth:`Rig.advance_to`.
"""

from __future__ import annotations

from typing import Protocol

import numpy as np

from homebot.body.result import NavResult
from homebot.knowledge.observations import LocationSearched, ObjectSeen, PersonSeen
from homebot.robot.joints import JointTrajectory
from homebot.robot.spec import DEFAULT_SPEC, KejiaSpec
from homebot.robot.upper import UpperBody
from homebot.world.model import Object, Pose, World

__all__ = ["Camera", "Rig", "camera_of"]


class Camera(Protocol):
    """What the skills look with: the geometric model (:mod:`homebot.sim.camera`, a module
    that has these functions) or a rendered camera (the 3D backend's), same signatures."""

    def observe(
        self,
        world: World,
        base_pose: Pose,
        pan: float,
        tilt: float,
        *,
        rng: np.random.Generator,
        camera_height: float | None = None,
        elevator: float | None = None,
        miss_prob: float = 0.0,
        false_prob: float = 0.0,
        t: float = 0.0,
        spec: KejiaSpec = DEFAULT_SPEC,
    ) -> list[ObjectSeen]:
        """The objects seen from the camera at this pan and tilt."""
        ...

    def search_location(
        self,
        world: World,
        location: str,
        base_pose: Pose,
        pan: float | None = None,
        tilt: float | None = None,
        *,
        rng: np.random.Generator,
        looked_for: str = "",
        camera_height: float | None = None,
        elevator: float | None = None,
        miss_prob: float = 0.0,
        false_prob: float = 0.0,
        t: float = 0.0,
        spec: KejiaSpec = DEFAULT_SPEC,
    ) -> tuple[list[ObjectSeen], LocationSearched | None]:
        """The objects seen on ``location`` and its search record (``None``: top not seen)."""
        ...

    def people_seen(
        self,
        world: World,
        base_pose: Pose,
        pan: float,
        tilt: float,
        *,
        rng: np.random.Generator,
        camera_height: float | None = None,
        elevator: float | None = None,
        miss_prob: float = 0.0,
        near_radius: float = 1.5,
        t: float = 0.0,
        spec: KejiaSpec = DEFAULT_SPEC,
    ) -> list[PersonSeen]:
        """The people seen from the camera at this pan and tilt."""
        ...


class Rig(Protocol):
    """A robot body the skills can drive.

    Attributes:
        spec: the robot.
        rng: the seeded generator for sensor misses.
        upper: the upper body's joints and gripper (the skills update it).
        camera: what the skills look with.
    """

    spec: KejiaSpec
    rng: np.random.Generator
    upper: UpperBody
    camera: Camera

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


def camera_of(rig: Rig) -> Camera:
    """The camera a rig perceives with (its ``camera``)."""
    return rig.camera
