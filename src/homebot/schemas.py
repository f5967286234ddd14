"""JSON Schemas (draft 2020-12) of homebot's files: world, scenario, suite and trace.

The schemas are built here from the loaders' own key lists
(:data:`~homebot.eval.scenario.SCENARIO_KEYS`, ``UNCERTAINTY_KEYS``,
``BUDGET_KEYS``, :data:`~homebot.eval.suites.SUITE_KEYS`, the world
schema's keys), so a key the loaders accept is a key the schema allows.
They are also shipped as files (``homebot/data/schemas/*.schema.json``, for
editors and other languages; a test keeps them equal to what this module
builds) and printed by ``homebot schema NAME``.

The loaders remain the authority and check more than a schema can (names
against the world, probabilities summing to at most 1, line numbers in
messages); the tests check that every bundled file passes both and that
each structural mistake (an unknown key, a missing key, a value of the
wrong type) is refused by both.
"""

from __future__ import annotations

import json
from importlib import resources
from typing import Any

from homebot.errors import UnknownNameError

__all__ = ["SCHEMA_NAMES", "schema", "schema_text", "shipped_schema"]

SCHEMA_NAMES = ("world", "scenario", "suite", "trace")

_DRAFT = "https://json-schema.org/draft/2020-12/schema"
_BASE = "https://homebot.invalid/schemas/"
_NAME = {"type": "string", "pattern": "^[a-z][a-z0-9_]*$"}
_NUM = {"type": "number"}
_PROB = {"type": "number", "minimum": 0, "maximum": 1}
_RECT = {"type": "array", "items": _NUM, "minItems": 4, "maxItems": 4}
_POSE = {"type": "array", "items": _NUM, "minItems": 2, "maxItems": 3}
_COUNT = {"type": "integer", "minimum": 0}


def _obj(required: tuple[str, ...], props: dict[str, Any], description: str = "") -> dict[str, Any]:
    out: dict[str, Any] = {
        "type": "object",
        "properties": props,
        "required": list(required),
        "additionalProperties": False,
    }
    if description:
        out["description"] = description
    return out


def _world() -> dict[str, Any]:
    category = _obj(
        ("name",),
        {
            "name": _NAME,
            "parent": _NAME,
            "graspable": {"type": "boolean"},
            "priors": {"type": "array", "items": _NAME},
        },
    )
    corner = {"type": "array", "items": {"type": "number"}, "minItems": 2, "maxItems": 2}
    room = _obj(
        ("name",),
        {
            "name": _NAME,
            "rect": _RECT,
            "polygon": {"type": "array", "items": corner, "minItems": 3},
        },
        "A rectangle room (rect) or a polygon room (polygon: its corners).",
    )
    room["oneOf"] = [{"required": ["rect"]}, {"required": ["polygon"]}]
    door = _obj(
        ("name", "rooms", "rect"),
        {
            "name": _NAME,
            "rooms": {"type": "array", "items": _NAME, "minItems": 2, "maxItems": 2},
            "rect": _RECT,
            "state": {"enum": ["open", "closed", "locked"]},
        },
    )
    location = _obj(
        ("name", "kind", "room", "rect", "height"),
        {
            "name": _NAME,
            "kind": _NAME,
            "room": _NAME,
            "rect": _RECT,
            "height": {"type": "number", "minimum": 0},
            "placement": {"type": "boolean"},
            "beacon": {"type": "boolean"},
        },
    )
    obj = _obj(
        ("name", "category", "location"),
        {
            "name": _NAME,
            "category": _NAME,
            "location": _NAME,
            "size": {
                "type": "array",
                "items": {"type": "number", "exclusiveMinimum": 0},
                "minItems": 3,
                "maxItems": 3,
            },
            "offset": {"type": "array", "items": _NUM, "minItems": 2, "maxItems": 2},
        },
    )
    person = _obj(("name", "room", "pose"), {"name": _NAME, "room": _NAME, "pose": _POSE})
    robot = _obj(("room", "pose"), {"room": _NAME, "pose": _POSE})

    def seq(item: dict[str, Any], nonempty: bool = False) -> dict[str, Any]:
        return {"type": "array", "items": item, **({"minItems": 1} if nonempty else {})}

    return _obj(
        ("name", "categories", "rooms", "locations", "robot"),
        {
            "name": _NAME,
            "speaker": _NAME,
            "categories": seq(category, True),
            "rooms": seq(room, True),
            "doors": seq(door),
            "locations": seq(location),
            "objects": seq(obj),
            "people": seq(person),
            "robot": robot,
            "map": {
                "type": "string",
                "description": "a ROS map_server YAML the world keeps, relative to the world file",
            },
        },
        "A homebot world: category catalogue and instance layout (docs/formats.md).",
    )


