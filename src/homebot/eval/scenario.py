"""Scenarios: one world, one command (or goal), what success means, uncertainty, seed, budgets.

A scenario file is YAML; every key is checked, names are checked against
the world, and any problem is an :class:`~homebot.errors.InputError` naming
``file:LINE: key.path`` before anything runs::

    name: beer_closed_door
    world: kejia_home                 # a bundled name, a path, or {rooms: 8, objects: 20, seed: 3}
    beliefs: map_and_people           # a belief policy
    command: Bring a beer from the kitchen for me
    # goal: ["action(robot, get, beer, kitchen, jamie)"]   # frames instead of a command
    domain: kejia                     # a bundled domain or a .hbd path (default kejia)
    expect: ["held(beer, jamie)"]     # checked against the truth at the end
    seed: 0
    level: medium                     # a label for reports (uncertainty level)
    kind: bring                       # a label for reports (command kind)
    budget: {max_sim_time: 900, max_replans: 8, max_conflicts: 200000, cpu_time: 60}
    uncertainty:
      misplaced: [{object: beer1, locations: {kitchen_table: 0.5}}]
      stale: 0.1
      doors_closed: 0.1
      doors_locked: 0.0
      door_closing: 0.1
      door_events: [{t: 30, door: kitchen_door, state: closed}]
      people_move: 0.3
      window: [0, 300]
      action_failure: {pickup: 0.1, give: 0.05, moveIn: 0.02, moveTo: 0.02}
      miss: 0.1
      false_detection: 0.05
"""

from __future__ import annotations

import os
import re
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

from homebot.errors import InputError, UnknownNameError
from homebot.eval.expect import Expect, parse_expect
from homebot.eval.fields import Fields
from homebot.executive.loop import Budget
from homebot.knowledge.policies import policy_names
from homebot.language.frames import Frame, FrameAction
from homebot.planning.planner import Limits as PlanLimits
from homebot.sim.faults import FAULT_ACTIONS, DoorEvent, Misplacement, Uncertainty
from homebot.world.io import load_world, parse_yaml
from homebot.world.model import DoorState, World

__all__ = [
    "HomeSpec",
    "Limits",
    "Scenario",
    "SCENARIO_KEYS",
    "UNCERTAINTY_KEYS",
    "load_scenario",
    "loads_scenario",
    "scenario_from_fields",
    "uncertainty_from_fields",
    "limits_from_fields",
    "world_of",
    "home_by_name",
    "parse_goal",
    "check_scenario",
]

SCENARIO_KEYS = (
    "name", "world", "beliefs", "command", "goal", "expect", "seed", "level",
    "budget", "uncertainty", "backend", "speaker", "kind", "domain",
)  # fmt: skip
UNCERTAINTY_KEYS = (
    "misplaced", "stale", "doors_closed", "doors_locked", "door_closing", "door_events",
    "people_move", "window", "action_failure", "miss", "false_detection",
)  # fmt: skip
BUDGET_KEYS = ("max_sim_time", "max_replans", "max_consecutive_failures", "max_horizon",
               "max_conflicts", "planning_timeout", "cpu_time", "wall_time")  # fmt: skip


@dataclass(frozen=True)
class HomeSpec:
    """A generated home: :func:`homebot.eval.homes.generate_home` arguments."""

    rooms: int
    objects: int
    seed: int

    def __str__(self) -> str:
        return f"home_{self.rooms}r_{self.objects}o_s{self.seed}"


@dataclass(frozen=True)
class Limits:
    """The budgets of one episode.

    Every budget that decides an outcome is in units that do not depend on
    the machine: sim time, replans, consecutive failures, the planner's
    horizon and search budget (:class:`homebot.planning.planner.Limits`).
    Two count CPU time (:mod:`homebot.cpu_clock`), which load does not
    change: ``planning_timeout`` (CPU seconds a planning call may use; none
    unless a scenario sets it) and ``cpu_time``, the guard against a hung
    episode (a bug), whose rows say ``hang``. In a scenario file
    ``wall_time`` is the older spelling of ``cpu_time`` (it always guarded
    against a hang; since session 6 it counts CPU seconds, not wall seconds).
    """

    max_sim_time: float = 1800.0
    max_replans: int = 12
    max_consecutive_failures: int = 4
    max_horizon: int | None = PlanLimits.max_horizon
    max_conflicts: int | None = PlanLimits.max_conflicts
    planning_timeout: float | None = None
    cpu_time: float = 120.0

    def budget(self) -> Budget:
        """The executive's base budget (search rounds are added by the episode path)."""
        return Budget(
            max_replans=self.max_replans,
            max_consecutive_failures=self.max_consecutive_failures,
            max_sim_time=self.max_sim_time,
            planning=PlanLimits(
                max_horizon=self.max_horizon,
                max_conflicts=self.max_conflicts,
                timeout=self.planning_timeout,
            ),
        )


