"""The language development set: accuracy, and every fetch/put command run end to end.

The set (``tests/data/language/``, see ``docs/language.md``) holds commands of
the public RoboCup@Home generators and hand-written paraphrases with the
frames each asks for. Here:

* the parser gives the expected frames on at least 98 % of the generated
  commands and 90 % of the paraphrases (the benchmark prints the figures);
* every correctly parsed fetch/put command succeeds on the symbolic backend
  in its world (a) when the object is where the command says, and (b) when
  it is elsewhere in the named room (found by search) — or, for a command
  that names no place, at the last of its category's usual places. A sample
  runs by default, all of them under ``-m slow``.
"""

from __future__ import annotations

import dataclasses
import random
from functools import cache
from pathlib import Path
from typing import Any

import pytest
import yaml

from homebot.errors import HomebotError
from homebot.language import Frame, FrameAction, parse_command
from homebot.outcome import Status
from homebot.session import Episode, run_episode
from homebot.world.io import load_world
from homebot.world.model import Object, Person, Pose, World

DATA = Path(__file__).parent / "data" / "language"


@cache
def _rows() -> tuple[dict[str, Any], ...]:
    gen = yaml.safe_load((DATA / "generated.yaml").read_text())
    para = [
        {**r, "source": "paraphrase"}
        for r in yaml.safe_load((DATA / "paraphrases.yaml").read_text())
    ]
    return tuple(gen + para)


@cache
def _world(name: str) -> World:
    return load_world(name)


def _parse(row: dict[str, Any]) -> list[Frame] | None:
    return _parse_text(row["text"], row["world"])


@cache
def _parse_text(text: str, world: str) -> list[Frame] | None:
    try:
        return parse_command(text, _world(world))
    except HomebotError:
        return None


def test_devset_is_big_enough_and_covers_the_families() -> None:
    rows = _rows()
    gen = [r for r in rows if r["source"] != "paraphrase"]
    para = [r for r in rows if r["source"] == "paraphrase"]
    assert len(para) >= 150 and len(gen) >= 500
    assert {r["source"] for r in gen} == {"commandgenerator2024", "gpsr2019"}
    assert {r["world"] for r in rows} == {"robocup_arena", "kejia_home"}
    families = {r["family"] for r in para}
    assert families == {
        "leading_go", "person_room", "verbs", "relative", "vague", "crowd", "heldout",
        "heldout6", "heldout6b",
    }  # fmt: skip
    assert sum(r["family"] == "heldout" for r in para) >= 100
    assert sum(r["family"] == "heldout6" for r in para) >= 150
    assert len(_world("robocup_arena").rooms) == 5
    assert len({o.category for o in _world("robocup_arena").objects}) >= 35


def test_exact_frame_accuracy_meets_the_targets() -> None:
    right: dict[str, list[bool]] = {"generated": [], "paraphrase": []}
    for r in _rows():
        frames = _parse(r)
        ok = frames is not None and [str(f) for f in frames] == r["frames"]
        right["paraphrase" if r["source"] == "paraphrase" else "generated"].append(ok)
    gen = sum(right["generated"]) / len(right["generated"])
    para = sum(right["paraphrase"]) / len(right["paraphrase"])
    assert gen >= 0.98, f"generated {gen:.1%}"
    assert para >= 0.90, f"paraphrases {para:.1%}"


# ---- end to end ----------------------------------------------------------------------------
def _object_frame(frames: list[Frame]) -> Frame | None:
    for f in frames:
        if f.action in (FrameAction.GET, FrameAction.PUT) and f.object is not None:
            return f
    return None


def _fetch_put_rows() -> list[dict[str, Any]]:
    out = []
    for r in _rows():
        frames = _parse(r)
        if frames is None or [str(f) for f in frames] != r["frames"]:
            continue  # only correctly parsed commands
        f = _object_frame(frames)
        if f is not None and f.goal is not None:
            out.append(r)
    return out


