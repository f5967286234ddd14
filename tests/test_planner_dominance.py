"""Dominated adjacent pairs (planning/dominance.py) and the horizon that is not a fixed 40."""

from __future__ import annotations

import re

import clingo
import pytest

from homebot.eval.planning_cases import make_case
from homebot.planning.atoms import Atom
from homebot.planning.clingo_planner import ClingoPlanner
from homebot.planning.domain import domain_source, load_domain
from homebot.planning.dominance import dominance_rules
from homebot.planning.lang.ast import Domain
from homebot.planning.lang.check import checked
from homebot.planning.lang.parser import parse_domain
from homebot.planning.plan import Plan
from homebot.planning.planner import Limits
from homebot.planning.problem import Problem
from homebot.planning.schema import rename_problem

#: Kejia names → new ones, actions included (``moveTo`` → ``approach``, ``moveIn`` → ``walk``).
RENAME = {"isNear": "besides", "inRoom": "within", "moveTo": "approach", "moveIn": "walk"}


def _renamed() -> Domain:
    text, _ = domain_source("kejia")
    for old, new in RENAME.items():
        text = re.sub(rf"\b{old}\b", new, text)
    return checked(parse_domain(text, "renamed.hbd"))


def test_kejia_gets_the_route_and_move_pairs() -> None:
    problem = make_case(7, "deliver1").problem
    rules = dominance_rules(load_domain("kejia"), problem, frozenset({"moveIn"}))
    assert rules.splitlines() == [
        ":- route(moveIn,A,B,_,t-1), route(moveIn,B,C,_,t), C != A.",
        ":- occ(moveTo(_,_),t-1), occ(moveIn_route(_,_),t).",
        ":- occ(moveTo(_,_),t-1), occ(moveTo(_,_),t).",
    ]


def test_renamed_kejia_gets_the_same_pairs_under_its_own_names() -> None:
    names = {k: v for k, v in RENAME.items() if k[0].islower() and k not in ("moveTo", "moveIn")}
    problem = rename_problem(make_case(7, "deliver1").problem, names)
    rules = dominance_rules(_renamed(), problem, frozenset({"walk"}))
    assert rules.splitlines() == [
        ":- route(walk,A,B,_,t-1), route(walk,B,C,_,t), C != A.",
        ":- occ(approach(_,_),t-1), occ(walk_route(_,_),t).",
        ":- occ(approach(_,_),t-1), occ(approach(_,_),t).",
    ]


def test_no_move_pairs_when_the_robot_is_near_two_places() -> None:
    problem = make_case(7, "deliver1").problem
    near = [a for a in problem.init if a.pred == "inRoom" and a.args[0] != "robot"][:2]
    two = Problem(
        problem.statics,
        problem.init | {Atom("isNear", ("robot", str(a.args[0]))) for a in near},
        problem.goal,
        problem.goal_not,
        problem.hypotheses,
    )
    rules = dominance_rules(load_domain("kejia"), two, frozenset({"moveIn"}))
    assert rules.splitlines() == [":- route(moveIn,A,B,_,t-1), route(moveIn,B,C,_,t), C != A."]


def test_the_pairs_forbid_what_they_say() -> None:
    """A two-step horizon reached only through ``moveTo; moveTo`` becomes unsatisfiable."""
    prog = """
    possible(moveTo(a,r),1). possible(moveTo(b,r),1). possible(moveTo(b,r),2).
    possible(moveTo(a,r),2).
    1 { occ(A,T) : possible(A,T) } 1 :- T = 1..2.
    """
    rules = ":- occ(moveTo(_,_),t-1), occ(moveTo(_,_),t).\n"
    ctl = clingo.Control(["--warn=none"])
    ctl.add("base", [], prog)
    ctl.add("step", ["t"], rules)
    ctl.ground([("base", []), ("step", [clingo.Number(2)])])
    assert ctl.solve().unsatisfiable


def test_the_horizon_has_no_fixed_cap_by_default() -> None:
    assert Limits().max_horizon is None


@pytest.mark.slow  # plans and proves a 100-room delivery: about 100 s on 2 cores
def test_a_plan_longer_than_40_steps_is_found_by_default() -> None:
    """No fixed 40: the 100-room home's two-object delivery is over 40 real steps."""
    assert Limits().max_horizon is None
    case = make_case(100, "deliver2")  # (deliver1's length depends on the generated home)
    res = ClingoPlanner().plan(load_domain("kejia"), case.problem)
    assert isinstance(res, Plan) and len(res.steps) > 40
    capped = ClingoPlanner().plan(load_domain("kejia"), case.problem, Limits(max_horizon=40))
    assert not isinstance(capped, Plan)
