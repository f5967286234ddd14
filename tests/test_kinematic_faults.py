"""The kinematic backend honours people walking away and false detections, like the symbolic one."""

from __future__ import annotations

import pytest

from homebot.session import Episode, run_episode
from homebot.sim.faults import Faults, PersonMove
from homebot.world.io import load_world
from homebot.world.model import Pose

DEMO = "Bring a beer from the kitchen for me"


@pytest.mark.parametrize("backend", ["symbolic", "kinematic"])
def test_jamie_walks_to_the_bedroom(backend: str) -> None:
    world = load_world("kejia_home")
    walk = PersonMove(5.0, "jamie", "bedroom", Pose(3.0, -1.2, 0.0))
    result, be = run_episode(
        Episode(world=world, command=DEMO, backend=backend, faults=Faults(person_moves=(walk,)))
    )
    assert be.truth.person("jamie").room == "bedroom"
    # the robot comes back to the study, does not find jamie there, and ends with a named
    # failure instead of handing the beer to nobody
    assert result.status != "success"
    assert result.reason
    assert "inRoom(jamie,study)" not in {str(a) for a in result.beliefs.state}
    if backend == "kinematic":
        assert be.body.people["jamie"][:2] == (3.0, -1.2)  # type: ignore[attr-defined]


@pytest.mark.parametrize("backend", ["symbolic", "kinematic"])
def test_a_false_detection_brings_the_wrong_thing(backend: str) -> None:
    world = load_world("kejia_home")
    result, be = run_episode(
        Episode(world=world, command=DEMO, backend=backend, faults=Faults(false_detection=1.0))
    )
    # the robot believes it succeeded; the truth shows a cup, not a beer, went to jamie
    assert result.status == "success"
    held = {o for o, who in be.holders.items() if who == "jamie"}  # type: ignore[attr-defined]
    assert held and "beer1" not in held
