"""The worlds shipped with homebot (``src/homebot/data/worlds/*.yaml``)."""

from __future__ import annotations

from collections.abc import Iterable
from importlib import resources
from importlib.resources.abc import Traversable

from homebot.errors import InputError, UnknownNameError, did_you_mean

__all__ = ["UnknownWorldError", "bundled_worlds", "bundled_world_file"]


class UnknownWorldError(UnknownNameError):
    """A world name that is neither bundled nor a file; the hint lists the bundled worlds."""

    def __init__(self, name: str, known: Iterable[str]) -> None:
        names = sorted(known)
        listing = "bundled worlds: " + (", ".join(names) if names else "none")
        hint = f"{did_you_mean(name, names)} {listing}".strip()
        InputError.__init__(self, "world", f"unknown bundled world {name!r}", hint)
        self.name = name
        self.kind = "bundled world"


def _folder() -> Traversable:
    return resources.files("homebot").joinpath("data", "worlds")


def bundled_worlds() -> list[str]:
    """The names of the bundled worlds, sorted (``["kejia_home", ...]``)."""
    folder = _folder()
    if not folder.is_dir():
        return []
    return sorted(
        entry.name.removesuffix(".yaml")
        for entry in folder.iterdir()
        if entry.is_file() and entry.name.endswith(".yaml")
    )


def bundled_world_file(name: str) -> Traversable:
    """The file of bundled world ``name``; raises :class:`UnknownWorldError` listing them."""
    known = bundled_worlds()
    if name not in known:
        raise UnknownWorldError(name, known)
    return _folder().joinpath(name + ".yaml")
