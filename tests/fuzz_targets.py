"""Fuzz targets over every input homebot reads, and the strategies that feed them.

Shared by the CI-scale harness (``tests/test_fuzz_inputs.py``) and the larger
run (``benchmarks/fuzz.py``). Each target takes one generated input and
returns ``"rejected"`` (a clean :class:`~homebot.errors.HomebotError` with a
one-line message of bounded length) or ``"accepted"``; it raises
:class:`Crash` for everything the hardening promises never happens:

* ``traceback``: the loader raised anything but a HomebotError;
* ``accepted-then-crashed``: the loader accepted the input, then the next
  step every accepted input must survive (rasterise, write and read back,
  translate, plan a task) raised;
* ``bad message``: a rejection whose message is not one short line;
* ``hang``: one case ran past :data:`HANG_SECONDS` (a SIGALRM guard).

Inputs are built by mutating valid files (values swapped for nasty ones:
401-digit integers, 1e300, ``NaN`` text, deep lists, alias bombs, names that
are not names) and by raw text edits, so most cases reach deep into the
loaders instead of dying at the first character.
"""

from __future__ import annotations

import functools
import io
import random
import signal
import tempfile
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import yaml
from hypothesis import Phase
from hypothesis import strategies as st

from homebot.errors import MAX_MESSAGE, HomebotError

HANG_SECONDS = 10.0
"""A case that runs longer than this is a hang."""


class Crash(Exception):
    """A broken promise: ``kind`` is traceback, accepted-then-crashed, bad message or hang."""

    def __init__(self, kind: str, detail: str) -> None:
        super().__init__(f"{kind}: {detail}")
        self.kind = kind


class _Hang(BaseException):
    pass


@contextmanager
def _guard() -> Iterator[None]:
    """Raise :class:`_Hang` after :data:`HANG_SECONDS` of CPU time (or 12 times that of wall).

    CPU time, so that a loaded machine (eight developers on two cores) does
    not turn a slow case into a "hang"; the wall-clock cap still catches a
    case blocked without using the CPU.
    """
    seconds = HANG_SECONDS  # read at each case, so a test can shorten it

    def alarm(signum: int, frame: Any) -> None:
        raise _Hang()

    old_prof = signal.signal(signal.SIGPROF, alarm)
    old_alarm = signal.signal(signal.SIGALRM, alarm)
    signal.setitimer(signal.ITIMER_PROF, seconds)
    signal.setitimer(signal.ITIMER_REAL, 12 * seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_PROF, 0.0)
        signal.setitimer(signal.ITIMER_REAL, 0.0)
        signal.signal(signal.SIGPROF, old_prof)
        signal.signal(signal.SIGALRM, old_alarm)


def run_case(load: Callable[[], Any], then: Callable[[Any], None]) -> str:
    """One case: ``load()`` may reject (a HomebotError); what it accepts must survive ``then``."""
    try:
        with _guard():
            try:
                value = load()
            except HomebotError as exc:
                msg = f"error: {exc}"
                if "\n" in msg or len(msg) > MAX_MESSAGE + 10:
                    raise Crash("bad message", repr(msg[:200])) from None
                return "rejected"
            except RecursionError as exc:
                raise Crash("traceback", f"RecursionError: {str(exc)[:200]}") from exc
            except Exception as exc:  # noqa: BLE001 - that is the finding
                raise Crash("traceback", f"{type(exc).__name__}: {str(exc)[:300]}") from exc
            try:
                then(value)
            except Exception as exc:  # noqa: BLE001 - accepted, then broke
                raise Crash(
                    "accepted-then-crashed", f"{type(exc).__name__}: {str(exc)[:300]}"
                ) from exc
    except _Hang:
        raise Crash("hang", f"over {HANG_SECONDS:g} s of CPU") from None
    return "accepted"


