#!/usr/bin/env python
"""Regenerate the generated part of the language development set.

Runs the two public RoboCup@Home command generators over homebot worlds and
keeps the commands whose every clause maps to a frame action (get, put,
find, go), writing next to each command the frames it asks for::

    python scripts/make_language_devset.py --cg /tmp/cg --gpsr /tmp/gcu \\
        --out tests/data/language/generated.yaml

Neither generator's code enters this repository; check them out anywhere:

* ``git clone https://github.com/RoboCupAtHome/CommandGenerator /tmp/cg``
  (``src/robocupathome_generator/gpsr_commands.py``, the 2024 generator);
* ``git clone https://github.com/nickswalker/gpsr-command-understanding /tmp/gcu``
  (the 2019 GPSR grammar ``gpsr_command_understanding/resources/generator2019/``
  and its loader; it needs ``lark`` and ``lxml``, and ``importlib_resources``,
  which this script stands in for with the standard library's).

**How the expected frames are written.** Not by homebot's parser. Each
generator builds a command from productions whose slots it fills from the
world's lists; we tag every slot value with its slot type (name, placement,
location, room, object, category, plural category), split the command at
the grammars' connectors (``and``, ``then``, ``,``), and match every clause
against the productions of the two grammars that map to a frame action,
written here with the grammars' own verb lists (``$vbtake``, ``$vbplace``,
``$vbdeliver``, ``$vbgopl``, ``$vbfind``, ``verb_dict``). A command with a
clause outside these productions (follow, guide, talk, count, describe a
person by a gesture, pick by a property, ...) is dropped. The productions
compose as the grammar means them:

* ``go to the P`` → ``go(P)``; P is the source of the object frames after it
  (P's room when P holds nothing, an armchair say);
* ``find the X [in the R]`` → ``find(X, R or the place gone to)``;
* ``take X [from the P]`` followed by ``deliver it to N [in/at the Q]`` or
  ``put it on the P2`` → one ``get(X, P, N)`` (with ``person_room(N, room
  of Q)``) or ``put(X, P, P2)``; ``it`` keeps the source of its antecedent;
* ``bring me the X [from the P]`` → ``get(X, P, speaker)``;
* ``take the X from the R to the P`` / ``put the X on the P`` → ``put``;
* counts: ``three`` → 3; a plural category without a count → 2 (homebot's
  convention for "the oranges"), a mass noun ("the food") → 1.
"""

from __future__ import annotations

import argparse
import random
import re
import sys
import types
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, field
from io import BytesIO
from pathlib import Path
from typing import Any

import yaml

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))

from homebot.world.io import load_world  # noqa: E402
from homebot.world.model import World  # noqa: E402

WORLDS = {"robocup_arena": 240, "kejia_home": 120}  # commands kept per generator
SEEDS = {"commandgenerator2024": 2024, "gpsr2019": 2019}

# ---- the grammars' verb lists (gpsr_commands.py verb_dict; common_rules.txt $vb...) --------
TAKE_V = r"(?:take|get|grasp|fetch|pick up)"
PLACE_V = r"(?:put|place)"
DELIV_V = r"(?:bring|give|deliver)"
GO_V = r"(?:go|navigate)"
FIND_V = r"(?:find|locate|look for)"
BTAKE_V = r"(?:bring|take)"
POLITE = re.compile(r"^(?:robot please|could you please|could you|please)\s+", re.I)
CONNECTOR = re.compile(r"\s*(?:,\s*and\s+|,\s*|\s+and\s+|\s+then\s+)\s*")

OBJ = r"\{(?P<o>[OC]P?)#(?P<oi>\d+)\}"
PLACE = r"\{(?P<p>[PLR])#(?P<pi>\d+)\}"
ROOM = r"\{(?P<p>R)#(?P<pi>\d+)\}"
PLCMT = r"\{(?P<g>P)#(?P<gi>\d+)\}"
PERSON = r"\{(?P<n>N)#(?P<ni>\d+)\}"
QPLACE = r"\{(?P<q>[PLR])#(?P<qi>\d+)\}"


@dataclass(frozen=True)
class Slot:
    """A slot value as the generator wrote it, and its type."""

    kind: str  # N person, P placement, L location, R room, O object, C category, CP plural
    text: str


