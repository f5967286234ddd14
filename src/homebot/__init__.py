"""homebot: a fast simulator of a domestic service robot for task planning research.

The Python API (``docs/api.md``) is here at the top level::

    import homebot

    run = homebot.run("Bring a beer from the kitchen for me")
    run.status                                  # 'success'
    homebot.bench("smoke", planners=["asp", "fd"], limit=4).summary

The heavy parts (spaCy, the kinematic backend, the web viewer, Ray) are
imported lazily by the functions that need them; importing :mod:`homebot`
itself is cheap, and so are the names below until they are used.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

from homebot.errors import HomebotError, InputError, UnknownNameError
from homebot.outcome import Outcome, Status

if TYPE_CHECKING:
    from homebot import env
    from homebot.api import (
        DEMO_COMMAND,
        Budget,
        Episode,
        Faults,
        Limits,
        Planner,
        Run,
        backends,
        bench,
        demo,
        load_domain,
        load_world,
        planners,
        register_backend,
        register_planner,
        run,
    )

__all__ = [
    "HomebotError",
    "InputError",
    "Outcome",
    "Status",
    "UnknownNameError",
    "__version__",
    "load_world",
    "load_domain",
    "Episode",
    "Run",
    "run",
    "demo",
    "bench",
    "Planner",
    "Limits",
    "Budget",
    "Faults",
    "register_planner",
    "register_backend",
    "planners",
    "backends",
    "DEMO_COMMAND",
    "env",
]

__version__ = "0.1.0"

_API = frozenset(__all__[6:])


def __getattr__(name: str) -> Any:
    if name == "env":  # the Gymnasium agent API, a module (imports gymnasium)
        return importlib.import_module("homebot.env")
    if name in _API:
        return getattr(importlib.import_module("homebot.api"), name)
    raise AttributeError(f"module 'homebot' has no attribute {name!r}")
