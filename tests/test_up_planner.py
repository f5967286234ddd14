"""The classical planners ("fd", "up"): valid, shortest plans that run in the simulator."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest
from tests.test_pddl import TINY

from homebot.errors import InputError, UnknownNameError
from homebot.eval.homes import generate_home
from homebot.executive.loop import Executive
from homebot.knowledge.policies import make_beliefs
from homebot.language.frames import Frame, FrameAction
from homebot.outcome import Status
from homebot.planning.atoms import parse_atom
from homebot.planning.clingo_planner import ClingoPlanner
from homebot.planning.lang.ast import Domain
from homebot.planning.lang.check import checked
from homebot.planning.lang.parser import parse_domain
from homebot.planning.plan import NoPlan, NoPlanReason, Plan, validate_plan
from homebot.planning.planner import _REGISTRY, Limits, get_planner, planner_names, register_planner
from homebot.planning.problem import Problem
from homebot.planning.semantics import Model
from homebot.planning.up_planner import FastDownwardPlanner, UnifiedPlanner
from homebot.session import DEMO_COMMAND, Episode, run_episode
from homebot.sim.symbolic import SymbolicBackend
from homebot.tasks.goals import SubGoal, Task
from homebot.world.model import World

A = parse_atom
CLASSICAL = ["fd", "up"]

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


@pytest.fixture(scope="module")
def omniscient(kejia_home: World) -> Problem:
    """Every object known where it is; the goal needs no assumption."""
    return make_beliefs(kejia_home, "omniscient").problem([A("isHeld(beer1,jamie)")])


@pytest.fixture(scope="module")
def table3(kejia_home: World) -> Problem:
    """The paper's Table 3 beliefs: a beer assumed on the kitchen table."""
    beliefs = make_beliefs(kejia_home).assume("o_a3_1", "beer", "kitchen_table")
    return beliefs.problem([A("isHeld(o_a3_1,jamie)")])


def test_classical_planners_are_registered() -> None:
    names = planner_names()
    assert {"asp", "fd", "up"} <= set(names)
    assert isinstance(get_planner("fd"), FastDownwardPlanner)
    assert isinstance(get_planner("up"), UnifiedPlanner)


@pytest.mark.parametrize("name", CLASSICAL)
def test_plan_without_assumptions_validates_and_is_shortest(
    name: str, kejia_domain: Domain, omniscient: Problem
) -> None:
    plan = get_planner(name).plan(kejia_domain, omniscient)
    assert isinstance(plan, Plan) and plan.planner == name
    # Planner.plan replays every plan already; check it here too, independently
    model = Model(kejia_domain, omniscient.statics)
    assert validate_plan(model, omniscient.init, plan.steps, omniscient.goal).ok
    assert plan.actions[4] == "pickup(beer1,cupboard,gripper)"
    exact = ClingoPlanner(compress_routes=False).plan(kejia_domain, omniscient)
    routes = ClingoPlanner().plan(kejia_domain, omniscient)
    assert isinstance(exact, Plan) and isinstance(routes, Plan)
    assert len(plan) == len(exact) == len(routes) == 10


@pytest.mark.parametrize("name", CLASSICAL)
def test_open_world_assumptions_are_ordinary_predicates(
    name: str, kejia_domain: Domain, table3: Problem
) -> None:
    plan = get_planner(name).plan(kejia_domain, table3)
    assert isinstance(plan, Plan)
    assert len(plan) == len(TABLE3)
    assert "findObj(o_a3_1,kitchen_table)" in plan.actions
    assert plan.actions[-1] == TABLE3[-1]


@pytest.mark.parametrize("name", CLASSICAL)
def test_plan_runs_to_success_in_the_symbolic_simulator(
    name: str, kejia_home: World, kejia_domain: Domain
) -> None:
    beliefs = make_beliefs(kejia_home, "omniscient")
    goal = frozenset([A("isHeld(beer1,jamie)")])
    task = Task(
        (Frame(FrameAction.GET, "beer1", None, "jamie"),),
        (SubGoal(Frame(FrameAction.GET, "beer1", None, "jamie"), goal),),
        (),
    )
    backend = SymbolicBackend(kejia_home, seed=0)
    result = Executive(kejia_domain, get_planner(name), backend).run(task, beliefs)
    assert result.status is Status.SUCCESS, result.reason
    assert result.trace.plans[0][-1] == "give(beer1,jamie,gripper)"
    assert len(result.trace.plans[0]) == 10
    assert result.beliefs.holds("isHeld(beer1,jamie)")


