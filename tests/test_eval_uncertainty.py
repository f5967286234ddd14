"""Declared uncertainty: realised from one seed, and honoured by the symbolic backend."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from homebot.eval.episode import EpisodeSpec, run_one
from homebot.eval.expect import Expect
from homebot.eval.scenario import Limits, Scenario
from homebot.knowledge.observations import ObjectSeen
from homebot.outcome import Status
from homebot.planning.plan import GroundAction
from homebot.sim.backend import ActionContext
from homebot.sim.faults import Faults, Misplacement, PersonMove, Uncertainty, realise
from homebot.sim.symbolic import SymbolicBackend
from homebot.world.model import DoorState, Pose, World

EVERYTHING = Uncertainty(
    misplaced=(Misplacement("beer1", {"kitchen_table": 0.6}),),
    stale=0.3,
    doors_closed=0.3,
    doors_locked=0.1,
    door_closing=0.3,
    people_move=0.8,
    action_failure={"pickup": 0.2, "give": 0.1},
    miss=0.2,
    false_detection=0.1,
)


def test_one_seed_gives_one_realisation(kejia_home: World) -> None:
    a = realise(kejia_home, EVERYTHING, np.random.default_rng(7))
    b = realise(kejia_home, EVERYTHING, np.random.default_rng(7))
    assert a == b
    others = [realise(kejia_home, EVERYTHING, np.random.default_rng(s)) for s in range(8)]
    assert any(o != a for o in others)


def test_certain_settings_change_the_truth(kejia_home: World) -> None:
    sure = Uncertainty(
        misplaced=(Misplacement("beer1", {"kitchen_table": 1.0}),),
        doors_locked=1.0,
        people_move=1.0,
        window=(10.0, 20.0),
    )
    truth, faults = realise(kejia_home, sure, np.random.default_rng(0))
    assert truth.object("beer1").location == "kitchen_table"
    assert all(d.state is DoorState.LOCKED for d in truth.doors)
    assert kejia_home.object("beer1").location != "kitchen_table"  # the declared world is kept
    assert len(faults.person_moves) == len(kejia_home.people)
    for mv in faults.person_moves:
        assert 10.0 <= mv.t <= 20.0
        home = kejia_home.person(mv.person).room
        assert mv.room in {d.other(home) for d in kejia_home.doors_of(home)}


def test_nothing_declared_changes_nothing(kejia_home: World) -> None:
    truth, faults = realise(kejia_home, Uncertainty(), np.random.default_rng(3))
    assert truth == kejia_home
    assert faults == Faults()


def test_the_backend_moves_people_at_their_time(kejia_home: World) -> None:
    assert kejia_home.person("jamie").room == kejia_home.robot_room == "study"
    moves = (PersonMove(2.0, "jamie", "corridor1", Pose(1.5, 0.0)),)
    b = SymbolicBackend(kejia_home, faults=Faults(person_moves=moves))
    b.execute(GroundAction("moveTo", ("desk", "study")), ActionContext())
    assert b.time > 2.0 and b.truth.person("jamie").room == "study"  # not yet: t was 0
    out = b.execute(GroundAction("moveTo", ("jamie", "study")), ActionContext())
    assert b.truth.person("jamie").room == "corridor1"
    assert out.status is Status.NOT_FOUND


def test_a_false_detection_binds_the_wrong_object(kejia_home: World) -> None:
    faults = Faults(false_detection=1.0)
    b = SymbolicBackend(kejia_home, faults=faults)
    b.near = "kitchen_table"
    ctx = ActionContext({}, {"o_a3_1": "beer"})
    out = b.execute(GroundAction("findObj", ("o_a3_1", "kitchen_table")), ctx)
    assert out.status is Status.SUCCESS
    wrong = str(out.details["bound"])
    assert kejia_home.object(wrong).category != "beer"
    seen = [o for o in out.observations if isinstance(o, ObjectSeen) and o.obj == wrong]
    assert seen and all(o.category == "beer" for o in seen)
    clean = SymbolicBackend(kejia_home)
    clean.near = "kitchen_table"
    out = clean.execute(GroundAction("findObj", ("o_a3_1", "kitchen_table")), ctx)
    assert out.status is Status.NOT_FOUND


def _demo(u: Uncertainty, **kw: object) -> Scenario:
    return Scenario(
        name="demo",
        world="kejia_home",
        command="Bring a beer from the kitchen for me",
        expect=(Expect("held", ("beer", "jamie")),),
        uncertainty=u,
        **kw,  # type: ignore[arg-type]
    )


def test_success_is_checked_against_the_truth() -> None:
    # The beer is in the refrigerator; the search of the kitchen table (the likeliest
    # place) mistakes a cup there for a beer, so the executive "succeeds" with the wrong thing.
    u = Uncertainty(misplaced=(Misplacement("beer1", {"refrigerator": 1.0}),), false_detection=1.0)
    row = run_one(EpisodeSpec(_demo(u), "asp", 0))
    assert row.exec_status == "success"
    assert row.status == "goal_not_met" and not row.success
    assert "held(beer,jamie)" in row.reason
    ok = run_one(EpisodeSpec(_demo(Uncertainty()), "asp", 0))
    assert ok.status == "success" and ok.success


@pytest.mark.parametrize(
    ("u", "status"),
    [
        (Uncertainty(action_failure={"give": 1.0}), "execution_failed"),
        (Uncertainty(doors_locked=1.0), "unreachable"),
        (Uncertainty(miss=1.0), "not_found"),
    ],
)
def test_each_uncertainty_gives_a_named_failure(u: Uncertainty, status: str) -> None:
    # a blind camera makes the robot search every place 5 rounds (as `homebot run`
    # does): more replans than the default bound, so the bound is raised here
    row = run_one(EpisodeSpec(_demo(u, limits=Limits(max_replans=40)), "asp", 0))
    assert row.status == status, row.reason
    assert row.reason


def test_a_sim_budget_overrun_is_a_timeout() -> None:
    s = replace(_demo(Uncertainty()), limits=Limits(max_sim_time=5.0))
    row = run_one(EpisodeSpec(s, "asp", 0))
    assert row.status == "timeout" and not row.success
