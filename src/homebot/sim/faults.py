"""Uncertainty injected on purpose: action failures, perception misses, door and people events.

Two layers:

* :class:`Faults` is what a backend honours while it runs: per-action failure
  probabilities (pickup slips, handover refused, navigation aborted),
  perception misses and false detections (drawn with the backend's seeded
  generator, one draw per event), and timed events (doors closing or
  opening, people walking to another room).
* :class:`Uncertainty` is what a scenario declares in data (probabilities,
  not outcomes). :func:`realise` turns it, with one seeded generator, into
  the true world the backend starts from (misplaced objects, stale beliefs,
  doors closed or locked at the start) and a :class:`Faults` with concrete
  event times. The robot's beliefs are made from the *declared* world, so
  whatever ``realise`` changed is exactly what the robot does not know.

All draws come from seeded generators, so one seed gives one trace.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field, replace

import numpy as np

from homebot.world.model import DoorState, Pose, World

__all__ = [
    "Faults",
    "DoorEvent",
    "PersonMove",
    "Misplacement",
    "Uncertainty",
    "FAULT_ACTIONS",
    "apply_door_events",
    "apply_person_moves",
    "realise",
]

FAULT_ACTIONS = ("moveIn", "moveTo", "findObj", "findPerson", "pickup", "putdown", "give", "open")
"""The action names an ``action_failure`` probability may be given for."""


@dataclass(frozen=True)
class DoorEvent:
    """At sim time ``t`` door ``door`` becomes ``state``."""

    t: float
    door: str
    state: DoorState


@dataclass(frozen=True)
class PersonMove:
    """At sim time ``t`` person ``person`` walks to room ``room`` (and stands at ``pose``)."""

    t: float
    person: str
    room: str
    pose: Pose


@dataclass(frozen=True)
class Faults:
    """What can go wrong while a backend runs, with probabilities and times.

    Attributes:
        action_failure: action name → probability that one execution fails.
        miss_prob: probability that the camera misses an object it should see.
        false_detection: probability that a search reports another object on
            the searched location as the kind looked for (a misclassification).
        door_events: doors that close or open during the run.
        person_moves: people who walk to another room during the run.
    """

    action_failure: Mapping[str, float] = field(default_factory=dict)
    miss_prob: float = 0.0
    door_events: tuple[DoorEvent, ...] = ()
    false_detection: float = 0.0
    person_moves: tuple[PersonMove, ...] = ()

    def action_fails(self, action: str, rng: np.random.Generator) -> str | None:
        """A failure reason when this execution of ``action`` fails, else ``None``."""
        p = self.action_failure.get(action, 0.0)
        if p > 0.0 and rng.random() < p:
            return f"{action} failed (injected failure, p={p:g})"
        return None

    def misses(self, rng: np.random.Generator) -> bool:
        """True when a detection is missed."""
        return self.miss_prob > 0.0 and bool(rng.random() < self.miss_prob)

    def falsely_detects(self, rng: np.random.Generator) -> bool:
        """True when this search mistakes another object for the one looked for."""
        return self.false_detection > 0.0 and bool(rng.random() < self.false_detection)

    def due(self, t: float, done: int) -> tuple[DoorEvent, ...]:
        """Door events with time ``<= t`` after the first ``done`` ones (in time order)."""
        events = sorted(self.door_events, key=lambda e: (e.t, e.door))
        return tuple(e for e in events[done:] if e.t <= t)

    def moves_due(self, t: float, done: int) -> tuple[PersonMove, ...]:
        """Person moves with time ``<= t`` after the first ``done`` ones (in time order)."""
        moves = sorted(self.person_moves, key=lambda m: (m.t, m.person))
        return tuple(m for m in moves[done:] if m.t <= t)


def apply_door_events(world: World, events: tuple[DoorEvent, ...]) -> World:
    """``world`` with each event's door state set."""
    for ev in events:
        world = world.with_door_state(ev.door, ev.state)
    return world


def apply_person_moves(world: World, moves: tuple[PersonMove, ...]) -> World:
    """``world`` with each moved person in their new room and pose."""
    for mv in moves:
        world.person(mv.person)
        people = tuple(
            replace(p, room=mv.room, pose=mv.pose) if p.name == mv.person else p
            for p in world.people
        )
        world = replace(world, people=people)
    return world


