"""The scenario catalogue: world, command, expected outcome, run through the whole loop."""

from __future__ import annotations

import json
from dataclasses import dataclass, replace

import pytest
from tests.test_paper_plans import TABLE3, TABLE4

from homebot.cli import main
from homebot.executive.loop import RunResult
from homebot.session import Episode, run_episode
from homebot.sim.symbolic import SymbolicBackend
from homebot.world.model import DoorState, World


def _run(world: World, command: str, seed: int = 0) -> tuple[RunResult, SymbolicBackend]:
    result, backend = run_episode(Episode(world=world, command=command, seed=seed))
    assert isinstance(backend, SymbolicBackend)
    return result, backend


def test_demo_json_matches_the_paper(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["demo", "--json"]) == 0
    trace = json.loads(capsys.readouterr().out)
    assert trace["frames"] == ["action(robot, get, beer, kitchen, jamie), number(1, beer)"]
    assert trace["plans"][0] == TABLE3
    assert trace["plans"][1] == TABLE4
    assert len(trace["plans"]) == 2
    ends = [e for e in trace["events"] if e["kind"] == "action_end"]
    first_find = next(e for e in ends if e["action"] == "findObj(o_a3_1,kitchen_table)")
    assert first_find["status"] == "not_found"
    belief = next(e for e in trace["events"] if e["kind"] == "belief" and e["t"] == first_find["t"])
    for obj in ("cup1", "bottle1", "bowl1"):
        assert f"isPlaced({obj},kitchen_table)" in belief["added"]
    assert not any("beer" in a for a in belief["added"])
    made = [
        e["atom"] for e in trace["events"] if e["kind"] == "assumption" and e["change"] == "made"
    ]
    assert made == ["assume(isPlaced(o_a3_1,kitchen_table))", "assume(isPlaced(o_a3_1,cupboard))"]
    assert trace["outcome"] == {"status": "success", "reason": ""}
    assert trace["metrics"]["replans"] == 1
    assert trace["metrics"]["sim_time"] > 60.0  # plausible durations, not zero


def test_demo_truth_beer_with_jamie(kejia_home: World) -> None:
    result, backend = _run(kejia_home, "Bring a beer from the kitchen for me")
    assert result.status == "success"
    assert backend.holders == {"beer1": "jamie"}
    assert "beer1" not in {o.name for o in backend.truth.objects}


def test_beer_really_on_the_kitchen_table_no_replan(kejia_home: World) -> None:
    world = kejia_home.with_object_on("beer1", "kitchen_table")
    result, backend = _run(world, "Bring a beer from the kitchen for me")
    assert result.status == "success"
    assert result.trace.plans == [TABLE3]
    assert result.trace.metrics["replans"] == 0
    assert backend.holders == {"beer1": "jamie"}


def test_no_beer_in_the_kitchen_is_a_named_failure(kejia_home: World) -> None:
    world = kejia_home.without_object("beer1")
    result, _ = _run(world, "Bring a beer from the kitchen for me")
    assert result.status == "not_found"
    for place in ("kitchen_table", "cupboard", "refrigerator"):
        assert place in result.reason
    assert "beer" in result.reason
    # it searched each plausible place once, not in a loop
    finds = [
        e.data["action"]
        for e in result.trace.events
        if e.kind == "action_end" and e.data["action"].startswith("findObj")
    ]
    assert finds == [
        "findObj(o_a3_1,kitchen_table)",
        "findObj(o_a3_1,cupboard)",
        "findObj(o_a3_1,refrigerator)",
    ]


def test_take_coke_and_put_it_on_the_dining_table(kejia_home: World) -> None:
    result, backend = _run(
        kejia_home, "Take the coke from the cupboard and put it on the dining table"
    )
    assert result.status == "success"
    on_table = {o.name for o in backend.truth.objects_on("dining_table")}
    assert on_table & {"coke1", "coke2"}
    assert backend.holders == {}


