"""What happens to the world on its own, at its sim time: doors closing, people walking.

One job: the seeded schedule of :class:`~homebot.sim.faults.Faults` (door
events, people's moves) put on the body's clock, so each happens at its
time, also in the middle of a drive or an arm motion, and changes both the
truth and what the body's sensors see. (The symbolic backend applies the same
events between actions; the body runs them itself, so nothing here counts
them or switches anything off.)
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from homebot.sim.faults import DoorEvent, Faults, PersonMove, apply_person_moves
from homebot.sim.kin_truth import Truth

__all__ = ["EventAction", "door_action", "person_action", "schedule_events"]

EventAction = Callable[[Any], None]
"""What runs on the body when an event is due (it is given the body)."""


def door_action(truth: Truth, ev: DoorEvent) -> EventAction:
    """The door ``ev.door`` takes ``ev.state``: in the truth and on the body's grid."""

    def act(body: Any) -> None:
        truth.world = truth.world.with_door_state(ev.door, ev.state)
        body.set_door(ev.door, ev.state)

    return act


def person_action(truth: Truth, mv: PersonMove) -> EventAction:
    """The person walks to ``mv.pose``: in the truth and as the body's circle."""

    def act(body: Any) -> None:
        truth.world = apply_person_moves(truth.world, (mv,))
        body.set_person(mv.person, mv.pose.x, mv.pose.y)

    return act


def schedule_events(
    body: Any,
    faults: Faults,
    on_door: Callable[[DoorEvent], EventAction],
    on_person: Callable[[PersonMove], EventAction],
) -> None:
    """Put every door event and person's move of ``faults`` on ``body``'s schedule.

    Door events by time, then moves by time and person (the order ties run in).
    """
    for ev in sorted(faults.door_events, key=lambda e: e.t):
        body.schedule(ev.t, on_door(ev))
    for mv in sorted(faults.person_moves, key=lambda m: (m.t, m.person)):
        body.schedule(mv.t, on_person(mv))
