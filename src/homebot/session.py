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
from homebot.pipeline import EpisodeInputs, episode_budget, execute
from homebot.sim.backend import Backend
from homebot.sim.faults import Faults
from homebot.sim.symbolic import SymbolicBackend
from homebot.world.model import World

__all__ = [
    "Episode",
    "run_episode",
    "search_budget",
    "backend_names",
    "make_backend",
    "DEMO_COMMAND",
]

DEMO_COMMAND = "Bring a beer from the kitchen for me"

BackendFactory = Callable[[World, int, Faults], Backend]


def _symbolic(world: World, seed: int, faults: Faults) -> Backend:
    return SymbolicBackend(world, seed=seed, faults=faults)


def _kinematic(world: World, seed: int, faults: Faults) -> Backend:
    try:
        module = importlib.import_module("homebot.sim.kinematic")
    except ImportError as exc:
        raise InputError("--backend", f"the kinematic backend is not available: {exc}") from None
    backend: Backend = module.KinematicBackend(world, seed=seed, faults=faults)
    return backend


_BACKENDS: dict[str, BackendFactory] = {"symbolic": _symbolic, "kinematic": _kinematic}


def backend_names() -> list[str]:
    """The registered backend names."""
    return sorted(_BACKENDS)


def make_backend(name: str, world: World, seed: int = 0, faults: Faults | None = None) -> Backend:
    """A new backend of the registered kind ``name``."""
    try:
        factory = _BACKENDS[name]
    except KeyError:
        raise UnknownNameError("--backend", "backend", name, _BACKENDS) from None
    return factory(world, seed, faults or Faults())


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


def search_budget(budget: Budget, faults: Faults) -> Budget:
    """The budget with enough search rounds for the robot's own detector.

    The same function every episode runs with (:func:`homebot.pipeline.episode_budget`).
    """
    return episode_budget(budget, faults)


def run_episode(ep: Episode) -> tuple[RunResult, Backend]:
    """Parse, make the task, run it; returns the result and the backend (for pictures).

    The world is both the declared one and the truth (the faults say what
    goes wrong); the backend's seed is ``ep.seed``.
    """
    inputs = EpisodeInputs(
        declared=ep.world,
        truth=ep.world,
        command=ep.command,
        backend=ep.backend,
        backend_seed=ep.seed,
        faults=ep.faults,
        planner=ep.planner,
        domain=ep.domain,
        beliefs=ep.beliefs,
        speaker=ep.speaker,
        budget=ep.budget,
    )
    result, backend = execute(inputs)
    result.trace.metrics["seed"] = ep.seed
    return result, backend
