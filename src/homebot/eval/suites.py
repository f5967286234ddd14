"""Suites: named sets of scenarios, planners and seeds, bundled or from a file.

A suite file (YAML) lists scenarios outright and/or asks for generated ones::

    name: smoke
    planners: [asp]
    seeds: 1                        # run seeds 0..N-1, or a list [0, 7, 9]
    levels:                         # named uncertainty levels (scenario 'uncertainty' blocks)
      none: {}
      high: {miss: 0.2, action_failure: {pickup: 0.1}}
    scenarios:                      # inline scenario mappings, or paths to scenario files
      - {name: demo, world: kejia_home, command: ..., expect: [...]}
    generate:
      homes: {count: 5, rooms: [4, 8], objects_per_room: [2, 4], seed: 11}
      commands: {per_home: 5, kinds: [bring, deliver, put, find_then, count]}
      levels: [none, high]          # every generated scenario at each of these levels
      beliefs: map_and_people
      budget: {max_sim_time: 1800}

Episodes are scenarios × planners × seeds. :func:`load_suite` takes a
bundled name (``smoke``, ``standard``, ``stress`` in ``homebot/data/suites``)
or a path; :func:`expand` gives the episodes.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, replace
from importlib import resources
from pathlib import Path

import numpy as np

from homebot.errors import InputError, UnknownNameError
from homebot.eval.commands import COMMAND_KINDS, generate_commands
from homebot.eval.episode import EpisodeSpec
from homebot.eval.fields import Fields
from homebot.eval.scenario import (
    HomeSpec,
    Limits,
    Scenario,
    limits_from_fields,
    load_scenario,
    scenario_from_fields,
    uncertainty_from_fields,
    world_of,
)
from homebot.knowledge.policies import policy_names
from homebot.sim.faults import Uncertainty
from homebot.world.io import parse_yaml

__all__ = ["Suite", "load_suite", "loads_suite", "suite_names", "expand", "SUITE_KEYS"]

SUITE_KEYS = ("name", "planners", "seeds", "levels", "scenarios", "generate", "description")
_GEN_KEYS = ("homes", "commands", "levels", "beliefs", "budget")


@dataclass(frozen=True)
class Suite:
    """Scenarios, the planners to run them with, and the run seeds."""

    name: str
    scenarios: tuple[Scenario, ...]
    planners: tuple[str, ...] = ("asp",)
    seeds: tuple[int, ...] = (0,)
    levels: tuple[tuple[str, Uncertainty], ...] = ()
    description: str = ""

    def level(self, name: str) -> Uncertainty:
        """The named uncertainty level."""
        for n, u in self.levels:
            if n == name:
                return u
        raise UnknownNameError("--level", "uncertainty level", name, [n for n, _ in self.levels])

    def at_level(self, name: str) -> Suite:
        """The suite with every scenario's uncertainty set to level ``name`` (a stress run)."""
        u = self.level(name)
        return replace(
            self, scenarios=tuple(replace(s, uncertainty=u, level=name) for s in self.scenarios)
        )


def _bundled_dir() -> Path:
    return Path(str(resources.files("homebot") / "data" / "suites"))


def suite_names() -> list[str]:
    """The bundled suites."""
    return sorted(p.stem for p in _bundled_dir().glob("*.yaml"))


def _range(f: Fields, key: str, default: tuple[int, int]) -> tuple[int, int]:
    raw = f.raw(key, list(default))
    if isinstance(raw, int) and not isinstance(raw, bool):
        raw = [raw, raw]
    if (
        not isinstance(raw, list)
        or len(raw) != 2
        or not all(isinstance(v, int) and not isinstance(v, bool) for v in raw)
    ):
        raise InputError(f.where(key), "expected a whole number or [low, high]")
    lo, hi = raw
    if lo > hi or lo < 0:
        raise InputError(f.where(key), f"[{lo}, {hi}] is not a range of counts")
    return lo, hi