# ---- nasty values and mutations ----------------------------------------------------------
#
# Cases are built from one seed that hypothesis draws (``st.integers``), with a
# ``random.Random`` of that seed: hypothesis' own draws cost ~1 ms each on this
# machine, and ten thousand structured cases must fit in seconds. A failing
# case is reported (and replayed) by its seed.

_NASTY_SCALARS: list[Any] = [
    0,
    -1,
    1,
    10**401,
    -(10**401),
    1e300,
    -1e300,
    1e-320,
    5e-324,
    1e6,
    2.5e5,
    0.0,
    -0.0,
    True,
    None,
    "",
    "NaN",
    ".nan",
    ".inf",
    "x" * 300,
    "Kitchen",
    "a b",
    "é",
    "\x00",
    "1e999",
    "beer1",
    "hall",
    "den",
    "table",
    "object",
    "a",
    "b1",
    "x_y",
    "1a",
    "_",
    "a" * 64,
    float("nan"),
    float("inf"),
]

_NASTY_NESTED: list[Any] = [
    [],
    {},
    [0, 0],
    [0, 0, 1, 1],
    [1, 1, 0, 0],
    [0, 0, 1e300, 1],
    [0, 0, 10**401, 1],
    [-1e6, -1e6, 1e6, 1e6],
    [0, 0, 400, 1],
    [0, 0, 1e-9, 1e-9],
    [1, "x", 2, 3],
    [None, None],
    [[0, 0], [1, 1]],
    [[[[[[0]]]]]],
    {"name": "x"},
    {"name": "hall", "rect": [0, 0, 1, 1]},
    ["den", "den"],
    ["hall", "nowhere"],
    [5.5, 0.5, 1e300],
    [0.1] * 50,
]

_NASTY_POOL = _NASTY_SCALARS + _NASTY_NESTED


def nasty(rng: random.Random) -> Any:
    """One value that breaks loaders: huge, tiny, wrong type, wrong shape, dangling name."""
    roll = rng.random()
    if roll < 0.6:
        return rng.choice(_NASTY_POOL)
    if roll < 0.75:
        return rng.randint(-(10**30), 10**30)
    if roll < 0.9:
        return rng.uniform(-50, 50)
    return rng.choice([1e-3, 1e3, 1e5, 1e7]) * rng.uniform(-1, 1)


def _paths(data: Any, prefix: tuple[Any, ...] = ()) -> list[tuple[Any, ...]]:
    out = [prefix]
    if isinstance(data, dict):
        for k, v in data.items():
            out.extend(_paths(v, prefix + (k,)))
    elif isinstance(data, list):
        for i, v in enumerate(data):
            out.extend(_paths(v, prefix + (i,)))
    return out


def _set(data: Any, path: tuple[Any, ...], op: str, value: Any) -> Any:
    if not path:
        return value if op == "set" else data
    head, rest = path[0], path[1:]
    if isinstance(data, dict):
        out = dict(data)
        if rest:
            out[head] = _set(out[head], rest, op, value)
        elif op == "delete":
            out.pop(head, None)
        elif op == "dup" and isinstance(out[head], list):
            out[head] = out[head] + out[head]
        else:
            out[head] = value
        return out
    out_list = list(data)
    if rest:
        out_list[head] = _set(out_list[head], rest, op, value)
    elif op == "delete":
        del out_list[head]
    elif op == "dup":
        out_list.append(out_list[head])
    else:
        out_list[head] = value
    return out_list


def mutate(rng: random.Random, base: Any, max_edits: int = 3) -> Any:
    """``base`` with one to ``max_edits`` values replaced, deleted or duplicated."""
    data = base
    for _ in range(rng.randint(1, max_edits)):
        path = rng.choice(_paths(data))
        op = rng.choice(["set", "set", "set", "delete", "dup"])
        data = _set(data, path, op, nasty(rng) if op == "set" else None)
    return data


