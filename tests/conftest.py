"""Shared fixtures: the bundled world and domain, loaded once per session."""

from __future__ import annotations

import os

import pytest

# MuJoCo picks its OpenGL platform when it is first imported (the 3D tests'
# importorskip comes before homebot's own default): render offscreen by EGL
# unless the caller chose otherwise, as homebot.sim.mujoco does.
os.environ.setdefault("MUJOCO_GL", "egl")

from homebot.planning.domain import load_domain
from homebot.planning.lang.ast import Domain
from homebot.world.io import load_world
from homebot.world.model import World


@pytest.fixture(scope="session")
def kejia_home() -> World:
    """The bundled default world."""
    return load_world("kejia_home")


@pytest.fixture(scope="session")
def kejia_domain() -> Domain:
    """The bundled Kejia domain, parsed and checked."""
    return load_domain("kejia")
