"""The kinematic backend is composed of parts with one job each, not a switched-off subclass."""

from __future__ import annotations

import inspect

from homebot.outcome import Outcome, Status
from homebot.planning.plan import GroundAction
from homebot.sim.backend import ActionContext, Backend
from homebot.sim.kin_actions import BodyActions
from homebot.sim.kin_motion import BaseMotion
from homebot.sim.kin_perception import Perception
from homebot.sim.kin_truth import Truth
from homebot.sim.kinematic import KinematicBackend
from homebot.sim.symbolic import SymbolicBackend
from homebot.world.io import load_world

ACTIONS = {"moveIn", "moveTo", "open", "findObj", "findPerson", "pickup", "putdown", "give"}


def test_the_backend_is_composed_not_derived() -> None:
    assert not issubclass(KinematicBackend, SymbolicBackend)
    b = KinematicBackend(load_world("kejia_home"), seed=3)
    assert isinstance(b, Backend)
    assert isinstance(b.state, Truth) and isinstance(b.base, BaseMotion)
    assert isinstance(b.perception, Perception) and isinstance(b.actions, BodyActions)
    # every part shares the one truth and the one body
    assert b.base.truth is b.state and b.perception.truth is b.state and b.actions.truth is b.state
    assert b.base.body is b.body and b.perception.body is b.body
    assert set(b.handlers) == ACTIONS
    assert all(b.can_execute(a) for a in ACTIONS) and not b.can_execute("wipe")
    # the symbolic state the harness reads is the truth part's
    b.room = "kitchen"
    assert b.state.room == "kitchen" and b.snapshot()["room"] == "kitchen"
    assert b.truth is b.state.world


def test_a_body_with_more_to_do_replaces_a_handler() -> None:
    b = KinematicBackend(load_world("kejia_home"))
    seen: list[tuple[str, ...]] = []

    def checked_open(door: str, *, context: ActionContext) -> Outcome:
        seen.append((door,))
        return Outcome(Status.EXECUTION_FAILED, "stuck", duration=1.5)

    b.handlers["open"] = checked_open
    out = b.execute(GroundAction("open", ("door_x",)), ActionContext())
    assert seen == [("door_x",)] and out.reason == "stuck"
    assert b.time == 1.5 and b.snapshot()["t"] == 1.5  # the dispatcher keeps the clock


def test_no_part_is_a_god_object() -> None:
    for part in (KinematicBackend, Truth, BaseMotion, Perception, BodyActions):
        methods = [n for n, _ in inspect.getmembers(part, inspect.isfunction)]
        assert len(methods) <= 25, (part.__name__, len(methods))
