"""Guards for the fast clingo encoding: what makes it fast, and that plans stay shortest."""

from __future__ import annotations

import clingo
import pytest

from homebot.eval.homes import generate_home
from homebot.knowledge.policies import make_beliefs
from homebot.planning.asp import facts_to_asp, translate_domain
from homebot.planning.atoms import Atom
from homebot.planning.clingo_planner import ClingoPlanner, decode_answer, relevant_problem
from homebot.planning.lang.ast import Domain
from homebot.planning.plan import GroundAction, NoPlan, NoPlanReason, Plan
from homebot.planning.planner import Limits
from homebot.planning.problem import Problem
from homebot.planning.routes import route_tables
from homebot.planning.semantics import Model
from homebot.world.model import World


def _far_problem(world: World, n_goals: int) -> Problem:
    beliefs = make_beliefs(world, "omniscient")
    far = sorted((loc for loc in world.locations if loc.placement and loc.room != world.robot_room),
                 key=lambda loc: loc.name)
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
    ctl.add("base", [], prog.base + facts_to_asp(problem, reach))
    ctl.add("step", ["t"], prog.step)
    ctl.ground([("base", []), ("step", [clingo.Number(1)]), ("step", [clingo.Number(2)])])
    choices = [a for a in ctl.symbolic_atoms.by_signature("possible", 2)
               if a.symbol.arguments[1].number == 2
               and a.symbol.arguments[0].name == "moveIn_route"]
    rooms = len(home.rooms)
    pairs = sum(len(t) for t in reach.values())
    assert pairs > 2 * rooms  # the old (target, source) encoding would ground every pair
    assert len(choices) <= rooms


def test_decode_expands_a_route_from_its_recorded_source(kejia_domain: Domain, home: World) -> None:
    problem = relevant_problem(kejia_domain, _far_problem(home, 1))
    routes = route_tables(kejia_domain, Model(kejia_domain, problem.statics), problem.init)
    table = routes["moveIn"]
    (src, dst), path = max(table.paths.items(), key=lambda kv: len(kv[1]))
    steps = decode_answer(
        [f"occ(moveIn_route({dst}),1)", f"route(moveIn,{src},{dst},1)",
         "occ(moveTo(x,y),2)"],
        routes,
    )
    assert steps == (*path, GroundAction("moveTo", ("x", "y")))
    assert len(path) > 1


@pytest.mark.parametrize("n_goals", [1, 2])
def test_route_plans_are_as_short_as_plain_plans(
    kejia_domain: Domain, n_goals: int
) -> None:
    world = generate_home(6, 30, 5)
    problem = _far_problem(world, n_goals)
    fast = ClingoPlanner().plan(kejia_domain, problem)
    plain = ClingoPlanner(compress_routes=False).plan(kejia_domain, problem)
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
    problem = Problem(problem.statics | {Atom("location", ("nowhere_at_all",))}, problem.init,
                      problem.goal)
    res = ClingoPlanner().plan(kejia_domain, problem, Limits(max_horizon=12))
    assert isinstance(res, NoPlan)
    assert res.reason is NoPlanReason.HORIZON