@dataclass
class Names:
    """A world's names as the generators' knowledge bases spell them."""

    world: World
    speaker: str
    spoken: dict[str, str] = field(default_factory=dict)  # "kitchen table" -> kitchen_table
    plural_of: dict[str, str] = field(default_factory=dict)  # category -> plural surface
    room_of: dict[str, str] = field(default_factory=dict)
    bare: set[str] = field(default_factory=set)  # locations nothing can be put on

    def name(self, slot: Slot) -> str:
        t = slot.text.strip().lower()
        if slot.kind == "CP":
            t = next(c for c, p in self.plural_of.items() if p == t)
            return t.replace(" ", "_")
        return self.spoken.get(t, t.replace(" ", "_"))


def _say(name: str) -> str:
    return name.replace("_", " ")


def _plural(word: str) -> str:
    last = word.split()[-1]
    if word in ("food",):
        return word
    if last.endswith("y") and last[-2] not in "aeiou":
        return word[:-1] + "ies"
    if last.endswith(("s", "x", "ch", "sh")):
        return word + "es"
    return word + "s"


def world_names(world: World) -> tuple[Names, dict[str, list[str]]]:
    """The knowledge-base lists of a world: leaf kinds with an object the gripper can take."""
    from homebot.eval.commands import takeable

    cats = world.categories
    kinds = sorted({o.category for o in world.objects if takeable(world, o)})
    top = sorted({cats.get(k).parent or k for k in kinds})
    names = Names(world, world.speaker or "")
    for n in [*kinds, *top, *(r.name for r in world.rooms), *(loc.name for loc in world.locations)]:
        names.spoken[_say(n)] = n
    names.plural_of = {_say(c): _plural(_say(c)) for c in top}
    names.room_of = {loc.name: loc.room for loc in world.locations}
    names.bare = {loc.name for loc in world.locations if not loc.placement}
    lists = {
        "people": [p.name.capitalize() for p in world.people],
        "locations": [_say(loc.name) for loc in world.locations],
        "placements": [_say(loc.name) for loc in world.locations if loc.placement],
        "rooms": [_say(r.name) for r in world.rooms],
        "objects": [_say(k) for k in kinds],
        "categories": [_say(c) for c in top],
        "by_category": {_say(c): [_say(k) for k in kinds if cats.get(k).parent == c] for c in top},
    }
    return names, lists


# ---- the RoboCup@Home 2024 generator (gpsr_commands.py) -------------------------------------
def commandgenerator_commands(cg: Path, lists: dict[str, Any], seed: int) -> Iterator[list]:
    """Commands of ``CommandGenerator.generate_command_start``, each as text and slots.

    The world's names are handed to the generator with an invisible type tag
    after each (``kitchen table⟦P⟧``), so the text it returns says which
    slot every value filled; the tags are removed for the command text.
    """
    sys.path.insert(0, str(cg / "src"))
    from robocupathome_generator.gpsr_commands import CommandGenerator  # type: ignore

    def tag(xs: Sequence[str], k: str) -> list[str]:
        return [f"{x}⟦{k}⟧" for x in xs]

    gen = CommandGenerator(
        tag(lists["people"], "N"),
        tag(lists["locations"], "L"),
        tag(lists["placements"], "P"),
        tag(lists["rooms"], "R"),
        tag(lists["objects"], "O"),
        tag([_plural(c) for c in lists["categories"]], "CP"),
        tag(lists["categories"], "C"),
    )
    random.seed(seed)
    values = sorted(
        {v for k in ("people", "locations", "rooms", "objects", "categories") for v in lists[k]}
        | {_plural(c) for c in lists["categories"]},
        key=len,
        reverse=True,
    )
    tagged = re.compile(r"\b(" + "|".join(map(re.escape, values)) + r")⟦([A-Z]+)⟧")
    while True:
        text = gen.generate_command_start(cmd_category="objects")
        yield _untag(text, tagged)
        text = gen.generate_command_start(cmd_category="people")
        yield _untag(text, tagged)


def _untag(text: str, tagged: re.Pattern[str]) -> list:
    parts: list = []
    pos = 0
    for m in tagged.finditer(text):
        parts.append(text[pos : m.start()])
        parts.append(Slot(m.group(2), m.group(1)))
        pos = m.end()
    parts.append(text[pos:])
    return parts