@dataclass(frozen=True)
class Scenario:
    """Everything one episode needs except the planner and the run seed."""

    name: str
    world: str | HomeSpec
    command: str | None = None
    goal: tuple[Frame, ...] = ()
    expect: tuple[Expect, ...] = ()
    beliefs: str = "map_and_people"
    seed: int = 0
    level: str = "none"
    limits: Limits = field(default_factory=Limits)
    uncertainty: Uncertainty = field(default_factory=Uncertainty)
    backend: str = "symbolic"
    speaker: str | None = None
    kind: str = ""
    domain: str = "kejia"
    """A bundled domain name or a ``.hbd`` path (relative to where the run starts)."""


@lru_cache(maxsize=64)
def _world_cached(world: str | HomeSpec) -> World:
    if isinstance(world, HomeSpec):
        from homebot.eval.homes import generate_home

        return generate_home(world.rooms, world.objects, world.seed)
    return load_world(world)


def world_of(s: Scenario) -> World:
    """The declared world of ``s`` (loaded or generated once per process)."""
    return _world_cached(s.world)


_HOME_NAME = re.compile(r"^home_(\d+)r_(\d+)o_s(\d+)$")


def home_by_name(name: str) -> World | None:
    """The generated home a name like ``home_6r_12o_s42`` stands for (``None``: not such a name).

    Rows and reports name generated homes so; this makes the name usable as
    ``--world`` (the bench folder also keeps each as ``worlds/<name>.yaml``).
    """
    m = _HOME_NAME.match(name)
    if m is None:
        return None
    from homebot.eval.homes import MAX_ROOMS, MIN_ROOMS

    rooms, objects, seed = (int(g) for g in m.groups())
    if not MIN_ROOMS <= rooms <= MAX_ROOMS:
        raise InputError("--world", f"{name}: {rooms} rooms lies outside {MIN_ROOMS}..{MAX_ROOMS}")
    return _world_cached(HomeSpec(rooms, objects, seed))


_FRAME = re.compile(r"^action\(\s*robot\s*,([^)]*)\)(?:\s*,\s*number\(\s*(\d+)\s*,[^)]*\))?\s*$")


def parse_goal(text: str, where: str) -> Frame:
    """A frame written the paper's way, ``action(robot, get, beer, kitchen, jamie)``."""
    m = _FRAME.match(text.strip())
    if m is None:
        raise InputError(
            where, f"cannot read goal {text!r}", "write action(robot, get, beer, kitchen, jamie)"
        )
    parts = [p.strip() for p in m.group(1).split(",")]
    if len(parts) != 4:
        raise InputError(where, "a goal frame has four roles after 'robot'")
    act, obj, src, goal = (None if p in ("", "none") else p for p in parts)
    try:
        action = FrameAction(act or "")
    except ValueError:
        raise UnknownNameError(
            where, "frame action", act or "", [a.value for a in FrameAction]
        ) from None
    number = int(m.group(2)) if m.group(2) else 1
    example = "write action(robot, get, beer, kitchen, jamie)"
    if action in (FrameAction.GET, FrameAction.PUT, FrameAction.FIND) and obj is None:
        raise InputError(
            where, f"a '{action.value}' frame needs an object (its second role)", example
        )
    if action is FrameAction.PUT and goal is None:
        raise InputError(
            where,
            "a 'put' frame needs a place (its last role)",
            "write action(robot, put, cup, none, tea_table)",
        )
    if action is FrameAction.GO and obj is None and goal is None:
        raise InputError(
            where,
            "a 'go' frame needs where to go (its last role)",
            "write action(robot, go, none, none, study)",
        )
    if number < 1:
        raise InputError(where, f"number({number}, ...) asks for nothing", "count 1 or more")
    return Frame(action, obj, src, goal, number)


