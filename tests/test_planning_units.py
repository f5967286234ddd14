"""The planner boundary as pure functions, limits, the registry and the truth/belief split."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

import homebot
from homebot.errors import InputError, UnknownNameError
from homebot.knowledge.observations import DoorObserved, LocationSearched, ObjectSeen, RobotAt
from homebot.knowledge.policies import make_beliefs
from homebot.planning.atoms import Atom, parse_atom
from homebot.planning.clingo_planner import ClingoPlanner, decode_answer, relevant_problem
from homebot.planning.lang.ast import Domain
from homebot.planning.plan import NoPlan, NoPlanReason, Plan
from homebot.planning.planner import Limits, get_planner, planner_names
from homebot.planning.routes import route_tables
from homebot.planning.semantics import Model
from homebot.world.model import DoorState, World

A = parse_atom


def test_beliefs_to_facts(kejia_home: World) -> None:
    b = make_beliefs(kejia_home, "map_and_people").assume("o_a3_1", "beer", "kitchen_table")
    p = b.problem([A("isHeld(o_a3_1,jamie)")])
    assert A("door(study_corridor1,study,corridor1)") in p.statics
    assert A("door(study_corridor1,corridor1,study)") in p.statics
    assert A("object(o_a3_1)") in p.statics and A("graspable(o_a3_1)") in p.statics
    assert A("isPlacement(oven,false)") in p.statics
    assert A("isPlacement(kitchen_table,true)") in p.statics
    assert A("human(jamie)") in p.statics
    assert A("inRoom(robot,study)") in p.init and A("empty(gripper)") in p.init
    assert A("inRoom(jamie,study)") in p.init
    assert A("assume(isPlaced(o_a3_1,kitchen_table))") in p.init
    # the demo's robot knows no objects
    assert not any(a.pred == "isPlaced" for a in p.init)
    assert p.goal == frozenset([A("isHeld(o_a3_1,jamie)")])


def test_beliefs_change_only_through_observations(kejia_home: World) -> None:
    b = make_beliefs(kejia_home)
    b2 = b.observe(ObjectSeen(3.0, "beer1", "beer", "cupboard"))
    assert b2.holds("isPlaced(beer1,cupboard)") and b2.holds("inRoom(beer1,kitchen)")
    assert not b.holds("isPlaced(beer1,cupboard)")  # beliefs are values
    assert b2.fluents[A("isPlaced(beer1,cupboard)")].provenance == "observed"
    assert b2.fluents[A("isPlaced(beer1,cupboard)")].t == 3.0
    b3 = b2.observe(LocationSearched(4.0, "cupboard", ("coke1",), "beer"))
    assert not b3.holds("isPlaced(beer1,cupboard)")
    assert ("cupboard", "beer") in b3.searched
    b4 = b3.observe(DoorObserved(5.0, "living_room_kitchen", DoorState.CLOSED))
    assert not b4.holds("open(living_room_kitchen)")
    b5 = b4.observe(RobotAt(6.0, "kitchen", "cupboard"))
    assert b5.robot_room() == "kitchen" and b5.holds("isNear(robot,cupboard)")


def test_hypothesis_binding_keeps_the_plan_names(kejia_home: World) -> None:
    b = make_beliefs(kejia_home).assume("o_a3_1", "beer", "cupboard")
    b = b.with_fluents([A("isPlaced(o_a3_1,cupboard)")], [A("assume(isPlaced(o_a3_1,cupboard))")])
    b = b.bind("o_a3_1", "beer1").observe(ObjectSeen(2.0, "beer1", "beer", "cupboard"))
    assert A("isPlaced(o_a3_1,cupboard)") in b.state  # exported under the plan's name
    assert A("object(beer1)") not in b.problem([]).statics


def test_answer_set_to_plan_is_pure() -> None:
    steps = decode_answer(
        [
            "occ(give(o1,jamie,gripper),3)",
            "occ(moveTo(jamie,study),2)",
            "occ(pickup(o1,desk,gripper),1)",
        ]
    )
    assert [str(s) for s in steps] == [
        "pickup(o1,desk,gripper)",
        "moveTo(jamie,study)",
        "give(o1,jamie,gripper)",
    ]


def test_route_steps_expand(kejia_home: World, kejia_domain: Domain) -> None:
    b = make_beliefs(kejia_home)
    p = b.problem([])
    routes = route_tables(kejia_domain, Model(kejia_domain, p.statics), p.init)
    steps = decode_answer(
        ["occ(moveIn_route(kitchen,0),1)", "route(moveIn,study,kitchen,0,1)"], routes
    )
    assert [str(s) for s in steps] == [
        "moveIn(corridor1,study,study_corridor1)",
        "moveIn(living_room,corridor1,living_room_corridor1)",
        "moveIn(kitchen,living_room,living_room_kitchen)",
    ]
    assert routes["moveIn"].costs()[("study", "kitchen", 0)] == 3


def test_relevance_drops_objects_the_goal_does_not_need(
    kejia_home: World, kejia_domain: Domain
) -> None:
    b = make_beliefs(kejia_home, "omniscient")
    p = relevant_problem(kejia_domain, b.problem([A("isHeld(beer1,jamie)")]))
    objects = {a.args[0] for a in p.statics if a.pred == "object"}
    assert objects == {"beer1"}


def test_known_object_plan(kejia_home: World, kejia_domain: Domain) -> None:
    b = make_beliefs(kejia_home, "omniscient")
    plan = ClingoPlanner().plan(kejia_domain, b.problem([A("isHeld(beer1,jamie)")]))
    assert isinstance(plan, Plan)
    assert plan.actions[3:5] == ["moveTo(cupboard,kitchen)", "pickup(beer1,cupboard,gripper)"]
    assert len(plan) == 10  # no findObj: the object is known


def test_horizon_limit_is_a_typed_no_plan(kejia_home: World, kejia_domain: Domain) -> None:
    b = make_beliefs(kejia_home).assume("o_a3_1", "beer", "kitchen_table")
    res = ClingoPlanner().plan(
        kejia_domain, b.problem([A("isHeld(o_a3_1,jamie)")]), Limits(max_horizon=4)
    )
    assert isinstance(res, NoPlan) and res.reason is NoPlanReason.HORIZON
    assert "4 steps" in res.message


def test_timeout_is_a_typed_no_plan(kejia_home: World, kejia_domain: Domain) -> None:
    b = make_beliefs(kejia_home).assume("o_a3_1", "beer", "kitchen_table")
    res = ClingoPlanner().plan(
        kejia_domain, b.problem([A("isHeld(o_a3_1,jamie)")]), Limits(timeout=0.0)
    )
    assert isinstance(res, NoPlan) and res.reason is NoPlanReason.TIMEOUT


def test_unsatisfiable_goal(kejia_home: World, kejia_domain: Domain) -> None:
    # the oven is no placement: not even the delete relaxation reaches the goal, and
    # the planner proves it instead of trying every horizon up to a cap
    b = make_beliefs(kejia_home).assume("o1", "beer", "kitchen_table")
    for limits in (Limits(max_horizon=12), Limits()):
        res = ClingoPlanner().plan(kejia_domain, b.problem([A("isPlaced(o1,oven)")]), limits)
        assert isinstance(res, NoPlan) and res.reason is NoPlanReason.UNSATISFIABLE


def test_goal_with_unknown_name(kejia_home: World, kejia_domain: Domain) -> None:
    b = make_beliefs(kejia_home)
    with pytest.raises(InputError, match="unknown name 'jamy'.*did you mean 'jamie'"):
        ClingoPlanner().plan(kejia_domain, b.problem([A("isNear(robot,jamy)")]))


def test_registry_covers_every_planner(kejia_home: World, kejia_domain: Domain) -> None:
    b = make_beliefs(kejia_home)
    for name in planner_names():
        res = get_planner(name).plan(kejia_domain, b.problem([A("inRoom(robot,kitchen)")]))
        assert isinstance(res, Plan), name
        assert res.actions[-1] == "moveIn(kitchen,living_room,living_room_kitchen)"
    with pytest.raises(UnknownNameError, match="did you mean 'asp'"):
        get_planner("aspp")


def test_planning_code_never_reads_the_world() -> None:
    """No module of planning/ imports the world, the simulator or the executive."""
    root = Path(homebot.__file__).parent / "planning"
    forbidden = ("homebot.world", "homebot.sim", "homebot.executive", "homebot.session")
    for path in root.rglob("*.py"):
        tree = ast.parse(path.read_text())
        for node in ast.walk(tree):
            names: list[str] = []
            if isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom) and node.module:
                names = [node.module]
            for n in names:
                assert not n.startswith(forbidden), f"{path.name} imports {n}"


def test_plan_follows_beliefs_not_truth(kejia_home: World, kejia_domain: Domain) -> None:
    # truth: beer1 in the cupboard; beliefs: assumed on the kitchen table
    b = make_beliefs(kejia_home).assume("o_a3_1", "beer", "kitchen_table")
    plan = ClingoPlanner().plan(kejia_domain, b.problem([A("isHeld(o_a3_1,jamie)")]))
    assert isinstance(plan, Plan)
    assert "findObj(o_a3_1,kitchen_table)" in plan.actions


def test_atom_parsing_errors() -> None:
    with pytest.raises(ValueError):
        parse_atom("isHeld(a,")
    assert parse_atom("empty") == Atom("empty")
