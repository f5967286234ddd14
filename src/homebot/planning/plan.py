"""Plans, "no plan" results and plan validation: values a replanner can use."""

from __future__ import annotations

from dataclasses import dataclass
from enum import StrEnum

from homebot.planning.atoms import Atom
from homebot.planning.semantics import Model, State

__all__ = ["GroundAction", "Plan", "NoPlan", "NoPlanReason", "Validation", "validate_plan"]


@dataclass(frozen=True)
class GroundAction:
    """A planning action with its arguments, e.g. ``moveIn(corridor1,study,study_corridor1)``."""

    name: str
    args: tuple[str, ...]

    def __str__(self) -> str:
        return f"{self.name}({','.join(self.args)})"

    @classmethod
    def parse(cls, text: str) -> GroundAction:
        """Parse ``name(a,b,c)``; raises ``ValueError`` on a malformed string.

        >>> GroundAction.parse("moveTo(kitchen_table, kitchen)").args
        ('kitchen_table', 'kitchen')
        """
        text = text.strip()
        if not text.endswith(")") or "(" not in text:
            raise ValueError(f"not an action string: {text!r} (write name(arg,...))")
        name, rest = text[:-1].split("(", 1)
        args = tuple(a.strip() for a in rest.split(",")) if rest.strip() else ()
        if not name.strip() or any(not a for a in args):
            raise ValueError(f"not an action string: {text!r} (write name(arg,...))")
        return cls(name.strip(), args)


@dataclass(frozen=True)
class Plan:
    """A sequence of actions with the state predicted after each.

    Attributes:
        steps: the actions, in order.
        states: ``len(steps) + 1`` predicted states, the initial one first.
        planner: registry name of the planner that made it.
        planning_time: wall seconds spent planning.
        horizon: the number of solver steps (a route step counts once).
    """

    steps: tuple[GroundAction, ...]
    states: tuple[State, ...]
    planner: str
    planning_time: float
    horizon: int

    @property
    def actions(self) -> list[str]:
        """The steps as the paper writes them."""
        return [str(s) for s in self.steps]

    def __len__(self) -> int:
        return len(self.steps)


class NoPlanReason(StrEnum):
    """Which limit ended planning without a plan."""

    TIMEOUT = "timeout"  # a wall-clock limit the user asked for
    HORIZON = "horizon"
    UNSATISFIABLE = "unsatisfiable"
    SEARCH_LIMIT = "search_limit"  # a machine-independent search budget (conflicts, memory)


@dataclass(frozen=True)
class NoPlan:
    """Planning ended without a plan: which limit was hit, and a message for a person."""

    reason: NoPlanReason
    message: str
    planner: str
    planning_time: float

    def __bool__(self) -> bool:
        return False


@dataclass(frozen=True)
class Validation:
    """The result of checking a plan against a state.

    ``failed_step`` is the index of the first inapplicable step (``None`` when
    every step applies); ``reasons`` says which preconditions failed there, or
    which goal atoms are missing at the end.
    """

    ok: bool
    failed_step: int | None
    reasons: tuple[str, ...]
    states: tuple[State, ...]

    def describe(self, steps: tuple[GroundAction, ...]) -> str:
        """A one-line account of the validation."""
        if self.ok:
            return "the plan is valid"
        if self.failed_step is not None:
            return (
                f"step {self.failed_step + 1} {steps[self.failed_step]} cannot run: "
                + "; ".join(self.reasons)
            )
        return "the plan ends without the goal: " + "; ".join(self.reasons)


def validate_plan(
    model: Model,
    init: State,
    steps: tuple[GroundAction, ...],
    goal: frozenset[Atom] = frozenset(),
    goal_not: frozenset[Atom] = frozenset(),
) -> Validation:
    """Replay ``steps`` from ``init``; report the first failing step or missing goal."""
    states = [init]
    state = init
    for i, step in enumerate(steps):
        chk, after = model.step(step.name, step.args, state)  # check, then apply
        if after is None:
            return Validation(False, i, chk.failed, tuple(states))
        state = after
        states.append(state)
    missing = [str(g) for g in sorted(goal) if not model.holds(g, state)]
    missing += [f"not {g}" for g in sorted(goal_not) if model.holds(g, state)]
    if missing:
        return Validation(False, None, tuple(missing), tuple(states))
    return Validation(True, None, (), tuple(states))
