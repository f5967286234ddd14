"""The paper's Table 3 and Table 4 plans, from the demo's beliefs."""

from __future__ import annotations

import pytest

from homebot.knowledge.observations import RobotAt
from homebot.knowledge.policies import make_beliefs
from homebot.planning.atoms import parse_atom
from homebot.planning.clingo_planner import ClingoPlanner
from homebot.planning.lang.ast import Domain
from homebot.planning.plan import Plan
from homebot.world.model import World

TABLE3 = [
    "moveIn(corridor1,study,study_corridor1)",
    "moveIn(living_room,corridor1,living_room_corridor1)",
    "moveIn(kitchen,living_room,living_room_kitchen)",
    "moveTo(kitchen_table,kitchen)",
    "findObj(o_a3_1,kitchen_table)",
    "pickup(o_a3_1,kitchen_table,gripper)",
    "moveIn(living_room,kitchen,living_room_kitchen)",
    "moveIn(corridor1,living_room,living_room_corridor1)",
    "moveIn(study,corridor1,study_corridor1)",
    "moveTo(jamie,study)",
    "give(o_a3_1,jamie,gripper)",
]

TABLE4 = [
    "moveTo(cupboard,kitchen)",
    "findObj(o_a3_1,cupboard)",
    "pickup(o_a3_1,cupboard,gripper)",
    "moveIn(living_room,kitchen,living_room_kitchen)",
    "moveIn(corridor1,living_room,living_room_corridor1)",
    "moveIn(study,corridor1,study_corridor1)",
    "moveTo(jamie,study)",
    "give(o_a3_1,jamie,gripper)",
]

GOAL = [parse_atom("isHeld(o_a3_1,jamie)")]


@pytest.mark.parametrize("compress", [True, False], ids=["routes", "plain"])
def test_table3(kejia_home: World, kejia_domain: Domain, compress: bool) -> None:
    beliefs = make_beliefs(kejia_home, "map_and_people").assume("o_a3_1", "beer", "kitchen_table")
    plan = ClingoPlanner(compress_routes=compress).plan(kejia_domain, beliefs.problem(GOAL))
    assert isinstance(plan, Plan)
    assert plan.actions == TABLE3
    # the predicted final state has the beer with jamie
    assert parse_atom("isHeld(o_a3_1,jamie)") in plan.states[-1]
    assert len(plan.states) == len(TABLE3) + 1


@pytest.mark.parametrize("compress", [True, False], ids=["routes", "plain"])
def test_table4(kejia_home: World, kejia_domain: Domain, compress: bool) -> None:
    beliefs = (
        make_beliefs(kejia_home, "map_and_people")
        .observe(RobotAt(5.0, "kitchen", "kitchen_table"))
        .assume("o_a3_1", "beer", "cupboard")
    )
    plan = ClingoPlanner(compress_routes=compress).plan(kejia_domain, beliefs.problem(GOAL))
    assert isinstance(plan, Plan)
    assert plan.actions == TABLE4