def _generate(g: Fields, levels: dict[str, Uncertainty]) -> list[Scenario]:
    g.only(_GEN_KEYS)
    from homebot.eval.homes import MAX_ROOMS, MIN_ROOMS

    h = g.sub("homes")
    h.only(("count", "rooms", "objects_per_room", "seed"))
    count = h.integer("count", 1, low=1)
    rooms = _range(h, "rooms", (4, 8))
    if rooms[0] < MIN_ROOMS or rooms[1] > MAX_ROOMS:
        raise InputError(h.where("rooms"), f"rooms must lie in {MIN_ROOMS}..{MAX_ROOMS}")
    per_room = _range(h, "objects_per_room", (2, 4))
    seed = h.integer("seed", 0, low=0)
    c = g.sub("commands")
    c.only(("per_home", "kinds"))
    per_home = c.integer("per_home", 5, low=1)
    kinds = c.texts("kinds", COMMAND_KINDS)
    for i, kind in enumerate(kinds):
        if kind not in COMMAND_KINDS:
            raise UnknownNameError(c.where("kinds", i), "command kind", kind, COMMAND_KINDS)
    names = g.texts("levels", tuple(levels) or ("none",))
    for i, lvl in enumerate(names):
        if lvl not in levels and lvl != "none":
            raise UnknownNameError(g.where("levels", i), "uncertainty level", lvl, levels)
    beliefs = g.text("beliefs", "map_and_people")
    if beliefs not in policy_names():
        raise UnknownNameError(g.where("beliefs"), "belief policy", beliefs, policy_names())
    limits = limits_from_fields(g, Limits())
    rng = np.random.default_rng(seed)
    out: list[Scenario] = []
    for k in range(count):
        n_rooms = int(rng.integers(rooms[0], rooms[1] + 1))
        n_objects = n_rooms * int(rng.integers(per_room[0], per_room[1] + 1))
        spec = HomeSpec(n_rooms, n_objects, int(rng.integers(2**31)))
        world = world_of(Scenario(name="", world=spec, command=""))
        cmds = generate_commands(world, per_home, rng, kinds)
        for j, cmd in enumerate(cmds):
            for lv in names:
                out.append(
                    Scenario(
                        name=f"g{k:03d}_{j}_{cmd.kind}_{lv}",
                        world=spec,
                        command=cmd.text,
                        expect=cmd.expect,
                        beliefs=beliefs,
                        seed=int(rng.integers(2**31)),
                        level=lv,
                        limits=limits,
                        uncertainty=levels.get(lv, Uncertainty()),
                        kind=cmd.kind,
                    )
                )
    return out


def _suite(f: Fields, base: Path | None, default_name: str) -> Suite:
    f.only(SUITE_KEYS)
    from homebot.planning.planner import check_planner

    planners = f.texts("planners", ("asp",))
    for i, p in enumerate(planners):
        check_planner(p, f.where("planners", i))  # a name, a plug-in or package.module:Class
    raw_seeds = f.raw("seeds", 1)
    if isinstance(raw_seeds, int) and not isinstance(raw_seeds, bool):
        seeds = tuple(range(f.integer("seeds", 1, low=1)))
    elif isinstance(raw_seeds, list) and all(
        isinstance(v, int) and not isinstance(v, bool) and v >= 0 for v in raw_seeds
    ):
        seeds = tuple(raw_seeds)
    else:
        raise InputError(f.where("seeds"), "expected a count or a list of seeds (whole numbers)")
    lv = f.sub("levels")
    levels: dict[str, Uncertainty] = {}
    for name in lv.data:
        levels[str(name)] = uncertainty_from_fields(lv.sub(str(name)))
    scenarios: list[Scenario] = []
    raw_list = f.raw("scenarios", [])
    if not isinstance(raw_list, list):
        raise InputError(f.where("scenarios"), "expected a list")
    for i, item in enumerate(raw_list):
        if isinstance(item, str):
            path = Path(item)
            if not path.is_absolute() and base is not None:
                path = base / path
            scenarios.append(load_scenario(path))
        elif isinstance(item, dict):
            sf = Fields(item, f.path + ("scenarios", i), f.smap)
            scenarios.append(scenario_from_fields(sf, default_name=f"scenario{i}"))
        else:
            raise InputError(f.where("scenarios", i), "expected a scenario mapping or a file path")
    if f.has("generate"):
        scenarios += _generate(f.sub("generate"), levels)
    names = [s.name for s in scenarios]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise InputError(f.where("scenarios"), f"scenario names repeat: {', '.join(dup[:5])}")
    if not scenarios:
        raise InputError(f.where(), "the suite has no scenarios", "add 'scenarios' or 'generate'")
    return Suite(
        name=f.text("name", default_name),
        scenarios=tuple(scenarios),
        planners=planners,
        seeds=seeds,
        levels=tuple(levels.items()),
        description=str(f.raw("description", "")),
    )


def loads_suite(text: str, source: str = "<string>", base: Path | None = None) -> Suite:
    """A suite from YAML text; errors name ``source`` and the line."""
    data, smap = parse_yaml(text, source)
    stem = Path(source).stem if source != "<string>" else "suite"
    return _suite(Fields.root(data, smap, "suite"), base, stem)


def load_suite(name_or_path: str | os.PathLike[str]) -> Suite:
    """A bundled suite by name (``smoke``) or a suite file by path."""
    text_name = str(name_or_path)
    if text_name in suite_names():
        path = _bundled_dir() / f"{text_name}.yaml"
        return loads_suite(path.read_text(encoding="utf-8"), f"{text_name}.yaml", path.parent)
    path = Path(name_or_path)
    if not path.is_file():
        raise UnknownNameError("suite", "suite", text_name, suite_names())
    return loads_suite(path.read_text(encoding="utf-8"), str(path), path.parent)


def expand(
    suite: Suite,
    planners: tuple[str, ...] | None = None,
    seeds: tuple[int, ...] | None = None,
) -> list[EpisodeSpec]:
    """Every scenario × planner × seed of ``suite`` (planners or seeds overridden when given)."""
    ps = planners or suite.planners
    ss = seeds if seeds is not None else suite.seeds
    return [EpisodeSpec(s, p, seed) for s in suite.scenarios for p in ps for seed in ss]
