"""JSON Schemas: shipped, printed by the CLI, passed by every bundled file, and in step
with the loaders (each structural mistake is refused by both)."""

from __future__ import annotations

import copy
import json
from importlib import resources
from pathlib import Path
from typing import Any

import jsonschema
import pytest
import yaml

from homebot.cli import main
from homebot.errors import InputError
from homebot.schemas import SCHEMA_NAMES, schema, schema_text, shipped_schema

DATA = resources.files("homebot") / "data"


def _valid(data: Any, name: str) -> bool:
    return jsonschema.Draft202012Validator(schema(name)).is_valid(data)


@pytest.mark.parametrize("name", SCHEMA_NAMES)
def test_shipped_files_are_current_and_valid_schemas(
    name: str, capsys: pytest.CaptureFixture[str]
) -> None:
    assert shipped_schema(name) == schema_text(name), "regenerate data/schemas (see schemas.py)"
    jsonschema.Draft202012Validator.check_schema(json.loads(shipped_schema(name)))
    assert main(["schema", name]) == 0
    assert json.loads(capsys.readouterr().out)["title"] == name


def test_every_bundled_file_passes_its_schema() -> None:
    worlds = [p for p in (DATA / "worlds").iterdir() if p.name.endswith(".yaml")]
    suites = [p for p in (DATA / "suites").iterdir() if p.name.endswith(".yaml")]
    assert worlds and suites
    for p in worlds:
        jsonschema.validate(yaml.safe_load(p.read_text()), schema("world"))
    for p in suites:
        jsonschema.validate(yaml.safe_load(p.read_text()), schema("suite"))


def test_generated_worlds_and_scenarios_pass() -> None:
    from homebot.eval.homes import generate_home
    from homebot.world.schema import world_to_data

    for rooms in (4, 9):
        jsonschema.validate(world_to_data(generate_home(rooms, 3 * rooms, 5)), schema("world"))
    smoke = yaml.safe_load((DATA / "suites" / "smoke.yaml").read_text())
    for sc in smoke["scenarios"]:
        jsonschema.validate(sc, schema("scenario"))


def test_a_trace_passes(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["run", "Bring me two cokes", "--json"]) == 0
    jsonschema.validate(json.loads(capsys.readouterr().out), schema("trace"))
    assert not _valid({"command": "x"}, "trace")


def _world_data() -> dict[str, Any]:
    return dict(yaml.safe_load((DATA / "worlds" / "kejia_home.yaml").read_text()))


def _set(d: dict[str, Any], path: tuple[Any, ...], value: Any) -> dict[str, Any]:
    d = copy.deepcopy(d)
    node: Any = d
    for k in path[:-1]:
        node = node[k]
    if value is _DELETE:
        del node[path[-1]]
    else:
        node[path[-1]] = value
    return d


_DELETE = object()

WORLD_MISTAKES = [
    (("bogus",), 1),
    (("name",), _DELETE),
    (("rooms",), _DELETE),
    (("robot",), _DELETE),
    (("rooms",), []),
    (("rooms", 0, "rect"), [0, 0, 1]),
    (("rooms", 0, "colour"), "red"),
    (("rooms", 0, "name"), "Kitchen Room"),
    (("doors", 0, "state"), "ajar"),
    (("doors", 0, "rooms"), ["kitchen"]),
    (("locations", 0, "height"), -1.0),
    (("locations", 0, "height"), _DELETE),
    (("locations", 0, "placement"), "yes"),
    (("objects", 0, "size"), [0.1, 0.1]),
    (("objects", 0, "category"), _DELETE),
    (("people", 0, "pose"), "here"),
    (("categories", 0, "graspable"), "maybe"),
    (("robot", "pose"), [1.0]),
]


@pytest.mark.parametrize(("path", "value"), WORLD_MISTAKES, ids=[str(p) for p, _ in WORLD_MISTAKES])
def test_world_mistakes_refused_by_loader_and_schema(path: tuple[Any, ...], value: Any) -> None:
    from homebot.world.io import loads_world

    base = _world_data()
    assert _valid(base, "world")
    bad = _set(base, path, value)
    assert not _valid(bad, "world")
    with pytest.raises(InputError):
        loads_world(yaml.safe_dump(bad), "w.yaml")


