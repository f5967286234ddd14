"""The world: a frozen model of a home, its YAML files, checks and bundled worlds."""

from homebot.world.bundled import UnknownWorldError, bundled_worlds
from homebot.world.check import Problem, check_world
from homebot.world.describe import describe_world
from homebot.world.io import dumps_world, load_world, loads_world, write_world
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
    "Problem",
    "Rect",
    "Room",
    "UnknownWorldError",
    "World",
    "bundled_worlds",
    "check_world",
    "describe_world",
    "dumps_world",
    "load_world",
    "loads_world",
    "write_world",
]
