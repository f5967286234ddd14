"""Budgets that do not depend on the machine (issue 12).

A planning call's outcome is a function of the problem and its budget in
machine-independent units (horizon, clingo conflicts, Fast Downward memory);
wall time is measured and decides nothing; the limits a user may ask for
(a planning time limit, the hang guard) count CPU time (issue 12b).
"""

from __future__ import annotations

import subprocess
import sys
import time
from collections.abc import Iterator
from dataclasses import replace

import pytest

from homebot.eval.bench import episodes_of
from homebot.eval.episode import EpisodeSpec, run_scenario
from homebot.eval.homes import generate_home
from homebot.eval.scenario import loads_scenario
from homebot.knowledge.policies import make_beliefs
from homebot.planning.atoms import Atom
from homebot.planning.domain import load_domain
from homebot.planning.plan import NoPlan, NoPlanReason, Plan
from homebot.planning.planner import Limits, get_planner


@pytest.fixture(scope="module")
def sample() -> list[EpisodeSpec]:
    _, eps = episodes_of("smoke", limit=8)
    return [eps[i] for i in (0, 1, 3, 7)]


def _outcomes(eps: list[EpisodeSpec]) -> list[tuple[dict[str, object], dict[str, object]]]:
    """Rows and traces without wall-clock figures."""
    out = []
    for e in eps:
        row, trace = run_scenario(e)
        out.append((row.comparable(), trace.comparable()))
    return out


@pytest.fixture
def cpu_hog() -> Iterator[None]:
    """Two busy processes (the machine has two cores) for the length of a test."""
    hogs = [subprocess.Popen([sys.executable, "-c", "while True: pass"]) for _ in range(2)]
    try:
        time.sleep(0.2)
        yield
    finally:
        for h in hogs:
            h.kill()
            h.wait()


Outcomes = list[tuple[dict[str, object], dict[str, object]]]


@pytest.fixture(scope="module")
def alone(sample: list[EpisodeSpec]) -> Outcomes:
    """The sample's rows and traces on the machine as it is (module scope: before any hog)."""
    return _outcomes(sample)


def test_rows_beside_a_cpu_hog_are_identical(
    sample: list[EpisodeSpec], alone: Outcomes, cpu_hog: None
) -> None:
    busy = _outcomes(sample)
    assert any(row["plans"] for row, _ in busy)
    assert busy == alone


def test_a_clock_a_thousand_times_slower_changes_no_row(
    sample: list[EpisodeSpec], alone: Outcomes, monkeypatch: pytest.MonkeyPatch
) -> None:
    # every reading of a wall clock says 30 s passed: any wall-clock limit (the old 10 s
    # planning timeout, the old wall-clock hang guard of 60 s, issue 12b) would end the
    # episode; the machine-independent budgets and the CPU-time guard do not
    for name in ("perf_counter", "monotonic", "time"):
        real = getattr(time, name)
        ticks = [0]

        def slow(real=real, ticks=ticks) -> float:  # type: ignore[no-untyped-def]
            ticks[0] += 1
            return float(real()) + 30.0 * ticks[0]

        monkeypatch.setattr(time, name, slow)
    assert _outcomes(sample) == alone


def _two_goal_problem():  # type: ignore[no-untyped-def]
    w = generate_home(12, 30, 5)
    objs = [o.name for o in w.objects]
    goal = [
        Atom("isHeld", (objs[0], w.people[0].name)),
        Atom("isPlaced", (objs[1], w.objects[2].location)),
    ]
    return load_domain("kejia"), make_beliefs(w, "omniscient").problem(goal)


def test_the_conflict_budget_ends_a_search_the_same_way_every_time(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    import homebot.planning.clingo_planner as clingo_planner

    # the length bounds (planning/bounds.py) settle this problem without a single conflict;
    # the budget is about the searches that need some, so the bounds are switched off here
    monkeypatch.setattr(clingo_planner, "length_bounds", lambda domain, problem: None)
    domain, problem = _two_goal_problem()
    planner = get_planner("asp")
    small = [planner.plan(domain, problem, Limits(max_conflicts=1)) for _ in range(3)]
    for r in small:
        assert isinstance(r, NoPlan) and r.reason is NoPlanReason.SEARCH_LIMIT
        assert r.message == small[0].message and "1 conflicts" in r.message
    full = planner.plan(domain, problem, Limits())
    # the search the budget cut short ends in a plan when it may run (its length is the
    # generated home's business)
    assert isinstance(full, Plan) and len(full.steps) >= 2
    again = planner.plan(domain, problem, Limits())
    assert isinstance(again, Plan) and again.steps == full.steps
    assert Limits().timeout is None  # no wall-clock limit unless asked for


def test_a_cpu_limit_applies_only_when_asked_for() -> None:
    domain, problem = _two_goal_problem()
    r = get_planner("asp").plan(domain, problem, Limits(timeout=0.0))
    assert isinstance(r, NoPlan) and r.reason is NoPlanReason.TIMEOUT and "CPU-time" in r.message


def test_a_scenario_declares_its_search_budget() -> None:
    text = (
        "name: tight\nworld: {rooms: 12, objects: 30, seed: 5}\n"
        "command: bring me a cup\nbudget: {max_conflicts: 1, max_horizon: 30}\n"
    )
    s = loads_scenario(text)
    assert s.limits.max_conflicts == 1 and s.limits.planning_timeout is None
    budget = s.limits.budget()
    assert budget.planning == Limits(max_horizon=30, max_conflicts=1, timeout=None)
    assert (
        loads_scenario(text.replace("max_conflicts: 1", "max_conflicts: null")).limits.max_conflicts
        is None
    )
    row, _ = run_scenario(EpisodeSpec(s, "asp", 0))
    again, _ = run_scenario(EpisodeSpec(replace(s), "asp", 0))
    assert row.comparable() == again.comparable()
    assert row.status == "unreachable" and "search budget of 1 conflicts" in row.reason


@pytest.mark.parametrize("name", ["asp", "fd"])
def test_a_planning_cpu_limit_is_not_reached_by_wall_time(
    name: str, monkeypatch: pytest.MonkeyPatch
) -> None:
    # each reading of a wall clock jumps 1000 s: a wall-clock deadline of 60 s would have
    # passed at the first look; a CPU-time limit (the watchdog reads the solving thread's
    # CPU clock, Fast Downward its own) plans as without a limit
    domain, problem = _two_goal_problem()
    free = get_planner(name).plan(domain, problem, Limits())
    for clock in ("perf_counter", "monotonic", "time"):
        real = getattr(time, clock)
        ticks = [0]

        def jumps(real=real, ticks=ticks) -> float:  # type: ignore[no-untyped-def]
            ticks[0] += 1
            return float(real()) + 1000.0 * ticks[0]

        monkeypatch.setattr(time, clock, jumps)
    limited = get_planner(name).plan(domain, problem, Limits(timeout=60.0))
    assert isinstance(free, Plan) and isinstance(limited, Plan)
    assert limited.steps == free.steps
