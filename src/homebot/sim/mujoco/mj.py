"""The one place MuJoCo is imported (lazily), with the rendering back end chosen first.

MuJoCo picks its OpenGL platform from ``MUJOCO_GL`` when it is first imported;
on a machine without a display the CPU path is Mesa's EGL (``egl``) or OSMesa
(``osmesa``). ``egl`` is the default here when nothing is set.
"""

from __future__ import annotations

import os
from types import ModuleType

from homebot.errors import InputError

__all__ = ["mujoco_module"]


def mujoco_module() -> ModuleType:
    """The ``mujoco`` module; a one-line error with the fix when it is not installed."""
    os.environ.setdefault("MUJOCO_GL", "egl")
    try:
        import mujoco as module
    except ImportError as exc:
        raise InputError(
            "--backend mujoco",
            f"MuJoCo is not installed ({exc})",
            "pip install 'homebot[mujoco]'",
        ) from None
    loaded: ModuleType = module
    return loaded
