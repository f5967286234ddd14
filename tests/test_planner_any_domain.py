"""Relevance from the action schemas: a renamed Kejia domain with an extra action plans alike."""

from __future__ import annotations

import re

import pytest

from homebot.eval.planning_cases import make_case
from homebot.planning.atoms import Atom
from homebot.planning.clingo_planner import ClingoPlanner, compressed_problem, relevant_problem
from homebot.planning.domain import domain_source
from homebot.planning.lang.ast import Domain
from homebot.planning.lang.check import checked
from homebot.planning.lang.parser import parse_domain
from homebot.planning.plan import Plan
from homebot.planning.planner import Limits
from homebot.planning.problem import Problem
from homebot.planning.schema import kejia_renaming, relevant_domain, rename_problem
from homebot.planning.semantics import model_for

#: Kejia name → new name (predicates; ``open`` is the action's name too).
RENAME = {
    "isPlaced": "placedOn",
    "inRoom": "within",
    "isNear": "besides",
    "isHeld": "heldBy",
    "inHand": "grasped",
    "empty": "handFree",
    "open": "ajar",
    "locked": "barred",
    "graspable": "liftable",
    "isPlacement": "canHold",
}

EXTRA = """
fluent waved(human)

action wave(H: human)
    pre besides(robot, H)
    add waved(H)
end
"""


def _renamed() -> Domain:
    text, _ = domain_source("kejia")
    for old, new in RENAME.items():
        text = re.sub(rf"\b{old}\b", new, text)
    return checked(parse_domain(text + EXTRA, "renamed.hbd"))


def _to(problem: Problem) -> Problem:
    return rename_problem(problem, RENAME)


def test_schema_relevance_drops_the_extra_action_and_finds_the_renaming() -> None:
    domain = _renamed()
    problem = _to(make_case(15, "deliver2").problem)
    assert [a.name for a in domain.actions][-1] == "wave"
    small = relevant_domain(domain, problem)
    assert "wave" not in [a.name for a in small.actions]  # waved: no goal names it
    assert kejia_renaming(small) == {v: k for k, v in RENAME.items()}
    assert kejia_renaming(domain) is None  # with the extra action it is no Kejia domain
    # a goal about waving keeps the action (and so, honestly, no Kejia pruning)
    waving = Problem(problem.statics, problem.init, frozenset({Atom("waved", ("jamie",))}))
    assert "wave" in [a.name for a in relevant_domain(domain, waving).actions]


@pytest.mark.parametrize("kind", ["deliver2", "held", "detour", "door_goal"])
def test_renamed_domain_prunes_and_plans_like_kejia(kejia_domain: Domain, kind: str) -> None:
    domain = _renamed()
    case = make_case(15, kind)
    mine = _to(case.problem)
    # the same pruning: the solver sees the same facts, renamed
    small = relevant_domain(domain, mine)
    ref = compressed_problem(
        kejia_domain,
        model_for(kejia_domain, case.problem.statics),
        relevant_problem(kejia_domain, case.problem),
    )
    got = compressed_problem(small, model_for(domain, mine.statics), relevant_problem(domain, mine))
    assert ref is not None and got is not None
    assert got[0] == _to(ref[0])
    assert got[1]["moveIn"].paths == {
        k: tuple(type(s)(s.name, s.args) for s in v) for k, v in ref[1]["moveIn"].paths.items()
    }
    # and the same plan, step for step (action names renamed back)
    a = ClingoPlanner().plan(kejia_domain, case.problem, Limits(timeout=120))
    b = ClingoPlanner().plan(domain, mine, Limits(timeout=120))
    assert isinstance(a, Plan) and isinstance(b, Plan)
    back = {v: k for k, v in RENAME.items()}
    assert [(back.get(s.name, s.name), s.args) for s in b.steps] == [
        (s.name, s.args) for s in a.steps
    ]