def _world_value(f: Fields) -> str | HomeSpec:
    raw = f.raw("world")
    if isinstance(raw, dict):
        sub = f.sub("world")
        sub.only(("rooms", "objects", "seed"))
        from homebot.eval.homes import MAX_ROOMS, MIN_ROOMS

        rooms = sub.integer("rooms", low=MIN_ROOMS)
        if rooms > MAX_ROOMS:
            raise InputError(sub.where("rooms"), f"{rooms} rooms is more than {MAX_ROOMS}")
        return HomeSpec(rooms, sub.integer("objects", low=0), sub.integer("seed", 0))
    return f.text("world")


def uncertainty_from_fields(u: Fields) -> Uncertainty:
    """An :class:`Uncertainty` from its mapping (every key and probability checked)."""
    u.only(UNCERTAINTY_KEYS)
    misplaced = []
    for item in u.items("misplaced"):
        item.only(("object", "locations"))
        probs = item.probabilities("locations")
        if sum(probs.values()) > 1.0 + 1e-9:
            raise InputError(
                item.where("locations"), "the probabilities sum to more than 1", "lower them"
            )
        misplaced.append(Misplacement(item.text("object"), probs))
    events = []
    for item in u.items("door_events"):
        item.only(("t", "door", "state"))
        state = item.text("state")
        try:
            ds = DoorState(state)
        except ValueError:
            raise UnknownNameError(
                item.where("state"), "door state", state, [s.value for s in DoorState]
            ) from None
        events.append(DoorEvent(item.number("t"), item.text("door"), ds))
    window = u.raw("window", [0.0, 300.0])
    if not isinstance(window, list) or len(window) != 2:
        raise InputError(u.where("window"), "expected [start, end] in sim seconds")
    w0, w1 = (u.check_number(v, "window") for v in window)
    if w1 < w0:
        raise InputError(u.where("window"), "the window ends before it starts")
    failures = u.probabilities("action_failure")
    for name in failures:
        if name not in FAULT_ACTIONS:
            raise UnknownNameError(u.where("action_failure", name), "action", name, FAULT_ACTIONS)
    return Uncertainty(
        misplaced=tuple(misplaced),
        stale=u.probability("stale"),
        doors_closed=u.probability("doors_closed"),
        doors_locked=u.probability("doors_locked"),
        door_closing=u.probability("door_closing"),
        door_events=tuple(events),
        people_move=u.probability("people_move"),
        window=(w0, w1),
        action_failure=failures,
        miss=u.probability("miss"),
        false_detection=u.probability("false_detection"),
    )


def limits_from_fields(f: Fields, base: Limits) -> Limits:
    """The ``budget`` mapping under ``f`` over ``base``."""
    b = f.sub("budget")
    b.only(BUDGET_KEYS)
    conflicts = base.max_conflicts
    if b.has("max_conflicts"):
        conflicts = None if b.raw("max_conflicts") is None else b.integer("max_conflicts", low=1)
    horizon = base.max_horizon
    if b.has("max_horizon"):
        horizon = None if b.raw("max_horizon") is None else b.integer("max_horizon", low=1)
    timeout = base.planning_timeout
    if b.has("planning_timeout"):
        timeout = b.number("planning_timeout", low=0.01)
    return Limits(
        max_sim_time=b.number("max_sim_time", base.max_sim_time, low=1.0),
        max_replans=b.integer("max_replans", base.max_replans, low=0),
        max_consecutive_failures=b.integer(
            "max_consecutive_failures", base.max_consecutive_failures, low=1
        ),
        max_horizon=horizon,
        max_conflicts=conflicts,
        planning_timeout=timeout,
        cpu_time=_cpu_time(b, base.cpu_time),
    )


