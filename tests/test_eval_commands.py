"""GPSR-style commands: the parser grounds them, and the frames agree with the expected goal."""

from __future__ import annotations

import numpy as np
import pytest

from homebot.eval.commands import COMMAND_KINDS, generate_commands, takeable
from homebot.eval.homes import generate_home
from homebot.language import FrameAction, parse_command
from homebot.world.model import World


@pytest.fixture(scope="module")
def homes() -> list[World]:
    return [generate_home(n, 3 * n, seed) for n, seed in ((5, 1), (9, 2), (16, 3))]


def test_every_kind_is_generated_and_parses(homes: list[World]) -> None:
    kinds: set[str] = set()
    for world in homes:
        for cmd in generate_commands(world, 10, np.random.default_rng(5)):
            kinds.add(cmd.kind)
            frames = parse_command(cmd.text, world)
            last = frames[-1]
            (exp,) = cmd.expect
            if exp.kind == "held":
                assert last.action is FrameAction.GET
                assert (last.object, last.goal, last.number) == (*exp.args, exp.number)
            else:
                assert exp.kind == "placed" and last.action is FrameAction.PUT
                assert (last.object, last.goal) == exp.args
            if cmd.kind == "find_then":
                assert frames[0].action is FrameAction.FIND
    assert kinds == set(COMMAND_KINDS)


def test_commands_ask_for_what_is_there(homes: list[World]) -> None:
    world = homes[1]
    for cmd in generate_commands(world, 12, np.random.default_rng(0), ("bring", "put")):
        cat = cmd.expect[0].args[0]
        assert any(o.category == cat and takeable(world, o) for o in world.objects)


def test_the_same_seed_gives_the_same_commands(homes: list[World]) -> None:
    a = generate_commands(homes[0], 8, np.random.default_rng(3))
    b = generate_commands(homes[0], 8, np.random.default_rng(3))
    assert a == b and len(a) == 8
