"""The plan-execute-monitor-replan loop (owned by neither the planner nor the robot).

Before each step the executive checks that step *and every later step* of
the plan against the current beliefs, so a conflict with a later action
(a door seen closed on the way back, an object seen gone) is caught as
early as possible. After each step it folds the outcome and observations
into the beliefs. When an assumption fails (findObj sees no beer) it drops
it, remembers the location as searched, makes the next assumption by the
priors and replans; a hypothetical object is bound to the real one when it
is seen. Replans and consecutive failures are bounded, and the task ends
with a named failure rather than a loop. The episode's CPU-time hang
guard (:mod:`homebot.hang_guard`) is checked before every planning call
and every action and after every planning call; once it has passed, the
run ends ``cancelled`` with the guard's reason.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, replace

from homebot import hang_guard
from homebot.executive.memory import FailureMemory
from homebot.executive.trace import Trace
from homebot.knowledge.beliefs import Beliefs
from homebot.outcome import Outcome, Status
from homebot.planning.atoms import Atom
from homebot.planning.lang.ast import Domain
from homebot.planning.plan import GroundAction, NoPlan, Plan, validate_plan
from homebot.planning.planner import Limits, Planner
from homebot.planning.semantics import Model, model_for
from homebot.sim.backend import ActionContext, Robot
from homebot.tasks.goals import Hypothesis, SubGoal, Task, next_location

__all__ = ["Budget", "Executive", "RunResult"]


@dataclass(frozen=True)
class Budget:
    """Bounds of one task.

    ``max_replans`` bounds the replans after a failed action or a conflict. A
    replan after a search that found nothing and moved on to the next place
    is not counted: it is progress (each rules out a place), and a search ends
    by itself, with the object found or every plausible place searched
    ``search_rounds`` times (#13: an object with no known place is searched,
    not given up on). The trace's ``replans`` counts every replan.
    """

    max_replans: int = 12
    max_consecutive_failures: int = 4
    max_sim_time: float = 3600.0
    planning: Limits = Limits()
    search_rounds: int = 1  # how often every plausible place may be searched for one hypothesis


@dataclass(frozen=True)
class RunResult:
    """The end of a run: status, reason, final beliefs and the trace."""

    status: Status
    reason: str
    beliefs: Beliefs
    trace: Trace


class _Fail(Exception):
    def __init__(self, status: Status, reason: str) -> None:
        super().__init__(reason)
        self.status = status
        self.reason = reason


class Executive:
    """Runs a :class:`Task` on a backend, planning from beliefs only."""

    def __init__(
        self, domain: Domain, planner: Planner, backend: Robot, budget: Budget | None = None
    ) -> None:
        self.domain = domain
        self.planner = planner
        self.backend = backend
        self.budget = budget or Budget()

    def run(self, task: Task, beliefs: Beliefs, trace: Trace | None = None) -> RunResult:
        """Carry out every sub-goal of ``task`` in order."""
        trace = trace or Trace()
        wall0 = time.perf_counter()
        self._planning_times: list[float] = []
        self._replans = 0
        # replans counted against Budget.max_replans: all but those after a failed
        # search that made the next assumption (each such search rules out a place, so
        # a search ends by itself: found, or every plausible place searched)
        self._retries = 0
        self._searched_on = False
        self._bindings: dict[str, str] = {}
        self._rounds: dict[str, int] = {}
        self._kinds = {h.name: h.category for h in task.hypotheses}
        self._memory = FailureMemory()
        trace.goals = [g.describe() for g in task.subgoals]
        for a in beliefs.assumptions():
            trace.add(self.backend.time, "assumption", change="made", atom=str(a))
        status, reason = Status.SUCCESS, ""
        try:
            for sub in task.subgoals:
                beliefs = self._achieve(task, sub, beliefs, trace)
        except _Fail as f:
            beliefs = self._latest  # what the robot knew when it gave up
            status, reason = f.status, f.reason
        except hang_guard.HangGuardHit as hit:  # a safe point found the guard passed
            beliefs = self._latest
            status, reason = Status.CANCELLED, str(hit)
        trace.status = str(status)
        trace.reason = reason
        trace.add(self.backend.time, "task_end", status=str(status), reason=reason)
        trace.metrics.update(
            {
                "sim_time": round(self.backend.time, 3),
                "wall_time": time.perf_counter() - wall0,
                "planning_time": sum(self._planning_times),
                "planning_times": self._planning_times,
                "plans": len(trace.plans),
                "replans": self._replans,
                "actions": sum(1 for e in trace.events if e.kind == "action_end"),
                "distance": round(float(getattr(self.backend, "distance", 0.0)), 3),
            }
        )
        return RunResult(status, reason, beliefs, trace)

    # ---- one sub-goal --------------------------------------------------------------
    def _achieve(self, task: Task, sub: SubGoal, beliefs: Beliefs, trace: Trace) -> Beliefs:
        failures = 0
        first = True
        while True:
            self._latest = beliefs
            model = model_for(self.domain, beliefs.statics)
            if _satisfied(model, beliefs, sub):
                return beliefs
            if self.backend.time > self.budget.max_sim_time:
                raise _Fail(
                    Status.TIMEOUT, f"sim time budget of {self.budget.max_sim_time:g} s used"
                )
            if not first:
                self._replans += 1
                if not self._searched_on:  # a search that moved on is progress, not a retry
                    self._retries += 1
                if self._retries > self.budget.max_replans:
                    raise _Fail(
                        Status.EXECUTION_FAILED, f"gave up after {self.budget.max_replans} replans"
                    )
            first = False
            self._searched_on = False
            hang_guard.check()
            plan = self._plan(beliefs, sub, trace)
            beliefs, ok, failed = self._execute(task, sub, plan, beliefs, model, trace)
            self._latest = beliefs
            if ok:
                continue
            failures = failures + 1 if failed else 0
            if failures >= self.budget.max_consecutive_failures:
                raise _Fail(Status.EXECUTION_FAILED, f"{failures} consecutive action failures")

    def _plan(self, beliefs: Beliefs, sub: SubGoal, trace: Trace) -> Plan:
        problem = beliefs.problem(sub.goal, sub.goal_not)
        result = self.planner.plan(self.domain, problem, self.budget.planning)
        self._planning_times.append(result.planning_time)
        hang_guard.check()  # a planner stopped by the guard is not a verdict on the goal
        if isinstance(result, NoPlan):
            trace.add(
                self.backend.time, "no_plan", reason=str(result.reason), message=result.message
            )
            raise _Fail(Status.UNREACHABLE, f"no plan for {sub.describe()}: {result.message}")
        trace.plans.append(result.actions)
        trace.add(
            self.backend.time,
            "plan",
            index=len(trace.plans) - 1,
            actions=result.actions,
            planner=result.planner,
            planning_time=result.planning_time,
        )
        return result

    def _execute(
        self, task: Task, sub: SubGoal, plan: Plan, beliefs: Beliefs, model: Model, trace: Trace
    ) -> tuple[Beliefs, bool, bool]:
        """Run the plan; returns (beliefs, finished, an action failed)."""
        steps = plan.steps
        # states the rest of the plan was last checked from: while the beliefs
        # are exactly what that check predicted, the rest is known to hold
        predicted: tuple[frozenset[Atom], ...] = plan.states
        offset = 0
        # the model the predicted states come from (the plan's: same beliefs, same statics)
        predicted_by = model
        for i, step in enumerate(steps):
            model = model_for(self.domain, beliefs.statics)
            state = beliefs.state
            if i - offset < len(predicted) and predicted[i - offset] == state:
                continue_ok = True
            else:
                check = validate_plan(model, state, steps[i:], sub.goal, sub.goal_not)
                continue_ok = check.ok
                predicted, offset, predicted_by = check.states, i, model
            if not continue_ok:
                idx = (check.failed_step or 0) + i
                trace.add(
                    self.backend.time,
                    "conflict",
                    step=idx,
                    action=str(steps[idx]) if check.failed_step is not None else "",
                    reason=check.describe(steps[i:]),
                )
                trace.add(self.backend.time, "replan", cause=check.describe(steps[i:]))
                return beliefs, False, False
            refused = self._memory.refuse(step, state)
            if refused is not None:
                trace.add(self.backend.time, "refused", action=str(step), reason=refused[1])
                raise _Fail(*refused)
            hang_guard.check()
            ctx = ActionContext(dict(self._bindings), dict(self._kinds))
            t0 = self.backend.time
            trace.add(t0, "action_start", action=str(step))
            out = self.backend.execute(step, ctx)
            trace.add(
                self.backend.time,
                "action_end",
                action=str(step),
                status=str(out.status),
                reason=out.reason,
                duration=round(out.duration, 3),
                **({"details": out.details} if out.details else {}),
            )
            before = beliefs
            if not out.ok:
                self._memory.record(step, state, out)
            if out.ok:
                # the state this step leads to was predicted from this very state and model
                k = i - offset + 1
                after = predicted[k] if predicted_by is model and k < len(predicted) else None
                beliefs = self._succeeded(step, out, beliefs, model, after)
            beliefs = beliefs.observe_all(out.observations)
            if not out.ok:
                self._latest = beliefs
                beliefs = self._failed(task, step, out, beliefs, trace)
            _log_belief_change(trace, self.backend.time, before, beliefs)
            if not out.ok:
                trace.add(self.backend.time, "replan", cause=f"{step} {out.status}: {out.reason}")
                return beliefs, False, out.status is not Status.NOT_FOUND
        return beliefs, True, False

    def _succeeded(
        self,
        step: GroundAction,
        out: Outcome,
        beliefs: Beliefs,
        model: Model,
        after: frozenset[Atom] | None = None,
    ) -> Beliefs:
        """Beliefs after ``step`` did what it should (``after``: its predicted state, if known)."""
        if after is None:
            after = model.apply(step.name, step.args, beliefs.state)
        beliefs = beliefs.after_state(after, self.backend.time)
        bound = out.details.get("bound")
        if step.name == "findObj" and bound and bound != step.args[0]:
            hyp = step.args[0]
            self._bindings[hyp] = str(bound)
            beliefs = beliefs.bind(hyp, str(bound))
        return beliefs

    def _failed(
        self, task: Task, step: GroundAction, out: Outcome, beliefs: Beliefs, trace: Trace
    ) -> Beliefs:
        """Revise every assumption the failed search disproved."""
        if step.name not in ("findObj", "pickup") or out.status is not Status.NOT_FOUND:
            return beliefs
        loc = step.args[1]
        for hyp in task.hypotheses:
            if hyp.name in self._bindings:
                continue
            atom = Atom("assume", (Atom("isPlaced", (hyp.name, loc)),))
            if not beliefs.holds(atom):
                continue
            if hyp.name != step.args[0] and not _searched(beliefs, loc, hyp.category):
                continue
            beliefs = self._revise(hyp, atom, beliefs, trace, out.reason)
        return beliefs

    def _revise(
        self, hyp: Hypothesis, atom: Atom, beliefs: Beliefs, trace: Trace, reason: str
    ) -> Beliefs:
        trace.add(self.backend.time, "assumption", change="dropped", atom=str(atom), reason=reason)
        beliefs = beliefs.with_fluents((), [atom])
        loc = next_location(beliefs, hyp)
        rounds = self._rounds.get(hyp.name, 1)
        if loc is None and rounds < self.budget.search_rounds:
            # the camera may have missed it: look again, from the most likely place on
            self._rounds[hyp.name] = rounds + 1
            cats = beliefs.static.categories
            beliefs = replace(
                beliefs,
                searched=frozenset(
                    (place, cat)
                    for place, cat in beliefs.searched
                    if not (cats.is_a(hyp.category, cat) or cats.is_a(cat, hyp.category))
                ),
            )
            trace.add(self.backend.time, "search_round", hypothesis=hyp.name, round=rounds + 1)
            loc = next_location(beliefs, hyp)
        if loc is None:
            where = f" in {hyp.source}" if hyp.source else ""
            searched = sorted(
                {
                    place
                    for place, cat in beliefs.searched
                    if beliefs.static.categories.is_a(hyp.category, cat)
                    or beliefs.static.categories.is_a(cat, hyp.category)
                }
            )
            raise _Fail(
                Status.NOT_FOUND,
                f"no {hyp.category} found{where} after searching " + ", ".join(searched),
            )
        beliefs = beliefs.assume(hyp.name, hyp.category, loc, self.backend.time)
        self._searched_on = True
        trace.add(
            self.backend.time,
            "assumption",
            change="made",
            atom=f"assume(isPlaced({hyp.name},{loc}))",
        )
        return beliefs


def _searched(beliefs: Beliefs, location: str, category: str) -> bool:
    cats = beliefs.static.categories
    return any(loc == location and cats.is_a(category, c) for loc, c in beliefs.searched)


def _satisfied(model: Model, beliefs: Beliefs, sub: SubGoal) -> bool:
    state = beliefs.state
    return all(model.holds(g, state) for g in sub.goal) and not any(
        model.holds(g, state) for g in sub.goal_not
    )


def _log_belief_change(trace: Trace, t: float, before: Beliefs, after: Beliefs) -> None:
    old, new = before.state, after.state
    added = sorted(str(a) for a in new - old)
    removed = sorted(str(a) for a in old - new)
    if added or removed:
        trace.add(t, "belief", added=added, removed=removed)