def _alias_bomb(levels: int, width: int) -> str:
    lines = ["a0: &a0 [lol]"]
    for i in range(1, levels):
        refs = ", ".join([f"*a{i - 1}"] * width)
        lines.append(f"a{i}: &a{i} [{refs}]")
    return "\n".join(lines) + "\n"


def text_edit(rng: random.Random, text: str) -> str:
    """Raw edits of a text: cut, duplicated line, inserted junk, deep brackets, alias bombs."""
    kind = rng.choice(["cut", "dup", "junk", "junk", "deep", "bomb", "flip"])
    lines = text.splitlines()
    if kind == "cut":
        return text[: rng.randint(0, len(text))]
    if kind == "dup" and lines:
        i = rng.randrange(len(lines))
        return "\n".join(lines[: i + 1] + lines[i:]) + "\n"
    if kind == "junk":
        i = rng.randint(0, len(text))
        junk = rng.choice(["\t", ":", "- ", "&x ", "*x", "{", "[", "\x00", "\ufeff", "#", "\n  "])
        return text[:i] + junk + text[i:]
    if kind == "deep":
        n = rng.choice([70, 500, 20_000])
        opener = rng.choice(["[", "{a: ", "("])
        return text + f"\nextra: {opener * n}\n"
    if kind == "bomb":
        return _alias_bomb(rng.randint(2, 9), rng.randint(2, 10)) + text
    b = bytearray(text.encode())
    if b:
        b[rng.randrange(len(b))] = rng.randrange(256)
    return b.decode("utf-8", errors="replace")


_Dumper = getattr(yaml, "CSafeDumper", yaml.SafeDumper)


def _dump(data: Any) -> str:
    return yaml.dump(data, Dumper=_Dumper, sort_keys=False, allow_unicode=True, width=10_000)


# ---- world YAML -------------------------------------------------------------------------

SMALL_WORLD = """\
name: small
speaker: ann
categories:
  - {name: object}
  - {name: drink, parent: object, priors: [table]}
  - {name: beer, parent: drink}
rooms:
  - {name: hall, rect: [0, 0, 3, 3]}
  - {name: den, rect: [3, 0, 6, 3]}
doors:
  - {name: hall_den, rooms: [den, hall], rect: [2.875, 1, 3.125, 2]}
locations:
  - {name: table, kind: table, room: den, rect: [4, 1, 5, 2], height: 0.75}
objects:
  - {name: beer1, category: beer, location: table}
people:
  - {name: ann, room: den, pose: [5.5, 0.5]}
robot: {room: hall, pose: [1, 1, 0]}
"""

_WORLD_DATA = yaml.safe_load(SMALL_WORLD)


def world_text(rng: random.Random) -> str:
    """A world file: the small world with values mutated (2 in 3) or its text edited."""
    if rng.random() < 2 / 3:
        return _dump(mutate(rng, _WORLD_DATA))
    return text_edit(rng, SMALL_WORLD)


def _world_survives(world: Any) -> None:
    from homebot.knowledge.policies import make_beliefs
    from homebot.maps.grid import rasterise
    from homebot.world.check import check_world
    from homebot.world.describe import describe_world
    from homebot.world.io import dumps_world, loads_world

    describe_world(world)
    problems = check_world(world)
    if loads_world(dumps_world(world)) != world:
        raise AssertionError("the world does not survive write → read")
    if problems:
        return  # `world check` refuses it (exit 1): nothing more may be asked of it
    # 10 cm cells: a quarter of the default's; that 5 cm fits too is tests/test_loader_limits.py's
    rasterise(world, 0.1)
    make_beliefs(world).problem(())


def world_case(text: str) -> str:
    """Target: a world file's text → ``world check`` → rasterise, round trip, beliefs."""
    from homebot.world.io import loads_world

    return run_case(lambda: loads_world(text, "fuzz.yaml"), _world_survives)


# ---- facts ------------------------------------------------------------------------------

