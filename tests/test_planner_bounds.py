"""Admissible length bounds (planning/bounds.py): never above the optimum, and what they save."""

from __future__ import annotations

import pytest

import homebot.planning.clingo_planner as clingo_planner
from homebot.eval.planning_cases import make_case, small_case
from homebot.planning.atoms import Atom
from homebot.planning.bounds import LengthBounds, length_bounds
from homebot.planning.clingo_planner import ClingoPlanner, relevant_problem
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


def _counting(monkeypatch: pytest.MonkeyPatch) -> tuple[list[int], list[int]]:
    """Solves and their conflicts, and the steps each ground call reaches, from here on."""
    conflicts: list[int] = []
    grounded: list[int] = []
    solve_once = clingo_planner._solve_once
    ground = clingo_planner._Horizons.ground

    def counted(ctl: object, *args: object, **kwargs: object) -> object:
        out = solve_once(ctl, *args, **kwargs)  # type: ignore[arg-type]
        stats = ctl.statistics  # type: ignore[attr-defined]
        conflicts.append(int(stats["solving"]["solvers"]["conflicts"]))
        return out

    def ground_counted(self: object, upto: int) -> None:
        grounded.append(upto)
        ground(self, upto)  # type: ignore[arg-type]

    monkeypatch.setattr(clingo_planner, "_solve_once", counted)
    monkeypatch.setattr(clingo_planner._Horizons, "ground", ground_counted)
    return conflicts, grounded


def test_a_closed_door_on_the_cheapest_tour_is_opened_by_the_hints(
    kejia_domain: Domain, monkeypatch: pytest.MonkeyPatch
) -> None:
    # 7 rooms, two beers, a closed door on the way: the cheapest tour opens it (20 steps,
    # 21 without opening). Its plan has 16 solver steps, the solver bound is 14: the
    # search tries the hinted plan's horizon first and the hints (with the open step)
    # lead clingo to it. Before: no hints, 3 solves, ~5000 conflicts.
    problem = make_case(7, "closed").problem
    bounds = length_bounds(kejia_domain, problem)
    assert bounds is not None and (bounds.real, bounds.solver) == (20, 14)
    assert any("open(" in h for h in bounds.hints)
    assert bounds.hint_horizon == 16
    assert [bounds.real_at(h) for h in (14, 15, 16)] == [21, 20, 20]
    conflicts, grounded = _counting(monkeypatch)
    plan = ClingoPlanner().plan(kejia_domain, problem, Limits(max_conflicts=3000))
    assert isinstance(plan, Plan) and len(plan.steps) == 20
    assert len(conflicts) == 1 and conflicts[0] <= 100
    assert grounded == [16]


def test_a_jump_past_lower_horizons_still_finds_the_shortest_plan(
    kejia_domain: Domain, monkeypatch: pytest.MonkeyPatch
) -> None:
    # a hinted horizon two steps too high holds no plan of the bound: the search then
    # goes back to the lower horizons, whose later steps must be empty again
    problem = make_case(7, "deliver2").problem
    bounds = length_bounds(kejia_domain, problem)
    assert bounds is not None and bounds.hint_horizon is not None
    wrong = LengthBounds(bounds.real, bounds.solver, bounds.hints, bounds.hint_horizon + 2)
    monkeypatch.setattr(clingo_planner, "length_bounds", lambda domain, problem: wrong)
    conflicts, grounded = _counting(monkeypatch)
    plan = ClingoPlanner().plan(kejia_domain, problem, Limits(max_conflicts=20000))
    assert isinstance(plan, Plan) and len(plan.steps) == bounds.real
    assert grounded[0] == bounds.hint_horizon + 2 and len(conflicts) >= 2


@pytest.mark.parametrize(
    ("kind", "solver", "lengths"),
    [
        ("closed", (14, 15), (21, 20)),
        ("deliver2", (14, 15), (19, 20)),
        ("detour", (7, 8), (10, 11)),
    ],
)
def test_each_kind_of_plan_keeps_its_bounds(
    kejia_domain: Domain, kind: str, solver: tuple[int, int], lengths: tuple[int, int]
) -> None:
    # (no door opened but the goal's, another door opened): solver and real bounds each
    bounds = length_bounds(kejia_domain, make_case(7, kind).problem)
    assert bounds is not None
    assert bounds.modes == tuple(zip(solver, lengths, strict=True))
    assert bounds.real == min(lengths) and bounds.solver == min(solver)


def test_the_demo_grounds_only_up_to_the_bound(
    kejia_domain: Domain, monkeypatch: pytest.MonkeyPatch
) -> None:
    # Table 3: the bound's 7 solver steps hold the plan; grounding 10 (the old first
    # chunk) cost the demo a third of its grounding and solving
    from homebot.knowledge.policies import make_beliefs
    from homebot.world.io import load_world

    beliefs = make_beliefs(load_world("kejia_home"), "map_and_people")
    beliefs = beliefs.assume("o_a3_1", "beer", "kitchen_table")
    problem = beliefs.problem([Atom("isHeld", ("o_a3_1", "jamie"))])
    conflicts, grounded = _counting(monkeypatch)
    plan = ClingoPlanner().plan(kejia_domain, problem)
    assert isinstance(plan, Plan) and len(plan.steps) == 11
    assert grounded == [7] and len(conflicts) == 1


