"""Guards for the fast clingo encoding: what makes it fast, and that plans stay shortest."""

from __future__ import annotations

from dataclasses import replace
from typing import Any

import clingo
import pytest

from homebot.eval.fd_reference import fd_optimal
from homebot.eval.homes import generate_home
from homebot.knowledge.policies import make_beliefs
from homebot.planning import clingo_planner
from homebot.planning.asp import facts_to_asp, translate_domain
from homebot.planning.atoms import Atom
from homebot.planning.clingo_planner import ClingoPlanner, decode_answer, relevant_problem
from homebot.planning.lang.ast import Domain
from homebot.planning.plan import GroundAction, NoPlan, NoPlanReason, Plan
from homebot.planning.planner import Limits
from homebot.planning.problem import Problem
from homebot.planning.relevance import relevant_rooms, restrict_to_rooms
from homebot.planning.routes import route_tables
from homebot.planning.semantics import Model, model_for
from homebot.world.model import World


def _far_problem(world: World, n_goals: int) -> Problem:
    beliefs = make_beliefs(world, "omniscient")
    far = sorted(
        (loc for loc in world.locations if loc.placement and loc.room != world.robot_room),
        key=lambda loc: loc.name,
    )
    goal = []
    for i, loc in enumerate(far[:n_goals]):
        beliefs = beliefs.assume(f"h{i}", "beer", loc.name)
        goal.append(Atom("isHeld", (f"h{i}", world.speaker)))
    return beliefs.problem(goal)


@pytest.fixture(scope="module")
def home() -> World:
    return generate_home(12, 60, 3)


def test_route_steps_ground_once_per_target(kejia_domain: Domain, home: World) -> None:
    problem = relevant_problem(kejia_domain, _far_problem(home, 1))
    routes = route_tables(kejia_domain, Model(kejia_domain, problem.statics), problem.init)
    reach = {n: t.costs() for n, t in routes.items()}
    prog = translate_domain(kejia_domain, compress_routes=True)
    ctl = clingo.Control(["--warn=none"])
    ctl.add("base", [], prog.base + facts_to_asp(problem, routes))
    ctl.add("step", ["t"], prog.step)
    ctl.ground([("base", []), ("step", [clingo.Number(1)]), ("step", [clingo.Number(2)])])
    choices = [
        a
        for a in ctl.symbolic_atoms.by_signature("possible", 2)
        if a.symbol.arguments[1].number == 2 and a.symbol.arguments[0].name == "moveIn_route"
    ]
    rooms = len(home.rooms)
    pairs = sum(len(t) for t in reach.values())
    assert pairs > 2 * rooms  # the old (target, source) encoding would ground every pair
    assert len(choices) <= rooms


def test_decode_expands_a_route_from_its_recorded_source(kejia_domain: Domain, home: World) -> None:
    problem = relevant_problem(kejia_domain, _far_problem(home, 1))
    routes = route_tables(kejia_domain, Model(kejia_domain, problem.statics), problem.init)
    table = routes["moveIn"]
    (src, dst, v), path = max(table.paths.items(), key=lambda kv: len(kv[1]))
    steps = decode_answer(
        [
            f"occ(moveIn_route({dst},{v}),1)",
            f"route(moveIn,{src},{dst},{v},1)",
            "occ(moveTo(x,y),2)",
        ],
        routes,
    )
    assert steps == (*path, GroundAction("moveTo", ("x", "y")))
    assert len(path) > 1


@pytest.mark.parametrize("n_goals", [1, 2])
def test_route_plans_are_as_short_as_plain_plans(kejia_domain: Domain, n_goals: int) -> None:
    world = generate_home(6, 30, 8)  # a 17-step far task (feasible homes redrew seed 5's)
    problem = _far_problem(world, n_goals)
    fast = ClingoPlanner().plan(kejia_domain, problem)
    plain = ClingoPlanner(compress_routes=False).plan(kejia_domain, problem, Limits(timeout=120))
    assert isinstance(fast, Plan) and isinstance(plain, Plan)
    assert len(fast.steps) == len(plain.steps)
    assert all(Atom("isHeld", (f"h{i}", world.speaker)) in fast.states[-1] for i in range(n_goals))