MAP_TEXT = (
    "room.hall\t0 0 3 3\n"
    "room.den\t3 0 6 3\n"
    "door.hall_den:hall,den\t2.9 1 3.1 2\n"
    "furniture.table\t4 1 5 2 0.75\n"
)

FACTS = {
    "name": "fuzz_home",
    "speaker": "ann",
    "categories": [
        {"name": "object"},
        {"name": "drink", "parent": "object", "priors": ["table"]},
        {"name": "beer", "parent": "drink"},
    ],
    "objects": [{"name": "beer1", "category": "beer", "location": "table"}],
    "people": [{"name": "ann", "room": "den"}],
    "robot": {"room": "hall", "pose": [1, 1]},
    "furniture": {"table": {"kind": "table", "height": 0.75}},
    "doors": {"hall_den": "open"},
}


def facts_text(rng: random.Random) -> str:
    """A facts file: values mutated (2 in 3) or its text edited."""
    if rng.random() < 2 / 3:
        return _dump(mutate(rng, FACTS))
    return text_edit(rng, _dump(FACTS))


def facts_case(text: str) -> str:
    """Target: a facts file over a fixed map → the imported world → as a world file must."""
    from homebot.maps.editor_format import parse_map_text
    from homebot.maps.import_world import world_from_semantic
    from homebot.world.io import parse_yaml

    def load() -> Any:
        data, src = parse_yaml(text, "facts.yaml")
        if data is not None and not isinstance(data, dict):
            from homebot.errors import InputError

            raise InputError("facts.yaml:1", "a facts file is a mapping")
        return world_from_semantic(parse_map_text(MAP_TEXT), data or {}, source=src)

    return run_case(load, _world_survives)


# ---- the map editor's text format ---------------------------------------------------------

_NUMBER_WORDS = ["0", "1", "3", "6", "1e300", "nan", "inf", "-0", "x", "9" * 401, "1e5", "-1e5"]


def _editor_line(rng: random.Random) -> str:
    kind = rng.choice(["room", "door", "furniture", "way", "wall", "room"])
    name = rng.choice(["hall", "den", "a", "Kitchen", "", "x" * 100, "t1", "table", "b2"])
    extra = rng.choice(["", ":hall,den", ":hall,hall", ":hall,den,left", ":a", ":hall,den,up"])
    nums = [
        rng.choice(_NUMBER_WORDS) if rng.random() < 0.3 else f"{rng.uniform(-1, 7):.3f}"
        for _ in range(rng.choice([4, 4, 4, 5, 0, 3, 6]))
    ]
    sep = "\t" if rng.random() < 0.8 else " "
    return f"{kind}.{name}{extra}{sep}" + " ".join(nums)


def editor_text(rng: random.Random) -> str:
    """Map-editor text: random lines, the fixed map plus random lines, or the map edited."""
    roll = rng.random()
    if roll < 0.3:
        return "\n".join(_editor_line(rng) for _ in range(rng.randint(0, 8))) + "\n"
    if roll < 0.7:
        extra = [_editor_line(rng) for _ in range(rng.randint(1, 3))]
        lines = MAP_TEXT.splitlines() + extra
        rng.shuffle(lines)
        return "\n".join(lines) + "\n"
    return text_edit(rng, MAP_TEXT)


def _semantic_survives(smap: Any) -> None:
    from homebot.errors import HomebotError
    from homebot.maps.editor_format import format_map_text, parse_map_text
    from homebot.maps.import_world import world_from_semantic

    if parse_map_text(format_map_text(smap)) != smap:
        raise AssertionError("the map does not survive write → read")
    try:
        world = world_from_semantic(smap, {}, name="fuzz")
    except HomebotError:
        return  # the world layer's own checks (its messages are tested by world_case)
    _world_survives(world)


def editor_case(text: str) -> str:
    """Target: map-editor text → the semantic map → write/read, and the world built from it."""
    from homebot.maps.editor_format import parse_map_text

    return run_case(lambda: parse_map_text(text, "fuzz.txt"), _semantic_survives)