def _command_problem(world_name: str, text: str, policy: str = "map_and_people") -> Problem:
    """The first sub-goal's problem of a command, through the parser and the task layer."""
    from homebot.knowledge.policies import make_beliefs
    from homebot.language import parse_command
    from homebot.tasks.goals import make_task
    from homebot.world.io import load_world

    world = load_world(world_name)
    task, beliefs = make_task(parse_command(text, world), make_beliefs(world, policy))
    sub = task.subgoals[0]
    return beliefs.problem(sorted(sub.goal), sorted(sub.goal_not))


def test_three_drinks_into_a_room_are_proved_by_the_bound(
    kejia_domain: Domain, monkeypatch: pytest.MonkeyPatch
) -> None:
    # "Bring three drinks to the living room": three hypothetical drinks, goals inRoom
    # (and not inHand). Without a bound for inRoom one horizon took minutes; the bound
    # (one room, one gripper: no parking) is the optimum and the hints find its plan.
    problem = _command_problem("robocup_arena", "Bring three drinks to the living room")
    assert {g.pred for g in problem.goal} == {"inRoom"} and len(problem.goal) == 3
    bounds = length_bounds(kejia_domain, problem)
    assert bounds is not None and bounds.real == 26 and bounds.hints
    conflicts, _ = _counting(monkeypatch)
    plan = ClingoPlanner().plan(kejia_domain, problem, Limits(max_conflicts=3000))
    assert isinstance(plan, Plan) and len(plan.steps) == 26
    assert len(conflicts) == 1


@pytest.mark.parametrize(
    ("world", "text", "policy"),
    [
        ("kejia_home", "put a beer in the living room", "map_and_people"),
        pytest.param(
            "kejia_home", "put two beers in the bedroom", "omniscient", marks=pytest.mark.slow
        ),
        pytest.param(
            "robocup_arena",
            "Bring two drinks to the living room",
            "map_and_people",
            marks=pytest.mark.slow,
        ),
    ],
)
def test_room_goals_get_bounds_that_never_exceed_the_optimum(
    kejia_domain: Domain, world: str, text: str, policy: str, monkeypatch: pytest.MonkeyPatch
) -> None:
    problem = _command_problem(world, text, policy)
    bounds = length_bounds(kejia_domain, problem)
    assert bounds is not None
    _without_bounds(monkeypatch)
    best = ClingoPlanner().plan(kejia_domain, problem, _LIMITS)
    assert isinstance(best, Plan) and bounds.real <= len(best.steps)
    monkeypatch.undo()
    bounded = ClingoPlanner().plan(kejia_domain, problem, _LIMITS)
    assert isinstance(bounded, Plan) and len(bounded.steps) == len(best.steps)


def test_parking_is_ruled_out_for_transports_into_one_room(kejia_domain: Domain) -> None:
    from homebot.planning.bounds import _Facts

    into = _command_problem("robocup_arena", "Bring three drinks to the living room")
    # the drinks are assumed on the kitchen counter: bringing them to the kitchen needs
    # only findObj there, so the premise (every first pickup outside the room) fails
    home = _command_problem("robocup_arena", "Bring three drinks to the kitchen")
    for problem, expected in ((into, True), (home, False)):
        facts = _Facts(problem)
        variants = facts.items()
        assert variants is not None
        assert facts.one_delivery(variants) is expected


def test_objects_put_into_a_room_get_room_pruning(kejia_domain: Domain) -> None:
    # the task layer's goal_not inHand(O, gripper) is implied by inRoom(O, R) when O starts
    # at one place: the room argument holds, and 30 rooms shrink to the few the goal needs
    from homebot.planning.relevance import relevant_rooms

    problem = relevant_problem(kejia_domain, make_case(30, "into_room").problem)
    rooms = relevant_rooms(kejia_domain, problem)
    assert rooms is not None and len(rooms) <= 6
    obj = sorted(str(g.args[0]) for g in problem.goal)[0]
    # assumed at a second place too: two findObj could put it in two rooms, no pruning
    other = next(
        str(a.args[0]) for a in problem.statics if a.pred == "isPlacement" and a.args[1] == "true"
    )
    twice = problem.with_init(problem.init | {Atom("assume", (Atom("isPlaced", (obj, other)),))})
    assert relevant_rooms(kejia_domain, twice) is None


@pytest.mark.parametrize("rooms", [7, 30])
def test_objects_put_into_a_room_are_proved_at_the_bound(
    kejia_domain: Domain, rooms: int, monkeypatch: pytest.MonkeyPatch
) -> None:
    problem = make_case(rooms, "into_room").problem
    bounds = length_bounds(kejia_domain, problem)
    assert bounds is not None
    conflicts, _ = _counting(monkeypatch)
    plan = ClingoPlanner().plan(kejia_domain, problem, Limits(max_conflicts=3000))
    assert isinstance(plan, Plan) and len(plan.steps) == bounds.real
    assert len(conflicts) == 1


def test_a_tour_that_must_open_two_doors_counts_both(
    kejia_domain: Domain, monkeypatch: pytest.MonkeyPatch
) -> None:
    # three beers into the kitchen of a small home: two closed doors cut three of the
    # rooms the plan must visit from the others (one more door locked), so any plan opens
    # two doors; counting one left the bound at 27 against the optimum 28 (Fast Downward's)
    # and the proofs of horizons 22-27 over 120 s
    case = small_case(20, ("into_room",))
    bounds = length_bounds(kejia_domain, case.problem)
    assert bounds is not None and bounds.real == 28
    assert sum("open(" in h for h in bounds.hints) == 2
    conflicts, _ = _counting(monkeypatch)
    plan = ClingoPlanner().plan(kejia_domain, case.problem, Limits(max_conflicts=3000))
    assert isinstance(plan, Plan) and len(plan.steps) == 28
    assert len(conflicts) == 1