def test_horizon_limit_still_gives_noplan(kejia_domain: Domain, home: World) -> None:
    problem = _far_problem(home, 2)
    res = ClingoPlanner().plan(kejia_domain, problem, Limits(max_horizon=5))
    assert isinstance(res, NoPlan)
    assert res.reason is NoPlanReason.HORIZON


def test_a_goal_no_step_can_reach_is_no_plan(kejia_domain: Domain, home: World) -> None:
    beliefs = make_beliefs(home, "map_and_people").assume("h0", "beer", home.locations[0].name)
    # a location in no room: the robot can never stand near it, so nothing is put there
    problem = beliefs.problem([Atom("isPlaced", ("h0", "nowhere_at_all"))])
    problem = Problem(
        problem.statics | {Atom("location", ("nowhere_at_all",))}, problem.init, problem.goal
    )
    res = ClingoPlanner().plan(kejia_domain, problem, Limits(max_horizon=12))
    assert isinstance(res, NoPlan)
    assert res.reason is NoPlanReason.UNSATISFIABLE  # not even the delete relaxation reaches it


# ---- room relevance ---------------------------------------------------------
def _solver_steps(plan: Plan) -> int:
    """Non-move actions plus one per run of moveIn steps (a route step)."""
    steps = 0
    prev_move = False
    for s in plan.steps:
        move = s.name == "moveIn"
        if not (move and prev_move):
            steps += 1
        prev_move = move
    return steps


def _goal_problem(
    world: World, goals: list[tuple[str, str]], policy: str = "omniscient", assume: bool = True
) -> Problem:
    """Each (place, target): a hypothetical beer at place for target (a person or placement)."""
    beliefs = make_beliefs(world, policy)
    goal = []
    for i, (place, target) in enumerate(goals):
        if assume:
            beliefs = beliefs.assume(f"h{i}", "beer", place)
        people = {p.name for p in world.people}
        goal.append(Atom("isHeld" if target in people else "isPlaced", (f"h{i}", target)))
    return beliefs.problem(goal)


def _holding(problem: Problem, obj: str) -> Problem:
    """``problem`` with ``obj`` in the robot's gripper instead of wherever it was."""
    init = frozenset(
        f for f in problem.init if f != Atom("empty", ("gripper",)) and obj not in f.names
    ) | {Atom("inHand", (obj, "gripper")), Atom("isHeld", (obj, "robot"))}
    return Problem(problem.statics, init, problem.goal, problem.goal_not, problem.hypotheses)


def _far_places(world: World) -> list[str]:
    return sorted(
        loc.name for loc in world.locations if loc.placement and loc.room != world.robot_room
    )