# ---- map YAML and images ------------------------------------------------------------------

MAP_YAML = {
    "image": "m.pgm",
    "resolution": 0.05,
    "origin": [0.0, 0.0, 0.0],
    "negate": 0,
    "occupied_thresh": 0.65,
    "free_thresh": 0.196,
}


def _pgm(width: int, height: int, body: bytes, maxval: int = 255, magic: bytes = b"P5") -> bytes:
    return magic + f"\n{width} {height}\n{maxval}\n".encode() + body


def _png(width: int, height: int, fill: int, mode: str = "L") -> bytes:
    from PIL import Image

    buf = io.BytesIO()
    Image.new(mode, (width, height), fill).save(buf, format="PNG")
    return buf.getvalue()


def _png_claiming(width: int, height: int) -> bytes:
    """A tiny PNG whose header claims ``width`` × ``height`` (a decompression bomb's header)."""
    import struct
    import zlib

    data = _png(2, 2, 0)
    ihdr = struct.pack(">IIBBBBB", width, height, 8, 0, 0, 0, 0)
    chunk = b"IHDR" + ihdr
    crc = struct.pack(">I", zlib.crc32(chunk) & 0xFFFFFFFF)
    return data[:8] + struct.pack(">I", 13) + chunk + crc + data[33:]


def map_image(rng: random.Random) -> tuple[str, bytes]:
    """An image file for a map: PGM (P5, P2, lying headers), PNG (modes, bomb headers), junk."""
    kind = rng.choice(["pgm", "pgm", "png", "bomb", "bytes", "pgm_lie", "p2"])
    w, h = rng.randint(0, 24), rng.randint(0, 24)
    if kind == "pgm":
        if rng.random() < 0.5:
            body = bytes([rng.choice([0, 254, 205, 128])]) * (w * h)
        else:
            body = bytes(rng.randrange(256) for _ in range(w * h))
        if rng.random() < 0.2:
            body = body[: rng.randint(0, len(body))]
        return "m.pgm", _pgm(w, h, body)
    if kind == "p2":
        vals = " ".join(str(rng.randint(0, 300)) for _ in range(w * h))
        return "m.pgm", _pgm(w, h, vals.encode(), magic=b"P2")
    if kind == "pgm_lie":
        big = rng.choice([10**5, 10**9, 2**31, 10**40])
        return "m.pgm", _pgm(big, big, b"\x00" * 16)
    if kind == "png":
        mode = rng.choice(["L", "RGB", "RGBA", "1", "I;16", "P", "LA"])
        return "m.png", _png(max(w, 1), max(h, 1), (0, 0, 0) if mode == "RGB" else 0, mode)
    if kind == "bomb":
        side = rng.choice([20_000, 60_000, 200_000])
        return "m.png", _png_claiming(side, side)
    junk = bytes(rng.randrange(256) for _ in range(rng.randint(0, 64)))
    return rng.choice(["m.pgm", "m.png", "m.bmp"]), junk


def map_files(rng: random.Random) -> tuple[str, tuple[str, bytes]]:
    """A map_server YAML (mutated or edited) and its image."""
    text = _dump(mutate(rng, MAP_YAML)) if rng.random() < 0.6 else text_edit(rng, _dump(MAP_YAML))
    if rng.random() < 0.3:
        text = _dump(MAP_YAML)  # a good YAML, so the image is what gets tested
    return text, map_image(rng)


def _grid_survives(grid: Any) -> None:
    from homebot.maps.grid import save_map
    from homebot.maps.segment import propose_semantic_map

    try:
        propose_semantic_map(grid)  # what the editor's "propose" does with a loaded map
    except HomebotError:
        pass  # a clean refusal (a rotated map cannot be segmented): the editor shows it
    grid.bounds  # noqa: B018 - the properties every consumer reads
    grid.world_to_cell(0.0, 0.0)
    grid.is_free(0.0, 0.0)
    with tempfile.TemporaryDirectory() as tmp:
        save_map(grid, Path(tmp) / "out.yaml")