@pytest.mark.parametrize("name", CLASSICAL)
def test_no_plan_within_the_horizon(name: str, kejia_domain: Domain, omniscient: Problem) -> None:
    res = get_planner(name).plan(kejia_domain, omniscient, Limits(max_horizon=6))
    assert isinstance(res, NoPlan) and not res
    assert res.reason is NoPlanReason.HORIZON and res.planner == name
    assert "10 steps, more than 6" in res.message


def test_a_bounded_search_says_horizon(kejia_domain: Domain, omniscient: Problem) -> None:
    planner = FastDownwardPlanner(search="astar(blind(),bound={bound})")
    res = planner.plan(kejia_domain, omniscient, Limits(max_horizon=6))
    assert isinstance(res, NoPlan) and res.reason is NoPlanReason.HORIZON
    assert "at most 6 steps" in res.message
    assert isinstance(planner.plan(kejia_domain, omniscient, Limits(max_horizon=10)), Plan)


@pytest.mark.parametrize("name", CLASSICAL)
def test_unreachable_goal_is_unsatisfiable(
    name: str, kejia_domain: Domain, omniscient: Problem
) -> None:
    # the oven is no placement: nothing can be put there
    p = Problem(omniscient.statics, omniscient.init, frozenset([A("isPlaced(beer1,oven)")]))
    res = get_planner(name).plan(kejia_domain, p)
    assert isinstance(res, NoPlan) and res.reason is NoPlanReason.UNSATISFIABLE


@pytest.mark.parametrize("name", CLASSICAL)
def test_timeout_is_respected(name: str, kejia_domain: Domain, omniscient: Problem) -> None:
    res = get_planner(name).plan(kejia_domain, omniscient, Limits(timeout=0.0))
    assert isinstance(res, NoPlan) and res.reason is NoPlanReason.TIMEOUT


@pytest.fixture
def user_planner() -> Iterator[str]:
    """A planner a user adds by registering a class (taken out of the registry afterwards)."""

    @register_planner
    class BlindFastDownward(FastDownwardPlanner):
        """Fast Downward with uninformed A*, registered by 'the user'."""

        name = "user_blind_fd"

        def __init__(self) -> None:
            super().__init__(search="astar(blind(),bound={bound})")

    yield BlindFastDownward.name
    _REGISTRY.pop(BlindFastDownward.name, None)


def test_a_user_registered_planner_runs_an_episode(kejia_home: World, user_planner: str) -> None:
    assert user_planner in planner_names()
    result, _ = run_episode(Episode(kejia_home, DEMO_COMMAND, planner=user_planner))
    assert result.status is Status.SUCCESS, result.reason
    first = result.trace.plans[0]
    assert len(first) == len(TABLE3) and first[4] == TABLE3[4] and first[-1] == TABLE3[-1]
    planners = {e.get("planner") for e in result.trace.to_json()["events"] if "planner" in e}
    assert planners == {user_planner}


def test_a_named_engine_plans_a_strips_domain_and_refuses_what_it_cannot(
    kejia_domain: Domain, omniscient: Problem
) -> None:
    tiny = checked(parse_domain(TINY, "tiny.hbd"))
    p = Problem(
        frozenset(A(s) for s in ("spot(s1)", "spot(s2)", "spot(s3)", "link(s1,s2)", "link(s2,s3)")),
        frozenset([A("at(r,s1)")]),
        frozenset([A("visited(s3)")]),
    )
    plan = UnifiedPlanner(engine="pyperplan").plan(tiny, p)
    assert isinstance(plan, Plan) and plan.actions == ["go(s2)", "go(s3)"]
    with pytest.raises(InputError, match="conditional_effects"):
        UnifiedPlanner(engine="pyperplan").plan(kejia_domain, omniscient)
    with pytest.raises(UnknownNameError, match="unified-planning engine 'nosuch'"):
        UnifiedPlanner(engine="nosuch").plan(kejia_domain, omniscient)


@pytest.mark.parametrize("cls", [FastDownwardPlanner, UnifiedPlanner])
def test_every_call_can_keep_its_pddl_files(
    cls: type[FastDownwardPlanner] | type[UnifiedPlanner],
    tmp_path: Path,
    kejia_domain: Domain,
    omniscient: Problem,
    table3: Problem,
) -> None:
    planner = cls(pddl_dir=tmp_path)
    assert isinstance(planner.plan(kejia_domain, omniscient), Plan)
    assert isinstance(planner.plan(kejia_domain, table3), Plan)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["plan_001", "plan_002"]
    second = (tmp_path / "plan_002" / "problem.pddl").read_text()
    assert "(assume_isPlaced o_a3_1 kitchen_table)" in second
    assert (tmp_path / "plan_001" / "domain.pddl").read_text().startswith("; generated by homebot")


