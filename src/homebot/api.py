"""homebot's Python API: what the ``homebot`` command does, callable from a script.

The CLI is a thin shell over these functions (they are its only back end),
so anything the command line can do a notebook can do too::

    import homebot

    world = homebot.load_world("kejia_home")
    run = homebot.run("Bring a beer from the kitchen for me", world=world)
    run.status, run.trace.plans[0][:2]

    res = homebot.bench("smoke", planners=["asp", "fd"], limit=4)
    res.summary["by_planner"]["asp"]["success_rate"]

Plug-ins (see :mod:`homebot.plugins`): :func:`register_planner` and
:func:`register_backend` add names for this process; entry points in the
groups ``homebot.planners`` / ``homebot.backends`` / ``homebot.agents``, or
``package.module:Name`` strings, work everywhere a name is taken, the CLI
included. ``docs/api.md`` has runnable examples.
"""

from __future__ import annotations

import importlib
import os
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING, Any

from homebot.world.model import World

if TYPE_CHECKING:  # the run machinery is imported on first use (start-up stays cheap)
    from homebot.executive.loop import Budget, RunResult
    from homebot.executive.trace import Trace
    from homebot.planning.lang.ast import Domain
    from homebot.planning.planner import Limits, Planner, register_planner
    from homebot.session import DEMO_COMMAND, Episode, register_backend
    from homebot.sim.backend import Backend
    from homebot.sim.faults import Faults

_LAZY = {
    "Budget": "homebot.executive.loop",
    "Limits": "homebot.planning.planner",
    "Planner": "homebot.planning.planner",
    "register_planner": "homebot.planning.planner",
    "DEMO_COMMAND": "homebot.session",
    "Episode": "homebot.session",
    "register_backend": "homebot.session",
    "Faults": "homebot.sim.faults",
}


def __getattr__(name: str) -> Any:
    module = _LAZY.get(name)
    if module is None:
        raise AttributeError(f"module 'homebot.api' has no attribute {name!r}")
    return getattr(importlib.import_module(module), name)


__all__ = [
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
]


def load_world(source: str | os.PathLike[str] | World) -> World:
    """A world: a bundled name (``"kejia_home"``), a YAML path, or a :class:`World` as is.

    Raises:
        InputError: the file is missing or malformed (the message names file, line and key).
    """
    if isinstance(source, World):
        return source
    from homebot.world.io import load_world as _load

    return _load(source)


def load_domain(source: str | os.PathLike[str] = "kejia") -> Domain:
    """A checked action domain: a bundled name (``"kejia"``) or a ``.hbd`` path."""
    from homebot.planning.domain import load_domain as _load

    return _load(str(source))


@dataclass(frozen=True)
class Run:
    """What one episode gave: the executive's result, the trace and the backend.

    Attributes:
        episode: what was run.
        result: status, reason, the final beliefs and the trace.
        backend: the backend after the run (its ``truth`` is the world as it ended).
    """

    episode: Episode
    result: RunResult
    backend: Backend

    @property
    def status(self) -> str:
        """``success`` or why not (``not_found``, ``unreachable``, ...)."""
        return str(self.result.status)

    @property
    def ok(self) -> bool:
        """True when the task succeeded."""
        return self.status == "success"

    @property
    def reason(self) -> str:
        """Why the task ended as it did (empty on success)."""
        return self.result.reason

    @property
    def trace(self) -> Trace:
        """Plans, events with sim time, outcome and metrics."""
        return self.result.trace

    def to_json(self) -> dict[str, Any]:
        """The trace as JSON data (what ``homebot run --json`` prints)."""
        return self.result.trace.to_json()