def map_case(case: tuple[str, tuple[str, bytes]]) -> str:
    """Target: a map YAML and its image → the occupancy grid → saved again."""
    from homebot.maps.grid import load_map

    text, (image_name, image) = case
    text = text.replace("m.pgm", image_name)
    with tempfile.TemporaryDirectory() as tmp:
        d = Path(tmp)
        (d / "m.yaml").write_text(text, encoding="utf-8", errors="replace")
        (d / image_name).write_bytes(image)
        return run_case(lambda: load_map(d / "m.yaml"), _grid_survives)


# ---- .hbd domains -------------------------------------------------------------------------


def _kejia_text() -> str:
    from homebot.planning.domain import domain_source

    return domain_source("kejia")[0]


_TOKENS = [
    "(",
    ")",
    ",",
    ":",
    "<",
    "not",
    "end",
    "pre",
    "add",
    "del",
    "if",
    "action",
    "type",
    "constant",
    "fluent",
    "static",
    "assumable",
    "X",
    "Y",
    "object",
    "thing",
    "inRoom",
    "assume(",
]


_DOMAIN_EXTRAS = [
    "type object < agent\n",
    "type loop < loop\n",
    "type a < b\ntype b < a\n",
    "action bad(X: object)\n  pre isGraspable(X)\n  add isHeld(X, Y)\nend\n",
    "action bad2(X: object)\n  add isHeld(X, robot) if not isGraspable(Z)\nend\n",
    "action bad3()\n  del inRoom(robot, R)\nend\n",
    "fluent inRoom(agent, room)\n",
    "constant robot : nothing\n",
    "assumable nope\n",
    "action moveIn(X: room)\nend\n",
    "action ok(X: object)\n  pre isGraspable(X)\n  add isHeld(X, robot) if isGraspable(Z)\nend\n",
]


def domain_text(rng: random.Random) -> str:
    """The Kejia domain with tokens dropped, swapped or inserted, an extra piece, deep atoms."""
    text = _kejia_text()
    kind = rng.choice(["tokens", "tokens", "append", "edit", "nest"])
    if kind == "tokens":
        words = text.split(" ")
        for _ in range(rng.randint(1, 4)):
            i = rng.randrange(len(words))
            op = rng.choice(["drop", "swap", "insert"])
            if op == "drop":
                del words[i]
            elif op == "swap":
                words[i] = rng.choice(_TOKENS)
            else:
                words.insert(i, rng.choice(_TOKENS))
        return " ".join(words)
    if kind == "append":
        return text + "\n" + rng.choice(_DOMAIN_EXTRAS)
    if kind == "nest":
        n = rng.choice([2, 40, 500, 5000])
        return text + "\naction deep()\n  pre " + "f(" * n + "x" + ")" * n + "\nend\n"
    return text_edit(rng, text)


def _domain_survives(domain: Any) -> None:
    from homebot.planning.asp import translate_domain
    from homebot.planning.pddl import domain_to_pddl

    translate_domain(domain)
    domain_to_pddl(domain)


def domain_case(text: str) -> str:
    """Target: ``.hbd`` text → parse and check (``domain check``) → ASP and PDDL."""
    from homebot.planning.lang.check import checked
    from homebot.planning.lang.parser import parse_domain

    return run_case(lambda: checked(parse_domain(text, "fuzz.hbd")), _domain_survives)


# ---- commands -----------------------------------------------------------------------------

_WORDS = [
    "bring",
    "me",
    "a",
    "the",
    "beer",
    "beers",
    "cup",
    "from",
    "kitchen",
    "to",
    "jamie",
    "and",
    "then",
    "it",
    "go",
    "find",
    "put",
    "on",
    "table",
    "kitchen_table",
    "two",
    "0",
    "-3",
    "99999999999999999999",
    "1000",
    "12",
    "take",
    "give",
    "study",
    ",",
    ".",
    "please",
    "xyzzy",
    "bedroom",
    "all",
    "bring me",
]