@pytest.mark.parametrize("seed", [1, 3])
def test_as_short_as_the_asp_planner_on_generated_homes(kejia_domain: Domain, seed: int) -> None:
    world = generate_home(8 + seed, 40, seed)
    person = sorted(p.name for p in world.people)[0]
    # two objects in two rooms, neither the robot's nor the person's: a long plan whatever
    # the generator puts where (the robot drives to both rooms and back to the person)
    near = {world.robot_room, world.person(person).room}
    rooms: dict[str, str] = {}
    for o in sorted(world.objects, key=lambda o: o.name):
        room = world.location(o.location).room
        if room not in near and room not in rooms.values():
            rooms[o.name] = room
    first, second = list(rooms)[:2]
    goal = [A(f"isHeld({first},{person})"), A(f"isHeld({second},{person})")]
    problem = make_beliefs(world, "omniscient").problem(goal)
    fd = get_planner("fd").plan(kejia_domain, problem)
    asp = get_planner("asp").plan(kejia_domain, problem)
    assert isinstance(fd, Plan) and isinstance(asp, Plan)
    assert len(fd) == len(asp) > 10


MULTI = """
domain multi
type a
type b
type c < a, b
fluent marked(b)
action mark(X: b)
    pre not marked(X)
    add marked(X)
end
"""


def test_a_type_split_off_the_tree_keeps_its_members(tmp_path: Path) -> None:
    """``c < a, b``: c sits under a in PDDL; b's members (b1 and c1) are found by is_b."""
    multi = checked(parse_domain(MULTI, "multi.hbd"))
    statics = frozenset(A(s) for s in ("a(a1)", "b(b1)", "c(c1)"))
    goal = frozenset([A("marked(c1)"), A("marked(b1)")])
    planner = FastDownwardPlanner(pddl_dir=tmp_path)
    plan = planner.plan(multi, Problem(statics, frozenset(), goal))
    assert isinstance(plan, Plan) and sorted(plan.actions) == ["mark(b1)", "mark(c1)"]
    text = (tmp_path / "plan_001" / "domain.pddl").read_text()
    assert "c_t - a_t" in text and ":parameters (?x - object)" in text
    assert ":precondition (and (is_b ?x) (not (marked ?x)))" in text
    res = planner.plan(multi, Problem(statics, frozenset(), frozenset([A("marked(a1)")])))
    assert isinstance(res, NoPlan) and res.reason is NoPlanReason.UNSATISFIABLE


@pytest.mark.parametrize("name", CLASSICAL)
def test_the_planner_process_keeps_out_of_the_working_directory(
    name: str,
    kejia_domain: Domain,
    omniscient: Problem,
    tmp_path: Path,
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    """Fast Downward's translator writes ``output.sas``; in the caller's folder two planning
    processes (an evaluation's workers) overwrite each other's file: crashes, wrong
    "unreachable" and another problem's plan (issue 7). A folder ``output.sas`` in the
    working directory makes any use of it fail."""
    monkeypatch.chdir(tmp_path)
    (tmp_path / "output.sas").mkdir()
    plan = get_planner(name).plan(kejia_domain, omniscient)
    assert isinstance(plan, Plan) and len(plan) == 10
    assert sorted(p.name for p in tmp_path.iterdir()) == ["output.sas"]


def test_fast_downward_gets_a_cpu_limit_and_a_far_wall_backstop() -> None:
    from homebot.cpu_clock import BACKSTOP_FACTOR
    from homebot.planning.up_planner import _backstop, _cpu_limit_args, _private_sas_file

    # the limit is CPU time, Fast Downward's own (whole seconds, rounded up)
    assert _cpu_limit_args(Limits()) == [] and _backstop(Limits()) is None
    assert _cpu_limit_args(Limits(timeout=0.3)) == ["--overall-time-limit", "1s"]
    assert _cpu_limit_args(Limits(timeout=12.5)) == ["--overall-time-limit", "13s"]
    assert _backstop(Limits(timeout=12.5)) == 13 * BACKSTOP_FACTOR
    # unified-planning's Fast Downward engines get it through their driver command

    class _Engine:
        def _base_cmd(self, plan_filename: str) -> list[str]:
            return ["fd", "--plan-file", plan_filename]

    engine = _Engine()
    _private_sas_file(engine, _cpu_limit_args(Limits(timeout=2.0)))
    cmd = engine._base_cmd("/tmp/x/plan")
    assert cmd[-2:] == ["--overall-time-limit", "2s"] and "--sas-file" in cmd
