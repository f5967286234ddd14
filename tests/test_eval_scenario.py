"""Scenario and suite files: good ones load, bad ones are rejected with file:line before running."""

from __future__ import annotations

from pathlib import Path

import pytest

from homebot.errors import InputError
from homebot.eval.expect import Expect, parse_expect
from homebot.eval.scenario import HomeSpec, load_scenario, loads_scenario
from homebot.eval.suites import expand, load_suite, loads_suite, suite_names
from homebot.sim.faults import DoorEvent
from homebot.world.model import DoorState

GOOD = """\
name: beer_doors
world: kejia_home
beliefs: map_and_people
command: Bring a beer from the kitchen for me
expect: ["held(beer, jamie)"]
seed: 4
level: medium
budget: {max_sim_time: 900, max_replans: 8, wall_time: 30}
uncertainty:
  misplaced: [{object: beer1, locations: {kitchen_table: 0.5, cupboard: 0.25}}]
  doors_closed: 0.1
  door_events: [{t: 30, door: living_room_kitchen, state: closed}]
  people_move: 0.3
  window: [0, 200]
  action_failure: {pickup: 0.1, give: 0.05}
  miss: 0.1
  false_detection: 0.05
"""


def test_a_good_scenario_loads_every_setting() -> None:
    s = loads_scenario(GOOD, "good.yaml")
    assert s.name == "beer_doors"
    assert s.world == "kejia_home"
    assert s.expect == (Expect("held", ("beer", "jamie")),)
    assert s.seed == 4 and s.level == "medium"
    assert s.limits.max_sim_time == 900.0 and s.limits.max_replans == 8
    u = s.uncertainty
    assert u.misplaced[0].obj == "beer1"
    assert dict(u.misplaced[0].locations) == {"kitchen_table": 0.5, "cupboard": 0.25}
    assert u.door_events == (DoorEvent(30.0, "living_room_kitchen", DoorState.CLOSED),)
    assert u.window == (0.0, 200.0)
    assert dict(u.action_failure) == {"pickup": 0.1, "give": 0.05}
    assert (u.miss, u.false_detection, u.people_move, u.doors_closed) == (0.1, 0.05, 0.3, 0.1)


def test_a_scenario_file_on_disk_and_a_generated_world(tmp_path: Path) -> None:
    p = tmp_path / "gen.yaml"
    p.write_text(
        "world: {rooms: 5, objects: 10, seed: 3}\n"
        "goal: ['action(robot, get, cup, none, jamie)']\n"
        "expect: ['held(cup, jamie)']\n"
    )
    s = load_scenario(p)
    assert s.name == "gen" and s.world == HomeSpec(5, 10, 3)
    assert s.goal[0].object == "cup" and s.goal[0].goal == "jamie" and s.goal[0].source is None


@pytest.mark.parametrize(
    ("old", "new", "line", "words"),
    [
        ("seed: 4", "sed: 4", 6, "unknown key 'sed'"),
        ("  miss: 0.1", "  miss: 1.5", 16, "greater than 1"),
        ("door: living_room_kitchen", "door: garage_door", 12, "unknown door 'garage_door'"),
        ("{object: beer1,", "{object: beer9,", 10, "unknown object 'beer9'"),
        ("{pickup: 0.1,", "{pikcup: 0.1,", 15, "did you mean 'pickup'"),
        ("cupboard: 0.25", "cupboard: 0.75", 10, "sum to more than 1"),
        ("state: closed", "state: ajar", 12, "unknown door state 'ajar'"),
        ("people_move: 0.3", "people_move: -0.3", 13, "below 0"),
        ("max_replans: 8", "max_replans: many", 8, "whole number"),
        ('expect: ["held(beer, jamie)"]', 'expect: ["held(beer, jaime)"]', 5, "unknown name"),
        ("beliefs: map_and_people", "beliefs: everything", 3, "unknown belief policy"),
    ],
)
def test_bad_scenarios_name_the_file_and_line(old: str, new: str, line: int, words: str) -> None:
    assert old in GOOD
    with pytest.raises(InputError) as err:
        loads_scenario(GOOD.replace(old, new), "bad.yaml")
    assert f"bad.yaml:{line}" in str(err.value)
    assert words in str(err.value)


def test_command_and_goal_are_exclusive() -> None:
    text = GOOD.replace("seed: 4", "goal: ['action(robot, get, beer, kitchen, jamie)']")
    with pytest.raises(InputError, match="exactly one of 'command' or 'goal'"):
        loads_scenario(text, "both.yaml")


def test_expected_goal_syntax() -> None:
    assert parse_expect("held(apple, jamie, 2)", "x") == Expect("held", ("apple", "jamie"), 2)
    assert str(parse_expect("robot_in( study )", "x")) == "robot_in(study)"
    with pytest.raises(InputError, match="unknown expected goal 'holds'"):
        parse_expect("holds(a, b)", "x")
    with pytest.raises(InputError, match="takes 2 names"):
        parse_expect("placed(cup)", "x")


def test_bundled_suites_sizes() -> None:
    assert {"smoke", "standard"} <= set(suite_names())
    smoke = expand(load_suite("smoke"))
    assert 40 <= len(smoke) <= 60
    standard = load_suite("standard")
    assert len(expand(standard)) >= 1000
    assert {s.level for s in standard.scenarios} == {"none", "low", "medium", "high"}
    rooms = {s.world.rooms for s in standard.scenarios if isinstance(s.world, HomeSpec)}
    assert min(rooms) >= 4 and max(rooms) > 15
    assert standard.at_level("all").scenarios[0].uncertainty.false_detection > 0


def test_suite_errors_name_the_line() -> None:
    text = "name: t\nplanners: [asp]\nlevels:\n  hi: {miss: 2}\ngenerate:\n  homes: {count: 1}\n"
    with pytest.raises(InputError, match=r"t\.yaml:4: levels\.hi\.miss: probability 2"):
        loads_suite(text, "t.yaml")
    with pytest.raises(InputError, match=r"t\.yaml:2: planners\[0\]: unknown planner 'aps'"):
        loads_suite("name: t\nplanners: [aps]\n", "t.yaml")
    with pytest.raises(InputError, match=r"t\.yaml:3: generate\.levels\[0\]"):
        loads_suite("name: t\ngenerate:\n  levels: [extreme]\n", "t.yaml")