# ---- the 2019 GPSR grammar (gpsr-command-understanding) -------------------------------------
def _kb_xml(lists: dict[str, Any], world: World) -> Any:
    from gpsr_command_understanding.generator.knowledge import KnowledgeBase  # type: ignore

    def f(s: str) -> BytesIO:
        return BytesIO(s.encode())

    objs = "".join(
        f'<category name="{_plural(c)}">'
        + "".join(
            f'<object name="{o}" type="{"alike" if i % 2 else "known"}"/>'
            for i, o in enumerate(lists["by_category"][c])
        )
        + "</category>"
        for c in lists["categories"]
        if lists["by_category"][c]
    )
    rooms = "".join(
        f'<room name="{_say(r.name)}">'
        + "".join(
            f'<location name="{_say(loc.name)}" isBeacon="true"'
            + (' isPlacement="true"' if loc.placement else "")
            + "/>"
            for loc in world.locations
            if loc.room == r.name
        )
        + "</room>"
        for r in world.rooms
    )
    import io

    return KnowledgeBase.from_component_paths(
        f(f"<categories>{objs}</categories>"),
        f(f"<rooms>{rooms}</rooms>"),
        f("<names>" + "".join(f"<name>{n}</name>" for n in lists["people"]) + "</names>"),
        f('<gestures><gesture name="waving"/><gesture name="raising their left arm"/></gestures>'),
        f("<questions><question><q>What time is it?</q><a>Noon.</a></question></questions>"),
        io.StringIO("the time\na joke\n"),
        io.StringIO(
            "name plural,name singular\n"
            + "".join(f"{_plural(c)},{c}\n" for c in lists["categories"])
        ),
    )


def gpsr2019_commands(gcu: Path, lists: dict[str, Any], world: World, seed: int) -> Iterator[list]:
    """Commands of the 2019 GPSR grammar (``gpsr.txt`` + ``common_rules.txt``) over ``world``."""
    import importlib.resources as ir
    import warnings

    warnings.filterwarnings("ignore", category=FutureWarning)
    sys.modules.setdefault("importlib_resources", types.ModuleType("importlib_resources"))
    shim = sys.modules["importlib_resources"]
    shim.open_text = ir.open_text  # type: ignore[attr-defined]
    shim.read_text = ir.read_text  # type: ignore[attr-defined]
    sys.path.insert(0, str(gcu))
    from gpsr_command_understanding.generator.generator import Generator  # type: ignore
    from gpsr_command_understanding.generator.loading_helpers import (  # type: ignore
        GRAMMAR_YEAR_TO_MODULE,
        load,
    )
    from gpsr_command_understanding.generator.tokens import ROOT_SYMBOL  # type: ignore

    populate = Generator._Generator__populate_with_constraints
    if "ignore_types" not in populate.__code__.co_varnames:  # their call passes it; accept it
        Generator._Generator__populate_with_constraints = (
            lambda self, t, c, random_generator=None, ignore_types=False: populate(
                self, t, c, random_generator=random_generator
            )
        )
    gen = Generator(None, 2019)
    load(gen, "gpsr", GRAMMAR_YEAR_TO_MODULE[2019])
    gen.knowledge_base = _kb_xml(lists, world)
    rng = random.Random(seed)
    while True:
        tree = gen.generate_random(ROOT_SYMBOL, random_generator=rng)
        tree, _meta = gen.extract_metadata(tree)
        try:
            assignment = next(gen.generate_grounding_assignments(tree, random_generator=rng))
        except StopIteration:
            continue
        parts: list = []
        for tok in _leaves(tree):
            card = assignment.get(tok) if _is_wildcard(tok) else None
            if card is None and _is_wildcard(tok):
                parts.append("<" + tok.name + ">")  # an unfilled wildcard (pron, gesture, ...)
                continue
            if card is not None:
                parts.append(Slot(_kind(tok), _obfuscated(gen, tok, card)))
            else:
                parts.append(str(tok))
        yield _join(parts)


def _is_wildcard(tok: Any) -> bool:
    return hasattr(tok, "obfuscated")


def _kind(card: Any) -> str:
    if card.name == "name":
        return "N"
    if card.name == "location":
        return {"placement": "P", "beacon": "L", "room": "R"}.get(card.type, "L")
    if card.name == "object":
        return "C" if card.obfuscated else "O"
    if card.name == "category":
        return "CP"
    return "X"


