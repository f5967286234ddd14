"""Admissible length bounds (planning/bounds.py): never above the optimum, and what they save."""

from __future__ import annotations

import pytest

import homebot.planning.clingo_planner as clingo_planner
from homebot.eval.planning_cases import make_case, small_case
from homebot.planning.atoms import Atom
from homebot.planning.bounds import LengthBounds, length_bounds
from homebot.planning.clingo_planner import ClingoPlanner
from homebot.planning.lang.ast import Domain
from homebot.planning.plan import NoPlan, Plan
from homebot.planning.planner import Limits
from homebot.planning.problem import Problem
from homebot.planning.schema import rename_problem

_LIMITS = Limits(timeout=120.0, max_horizon=40)


def _without_bounds(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(clingo_planner, "length_bounds", lambda domain, problem: None)


@pytest.mark.parametrize("index", [2, 3, 4, 5, 6, 7, 9, 10, 11, 12, 13])
def test_the_bounds_never_exceed_the_optimum(
    kejia_domain: Domain, index: int, monkeypatch: pytest.MonkeyPatch
) -> None:
    # the optimum from the route encoding searching every horizon from 0, without bounds
    case = small_case(index)
    bounds = length_bounds(kejia_domain, case.problem)
    _without_bounds(monkeypatch)
    best = ClingoPlanner().plan(kejia_domain, case.problem, _LIMITS)
    if bounds is None or isinstance(best, NoPlan):
        return
    assert isinstance(best, Plan)
    assert bounds.real <= len(best.steps), (index, case.kind, case.note)
    monkeypatch.undo()
    bounded = ClingoPlanner().plan(kejia_domain, case.problem, _LIMITS)
    assert isinstance(bounded, Plan) and len(bounded.steps) == len(best.steps)


@pytest.mark.parametrize(("rooms", "kind"), [(7, "deliver2"), (7, "deliver3"), (7, "deliver4")])
def test_deliveries_through_open_doors_are_proved_by_the_bound(
    kejia_domain: Domain, rooms: int, kind: str
) -> None:
    # one person, one gripper, every door open: the tour of separate trips is a plan,
    # and the hints lead clingo to it at once (without them 3 objects took ~20000 conflicts)
    case = make_case(rooms, kind)
    bounds = length_bounds(kejia_domain, case.problem)
    plan = ClingoPlanner().plan(kejia_domain, case.problem, Limits(max_conflicts=3000))
    assert bounds is not None and isinstance(plan, Plan)
    assert len(plan.steps) == bounds.real


@pytest.mark.parametrize("kind", ["deliver2", "closed"])
def test_the_bound_ends_the_search_at_the_first_plan(
    kejia_domain: Domain, kind: str, monkeypatch: pytest.MonkeyPatch
) -> None:
    # no proof horizons past the first plan: it has the bound's length
    problem = make_case(7, kind).problem
    solves: list[int] = []
    solve_once = clingo_planner._solve_once

    def counted(*args: object, **kwargs: object) -> object:
        solves.append(1)
        return solve_once(*args, **kwargs)  # type: ignore[arg-type]

    monkeypatch.setattr(clingo_planner, "_solve_once", counted)
    plan = ClingoPlanner().plan(kejia_domain, problem, Limits(max_conflicts=3000))
    bounds = length_bounds(kejia_domain, problem)
    assert isinstance(plan, Plan) and bounds is not None
    assert len(plan.steps) == bounds.real
    assert len(solves) <= 3


@pytest.mark.slow
@pytest.mark.parametrize("kind", ["deliver2", "closed"])
def test_two_objects_are_proved_within_a_small_budget_only_with_the_bound(
    kejia_domain: Domain, kind: str, monkeypatch: pytest.MonkeyPatch
) -> None:
    problem = make_case(30, kind).problem
    budget = Limits(max_conflicts=3000)
    plan = ClingoPlanner().plan(kejia_domain, problem, budget)
    assert isinstance(plan, Plan)
    _without_bounds(monkeypatch)
    unproved = ClingoPlanner().plan(kejia_domain, problem, budget)
    assert isinstance(unproved, NoPlan) and "no proof" in unproved.message


def test_parking_is_ruled_out_only_for_deliveries_to_one_person(kejia_domain: Domain) -> None:
    from homebot.planning.bounds import _Facts

    for kind, expected in (("deliver2", True), ("closed", True), ("mix", False), ("held", False)):
        facts = _Facts(make_case(7, kind).problem)
        variants = facts.items()
        assert variants is not None
        assert facts.one_delivery(variants) is expected, kind


def test_no_bound_outside_the_premises(kejia_domain: Domain) -> None:
    problem = make_case(7, "deliver1").problem
    rooms = sorted(str(a.args[0]) for a in problem.statics if a.pred == "room")
    other = Problem(problem.statics, problem.init, frozenset({Atom("inRoom", ("robot", rooms[0]))}))
    assert length_bounds(kejia_domain, other) is None  # a goal predicate the argument leaves out
    places = [str(a.args[0]) for a in problem.init if a.pred == "inRoom" and a.args[0] != "robot"]
    near_two = problem.with_init(problem.init | {Atom("isNear", ("robot", p)) for p in places[:2]})
    assert length_bounds(kejia_domain, near_two) is None
    assert length_bounds(kejia_domain, Problem(problem.statics, problem.init, frozenset())) == (
        LengthBounds(0, 0)
    )


def test_a_renamed_domain_gets_the_same_bounds(kejia_domain: Domain) -> None:
    from tests.test_planner_dominance import RENAME, _renamed

    names = {k: v for k, v in RENAME.items() if k not in ("moveTo", "moveIn")}
    for kind in ("deliver2", "mix", "door_goal"):
        problem = make_case(7, kind).problem
        assert length_bounds(_renamed(), rename_problem(problem, names)) == length_bounds(
            kejia_domain, problem
        )