def _budget() -> dict[str, Any]:
    from homebot.eval.scenario import BUDGET_KEYS

    kinds = {
        "max_sim_time": {"type": "number", "minimum": 1},
        "max_replans": _COUNT,
        "max_consecutive_failures": {"type": "integer", "minimum": 1},
        "max_horizon": {"type": "integer", "minimum": 1},
        "max_conflicts": {"oneOf": [{"type": "integer", "minimum": 1}, {"type": "null"}]},
        "planning_timeout": {"type": "number", "minimum": 0.01},
        "cpu_time": {"type": "number", "minimum": 0.1},
        "wall_time": {"type": "number", "minimum": 0.1},
    }
    return _obj((), {k: kinds[k] for k in BUDGET_KEYS})


def _uncertainty() -> dict[str, Any]:
    from homebot.eval.scenario import UNCERTAINTY_KEYS
    from homebot.sim.faults import FAULT_ACTIONS

    kinds: dict[str, Any] = {
        "misplaced": {
            "type": "array",
            "items": _obj(
                ("object", "locations"),
                {
                    "object": _NAME,
                    "locations": {"type": "object", "additionalProperties": _PROB},
                },
            ),
        },
        "door_events": {
            "type": "array",
            "items": _obj(
                ("t", "door", "state"),
                {"t": _NUM, "door": _NAME, "state": {"enum": ["open", "closed", "locked"]}},
            ),
        },
        "window": {"type": "array", "items": _NUM, "minItems": 2, "maxItems": 2},
        "action_failure": {
            "type": "object",
            "propertyNames": {"enum": list(FAULT_ACTIONS)},
            "additionalProperties": _PROB,
        },
    }
    return _obj((), {k: kinds.get(k, _PROB) for k in UNCERTAINTY_KEYS})


def _scenario_props() -> dict[str, Any]:
    from homebot.eval.scenario import SCENARIO_KEYS

    kinds: dict[str, Any] = {
        "name": {"type": "string"},
        "world": {
            "oneOf": [
                {"type": "string", "minLength": 1},
                _obj(
                    ("rooms", "objects"),
                    {
                        "rooms": {"type": "integer", "minimum": 1},
                        "objects": _COUNT,
                        "seed": {"type": "integer"},
                    },
                ),
            ]
        },
        "beliefs": {"type": "string"},
        "command": {"type": "string"},
        "goal": {"type": "array", "items": {"type": "string"}},
        "expect": {"type": "array", "items": {"type": "string"}},
        "seed": _COUNT,
        "level": {"type": "string"},
        "budget": _budget(),
        "uncertainty": _uncertainty(),
        "backend": {"type": "string"},
        "speaker": {"type": "string"},
        "kind": {"type": "string"},
        "domain": {"type": "string"},
    }
    return {k: kinds[k] for k in SCENARIO_KEYS}


def _scenario() -> dict[str, Any]:
    s = _obj(
        ("world",),
        _scenario_props(),
        "One evaluation scenario: world, command or goal frames, expected goal, "
        "uncertainty, budget (docs/formats.md).",
    )
    s["oneOf"] = [{"required": ["command"]}, {"required": ["goal"]}]
    return s