@dataclass(frozen=True)
class Misplacement:
    """Object ``obj`` truly stands on one of ``locations`` (location → probability).

    The probabilities may sum to less than one; the rest is the chance that
    the object is where the declared world says.
    """

    obj: str
    locations: Mapping[str, float]


@dataclass(frozen=True)
class Uncertainty:
    """The uncertainty a scenario declares (all probabilities in [0, 1]).

    Attributes:
        misplaced: objects whose true place differs from the declared one.
        stale: chance that each object has moved to another placement since
            the robot's beliefs were made.
        doors_closed: chance that each door is closed at the start.
        doors_locked: chance that each door is locked at the start (drawn first).
        door_closing: chance that each open door closes once during the run.
        door_events: explicit timed door events.
        people_move: chance that each person walks to a neighbouring room once.
        window: (start, end) sim seconds in which timed events happen.
        action_failure: action name → failure probability.
        miss: perception miss probability.
        false_detection: false detection (misclassification) probability.
    """

    misplaced: tuple[Misplacement, ...] = ()
    stale: float = 0.0
    doors_closed: float = 0.0
    doors_locked: float = 0.0
    door_closing: float = 0.0
    door_events: tuple[DoorEvent, ...] = ()
    people_move: float = 0.0
    window: tuple[float, float] = (0.0, 300.0)
    action_failure: Mapping[str, float] = field(default_factory=dict)
    miss: float = 0.0
    false_detection: float = 0.0

    @property
    def level(self) -> float:
        """A rough scalar of how uncertain this is (the largest probability declared)."""
        probs = [self.stale, self.doors_closed, self.doors_locked, self.door_closing]
        probs += [self.people_move, self.miss, self.false_detection]
        probs += list(self.action_failure.values())
        probs += [sum(m.locations.values()) for m in self.misplaced]
        return max(probs, default=0.0)


def _pose_in(world: World, room: str, rng: np.random.Generator) -> Pose:
    r = world.room(room).rect
    cx, cy = r.center
    dx = float(rng.uniform(-0.25, 0.25)) * r.width
    dy = float(rng.uniform(-0.25, 0.25)) * r.depth
    return Pose(
        round(cx + dx, 3), round(cy + dy, 3), round(float(rng.uniform(-math.pi, math.pi)), 3)
    )


def realise(world: World, unc: Uncertainty, rng: np.random.Generator) -> tuple[World, Faults]:
    """Draw one concrete truth and fault schedule from ``unc``.

    The draws happen in a fixed order (misplaced, stale, doors, closings,
    people) and a fixed number per item, so the same generator state always
    gives the same world and faults.

    Returns:
        The true starting world and the faults the backend honours.
    """
    truth = world
    placements = [loc.name for loc in world.locations if loc.placement]
    for m in unc.misplaced:
        u = float(rng.random())
        acc = 0.0
        for loc, prob in sorted(m.locations.items()):
            acc += prob
            if u < acc:
                truth = truth.with_object_on(m.obj, loc)
                break
    if unc.stale > 0.0 and placements:
        for o in world.objects:
            u, k = float(rng.random()), int(rng.integers(len(placements)))
            if u < unc.stale and placements[k] != o.location:
                truth = truth.with_object_on(o.name, placements[k])
    t0, t1 = unc.window
    events: list[DoorEvent] = list(unc.door_events)
    for d in world.doors:
        u_lock, u_close, u_event, t = rng.random(4).tolist()
        state = d.state
        if u_lock < unc.doors_locked:
            state = DoorState.LOCKED
        elif u_close < unc.doors_closed:
            state = DoorState.CLOSED
        if state is not d.state:
            truth = truth.with_door_state(d.name, state)
        if state is DoorState.OPEN and u_event < unc.door_closing:
            events.append(DoorEvent(round(t0 + t * (t1 - t0), 3), d.name, DoorState.CLOSED))
    moves: list[PersonMove] = []
    for p in world.people:
        u, t = rng.random(2).tolist()
        near = sorted(d.other(p.room) for d in world.doors_of(p.room))
        k = int(rng.integers(max(1, len(near))))
        if u < unc.people_move and near:
            pose = _pose_in(world, near[k], rng)
            moves.append(PersonMove(round(t0 + t * (t1 - t0), 3), p.name, near[k], pose))
    faults = Faults(
        action_failure=dict(unc.action_failure),
        miss_prob=unc.miss,
        door_events=tuple(events),
        false_detection=unc.false_detection,
        person_moves=tuple(moves),
    )
    return truth, faults