def test_closed_door_noticed_and_route_changed(kejia_home: World) -> None:
    world = kejia_home.with_door_state("living_room_corridor1", DoorState.CLOSED)
    result, backend = _run(world, "Bring a beer from the kitchen for me")
    assert result.status == "success"
    ends = [e for e in result.trace.events if e.kind == "action_end"]
    blocked = [e for e in ends if e.data["status"] == "blocked"]
    assert blocked and "living_room_corridor1" in blocked[0].data["action"]
    removed = [
        e
        for e in result.trace.events
        if e.kind == "belief" and "open(living_room_corridor1)" in e.data["removed"]
    ]
    assert removed, "the beliefs must record the door closed"
    later = [a for p in result.trace.plans[1:] for a in p]
    # the new plan opens the door (the optimal way since the planner may open doors in
    # route mode) or goes around through the dining room
    assert any(a == "open(living_room_corridor1)" or "dining_room" in a for a in later)
    assert backend.holders == {"beer1": "jamie"}


def test_bring_me_two_cokes(kejia_home: World) -> None:
    result, backend = _run(kejia_home, "Bring me two cokes")
    assert result.status == "success"
    assert backend.holders == {"coke1": "jamie", "coke2": "jamie"}


def test_same_seed_same_trace(kejia_home: World) -> None:
    a, _ = _run(kejia_home, "Bring a beer from the kitchen for me", seed=3)
    b, _ = _run(kejia_home, "Bring a beer from the kitchen for me", seed=3)
    assert json.dumps(a.trace.comparable()) == json.dumps(b.trace.comparable())


@dataclass(frozen=True)
class Case:
    name: str
    command: str
    status: str
    world_change: str = ""


CATALOGUE = [
    Case("serve", "Bring a beer from the kitchen for me", "success"),
    Case("go_room", "Go to the kitchen", "success"),
    Case("go_furniture", "Navigate to the dining table", "success"),
    Case("fetch_any", "Fetch me an apple", "success"),
    Case(
        "find_then_take", "Find a beer in the kitchen, then take it and bring it to me", "success"
    ),
    Case("put_on_table", "Take the coke from the cupboard and put it on the desk", "success"),
    Case("give_alex", "Take the coke from the cupboard and give it to alex", "success"),
    Case("missing", "Bring me a beer from the bedroom", "not_found"),
    Case("locked_only_way", "Bring a beer from the kitchen for me", "unreachable", "lock"),
]


@pytest.mark.parametrize("case", CATALOGUE, ids=lambda c: c.name)
def test_catalogue(kejia_home: World, case: Case) -> None:
    world = kejia_home
    if case.world_change == "lock":
        world = world.with_door_state("living_room_kitchen", DoorState.LOCKED)
    result, _ = _run(world, case.command)
    assert result.status == case.status, result.reason
    for plan in result.trace.plans:
        assert plan, "no empty plans are executed"


def test_invalid_plan_is_rejected_by_validation(kejia_home: World) -> None:
    from homebot.knowledge.policies import make_beliefs
    from homebot.planning.atoms import parse_atom
    from homebot.planning.domain import load_domain
    from homebot.planning.plan import GroundAction, validate_plan
    from homebot.planning.semantics import Model

    beliefs = make_beliefs(kejia_home).assume("o_a3_1", "beer", "kitchen_table")
    problem = beliefs.problem([parse_atom("isHeld(o_a3_1,jamie)")])
    model = Model(load_domain("kejia"), problem.statics)
    bad = tuple(GroundAction.parse(a) for a in [TABLE3[0], TABLE3[2]])  # skips living_room
    v = validate_plan(model, problem.init, bad)
    assert not v.ok and v.failed_step == 1
    assert "inRoom(robot,living_room)" in " ".join(v.reasons)
    good = tuple(GroundAction.parse(a) for a in TABLE3)
    assert validate_plan(model, problem.init, good, problem.goal).ok
    short = good[:-1]
    v = validate_plan(model, problem.init, short, problem.goal)
    assert not v.ok and v.failed_step is None and "isHeld(o_a3_1,jamie)" in v.reasons


