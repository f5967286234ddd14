"""Plug-ins: planners, backends and agents from other packages.

Two ways to name one, wherever homebot takes a planner, backend or agent
name (``--planner``, ``--backend``, ``--agent``, scenario files, the API):

* ``package.module:Name`` imports ``Name`` from ``package.module``;
* a name a distribution declares as an entry point in the group
  ``homebot.planners``, ``homebot.backends`` or ``homebot.agents``,
  e.g. in its ``pyproject.toml``::

      [project.entry-points."homebot.planners"]
      greedy = "my_planners.greedy:GreedyPlanner"

Entry points are read only when a name is not a built-in one, so start-up
never pays for scanning the installed distributions.
"""

from __future__ import annotations

import importlib
from functools import lru_cache
from typing import Any

from homebot.errors import InputError

__all__ = [
    "PLANNERS_GROUP",
    "BACKENDS_GROUP",
    "AGENTS_GROUP",
    "is_import_path",
    "load_object",
    "entry_point_names",
    "load_entry_point",
    "find_plugin",
]

PLANNERS_GROUP = "homebot.planners"
BACKENDS_GROUP = "homebot.backends"
AGENTS_GROUP = "homebot.agents"


def is_import_path(name: str) -> bool:
    """True for ``package.module:Name``."""
    mod, sep, attr = name.partition(":")
    return bool(sep and mod and attr)


def load_object(spec: str, where: str) -> Any:
    """Import ``package.module:Name`` (``Name`` may be dotted: ``module:Outer.Inner``)."""
    mod_name, _, attr = spec.partition(":")
    if not mod_name or not attr:
        raise InputError(where, f"{spec!r} is not package.module:Name")
    try:
        obj: Any = importlib.import_module(mod_name)
    except ImportError as exc:
        raise InputError(
            where, f"cannot import {mod_name!r}: {exc}", "is the package installed?"
        ) from None
    for part in attr.split("."):
        try:
            obj = getattr(obj, part)
        except AttributeError:
            raise InputError(where, f"module {mod_name!r} has no {attr!r}") from None
    return obj


@lru_cache(maxsize=8)
def _entry_points(group: str) -> dict[str, Any]:
    from importlib.metadata import entry_points

    return {ep.name: ep for ep in entry_points(group=group)}


def entry_point_names(group: str) -> list[str]:
    """The names installed distributions declare in ``group``."""
    return sorted(_entry_points(group))


def load_entry_point(group: str, name: str, where: str) -> Any | None:
    """The object behind entry point ``name`` of ``group``, or ``None`` when there is none."""
    ep = _entry_points(group).get(name)
    if ep is None:
        return None
    try:
        return ep.load()
    except Exception as exc:  # noqa: BLE001 - a broken plug-in is the user's input problem
        raise InputError(where, f"plug-in {name!r} ({ep.value}) fails to load: {exc}") from None


def find_plugin(group: str, name: str, where: str) -> Any | None:
    """``name`` as an import path or an entry point of ``group``; ``None`` when neither."""
    if is_import_path(name):
        return load_object(name, where)
    return load_entry_point(group, name, where)
