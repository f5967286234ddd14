"""The executive's rules, one action at a time, for agents that choose every step.

:class:`Stepper` is the loop of :mod:`homebot.executive.loop` turned inside
out: instead of planning, it is handed one ground action, checks it against
the beliefs, runs it on the backend and folds the outcome into the beliefs
exactly as the executive does (predicted effects on success, observations,
a hypothetical object bound when seen, assumptions a failed search disproved
dropped and the next place assumed). Sub-goals are taken in order; the task
ends in success when the last one holds in the beliefs, or with the
executive's named failures (nothing left to search, too many consecutive
failures, sim time used up). :mod:`homebot.env` is built on it.
"""

from __future__ import annotations

from dataclasses import dataclass

from homebot.executive.loop import Budget, Executive, _Fail, _log_belief_change, _satisfied
from homebot.executive.trace import Trace
from homebot.knowledge.beliefs import Beliefs
from homebot.outcome import Outcome, Status
from homebot.planning.lang.ast import Domain
from homebot.planning.plan import GroundAction, NoPlan, NoPlanReason
from homebot.planning.planner import Limits, Planner
from homebot.planning.problem import Problem
from homebot.planning.semantics import model_for
from homebot.sim.backend import ActionContext, Backend
from homebot.tasks.goals import SubGoal, Task

__all__ = ["Stepper", "StepResult"]


class _AgentChooses(Planner):
    """Stands where the executive keeps its planner: here the agent chooses each action."""

    name = "agent"

    def _plan(
        self, domain: Domain, problem: Problem, limits: Limits
    ) -> tuple[GroundAction, ...] | NoPlan:
        return NoPlan(NoPlanReason.UNSATISFIABLE, "the agent chooses the actions", self.name, 0.0)


@dataclass(frozen=True)
class StepResult:
    """What one action did."""

    outcome: Outcome
    executed: bool
    """False when the action was refused before it reached the backend."""


class Stepper(Executive):
    """Runs a task one agent-chosen action at a time, by the executive's rules."""

    def __init__(self, domain: Domain, backend: Backend, budget: Budget | None = None) -> None:
        super().__init__(domain, _AgentChooses(), backend, budget)

    def start(self, task: Task, beliefs: Beliefs, trace: Trace | None = None) -> None:
        """Begin ``task`` from ``beliefs``."""
        self.task = task
        self.beliefs = beliefs
        self.trace = trace or Trace()
        self.trace.goals = [g.describe() for g in task.subgoals]
        self._bindings = {}
        self._rounds = {}
        self._kinds = {h.name: h.category for h in task.hypotheses}
        self._latest = beliefs
        self._planning_times = []
        self._replans = 0
        self.index = 0
        self.failures = 0
        self.status: Status | None = None
        self.reason = ""
        for a in beliefs.assumptions():
            self.trace.add(backend_time(self), "assumption", change="made", atom=str(a))
        self._advance()

    @property
    def done(self) -> bool:
        """True when the task has ended (successfully or not)."""
        return self.status is not None

    @property
    def subgoal(self) -> SubGoal | None:
        """The sub-goal being worked on (``None`` once the task ended)."""
        return None if self.done else self.task.subgoals[self.index]

    def _advance(self) -> None:
        model = model_for(self.domain, self.beliefs.statics)
        while self.index < len(self.task.subgoals) and _satisfied(
            model, self.beliefs, self.task.subgoals[self.index]
        ):
            self.index += 1
        if self.index == len(self.task.subgoals):
            self._end(Status.SUCCESS, "")

    def _end(self, status: Status, reason: str) -> None:
        self.status, self.reason = status, reason
        self.trace.status, self.trace.reason = str(status), reason
        self.trace.add(backend_time(self), "task_end", status=str(status), reason=reason)

    def act(self, step: GroundAction) -> StepResult:
        """Check ``step`` against the beliefs, run it, and update beliefs and the task."""
        if self.done:
            raise RuntimeError("the task has ended; reset first")
        model = model_for(self.domain, self.beliefs.statics)
        check = model.check(step.name, step.args, self.beliefs.state)
        t = backend_time(self)
        if not check.ok:
            reason = "; ".join(check.failed)
            self.trace.add(t, "conflict", step=0, action=str(step), reason=reason)
            return StepResult(Outcome(Status.PRECONDITION_FAILED, reason), executed=False)
        ctx = ActionContext(dict(self._bindings), dict(self._kinds))
        self.trace.add(t, "action_start", action=str(step))
        out = self.backend.execute(step, ctx)
        self.trace.add(
            backend_time(self),
            "action_end",
            action=str(step),
            status=str(out.status),
            reason=out.reason,
            duration=round(out.duration, 3),
            **({"details": out.details} if out.details else {}),
        )
        before = beliefs = self.beliefs
        if out.ok:
            beliefs = self._succeeded(step, out, beliefs, model)
        beliefs = beliefs.observe_all(out.observations)
        try:
            if not out.ok:
                self._latest = beliefs
                beliefs = self._failed(self.task, step, out, beliefs, self.trace)
        except _Fail as f:
            self.beliefs = self._latest
            self._end(f.status, f.reason)
            return StepResult(out, executed=True)
        _log_belief_change(self.trace, backend_time(self), before, beliefs)
        self.beliefs = self._latest = beliefs
        failed = not out.ok and out.status is not Status.NOT_FOUND
        self.failures = self.failures + 1 if failed else 0
        self._advance()
        if self.done:
            return StepResult(out, executed=True)
        if self.failures >= self.budget.max_consecutive_failures:
            self._end(Status.EXECUTION_FAILED, f"{self.failures} consecutive action failures")
        elif backend_time(self) > self.budget.max_sim_time:
            self._end(Status.TIMEOUT, f"sim time budget of {self.budget.max_sim_time:g} s used")
        return StepResult(out, executed=True)

    def give_up(self, status: Status, reason: str) -> None:
        """End the task now (the agent has no action to offer, or a step budget ran out)."""
        if not self.done:
            self._end(status, reason)


def backend_time(stepper: Executive) -> float:
    """The backend's sim time."""
    return stepper.backend.time