def test_world_unchanged_by_run(kejia_home: World) -> None:
    before = replace(kejia_home)
    _run(kejia_home, "Bring me two cokes")
    assert kejia_home == before  # worlds are values


def test_misses_are_overcome_by_looking_again(kejia_home: World) -> None:
    from homebot.sim.faults import Faults

    looked_again = 0
    for seed in range(12):
        result, backend = run_episode(
            Episode(
                world=kejia_home,
                command="Bring a beer from the kitchen for me",
                faults=Faults(miss_prob=0.3),
                seed=seed,
            )
        )
        assert result.status == "success", (seed, result.reason)
        assert backend.holders == {"beer1": "jamie"}
        finds = [
            e
            for e in result.trace.events
            if e.kind == "action_end" and e.data["action"].startswith("findObj")
        ]
        looked_again += len(finds) > 2
    assert looked_again > 0  # some seed missed the beer and had to look again


def test_one_search_round_without_misses(kejia_home: World) -> None:
    from homebot.executive.loop import Budget
    from homebot.session import search_budget
    from homebot.sim.faults import Faults

    assert search_budget(Budget(), Faults()).search_rounds == 1
    assert search_budget(Budget(), Faults(miss_prob=0.3)).search_rounds == 4


def test_conflict_with_a_later_step_is_caught_before_it_runs(kejia_home: World) -> None:
    """A door seen closed during step 1 invalidates step 2 before step 2 starts."""
    from homebot.executive.loop import Executive
    from homebot.knowledge.observations import DoorObserved
    from homebot.knowledge.policies import make_beliefs
    from homebot.language import parse_command
    from homebot.outcome import Outcome
    from homebot.planning.domain import load_domain
    from homebot.planning.planner import get_planner
    from homebot.sim.backend import ActionContext
    from homebot.tasks import make_task

    world = kejia_home.with_door_state("living_room_corridor1", DoorState.CLOSED)

    class Watching(SymbolicBackend):
        """Sees the closed door from the corridor, as a laser would."""

        def execute(self, action, context: ActionContext) -> Outcome:  # type: ignore[no-untyped-def]
            out = super().execute(action, context)
            if str(action) == "moveIn(corridor1,study,study_corridor1)":
                seen = DoorObserved(self.time, "living_room_corridor1", DoorState.CLOSED)
                out = replace(out, observations=out.observations + (seen,))
            return out

    task, beliefs = make_task(
        parse_command("Bring a beer from the kitchen for me", world), make_beliefs(world)
    )
    backend = Watching(world)
    result = Executive(load_domain("kejia"), get_planner("asp"), backend).run(task, beliefs)
    conflicts = [e for e in result.trace.events if e.kind == "conflict"]
    assert conflicts and conflicts[0].data["action"] == (
        "moveIn(living_room,corridor1,living_room_corridor1)"
    )
    started = [e.data["action"] for e in result.trace.events if e.kind == "action_start"]
    # the step through the closed door never starts while the door is believed closed:
    # only after the new plan's open of that door (or not at all, on a detour)
    through = [
        i
        for i, a in enumerate(started)
        if a == "moveIn(living_room,corridor1,living_room_corridor1)"
    ]
    opened = [i for i, a in enumerate(started) if a == "open(living_room_corridor1)"]
    assert all(opened and i > opened[0] for i in through)
    assert result.status == "success"
    assert backend.holders == {"beer1": "jamie"}


def test_after_the_priors_every_other_surface_of_the_room_is_searched(kejia_home: World) -> None:
    world = kejia_home.with_object_on("coke1", "tv_cabinet")  # drinks' prior here: tea_table
    result, backend = _run(world, "Bring me a coke from the living room")
    assert result.status == "success", result.reason
    finds = [
        e.data["action"]
        for e in result.trace.events
        if e.kind == "action_end" and e.data["action"].startswith("findObj")
    ]
    assert finds == ["findObj(o_a3_1,tea_table)", "findObj(o_a3_1,tv_cabinet)"]
    assert backend.holders == {"coke1": "jamie"}