def _staged(world: World, frames: list[Frame], elsewhere: bool, seed: int) -> World | None:
    """``world`` with the commanded object(s) placed as the command says (or elsewhere there).

    Every other object of the category is removed, so the robot must find
    the one put there; people are put in the rooms the command names.
    ``None`` when the only place to stage it is the put's goal (nothing to do).
    """
    f = _object_frame(frames)
    assert f is not None and f.object is not None
    rng = random.Random(seed)
    cats = world.categories
    leaves = [c for c in cats.leaves_under(f.object) if cats.graspable(c)] or [f.object]
    kind = leaves[rng.randrange(len(leaves))] if f.object in cats else f.object
    rooms = {loc.name: loc.room for loc in world.locations}
    surfaces = [loc.name for loc in world.locations if loc.placement]
    src = f.source
    if src in rooms:
        room = rooms[src]
        where = src
        if elsewhere:
            others = [s for s in surfaces if rooms[s] == room and s != src]
            where = rng.choice(others) if others else src
    elif src is not None:
        in_room = [s for s in surfaces if rooms[s] == src]
        priors = [p for p in cats.priors(kind) if p in in_room]
        first = priors[0] if priors else sorted(in_room)[0]
        where = first
        if elsewhere:
            others = [s for s in in_room if s != first]
            where = rng.choice(others) if others else first
    else:
        # no place said: where it usually is (its first prior), or "elsewhere":
        # its last prior, so the robot must search on from the first
        priors = [p for p in cats.priors(kind) if p in rooms and p != f.goal] or surfaces
        where = priors[-1] if elsewhere else priors[0]
    if f.action is FrameAction.PUT and where == f.goal:
        room = rooms.get(src or "", src)
        other = [s for s in surfaces if s != f.goal and (room is None or rooms[s] == room)]
        if not other:
            return None
        where = other[0]
    keep = [o for o in world.objects if not cats.is_a(o.category, f.object)]
    placed = [
        Object(f"staged{i}", kind, where, (0.07, 0.07, 0.12), (0.1 * i - 0.1, 0.0))
        for i in range(f.number)
    ]
    people = {p.name: p for p in world.people}
    for g in frames:
        who, room = None, None
        if g.person_room is not None:
            who, room = g.goal, g.person_room
        elif g.object_is_person and g.source in {r.name for r in world.rooms}:
            who, room = g.object, g.source
        if who in people and room is not None:
            r = next(x for x in world.rooms if x.name == room)
            centre = Pose((r.rect.x1 + r.rect.x2) / 2, (r.rect.y1 + r.rect.y2) / 2, 0.0)
            people[who] = Person(who, room, centre)
    return dataclasses.replace(world, objects=(*keep, *placed), people=tuple(people.values()))


def _run(row: dict[str, Any], elsewhere: bool) -> tuple[Status, str]:
    world = _world(row["world"])
    frames = parse_command(row["text"], world)
    seed = sum(map(ord, row["text"])) % 1000
    staged = _staged(world, frames, elsewhere, seed)
    if staged is None:
        return Status.SUCCESS, "nothing to do"
    result, _ = run_episode(Episode(staged, row["text"], backend="symbolic", seed=0))
    return result.status, result.reason


def _sample(n: int) -> list[dict[str, Any]]:
    rows = _fetch_put_rows()
    rng = random.Random(13)
    return rng.sample(rows, min(n, len(rows)))


@pytest.mark.parametrize("elsewhere", [False, True], ids=["where_said", "elsewhere_in_room"])
def test_fetch_put_commands_succeed_end_to_end_sample(elsewhere: bool) -> None:
    for row in _sample(8):
        status, reason = _run(row, elsewhere)
        assert status is Status.SUCCESS, f"{row['text']!r}: {status} {reason}"


@pytest.mark.slow
@pytest.mark.parametrize("elsewhere", [False, True], ids=["where_said", "elsewhere_in_room"])
def test_fetch_put_commands_succeed_end_to_end_all(
    elsewhere: bool, request: pytest.FixtureRequest
) -> None:
    if "slow" not in (request.config.option.markexpr or ""):
        pytest.skip("every command of the set (minutes): run with -m slow")
    failures = []
    for row in _fetch_put_rows():
        status, reason = _run(row, elsewhere)
        if status is not Status.SUCCESS:
            failures.append(f"{row['text']!r} ({row['world']}): {status} {reason}")
    assert not failures, f"{len(failures)} failed:\n" + "\n".join(failures[:20])
