"""Observations: the only path from the world's truth to the robot's beliefs.

Backends (symbolic, kinematic) produce these values from what the robot's
sensors and actions reveal; :mod:`homebot.knowledge.beliefs` folds them in.
Each carries the simulated time ``t`` at which it was made.
"""

from __future__ import annotations

from dataclasses import dataclass

from homebot.world.model import DoorState

__all__ = [
    "Observation",
    "ObjectSeen",
    "LocationSearched",
    "PersonSeen",
    "PersonAbsent",
    "DoorObserved",
    "RobotAt",
    "ObjectHeld",
    "ObjectPlaced",
]


@dataclass(frozen=True)
class ObjectSeen:
    """An object was seen on a location.

    ``pose`` is ``(x, y, z)`` in the map frame when the backend measured it.
    """

    t: float
    obj: str
    category: str
    location: str
    pose: tuple[float, float, float] | None = None


@dataclass(frozen=True)
class LocationSearched:
    """A location was looked at; ``seen`` lists every object seen there.

    ``looked_for`` names the object (or category) the search was for, so that
    the beliefs can record "looked for and not seen".
    """

    t: float
    location: str
    seen: tuple[str, ...]
    looked_for: str = ""


@dataclass(frozen=True)
class PersonSeen:
    """A person was seen in a room, near ``location`` (a furniture name or "")."""

    t: float
    person: str
    room: str
    location: str = ""
    pose: tuple[float, float] | None = None


@dataclass(frozen=True)
class PersonAbsent:
    """A person was looked for at a place and not seen."""

    t: float
    person: str
    location: str


@dataclass(frozen=True)
class DoorObserved:
    """The state of a door was observed (by the laser or by trying it)."""

    t: float
    door: str
    state: DoorState


@dataclass(frozen=True)
class RobotAt:
    """Where the robot is: its room and what it is near ("" for nothing)."""

    t: float
    room: str
    near: str = ""


@dataclass(frozen=True)
class ObjectHeld:
    """An object is held by ``holder`` (``robot`` or a person's name)."""

    t: float
    obj: str
    holder: str
    gripper: str = "gripper"


@dataclass(frozen=True)
class ObjectPlaced:
    """An object was put down on a location."""

    t: float
    obj: str
    location: str


Observation = (
    ObjectSeen
    | LocationSearched
    | PersonSeen
    | PersonAbsent
    | DoorObserved
    | RobotAt
    | ObjectHeld
    | ObjectPlaced
)