def run(
    episode: Episode | str | None = None,
    *,
    world: str | os.PathLike[str] | World = "kejia_home",
    goal: str | None = None,
    backend: str = "symbolic",
    planner: str = "asp",
    domain: str = "kejia",
    beliefs: str = "map_and_people",
    seed: int = 0,
    speaker: str | None = None,
    faults: Faults | None = None,
    budget: Budget | None = None,
    pace: float | None = None,
    follow: Callable[[Any, Any], None] | None = None,
) -> Run:
    """Run one command (or goal) end to end: parse, plan, execute, monitor, replan.

    Args:
        episode: an :class:`Episode`, or the command in English.
        world: a bundled world name, a YAML path or a :class:`World`.
        goal: goal atoms (``"clean(kitchen_table)"``) instead of a command, e.g. for
            an action of your own domain that the language does not know.
        backend: ``symbolic``, ``kinematic``, a plug-in or ``package.module:Class``.
        planner: ``asp``, ``fd``, ``up``, a plug-in or ``package.module:Class``.
        domain: a bundled domain name or a ``.hbd`` path.
        beliefs: the belief policy (``map_and_people``, ``map_only``, ``omniscient``).
        seed: the backend's random seed (0 or more).
        speaker: who gives the command (``me`` in it), default the world's.
        faults: seeded faults of the backend.
        budget: limits of the executive.
        pace: run at most this many times faster than real time (a live viewer).
        follow: called with the trace and the truth recorder before the first action
            (:func:`homebot.session.run_episode`; the live viewer reads them).

    Raises:
        InputError: anything wrong with the input, before the run starts.
    """
    from homebot.errors import InputError
    from homebot.session import Episode, run_episode

    if isinstance(episode, Episode):
        ep = episode
    else:
        if (episode is None) == (goal is None):
            raise InputError("run", "give exactly one of a command or goal=")
        if seed < 0:
            raise InputError("--seed", f"{seed} is negative", "use 0 or more")
        ep = Episode(
            world=load_world(world),
            command=episode or "",
            backend=backend,
            planner=planner,
            domain=str(domain),
            beliefs=beliefs,
            seed=seed,
            speaker=speaker,
            goal=goal,
        )
        if faults is not None:
            ep = replace(ep, faults=faults)
        if budget is not None:
            ep = replace(ep, budget=budget)
    result, be = run_episode(ep, pace=pace, follow=follow)
    return Run(ep, result, be)


def demo(backend: str = "symbolic", seed: int = 0, domain: str = "kejia") -> Run:
    """The paper's serving-drink task ("Bring a beer from the kitchen for me")."""
    from homebot.session import DEMO_COMMAND

    return run(DEMO_COMMAND, backend=backend, seed=seed, domain=domain)


def bench(
    suite: str,
    planners: Sequence[str] = (),
    *,
    workers: int = 1,
    ray_address: str | None = None,
    out: str | os.PathLike[str] | None = None,
    seeds: int | Sequence[int] | None = None,
    level: str | None = None,
    backend: str | None = None,
    domain: str | None = None,
    agents: Sequence[str] = (),
    limit: int | None = None,
    progress: bool = False,
    traces: str = "failed",
    record: bool = False,
    resume: bool = False,
) -> Any:
    """Run every scenario × planner × seed of a suite; see :func:`homebot.eval.bench.bench`.

    ``agents`` are closed-loop agents (:mod:`homebot.agents`: ``asp_replan``,
    ``random``, plug-ins), scored like planners under the name ``agent:NAME``.
    Returns a :class:`~homebot.eval.bench.BenchResult` (``rows``, ``out``, ``summary``).
    """
    from homebot.agents import agent_planner_name
    from homebot.eval.bench import bench as _bench

    names = list(planners) + [agent_planner_name(a) for a in agents]
    return _bench(
        suite,
        names,
        workers,
        ray_address,
        out,
        seeds=seeds,
        level=level,
        backend=backend,
        limit=limit,
        progress=progress,
        domain=domain,
        traces=traces,
        record=record,
        resume=resume,
    )


def planners() -> list[str]:
    """Every planner name: built-in and installed plug-ins."""
    from homebot.planning.planner import planner_names

    return planner_names()


def backends() -> list[str]:
    """Every backend name: built-in and installed plug-ins."""
    from homebot.session import backend_names

    return backend_names()