def _obfuscated(gen: Any, card: Any, value: str) -> str:
    if card.obfuscated and card.name == "object":
        return gen.obfuscate(card, value)
    return value


def _leaves(tree: Any) -> Iterator[Any]:
    for c in tree.children:
        if hasattr(c, "children"):
            yield from _leaves(c)
        else:
            yield c


def _join(parts: list) -> list:
    """Tokens → text pieces and slots, spaced as written ("the dresser, locate ...")."""
    out: list = []
    for p in parts:
        if isinstance(p, Slot):
            out.append(" ")
            out.append(p)
        elif p in (",", ".", "?", "!"):
            out.append(p)
        else:
            out.append(" " + p)
    return out


# ---- from slots to expected frames ----------------------------------------------------------
def render(parts: list) -> tuple[str, str, list[Slot]]:
    """(text, skeleton with numbered slot tokens, slots)."""
    text, skel, slots = "", "", []
    for p in parts:
        if isinstance(p, Slot):
            text += p.text
            skel += f"{{{p.kind}#{len(slots)}}}"
            slots.append(p)
        else:
            text += p
            skel += p
    return " ".join(text.split()), " ".join(skel.split()), slots


@dataclass
class _Thing:
    name: str
    number: int
    source: str | None


def _get(t: _Thing, goal: str, person_room: str | None = None) -> str:
    s = f"action(robot, get, {t.name}, {t.source or 'none'}, {goal}), number({t.number}, {t.name})"
    return s + (f", person_room({goal}, {person_room})" if person_room else "")


def _put(t: _Thing, goal: str) -> str:
    return (
        f"action(robot, put, {t.name}, {t.source or 'none'}, {goal}), number({t.number}, {t.name})"
    )


def _find(t: _Thing) -> str:
    return (
        f"action(robot, find, {t.name}, {t.source or 'none'}, none), number({t.number}, {t.name})"
    )


def expected_frames(skeleton: str, slots: list[Slot], names: Names) -> list[str] | None:
    """The frames of a command by the productions above, or ``None`` to drop it."""
    if "<" in skeleton or "{X#" in skeleton:
        return None
    body = POLITE.sub("", skeleton.strip().rstrip(".").strip())
    clauses = [c for c in CONNECTOR.split(body) if c]
    frames: list[str] = []
    place: str | None = None  # where a leading go took the robot
    it: _Thing | None = None
    held: _Thing | None = None

    def val(m: re.Match[str], k: str) -> str | None:
        i = m.groupdict().get(k + "i")
        return names.name(slots[int(i)]) if i is not None else None

    def thing(m: re.Match[str], number: int | None = None, source: str | None = None) -> _Thing:
        slot = slots[int(m.group("oi"))]
        n = number if number is not None else 1
        if number is None and slot.kind == "CP":
            n = 1 if slot.text == names.name(slot).replace("_", " ") else 2
        return _Thing(names.name(slot), n, source)

    rules: list[tuple[str, Callable[[re.Match[str]], None]]] = []

    def rule(pattern: str) -> Callable[[Callable[[re.Match[str]], None]], None]:
        def deco(fn: Callable[[re.Match[str]], None]) -> None:
            rules.append((pattern, fn))

        return deco

    @rule(rf"^{GO_V} to the {PLACE}$")
    def _go(m: re.Match[str]) -> None:
        nonlocal place
        goal = val(m, "p") or ""
        frames.append(f"action(robot, go, none, none, {goal})")
        # the place gone to is where what follows is; a location that holds
        # nothing (an armchair) stands for its room
        place = names.room_of[goal] if goal in names.bare else goal

    @rule(rf"^{FIND_V} (?:(?P<three>three)|a|an|the) {OBJ}(?: in the {ROOM})?$")
    def _find_obj(m: re.Match[str]) -> None:
        nonlocal it
        t = thing(m, 3 if m.group("three") else None, val(m, "p") or place)
        frames.append(_find(t))
        it = t

    @rule(rf"^{TAKE_V} (?:it|(?:a|an|the) {OBJ})(?: from the {PLACE})?$")
    def _take(m: re.Match[str]) -> None:
        nonlocal it, held
        src = val(m, "p")
        if m.group("oi") is not None:
            t = thing(m, source=src or place)
        else:
            if it is None:
                raise LookupError
            t = _Thing(it.name, it.number, src or it.source)
        held = it = t

    @rule(rf"^{DELIV_V} it to (?:me|{PERSON})(?: (?:in|at) the {QPLACE})?$")
    def _deliver(m: re.Match[str]) -> None:
        nonlocal held
        t = held or it
        if t is None:
            raise LookupError
        who = val(m, "n") or names.speaker
        q = val(m, "q")
        room = names.room_of.get(q, q) if q else None
        frames.append(_get(t, who, room))
        held = None

    @rule(rf"^{PLACE_V} it on the {PLCMT}$")
    def _place_it(m: re.Match[str]) -> None:
        nonlocal held
        t = held or it
        if t is None:
            raise LookupError
        frames.append(_put(t, val(m, "g") or ""))
        held = None

    @rule(rf"^{DELIV_V} me (?:a|an|the) {OBJ}(?: from the {PLACE})?$")
    def _bring_me(m: re.Match[str]) -> None:
        frames.append(_get(thing(m, source=val(m, "p") or place), names.speaker))

    @rule(rf"^{DELIV_V} (?:the )?{OBJ} to me$")
    def _deliver_obj(m: re.Match[str]) -> None:
        frames.append(_get(thing(m, source=place), names.speaker))

    @rule(rf"^{BTAKE_V} the {OBJ}(?: from the {ROOM})? to the {PLCMT}$")
    def _take_to(m: re.Match[str]) -> None:
        frames.append(_put(thing(m, source=val(m, "p")), val(m, "g") or ""))

    @rule(rf"^{PLACE_V} the {OBJ} on the {PLCMT}$")
    def _place_obj(m: re.Match[str]) -> None:
        frames.append(_put(thing(m, source=place), val(m, "g") or ""))

    for clause in clauses:
        for pattern, fn in rules:
            m = re.match(pattern, clause.strip(), re.I)
            if m:
                try:
                    fn(m)
                except LookupError:
                    return None
                break
        else:
            return None
    if held is not None or not frames or frames[-1].startswith("action(robot, go"):
        return None  # a take that nothing delivers, or a go the grammar continues with people
    return frames


