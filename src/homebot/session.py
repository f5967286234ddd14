"""One episode, end to end: command → frames → task → executive on a backend.

This is the library entry point behind ``homebot run`` and ``homebot demo``
(the CLI only parses options and prints). It runs through the one episode
path, :func:`homebot.pipeline.execute`, as the evaluator's rows do.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable
from dataclasses import dataclass, field

from homebot.errors import InputError, UnknownNameError
from homebot.executive.loop import Budget, RunResult
from homebot.executive.trace import Trace
from homebot.pipeline import EpisodeInputs, episode_budget, execute
from homebot.sim.backend import Backend
from homebot.sim.faults import Faults
from homebot.sim.recording import TruthRecorder
from homebot.sim.symbolic import SymbolicBackend
from homebot.world.model import World

__all__ = [
    "Episode",
    "run_episode",
    "search_budget",
    "backend_names",
    "make_backend",
    "register_backend",
    "backend_factory",
    "check_backend",
    "DEMO_COMMAND",
]

DEMO_COMMAND = "Bring a beer from the kitchen for me"

BackendFactory = Callable[[World, int, Faults], Backend]


def _symbolic(world: World, seed: int, faults: Faults) -> Backend:
    return SymbolicBackend(world, seed=seed, faults=faults)


def _kinematic(world: World, seed: int, faults: Faults) -> Backend:
    from homebot.sim.compile_note import note_if_cold

    note_if_cold()
    try:
        module = importlib.import_module("homebot.sim.kinematic")
    except ImportError as exc:
        raise InputError("--backend", f"the kinematic backend is not available: {exc}") from None
    backend: Backend = module.KinematicBackend(world, seed=seed, faults=faults)
    return backend


def _mujoco(world: World, seed: int, faults: Faults) -> Backend:
    from homebot.sim.mujoco.mj import mujoco_module

    mujoco_module()  # a clear message when MuJoCo is not installed
    module = importlib.import_module("homebot.sim.mujoco.backend3d")
    backend: Backend = module.MujocoBackend(world, seed=seed, faults=faults)
    return backend


_BACKENDS: dict[str, BackendFactory] = {
    "symbolic": _symbolic,
    "kinematic": _kinematic,
    "mujoco": _mujoco,
}


def backend_names(*, plugins: bool = True) -> list[str]:
    """The registered backend names (and, with ``plugins``, installed plug-ins)."""
    names = set(_BACKENDS)
    if plugins:
        from homebot.plugins import BACKENDS_GROUP, entry_point_names

        names.update(entry_point_names(BACKENDS_GROUP))
    return sorted(names)


def register_backend(name: str, factory: BackendFactory) -> None:
    """Make ``factory(world, seed, faults)`` available as ``backend=name`` in this process."""
    if not name or name in _BACKENDS:
        raise ValueError(f"backend name {name!r} is empty or taken")
    _BACKENDS[name] = factory


def backend_factory(name: str) -> BackendFactory:
    """The factory of backend ``name``: registered, a plug-in, or ``package.module:Name``.

    A plug-in is called as ``factory(world, seed=..., faults=...)``.
    """
    if name in _BACKENDS:
        return _BACKENDS[name]
    from homebot.plugins import BACKENDS_GROUP, find_plugin

    found = find_plugin(BACKENDS_GROUP, name, "--backend")
    if found is None:
        raise UnknownNameError("--backend", "backend", name, backend_names())
    if not callable(found):
        raise InputError("--backend", f"{name!r} is not a backend class or factory")

    def plugin(world: World, seed: int, faults: Faults) -> Backend:
        backend: Backend = found(world, seed=seed, faults=faults)
        return backend

    return plugin


def check_backend(name: str, where: str = "--backend") -> None:
    """Raise an :class:`InputError` at ``where`` unless ``name`` is a backend."""
    try:
        backend_factory(name)
    except InputError as exc:
        raise InputError(where, exc.problem, exc.hint) from None


def make_backend(name: str, world: World, seed: int = 0, faults: Faults | None = None) -> Backend:
    """A new backend of the registered kind ``name``."""
    return backend_factory(name)(world, seed, faults or Faults())


@dataclass(frozen=True)
class Episode:
    """What to run: a world, a command and how."""

    world: World
    command: str
    backend: str = "symbolic"
    planner: str = "asp"
    domain: str = "kejia"
    beliefs: str = "map_and_people"
    seed: int = 0
    speaker: str | None = None
    faults: Faults = field(default_factory=Faults)
    budget: Budget = field(default_factory=Budget)
    goal: str | None = None
    """Goal atoms (``"clean(kitchen_table)"``) to achieve instead of parsing ``command``."""


def search_budget(budget: Budget, faults: Faults) -> Budget:
    """The budget with enough search rounds for the robot's own detector.

    The same function every episode runs with (:func:`homebot.pipeline.episode_budget`).
    """
    return episode_budget(budget, faults)


def run_episode(
    ep: Episode,
    *,
    pace: float | None = None,
    follow: Callable[[Trace, TruthRecorder], None] | None = None,
) -> tuple[RunResult, Backend]:
    """Parse, make the task, run it; returns the result and the backend (for pictures).

    The world is both the declared one and the truth (the faults say what
    goes wrong); the backend's seed is ``ep.seed``. Everything the run needs
    is checked before it starts: the domain, the planner, the backend, and
    that the backend can run every action of the domain
    (:func:`homebot.sim.capability.check_backend_can_run`). The trace
    records the truth after every action (``trace.truth``, for the viewer and
    recordings; the executive itself never sees it).

    Args:
        ep: what to run.
        pace: run at most this many times faster than real time (a live viewer).
        follow: called once with the trace and the recorder before the first
            action, so that a live viewer can read them while the run goes on.
    """
    inputs = EpisodeInputs(
        declared=ep.world,
        truth=ep.world,
        command=ep.command,
        goal=ep.goal,
        backend=ep.backend,
        backend_seed=ep.seed,
        faults=ep.faults,
        planner=ep.planner,
        domain=ep.domain,
        beliefs=ep.beliefs,
        speaker=ep.speaker,
        budget=ep.budget,
    )
    result, backend = execute(inputs, pace=pace, follow=follow)
    result.trace.metrics["seed"] = ep.seed
    return result, backend
