"""The world: a frozen model of a home, its YAML files, checks and bundled worlds."""

from homebot.world.model import (
    Category,
    CategoryTree,
    Door,
    DoorState,
    Location,
    Object,
    Person,
    Pose,
    Rect,
    Room,
    World,
)

__all__ = [
    "Category",
    "CategoryTree",
    "Door",
    "DoorState",
    "Location",
    "Object",
    "Person",
    "Pose",
    "Rect",
    "Room",
    "World",
]
