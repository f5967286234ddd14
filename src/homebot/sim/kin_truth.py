"""The world's truth as the kinematic backend keeps it: placements, holders, where the robot is.

One job: the state of the world and of the robot's symbolic situation
(room, what it stands near, who holds what), changed only by the backend's
parts (an event, an action's effect, a skill's grasp or release). Held
objects are kept apart from the world's placements, as in the symbolic
backend: ``holders`` maps an object to ``"robot"`` or the person holding it.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Any

from homebot.world.model import Object, World

__all__ = ["Truth"]


class Truth:
    """The world as it is and the robot's place in it.

    Attributes:
        world: the world now (objects held are on no location).
        room: the room the robot is in.
        near: what it stands near (``""``: nothing).
        pos: its position ``(x, y)`` (the body's, after each motion).
        distance: metres driven.
        holders: object → ``"robot"`` or the person holding it.
        held: object → the object as it was when picked up (its size, category).
        t: sim time of the last action's end.
    """

    def __init__(self, world: World) -> None:
        self.world = world
        self.room = world.robot_room
        self.near = ""
        self.pos = (world.robot_pose.x, world.robot_pose.y)
        self.distance = 0.0
        self.holders: dict[str, str] = {}
        self.held: dict[str, Object] = {}
        self.t = 0.0

    def snapshot(self) -> dict[str, Any]:
        """Robot room, position, what it is near and who holds what."""
        return {
            "t": round(self.t, 3),
            "room": self.room,
            "pose": [round(self.pos[0], 3), round(self.pos[1], 3)],
            "near": self.near,
            "holders": dict(sorted(self.holders.items())),
        }

    def attach(self, name: str) -> None:
        """``name`` leaves its location and is fixed to the hand."""
        o = self.world.object(name)
        self.world = self.world.without_object(name)
        self.holders[name] = "robot"
        self.held[name] = o

    def place(self, name: str, location: str, offset: tuple[float, float]) -> None:
        """The held ``name`` stands on ``location`` at ``offset`` (where the hand let go)."""
        o = self.held.pop(name)
        placed = replace(o, location=location, offset=(float(offset[0]), float(offset[1])))
        self.world = replace(self.world, objects=self.world.objects + (placed,))
        del self.holders[name]

    def hand_to(self, name: str, person: str) -> None:
        """``person`` now holds ``name``."""
        self.holders[name] = person
