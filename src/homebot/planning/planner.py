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

from homebot.errors import HomebotError, UnknownNameError
from homebot.planning.lang.ast import Domain
from homebot.planning.plan import GroundAction, NoPlan, Plan, validate_plan
from homebot.planning.problem import Problem
from homebot.planning.semantics import model_for

__all__ = [
    "Limits",
    "Planner",
    "PlannerBug",
    "register_planner",
    "get_planner",
    "planner_names",
]


@dataclass(frozen=True)
class Limits:
    """Budgets of one planning call.

    ``max_horizon`` caps the plan length (solver steps in the ASP planner's
    search); ``None`` (the default) sets no fixed cap: the first plan found
    bounds the optimum, and the time budget ends a search that finds none.
    """

    timeout: float = 10.0
    max_horizon: int | None = None


class PlannerBug(HomebotError):
    """A planner returned a plan that does not replay: a bug, not bad input."""


class Planner(ABC):
    """Base class of planners (template method: ``plan`` wraps ``_plan``)."""

    name: ClassVar[str] = ""

    def plan(self, domain: Domain, problem: Problem, limits: Limits | None = None) -> Plan | NoPlan:
        """Find a plan for ``problem`` in ``domain`` within ``limits``."""
        limits = limits or Limits()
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
    """Class decorator: make ``cls`` available as ``--planner cls.name``."""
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


def planner_names() -> list[str]:
    """The names of every registered planner."""
    _load_builtin()
    return sorted(_REGISTRY)


def get_planner(name: str) -> Planner:
    """A new planner of the registered class ``name`` (with a "did you mean")."""
    _load_builtin()
    try:
        return _REGISTRY[name]()
    except KeyError:
        raise UnknownNameError("--planner", "planner", name, _REGISTRY) from None