def command(rng: random.Random) -> str:
    """A command: words of the home's vocabulary, a counted request, or junk."""
    roll = rng.random()
    if roll < 0.5:
        return " ".join(rng.choice(_WORDS) for _ in range(rng.randint(0, 10)))
    if roll < 0.8:
        n = rng.choice(["1", "2", "13", "99", "1000", "99999999999999999999", "0", "one", "-2"])
        what = rng.choice(["beers", "cups", "drinks", "objects", "apples"])
        return f"bring {n} {what} to me"
    alphabet = "abcdefghijklmnopqrstuvwxyz 0123456789,.'"
    return "".join(rng.choice(alphabet) for _ in range(rng.randint(0, 30)))


@functools.lru_cache(maxsize=1)
def _home() -> tuple[Any, Any]:
    from homebot.knowledge.policies import make_beliefs
    from homebot.world.io import load_world

    world = load_world("kejia_home")
    return world, make_beliefs(world)


def command_case(text: str) -> str:
    """Target: a command in the bundled home → frames → a task (sub-goals and hypotheses)."""
    from homebot.language import parse_command
    from homebot.tasks.goals import make_task

    world, beliefs = _home()

    def load() -> Any:
        return make_task(parse_command(text, world), beliefs)

    def survives(task_beliefs: Any) -> None:
        task, beliefs = task_beliefs
        str(task)
        beliefs.problem(())

    return run_case(load, survives)


TARGETS: dict[str, tuple[Callable[[Any], str], Callable[[random.Random], Any]]] = {
    "world": (world_case, world_text),
    "facts": (facts_case, facts_text),
    "editor": (editor_case, editor_text),
    "map": (map_case, map_files),
    "domain": (domain_case, domain_text),
    "command": (command_case, command),
}
"""Name → (target, strategy) for every input kind."""


def run_target(name: str, cases: int, batch: int = 10) -> dict[str, Any]:
    """Run ``cases`` cases of one target; every case is counted, none stops the run.

    Hypothesis draws one seed per ``batch`` cases (its own bookkeeping costs
    more than a case), derandomised so that every run tests the same cases;
    case ``i`` of a batch is built from ``random.Random(seed + i)``.

    Returns:
        ``{"cases", "accepted", "rejected", "crashes", "cpu_s", "max_case_s"}``, where
        ``crashes`` lists ``(kind, detail, seed)`` and ``max_case_s`` is the slowest
        case's CPU time.
    """
    import time

    from hypothesis import HealthCheck, given, settings

    target, make = TARGETS[name]
    if name == "command":  # the language model loads once, outside the per-case clock
        from homebot.language import parse_command

        parse_command("bring me a beer", _home()[0])
    tally: dict[str, Any] = {
        "cases": 0,
        "accepted": 0,
        "rejected": 0,
        "crashes": [],
        "max_case_s": 0.0,
    }

    @settings(
        max_examples=max(1, -(-cases // batch)),
        deadline=None,
        database=None,
        derandomize=True,
        suppress_health_check=list(HealthCheck),
        phases=(Phase.generate,),
    )
    @given(seed=st.integers(min_value=0, max_value=2**62))
    def one(seed: int) -> None:
        for i in range(min(batch, cases - tally["cases"])):
            case = make(random.Random(seed + i))
            t0 = time.process_time()
            try:
                outcome = target(case)
            except Crash as exc:
                tally["crashes"].append((exc.kind, str(exc)[:400], seed + i))
            else:
                tally[outcome] += 1
            tally["cases"] += 1
            tally["max_case_s"] = max(tally["max_case_s"], time.process_time() - t0)

    c0 = time.process_time()
    one()
    tally["cpu_s"] = time.process_time() - c0
    return tally