SCENARIO = {
    "name": "s",
    "world": "kejia_home",
    "command": "Bring a beer from the kitchen for me",
    "expect": ["held(beer, jamie)"],
    "budget": {"max_sim_time": 900, "max_replans": 8},
    "uncertainty": {
        "miss": 0.1,
        "door_events": [{"t": 30, "door": "living_room_kitchen", "state": "closed"}],
    },  # noqa: E501
}

SCENARIO_MISTAKES = [
    (("bogus",), 1),
    (("world",), _DELETE),
    (("command",), _DELETE),
    (("goal",), ["action(robot, get, beer, kitchen, jamie)"]),
    (("seed",), -1),
    (("budget", "max_replans"), -2),
    (("budget", "time"), 3),
    (("uncertainty", "miss"), 1.5),
    (("uncertainty", "misses"), 0.1),
    (("uncertainty", "door_events", 0, "state"), "ajar"),
    (("uncertainty", "window"), [0]),
    (("uncertainty", "action_failure"), {"fly": 0.1}),
    (("world",), {"rooms": 5}),
]


@pytest.mark.parametrize(
    ("path", "value"), SCENARIO_MISTAKES, ids=[str(p) for p, _ in SCENARIO_MISTAKES]
)
def test_scenario_mistakes_refused_by_loader_and_schema(path: tuple[Any, ...], value: Any) -> None:
    from homebot.eval.scenario import loads_scenario

    assert _valid(SCENARIO, "scenario")
    loads_scenario(yaml.safe_dump(SCENARIO), "s.yaml")
    bad = _set(SCENARIO, path, value)
    assert not _valid(bad, "scenario")
    with pytest.raises(InputError):
        loads_scenario(yaml.safe_dump(bad), "s.yaml")


def test_suite_mistakes_refused_by_loader_and_schema(tmp_path: Path) -> None:
    from homebot.eval.suites import loads_suite

    good = {"name": "x", "planners": ["asp"], "seeds": 2, "scenarios": [SCENARIO]}
    assert _valid(good, "suite")
    loads_suite(yaml.safe_dump(good), "x.yaml", tmp_path)
    for bad in (
        {**good, "bogus": 1},
        {**good, "seeds": 0},
        {**good, "seeds": "two"},
        {"name": "x"},
        {**good, "scenarios": [{**SCENARIO, "bogus": 1}]},
        {**good, "generate": {"homes": {"count": 0}}},
    ):
        assert not _valid(bad, "suite"), bad
        with pytest.raises(InputError):
            loads_suite(yaml.safe_dump(bad), "x.yaml", tmp_path)


def test_the_examples_in_formats_md_pass_schema_and_loader() -> None:
    import re

    from homebot.eval.scenario import loads_scenario
    from homebot.eval.suites import loads_suite
    from homebot.world.check import check_world
    from homebot.world.io import loads_world

    doc = (Path(__file__).resolve().parents[1] / "docs" / "formats.md").read_text()
    blocks = re.findall(r"```(yaml|json)\n(.*?)```", doc, flags=re.S)
    assert [lang for lang, _ in blocks] == ["yaml", "yaml", "yaml", "json"]
    for (lang, text), name in zip(blocks, SCHEMA_NAMES, strict=True):
        data = yaml.safe_load(text) if lang == "yaml" else json.loads(text)
        jsonschema.validate(data, schema(name))
    assert check_world(loads_world(blocks[0][1], "tiny.yaml")) == []
    assert loads_scenario(blocks[1][1], "s.yaml").name == "beer_closed_door"
    suite = yaml.safe_load(blocks[2][1])
    suite["scenarios"] = suite["scenarios"][:1]  # the second entry names a file not shipped here
    assert loads_suite(yaml.safe_dump(suite), "my_suite.yaml").name == "my_suite"