def _suite() -> dict[str, Any]:
    from homebot.eval.suites import SUITE_KEYS

    scenario = _scenario()
    scenario.pop("$schema", None)
    gen = _obj(
        (),
        {
            "homes": _obj(
                (),
                {
                    "count": {"type": "integer", "minimum": 1},
                    "rooms": {"$ref": "#/$defs/range"},
                    "objects_per_room": {"$ref": "#/$defs/range"},
                    "seed": _COUNT,
                },
            ),
            "commands": _obj(
                (),
                {
                    "per_home": {"type": "integer", "minimum": 1},
                    "kinds": {"type": "array", "items": {"type": "string"}},
                },
            ),
            "levels": {"type": "array", "items": {"type": "string"}},
            "beliefs": {"type": "string"},
            "budget": _budget(),
        },
    )
    kinds: dict[str, Any] = {
        "name": {"type": "string"},
        "description": {"type": "string"},
        "planners": {"type": "array", "items": {"type": "string"}},
        "seeds": {
            "oneOf": [
                {"type": "integer", "minimum": 1},
                {"type": "array", "items": _COUNT},
            ]
        },
        "levels": {"type": "object", "additionalProperties": _uncertainty()},
        "scenarios": {
            "type": "array",
            "items": {"oneOf": [{"type": "string"}, {"$ref": "#/$defs/scenario"}]},
        },
        "generate": gen,
    }
    out = _obj((), {k: kinds[k] for k in SUITE_KEYS}, "A suite of scenarios (docs/formats.md).")
    out["$defs"] = {
        "scenario": scenario,
        "range": {
            "oneOf": [
                _COUNT,
                {"type": "array", "items": _COUNT, "minItems": 2, "maxItems": 2},
            ]
        },
    }
    out["anyOf"] = [{"required": ["scenarios"]}, {"required": ["generate"]}]
    return out


def _trace() -> dict[str, Any]:
    event = {
        "type": "object",
        "required": ["t", "kind"],
        "properties": {"t": {"type": "number", "minimum": 0}, "kind": {"type": "string"}},
        "additionalProperties": True,
    }
    strings = {"type": "array", "items": {"type": "string"}}
    return {
        "type": "object",
        "description": "The JSON trace of one run (homebot run --json; docs/formats.md).",
        "required": ["command", "frames", "goals", "plans", "events", "outcome", "metrics"],
        "properties": {
            "command": {"type": "string"},
            "frames": strings,
            "goals": strings,
            "plans": {"type": "array", "items": strings},
            "events": {"type": "array", "items": event},
            "outcome": _obj(
                ("status", "reason"), {"status": {"type": "string"}, "reason": {"type": "string"}}
            ),
            "metrics": {
                "type": "object",
                "properties": {
                    "sim_time": {"type": "number", "minimum": 0},
                    "wall_time": {"type": "number", "minimum": 0},
                    "planning_time": {"type": "number", "minimum": 0},
                    "plans": _COUNT,
                    "replans": _COUNT,
                    "actions": _COUNT,
                    "distance": {"type": "number", "minimum": 0},
                },
                "additionalProperties": True,
            },
        },
        "additionalProperties": True,
    }


_BUILDERS = {"world": _world, "scenario": _scenario, "suite": _suite, "trace": _trace}


def schema(name: str) -> dict[str, Any]:
    """The JSON Schema of file kind ``name`` (``world``, ``scenario``, ``suite``, ``trace``)."""
    build = _BUILDERS.get(name)
    if build is None:
        raise UnknownNameError("schema", "schema", name, SCHEMA_NAMES)
    body = build()
    return {"$schema": _DRAFT, "$id": f"{_BASE}{name}.schema.json", "title": name, **body}


def schema_text(name: str) -> str:
    """:func:`schema` as the indented JSON text that is shipped."""
    return json.dumps(schema(name), indent=2) + "\n"


def shipped_schema(name: str) -> str:
    """The text of the shipped file ``homebot/data/schemas/NAME.schema.json``."""
    if name not in SCHEMA_NAMES:
        raise UnknownNameError("schema", "schema", name, SCHEMA_NAMES)
    f = resources.files("homebot") / "data" / "schemas" / f"{name}.schema.json"
    return f.read_text(encoding="utf-8")
