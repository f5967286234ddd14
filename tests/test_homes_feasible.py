"""Generated homes are feasible by construction: world check (physical feasibility
included) finds no problem in them, so a kinematic failure in one is the robot's."""

from __future__ import annotations

import pytest

from homebot.eval.homes import MIN_ROOMS, generate_home
from homebot.sim.feasible import check_all


def _homes(n: int) -> list[tuple[int, int, int]]:
    span = 24 - MIN_ROOMS + 1  # up to 24 rooms: the sizes the bundled suites draw
    return [(MIN_ROOMS + s % span, 4 + (7 * s) % 40, 1000 + s) for s in range(n)]


@pytest.mark.parametrize("rooms,objects,seed", _homes(12))
def test_generated_homes_pass_world_check(rooms: int, objects: int, seed: int) -> None:
    w = generate_home(rooms, objects, seed)
    assert check_all(w) == []
    assert len(w.objects) == objects


@pytest.mark.slow
def test_500_generated_homes_pass_world_check() -> None:
    bad = {}
    for rooms, objects, seed in _homes(500):
        problems = check_all(generate_home(rooms, objects, seed))
        if problems:
            bad[(rooms, objects, seed)] = [str(p) for p in problems]
    assert bad == {}


def test_a_big_home_passes_world_check() -> None:
    assert check_all(generate_home(50, 60, 7)) == []
