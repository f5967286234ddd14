"""From a semantic map (and a short facts file) to a full homebot world, and back.

A map-editor text file says where rooms, doors and furniture are; it cannot
say what stands on the furniture, who lives there or what a ``beer`` is. The
*facts file* adds that, in the world file's own words (see
:mod:`homebot.world.schema`), so everything that is not geometry reads the
same in both::

    name: my_home                 # default: the map file's stem
    speaker: jamie
    categories: [{name: object}, {name: drink, parent: object},
                 {name: beer, parent: drink, priors: [kitchen_table]}]
    objects: [{name: beer1, category: beer, location: kitchen_table}]
    people:  [{name: jamie, room: study}]          # pose: default the room's centre
    robot:   {room: study, pose: [3.5, 2.4]}       # default: the first room's centre
    furniture:                                     # per furniture, all keys optional
      kitchen_table: {kind: table, height: 0.75, placement: true, beacon: true}
    doors: {bedroom_door: closed}                  # default: open

A furniture's ``kind`` defaults to the last word of its name without digits
(``kitchen_table`` → ``table``), its height to the map file's height, else
:data:`DEFAULT_HEIGHT`. Errors in the facts name the facts file, the line and
the key path.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from homebot.errors import InputError, UnknownNameError, did_you_mean
from homebot.limits import read_input_text
from homebot.maps.editor_format import atomic_write_text, read_map_text, write_map_text
from homebot.maps.grid import OccupancyGrid, load_map
from homebot.maps.semantic import Problem, SemanticMap, semantic_from_world, validate
from homebot.world.io import parse_yaml, write_world
from homebot.world.model import World
from homebot.world.schema import SourceMap, world_from_data, world_to_data

__all__ = [
    "DEFAULT_HEIGHT",
    "FACTS_KEYS",
    "furniture_kind",
    "read_facts",
    "facts_from_world",
    "world_from_semantic",
    "check_against_grid",
    "import_map",
    "import_map_to_file",
    "export_map",
]

#: Surface height (m) of furniture whose height neither the map nor the facts give.
DEFAULT_HEIGHT = 0.75

#: The keys a facts file may have.
FACTS_KEYS = ("name", "speaker", "categories", "objects", "people", "robot", "furniture", "doors")

_FURNITURE_KEYS = ("kind", "height", "placement", "beacon", "room")


def furniture_kind(name: str) -> str:
    """The furniture type guessed from its name: the last word without digits.

    >>> furniture_kind("kitchen_table"), furniture_kind("bed2"), furniture_kind("tv_1")
    ('table', 'bed', 'tv')
    """
    words = [re.sub(r"\d+$", "", w) for w in name.split("_")]
    words = [w for w in words if w]
    return words[-1] if words else "furniture"


def read_facts(path: str | Path) -> tuple[dict[str, Any], SourceMap]:
    """Read a facts file: its data (a mapping) and where each key came from."""
    p = Path(path)
    text = read_input_text(p, "facts file")
    data, smap = parse_yaml(text, str(p))
    if data is None:
        data = {}
    if not isinstance(data, dict):
        raise InputError(f"{p}:1", "a facts file is a mapping", "keys: " + ", ".join(FACTS_KEYS))
    return data, smap


def facts_from_world(world: World) -> dict[str, Any]:
    """The facts part of a world: everything the map-editor text file does not hold.

    ``world_from_semantic(semantic_from_world(w), facts_from_world(w)) == w``
    when every rectangle is given to the millimetre.
    """
    data = world_to_data(world)
    smap = semantic_from_world(world)
    furniture: dict[str, dict[str, Any]] = {}
    for loc in world.locations:
        entry: dict[str, Any] = {"kind": loc.kind, "placement": loc.placement, "beacon": loc.beacon}
        if smap.room_of(loc.rect) != loc.room:
            entry["room"] = loc.room
        furniture[loc.name] = entry
    facts: dict[str, Any] = {"name": world.name}
    if world.speaker:
        facts["speaker"] = world.speaker
    for key in ("categories", "objects", "people", "robot"):
        facts[key] = data[key]
    facts["furniture"] = furniture
    closed = {d.name: d.state.value for d in world.doors if d.state.value != "open"}
    if closed:
        facts["doors"] = closed
    return facts


def world_from_semantic(
    smap: SemanticMap,
    facts: Mapping[str, Any] | None = None,
    *,
    name: str = "imported",
    source: SourceMap | None = None,
) -> World:
    """Build a homebot world from a semantic map and facts.

    Args:
        smap: the semantic map (checked with :func:`~homebot.maps.semantic.validate`).
        facts: the facts mapping (see the module doc), or ``None`` for an empty home.
        name: the world's name when the facts give none.
        source: where the facts came from, for line numbers in errors.

    Raises:
        InputError: a problem in the map, or in the facts naming file, line and key.
    """
    problems = validate(smap)
    if problems:
        p = problems[0]
        raise InputError(f"semantic map: {p.where}", p.message, p.hint)
    src = source or SourceMap("facts")
    facts = dict(facts or {})
    for key in facts:
        if key not in FACTS_KEYS:
            hint = did_you_mean(str(key), FACTS_KEYS) or "allowed keys: " + ", ".join(FACTS_KEYS)
            raise InputError(src.where((str(key),)), f"unknown key {key!r}", hint)
    furn = _mapping(facts.get("furniture", {}), ("furniture",), src)
    door_states = _mapping(facts.get("doors", {}), ("doors",), src)
    for given, known, kind, top in (
        (furn, [f.name for f in smap.furniture], "furniture", "furniture"),
        (door_states, [d.name for d in smap.doors], "door", "doors"),
    ):
        for n in given:
            if n not in known:
                raise UnknownNameError(src.where((top, str(n))), kind, str(n), known)

    locations = []
    for f in smap.furniture:
        extra = _mapping(furn.get(f.name, {}), ("furniture", f.name), src)
        for k in extra:
            if k not in _FURNITURE_KEYS:
                hint = did_you_mean(str(k), _FURNITURE_KEYS) or "keys: " + ", ".join(
                    _FURNITURE_KEYS
                )
                raise InputError(
                    src.where(("furniture", f.name, str(k))), f"unknown key {k!r}", hint
                )
        height = f.height if f.height is not None else extra.get("height", DEFAULT_HEIGHT)
        locations.append(
            {
                "name": f.name,
                "kind": extra.get("kind", furniture_kind(f.name)),
                "room": extra.get("room", smap.room_of(f.rect)),
                "rect": list(f.rect.as_tuple()),
                "height": height,
                "placement": extra.get("placement", True),
                "beacon": extra.get("beacon", True),
            }
        )
    centres = {r.name: r.rect.center for r in smap.rooms}
    people: Any = facts.get("people", []) or []
    if isinstance(people, list):  # anything else is reported by the world schema
        people = [
            # an unknown room keeps a placeholder pose, so the room is what gets reported
            {**p, "pose": list(centres.get(str(p.get("room")), (0.0, 0.0)))}
            if isinstance(p, dict) and "pose" not in p
            else p
            for p in people
        ]
    first = smap.rooms[0].name if smap.rooms else ""
    robot = facts.get("robot", {"room": first})
    if isinstance(robot, dict) and "pose" not in robot:
        robot = {**robot, "pose": list(centres.get(str(robot.get("room")), (0.0, 0.0)))}
    data: dict[str, Any] = {
        "name": facts.get("name", name),
        "categories": facts.get("categories", [{"name": "object"}]),
        "rooms": [{"name": r.name, "rect": list(r.rect.as_tuple())} for r in smap.rooms],
        "doors": [
            {
                "name": d.name,
                "rooms": list(d.rooms),
                "rect": list(d.rect.as_tuple()),
                "state": door_states.get(d.name, "open"),
            }
            for d in smap.doors
        ],
        "locations": locations,
        "objects": facts.get("objects", []),
        "people": people,
        "robot": robot,
    }
    if facts.get("speaker") is not None:
        data["speaker"] = facts["speaker"]
    return world_from_data(data, src)


def _mapping(value: object, path: tuple[str, ...], src: SourceMap) -> dict[str, Any]:
    if value is None:
        return {}
    if not isinstance(value, dict):
        raise InputError(src.where(path), "expected a mapping of name: value")
    return value


def check_against_grid(smap: SemanticMap, grid: OccupancyGrid) -> list[Problem]:
    """Problems of a semantic map against its occupancy grid.

    An entity sticking out of the grid by more than one cell is a problem; so is
    a door whose centre cell is occupied (the door looks blocked on the map).
    """
    out: list[Problem] = []
    b = grid.bounds
    tol = grid.resolution
    for kind, i, e in smap.entities():
        r = e.rect
        if r.x1 < b.x1 - tol or r.y1 < b.y1 - tol or r.x2 > b.x2 + tol or r.y2 > b.y2 + tol:
            out.append(
                Problem(
                    kind,
                    i,
                    e.name,
                    e.line,
                    f"{kind} {e.name!r} lies outside the map "
                    f"({b.x1:.2f}, {b.y1:.2f}, {b.x2:.2f}, {b.y2:.2f})",
                    "is the map's origin right?",
                )
            )
    for i, d in enumerate(smap.doors):
        row, col = grid.world_to_cell(*d.rect.center)
        if grid.in_bounds(row, col) and grid.occupied[row, col]:
            out.append(
                Problem(
                    "door",
                    i,
                    d.name,
                    d.line,
                    f"door {d.name!r} is occupied on the map",
                    "is it closed?",
                )
            )
    return out


def import_map(
    map_txt: str | Path,
    *,
    grid_yaml: str | Path | None = None,
    facts_yaml: str | Path | None = None,
) -> World:
    """Read a map-editor text file (+ grid, + facts) and build the world.

    With a grid, entities outside the map are an error (naming the text line),
    and the world keeps the grid (:attr:`~homebot.world.model.World.grid_map`;
    its file names the map relative to itself when written).
    """
    smap = read_map_text(map_txt)
    if grid_yaml is not None:
        grid = load_map(grid_yaml)
        for p in check_against_grid(smap, grid):
            if "outside the map" in p.message:
                raise InputError(f"{map_txt}:{p.line}", p.message, p.hint)
    facts: dict[str, Any] = {}
    src = None
    if facts_yaml is not None:
        facts, src = read_facts(facts_yaml)
    world = world_from_semantic(smap, facts, name=_stem_name(Path(map_txt)), source=src)
    if grid_yaml is not None:  # the world keeps its map: the truth of walls
        from dataclasses import replace

        from homebot.world.gridmap import load_world_map

        gm = load_world_map(str(Path(grid_yaml).resolve()), ".", f"{grid_yaml}")
        world = replace(world, grid_map=replace(gm, path=str(grid_yaml)))
    return world


def _stem_name(path: Path) -> str:
    stem = re.sub(r"[^a-z0-9_]", "_", path.stem.lower())
    return stem if stem[:1].isalpha() else f"home_{stem}"


def import_map_to_file(
    map_txt: str | Path,
    out: str | Path,
    *,
    grid_yaml: str | Path | None = None,
    facts_yaml: str | Path | None = None,
) -> World:
    """:func:`import_map`, then write the world file atomically to ``out``; returns the world."""
    world = import_map(map_txt, grid_yaml=grid_yaml, facts_yaml=facts_yaml)
    write_world(world, out)
    return world


def export_map(world: World, map_txt: str | Path, facts_yaml: str | Path) -> None:
    """Write a world as a map-editor text file plus a facts file (both atomically).

    :func:`import_map` of the two gives the world back.
    """
    import yaml

    write_map_text(semantic_from_world(world), map_txt)
    text = yaml.safe_dump(facts_from_world(world), sort_keys=False, allow_unicode=True)
    atomic_write_text(facts_yaml, "# homebot facts file (see homebot.maps.import_world)\n" + text)