def _cpu_time(b: Fields, default: float) -> float:
    """The ``cpu_time`` guard, or its older spelling ``wall_time`` (not both)."""
    if b.has("cpu_time") and b.has("wall_time"):
        raise InputError(
            b.where("wall_time"),
            "give cpu_time or wall_time, not both",
            "wall_time is the older spelling of cpu_time (CPU seconds): keep cpu_time",
        )
    key = "wall_time" if b.has("wall_time") else "cpu_time"
    return b.number(key, default, low=0.1)


def scenario_from_fields(f: Fields, *, default_name: str = "scenario") -> Scenario:
    """Build and check one scenario from a parsed mapping."""
    f.only(SCENARIO_KEYS)
    if f.has("command") == f.has("goal"):
        raise InputError(f.where(), "give exactly one of 'command' or 'goal'")
    expects = tuple(
        parse_expect(str(t), f.where("expect", i)) for i, t in enumerate(f.texts("expect"))
    )
    goal = tuple(parse_goal(t, f.where("goal", i)) for i, t in enumerate(f.texts("goal")))
    beliefs = f.text("beliefs", "map_and_people")
    if beliefs not in policy_names():
        raise UnknownNameError(f.where("beliefs"), "belief policy", beliefs, policy_names())
    backend = f.text("backend", "symbolic")
    from homebot.session import check_backend

    check_backend(backend, f.where("backend"))  # a name, a plug-in or package.module:Class
    domain = f.text("domain", "kejia")
    _check_domain(domain, f.where("domain"))
    s = Scenario(
        name=f.text("name", default_name),
        world=_world_value(f),
        command=f.text("command") if f.has("command") else None,
        goal=goal,
        expect=expects,
        beliefs=beliefs,
        seed=f.integer("seed", 0, low=0),
        level=f.text("level", "none"),
        limits=limits_from_fields(f, Limits()),
        uncertainty=uncertainty_from_fields(f.sub("uncertainty")),
        backend=backend,
        speaker=f.text("speaker") if f.has("speaker") else None,
        kind=f.text("kind", "custom"),
        domain=domain,
    )
    check_scenario(s, f)
    return s


def _check_domain(domain: str, where: str) -> None:
    from homebot.planning.domain import load_domain

    try:
        load_domain(domain)
    except InputError as exc:
        raise InputError(where, f"cannot load domain {domain!r}: {exc}") from None


def check_scenario(s: Scenario, f: Fields) -> None:
    """Check the scenario's names against its world (errors point into ``f``)."""
    try:
        world = world_of(s)
    except InputError as exc:
        raise InputError(f.where("world"), f"cannot load world {s.world}: {exc}") from None
    u = f.sub("uncertainty")
    objects = {o.name for o in world.objects}
    places = {loc.name for loc in world.locations if loc.placement}
    for i, m in enumerate(s.uncertainty.misplaced):
        item = u.items("misplaced")[i]
        if m.obj not in objects:
            raise UnknownNameError(item.where("object"), "object", m.obj, objects)
        for loc in m.locations:
            if loc not in places:
                raise UnknownNameError(item.where("locations", loc), "placement", loc, places)
    doors = {d.name for d in world.doors}
    for i, ev in enumerate(s.uncertainty.door_events):
        if ev.door not in doors:
            raise UnknownNameError(u.items("door_events")[i].where("door"), "door", ev.door, doors)
    known = set(world.names) | set(world.categories.names)
    for i, frame in enumerate(s.goal):
        for name in (frame.object, frame.source, frame.goal):
            if name is not None and name not in known:
                raise UnknownNameError(f.where("goal", i), "name", name, known)
    for i, e in enumerate(s.expect):
        for name in e.names():
            if name not in known:
                raise UnknownNameError(f.where("expect", i), "name", name, known)


def loads_scenario(text: str, source: str = "<string>") -> Scenario:
    """A scenario from YAML text; errors name ``source`` and the line."""
    data, smap = parse_yaml(text, source)
    stem = Path(source).stem if source != "<string>" else "scenario"
    return scenario_from_fields(Fields.root(data, smap, "scenario"), default_name=stem)


def load_scenario(path: str | os.PathLike[str]) -> Scenario:
    """A scenario from a YAML file."""
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except OSError as exc:
        raise InputError(str(p), f"cannot read the scenario file ({exc.strerror})") from None
    return loads_scenario(text, str(p))
