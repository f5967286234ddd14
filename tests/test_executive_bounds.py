"""Every bound of the executive, at its exact value (off by one must fail here).

The bounds: consecutive failed plan executions (``max_consecutive_failures``,
reset by a search that finds nothing or a conflict), replans
(``max_replans``; a search that moves on to the next place is not counted)
and sim time (``max_sim_time``, checked before each plan).
"""

from __future__ import annotations

import pytest

from homebot.executive.loop import Budget, Executive, RunResult
from homebot.executive.trace import Trace
from homebot.knowledge.policies import make_beliefs
from homebot.language.frames import Frame, FrameAction
from homebot.outcome import Outcome, Status
from homebot.planning.domain import load_domain
from homebot.planning.plan import GroundAction
from homebot.planning.planner import get_planner
from homebot.sim.backend import ActionContext
from homebot.sim.faults import Faults
from homebot.sim.symbolic import SymbolicBackend
from homebot.tasks.goals import make_task
from homebot.world.io import load_world
from homebot.world.model import World


class _Scripted(SymbolicBackend):
    """The symbolic backend, except that the n-th call of an action may be scripted."""

    def __init__(
        self, world: World, script: dict[str, list[Status | None]], faults: Faults | None = None
    ) -> None:
        super().__init__(world, seed=0, faults=faults)
        self.script = {k: list(v) for k, v in script.items()}

    def execute(self, action: GroundAction, context: ActionContext) -> Outcome:
        todo = self.script.get(action.name)
        status = todo.pop(0) if todo else None
        if status is None:
            return super().execute(action, context)
        self._time += 1.0
        return Outcome(status, f"scripted {status}", duration=1.0)


def _run(
    budget: Budget, script: dict[str, list[Status | None]], faults: Faults | None = None
) -> RunResult:
    world = load_world("kejia_home")
    task, beliefs = make_task(
        [Frame(FrameAction.GET, "beer", "kitchen", "jamie")], make_beliefs(world)
    )
    backend = _Scripted(world, script, faults)
    return Executive(load_domain("kejia"), get_planner("asp"), backend, budget).run(
        task, beliefs, Trace()
    )


def _failed_actions(result: RunResult, name: str) -> int:
    return sum(
        1
        for e in result.trace.events
        if e.kind == "action_end"
        and e.data["action"].startswith(name)
        and e.data["status"] != "success"
    )


F = Status.EXECUTION_FAILED


def test_the_unscripted_run_succeeds() -> None:
    assert _run(Budget(), {}).status is Status.SUCCESS


@pytest.mark.parametrize("bound", [1, 2, 3, 4])
def test_the_consecutive_failure_bound_is_exact(bound: int) -> None:
    result = _run(Budget(max_consecutive_failures=bound, max_replans=50), {"moveTo": [F] * 20})
    assert result.status is Status.EXECUTION_FAILED
    assert result.reason == f"{bound} consecutive action failures"
    assert _failed_actions(result, "moveTo") == bound
    assert len(result.trace.plans) == bound


def test_a_search_that_finds_nothing_resets_the_failure_count() -> None:
    # three failures, a look that finds nothing (not a failure of the robot), four more
    script = {"moveTo": [F, F, F, None, F, F, F, F], "findObj": [Status.NOT_FOUND]}
    result = _run(Budget(max_consecutive_failures=4, max_replans=50), script)
    assert result.reason == "4 consecutive action failures"
    assert _failed_actions(result, "moveTo") == 7
    assert _failed_actions(result, "findObj") >= 1


@pytest.mark.parametrize("bound", [0, 1, 2, 3])
def test_the_replan_bound_is_exact(bound: int) -> None:
    # every moveTo fails: each failure makes a new plan, none of them a search moving on
    budget = Budget(max_replans=bound, max_consecutive_failures=50)
    result = _run(budget, {"moveTo": [F] * 20})
    assert result.status is Status.EXECUTION_FAILED
    assert result.reason == f"gave up after {bound} replans"
    assert len(result.trace.plans) == bound + 1
    assert _failed_actions(result, "moveTo") == bound + 1


@pytest.mark.parametrize("bound", [0, 3])
def test_a_search_moving_on_is_not_a_replan_against_the_bound(bound: int) -> None:
    # a blind camera: every search finds nothing and the next place is assumed; the
    # search ends by itself, when every plausible place was searched search_rounds times
    budget = Budget(max_replans=bound, search_rounds=2)
    result = _run(budget, {}, Faults(miss_prob=1.0))
    assert result.status is Status.NOT_FOUND, result.reason
    assert result.reason.startswith("no beer found in kitchen after searching ")
    searches = _failed_actions(result, "findObj")
    assert searches > bound + 1 and len(result.trace.plans) == searches
    assert result.trace.metrics["replans"] == searches - 1  # still reported, all of them


def test_an_object_with_no_place_is_searched_past_the_replan_bound() -> None:
    # robocup_arena: the mug (no place given) is on the 14th placement the search tries,
    # more than Budget.max_replans (12) searches away
    from homebot.api import run

    result = run("bring me the mug", world="robocup_arena")
    assert result.status == "success", result.reason
    assert result.trace.metrics["replans"] > Budget().max_replans


def test_the_sim_time_bound_is_checked_before_each_plan() -> None:
    # at t = 0 the budget of 0 s is not yet overrun: one plan is made and run
    result = _run(Budget(max_sim_time=0.0), {"moveTo": [F]})
    assert result.status is Status.TIMEOUT
    assert len(result.trace.plans) == 1
    assert result.reason == "sim time budget of 0 s used"
