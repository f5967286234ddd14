"""The planner interface and the registry of planners.

A planner is a class with a registry ``name`` and a ``_plan`` method; the
public :meth:`Planner.plan` checks the problem, times the call and replays
the result through :mod:`homebot.planning.semantics` so that no planner can
hand the executive an invalid plan. Planners read a :class:`Problem` made
from beliefs; they are never given the world.
"""

from __future__ import annotations

import importlib
import time
from abc import ABC, abstractmethod
from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import ClassVar, TypeVar

from homebot.errors import HomebotError, InputError, UnknownNameError
from homebot.hang_guard import remaining
from homebot.planning.lang.ast import Domain
from homebot.planning.plan import GroundAction, NoPlan, Plan, validate_plan
from homebot.planning.problem import Problem
from homebot.planning.semantics import model_for

__all__ = [
    "Limits",
    "DEFAULT_MAX_CONFLICTS",
    "DEFAULT_MAX_MEMORY_MB",
    "Planner",
    "PlannerBug",
    "register_planner",
    "get_planner",
    "planner_names",
    "check_planner",
]


#: The ASP planner's default search budget: clingo conflicts per solved horizon.
#: The hardest planning call of the ``standard`` suite needs 266 279 in one solve
#: (the optimality proof of a 36-step plan); the default is well above every
#: call of the bundled suites, so it decides none of their verdicts (see
#: docs/benchmarks.md, "Budgets that do not depend on the machine"), while
#: still ending a hopeless search on every machine alike.
DEFAULT_MAX_CONFLICTS = 1_000_000
#: Fast Downward's default memory limit (MiB) for its translator and its search.
DEFAULT_MAX_MEMORY_MB = 2048


@dataclass(frozen=True)
class Limits:
    """Budgets of one planning call, in units that do not depend on the machine.

    The outcome of a planning call is a function of the problem and these
    numbers, never of how busy the machine is: a search that needs more than
    its budget gives ``NoPlan(search_limit)`` on every machine.

    Attributes:
        max_horizon: the longest plan looked for (steps), or ``None`` (the
            default) for a limit derived from the problem: the ASP planner's
            first plan bounds the rest of its search (an upper bound on the
            shortest plan's length), a goal the delete relaxation never reaches
            is unsatisfiable at once, and ``max_conflicts`` bounds each solve;
            Fast Downward searches without a cost bound.
        max_conflicts: the ASP planner's budget: clingo conflicts a solve of one
            horizon may use (``--solve-limit``); ``None`` for no limit.
        max_memory_mb: Fast Downward's memory limit (translator and search), MiB.
        timeout: a CPU-time limit in seconds (of the thread or process that
            plans), only when a user asks for one or the episode's hang guard
            hands over its time left (``None``, the default, means none). Load
            does not change it; a slower CPU can (:mod:`homebot.cpu_clock`).
    """

    max_horizon: int | None = None
    max_conflicts: int | None = DEFAULT_MAX_CONFLICTS
    max_memory_mb: int = DEFAULT_MAX_MEMORY_MB
    timeout: float | None = None


def _guarded(limits: Limits) -> Limits:
    """``limits`` with the episode's hang guard (:mod:`homebot.hang_guard`) as its CPU limit.

    The guard's CPU time left becomes ``timeout`` (the smaller one when the
    caller asked for a limit too), so every planner stops at it in its
    own safe way; without a guard the limits are unchanged.
    """
    left = remaining()
    if left is None:
        return limits
    return replace(limits, timeout=left if limits.timeout is None else min(left, limits.timeout))


class PlannerBug(HomebotError):
    """A planner returned a plan that does not replay: a bug, not bad input."""


class Planner(ABC):
    """Base class of planners (template method: ``plan`` wraps ``_plan``)."""

    name: ClassVar[str] = ""

    def plan(self, domain: Domain, problem: Problem, limits: Limits | None = None) -> Plan | NoPlan:
        """Find a plan for ``problem`` in ``domain`` within ``limits``."""
        limits = _guarded(limits or Limits())
        problem.validate_names()
        start = time.perf_counter()
        result = self._plan(domain, problem, limits)
        elapsed = time.perf_counter() - start
        if isinstance(result, NoPlan):
            return replace(result, planner=self.name, planning_time=elapsed)
        model = model_for(domain, problem.statics)
        val = validate_plan(model, problem.init, result, problem.goal, problem.goal_not)
        if not val.ok:
            raise PlannerBug(
                f"planner {self.name!r} returned an invalid plan: {val.describe(result)}"
            )
        return Plan(result, val.states, self.name, elapsed, self._horizon(result))

    def _horizon(self, steps: tuple[GroundAction, ...]) -> int:
        return len(steps)

    @abstractmethod
    def _plan(
        self, domain: Domain, problem: Problem, limits: Limits
    ) -> tuple[GroundAction, ...] | NoPlan:
        """Return the steps of a plan, or a :class:`NoPlan`."""


_REGISTRY: dict[str, Callable[[], Planner]] = {}
_P = TypeVar("_P", bound=type[Planner])


def register_planner(cls: _P) -> _P:
    """Class decorator: make ``cls`` available as ``--planner cls.name`` in this process.

    For the command line, declare the class as an entry point of group
    ``homebot.planners`` instead, or name it ``--planner package.module:Class``.
    """
    if not cls.name:
        raise ValueError(f"{cls.__name__} has no registry name")
    _REGISTRY[cls.name] = cls
    return cls


def _load_builtin() -> None:
    # Importing registers them; optional planners register only when their library imports.
    from homebot.planning import clingo_planner  # noqa: F401

    for optional in ("homebot.planning.up_planner",):
        try:
            importlib.import_module(optional)
        except ImportError:
            pass


def planner_names(*, plugins: bool = True) -> list[str]:
    """The names of every registered planner (and, with ``plugins``, installed plug-ins)."""
    _load_builtin()
    names = set(_REGISTRY)
    if plugins:
        from homebot.plugins import PLANNERS_GROUP, entry_point_names

        names.update(entry_point_names(PLANNERS_GROUP))
    return sorted(names)


def get_planner(name: str) -> Planner:
    """A new planner: a registered name, an installed plug-in or ``package.module:Class``.

    Raises:
        UnknownNameError: no such planner (with a "did you mean").
        InputError: the plug-in cannot be imported or is not a :class:`Planner`.
    """
    _load_builtin()
    if name in _REGISTRY:
        return _REGISTRY[name]()
    from homebot.plugins import PLANNERS_GROUP, find_plugin

    found = find_plugin(PLANNERS_GROUP, name, "--planner")
    if found is None:
        raise UnknownNameError("--planner", "planner", name, planner_names())
    if isinstance(found, type):
        planner = found() if issubclass(found, Planner) else found
    else:
        planner = found() if callable(found) and not isinstance(found, Planner) else found
    if not isinstance(planner, Planner):
        raise InputError(
            "--planner",
            f"{name!r} is {getattr(planner, '__name__', type(planner).__name__)}, "
            "not a homebot Planner",
            "subclass homebot.planning.planner.Planner and define _plan",
        )
    if not planner.name:
        planner.name = name  # type: ignore[misc]  # the plug-in's name is how it was named
    return planner


def check_planner(name: str, where: str = "--planner") -> None:
    """Raise an :class:`InputError` at ``where`` unless ``name`` gives a planner."""
    try:
        get_planner(name)
    except InputError as exc:
        raise InputError(where, exc.problem, exc.hint) from None