@pytest.mark.parametrize("seed", [1, 2])
def test_room_pruning_keeps_plans_shortest(
    kejia_domain: Domain, seed: int, monkeypatch: pytest.MonkeyPatch
) -> None:
    plain_calls: list[int] = []
    solve = clingo_planner._solve

    def no_fallback(*args: Any) -> Any:
        plain_calls.append(args[-1] is None)
        return solve(*args)

    monkeypatch.setattr(clingo_planner, "_solve", no_fallback)
    world = generate_home(8, 30, seed)
    far = _far_places(world)
    people = sorted(p.name for p in world.people)
    cases = [
        [(far[0], world.speaker)],
        [(far[-1], world.speaker), (far[len(far) // 2], world.speaker)],
        [(far[1], far[-2])],  # fetch and put down on other furniture
        [(far[2], people[-1]), (far[-3], world.speaker)],  # two different people
    ]
    problems = [_goal_problem(world, goals) for goals in cases]
    problems.append(_holding(problems[1], "h0"))  # replanning with a goal object in hand
    for goals, problem in zip([*cases, cases[1]], problems, strict=True):
        assert relevant_rooms(kejia_domain, relevant_problem(kejia_domain, problem)) is not None
        plain_calls.clear()
        pruned = ClingoPlanner().plan(kejia_domain, problem, Limits(timeout=120))
        assert plain_calls == [False], goals  # found in route mode over the kept rooms
        # the optimal reference: Fast Downward's A* with h^max over every room
        # (the unpruned route search proves the same, but takes seconds here)
        full = fd_optimal(kejia_domain, problem, 60.0)
        assert isinstance(pruned, Plan) and full.length is not None, goals
        assert len(pruned.steps) == full.length, goals


def test_relevant_rooms_are_where_the_task_happens(kejia_domain: Domain, kejia_home: World) -> None:
    beliefs = make_beliefs(kejia_home, "map_and_people").assume("o_a3_1", "beer", "kitchen_table")
    problem = relevant_problem(kejia_domain, beliefs.problem([Atom("isHeld", ("o_a3_1", "jamie"))]))
    assert relevant_rooms(kejia_domain, problem) == {"study", "kitchen"}
    solver = restrict_to_rooms(problem, frozenset({"study", "kitchen"}))
    assert Atom("inRoom", ("kitchen_table", "kitchen")) in solver.init
    assert not any("corridor1" in a.names for a in solver.statics | solver.init)


def test_no_room_pruning_without_its_premises(kejia_domain: Domain, kejia_home: World) -> None:
    beliefs = make_beliefs(kejia_home, "map_and_people").assume("o_a3_1", "beer", "kitchen_table")
    problem = relevant_problem(kejia_domain, beliefs.problem([Atom("isHeld", ("o_a3_1", "jamie"))]))
    held = _holding(problem, "o_a3_1")
    assert relevant_rooms(kejia_domain, held) is not None  # the goal's object: never parked
    other = Problem(held.statics, held.init, frozenset({Atom("inRoom", ("robot", "kitchen"))}))
    # a held object no goal names is parked in the robot's room (the study has its desk) ...
    assert relevant_rooms(kejia_domain, other) == {"study", "kitchen"}
    no_spot = Problem(
        held.statics - {Atom("isPlacement", (p, "true")) for p in ("desk", "bookshelf")},
        held.init,
        other.goal,
    )
    assert relevant_rooms(kejia_domain, no_spot) is None  # ... else it may be parked anywhere
    two_grippers = Problem(
        problem.statics | {Atom("gripper", ("left",))},
        problem.init | {Atom("empty", ("left",))},
        problem.goal,
    )
    assert relevant_rooms(kejia_domain, two_grippers) is None
    negated = Problem(
        problem.statics, problem.init, problem.goal, frozenset({Atom("inRoom", ("robot", "study"))})
    )
    assert relevant_rooms(kejia_domain, negated) is None
    doors = Problem(problem.statics, problem.init, frozenset({Atom("open", ("study_corridor1",))}))
    assert relevant_rooms(kejia_domain, doors) == {"study", "corridor1", "kitchen"}  # both sides
    assert relevant_rooms(replace(kejia_domain, name="kejia_copy"), problem) is not None
    edited = replace(kejia_domain, actions=kejia_domain.actions[:-1])  # no open(D)
    assert relevant_rooms(edited, problem) is None


def test_restricted_route_tables_keep_whole_graph_paths(kejia_domain: Domain, home: World) -> None:
    problem = relevant_problem(kejia_domain, _far_problem(home, 1))
    model = model_for(kejia_domain, problem.statics)
    full = route_tables(kejia_domain, model, problem.init)["moveIn"]
    keep = frozenset(sorted(r.name for r in home.rooms)[::3])
    part = route_tables(kejia_domain, model, problem.init, places=keep)["moveIn"]
    assert part.paths
    assert all(src in keep and dst in keep for src, dst, _ in part.paths)
    assert all(full.paths[k] == v for k, v in part.paths.items())
    # cached: the same facts give equal tables
    assert route_tables(kejia_domain, model, problem.init, places=keep)["moveIn"] == part
    assert model_for(kejia_domain, problem.statics) is model


def test_a_deadline_inside_a_solve_is_a_timeout(kejia_domain: Domain, home: World) -> None:
    # unpruned two-object search: its solving takes far longer than the budget
    problem = _far_problem(home, 2)
    res = ClingoPlanner(prune_rooms=False).plan(kejia_domain, problem, Limits(timeout=0.02))
    assert isinstance(res, NoPlan)
    assert res.reason is NoPlanReason.TIMEOUT
    # the first call's watchdog is gone: a later call with time to spare plans
    assert isinstance(ClingoPlanner().plan(kejia_domain, problem, Limits(timeout=120)), Plan)