def generate(
    source: str, world_name: str, n: int, cg: Path, gcu: Path, seed_offset: int = 0
) -> list[dict[str, Any]]:
    """Up to ``n`` kept commands of one generator over one world, with their frames."""
    world = load_world(world_name)
    names, lists = world_names(world)
    seed = SEEDS[source] + sum(map(ord, world_name)) + seed_offset
    stream = (
        commandgenerator_commands(cg, lists, seed)
        if source == "commandgenerator2024"
        else gpsr2019_commands(gcu, lists, world, seed)
    )
    out: list[dict[str, Any]] = []
    seen: set[str] = set()
    for attempts, parts in enumerate(stream):
        if len(out) >= n or attempts > 200 * n:
            break
        text, skel, slots = render(parts)
        frames = expected_frames(skel, slots, names)
        if frames is None or text.lower() in seen:
            continue
        seen.add(text.lower())
        out.append(
            {
                "world": world_name,
                "source": source,
                "text": text,
                "skeleton": skel,
                "frames": frames,
            }
        )
    return out


def main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cg", type=Path, required=True, help="CommandGenerator checkout")
    ap.add_argument("--gpsr", type=Path, required=True, help="gpsr-command-understanding checkout")
    ap.add_argument("--out", type=Path, default=ROOT / "tests/data/language/generated.yaml")
    ap.add_argument(
        "--seed-offset", type=int, default=0, help="other seeds, e.g. for a held-out set"
    )
    ap.add_argument("--worlds", nargs="*", default=list(WORLDS), help="bundled world names")
    args = ap.parse_args(argv)
    rows: list[dict[str, Any]] = []
    for source in SEEDS:
        for world_name in args.worlds:
            n = WORLDS.get(world_name, 120)
            got = generate(source, world_name, n, args.cg, args.gpsr, args.seed_offset)
            print(f"{source:22s} {world_name:14s} {len(got)} commands", file=sys.stderr)
            rows.extend(got)
    header = (
        "# Generated part of the language development set: do not edit by hand.\n"
        "# Regenerate with scripts/make_language_devset.py (see its docstring for the\n"
        "# generators, the seeds and how the expected frames are derived from the grammar).\n"
    )
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(
        header + yaml.safe_dump(rows, sort_keys=False, allow_unicode=True, width=200)
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
