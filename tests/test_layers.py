"""The body's packages are layers: robot < body < nav | skills < sim (see homebot.body).

Every import among these packages is read from the source (module level,
inside functions, under ``TYPE_CHECKING``, relative or absolute, and
``importlib.import_module("homebot....")`` with a literal name), so a lazy
import that closes a cycle counts. A package may import only packages of a
lower layer; ``nav`` and ``skills`` share a layer and import neither the
other. Each failure names the importing module, its line and what it imports.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parents[1] / "src" / "homebot"

LAYERS: dict[str, int] = {"robot": 0, "body": 1, "nav": 2, "skills": 2, "sim": 3}
"""Package → layer; an import must go to a strictly lower layer."""


def _module_name(path: Path, root: Path) -> str:
    parts = list(path.relative_to(root.parent).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def _imports(path: Path, root: Path) -> list[tuple[int, str]]:
    """``(line, module)`` for every homebot module ``path`` imports, anywhere in it."""
    mod = _module_name(path, root)
    package = mod if path.name == "__init__.py" else mod.rpartition(".")[0]
    found: list[tuple[int, str]] = []
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"), str(path))):
        if isinstance(node, ast.Import):
            found += [(node.lineno, a.name) for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")[: len(package.split(".")) - node.level + 1]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            found.append((node.lineno, target))
            if target == "homebot":  # ``from homebot import sim`` imports homebot.sim
                found += [(node.lineno, f"homebot.{a.name}") for a in node.names]
        elif (
            isinstance(node, ast.Call)
            and isinstance(node.func, ast.Attribute | ast.Name)
            and (node.func.attr if isinstance(node.func, ast.Attribute) else node.func.id)
            in {"import_module", "__import__"}
            and node.args
            and isinstance(node.args[0], ast.Constant)
            and isinstance(node.args[0].value, str)
        ):
            found.append((node.lineno, node.args[0].value))
    return [(line, t) for line, t in found if t == "homebot" or t.startswith("homebot.")]


def _package(module: str) -> str | None:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 and parts[1] in LAYERS else None


def layer_problems(root: Path = SRC) -> list[str]:
    """Every import among the layered packages that goes sideways or up, and every cycle."""
    problems: list[str] = []
    edges: dict[str, dict[str, list[str]]] = {}
    for path in sorted(root.rglob("*.py")):
        mod = _module_name(path, root)
        src_pkg = _package(mod)
        if src_pkg is None:
            continue
        for line, target in _imports(path, root):
            dst_pkg = _package(target)
            if dst_pkg is None or dst_pkg == src_pkg:
                continue
            where = f"{mod} (line {line}) imports {target}"
            edges.setdefault(src_pkg, {}).setdefault(dst_pkg, []).append(where)
            if LAYERS[dst_pkg] >= LAYERS[src_pkg]:
                kind = "sideways" if LAYERS[dst_pkg] == LAYERS[src_pkg] else "upward"
                problems.append(
                    f"{kind} import: {where}; {src_pkg} (layer {LAYERS[src_pkg]}) may import "
                    f"only lower layers than itself ({dst_pkg} is layer {LAYERS[dst_pkg]})"
                )
    problems += [f"package import cycle {' -> '.join(c)}: {w}" for c, w in _cycles(edges)]
    return problems


def _cycles(edges: dict[str, dict[str, list[str]]]) -> list[tuple[list[str], str]]:
    """Package cycles (each once, from its smallest package), with one import per edge."""
    out: list[tuple[list[str], str]] = []

    def walk(path: list[str]) -> None:
        for nxt in sorted(edges.get(path[-1], {})):
            if nxt == path[0]:
                cyc = [*path, nxt]
                why = "; ".join(edges[a][b][0] for a, b in zip(cyc, cyc[1:], strict=False))
                out.append((cyc, why))
            elif nxt not in path and nxt > path[0]:
                walk([*path, nxt])

    for start in sorted(edges):
        walk([start])
    return out


def test_the_body_packages_are_layers() -> None:
    problems = layer_problems()
    assert not problems, "the body's layers are broken:\n" + "\n".join(problems)


def _write(root: Path, files: dict[str, str]) -> Path:
    pkg = root / "homebot"
    for name, text in files.items():
        path = pkg / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text, encoding="utf-8")
    return pkg


@pytest.mark.parametrize(
    ("files", "expected"),
    [
        # today's main: sim/body.py imports nav, nav/drive.py imports sim under TYPE_CHECKING
        (
            {
                "sim/body.py": "from homebot.nav.drive import DriveLoop\n",
                "nav/drive.py": (
                    "from typing import TYPE_CHECKING\n"
                    "if TYPE_CHECKING:\n"
                    "    from homebot.sim.body import KinematicBody\n"
                ),
            },
            [
                "upward import: homebot.nav.drive (line 3) imports homebot.sim.body",
                "package import cycle nav -> sim -> nav",
            ],
        ),
        # a lazy import inside a function closes the cycle just the same
        (
            {
                "sim/kinematic.py": "from homebot.skills import SKILLS\n",
                "skills/rig.py": "def camera_of(r):\n    from homebot.sim import camera\n",
            },
            ["homebot.skills.rig (line 2) imports homebot.sim", "cycle sim -> skills -> sim"],
        ),
        # relative imports and import_module count; nav and skills may not import each other
        (
            {
                "skills/rig.py": "from ..nav.result import NavResult\n",
                "nav/x.py": "import importlib\nimportlib.import_module('homebot.skills.motion')\n",
            },
            [
                "sideways import: homebot.skills.rig (line 1) imports homebot.nav.result",
                "sideways import: homebot.nav.x (line 2) imports homebot.skills.motion",
            ],
        ),
        # the robot layer may import none of the others
        ({"robot/arm.py": "import homebot.body.rig\n"}, ["upward import: homebot.robot.arm"]),
        (
            {"robot/arm.py": "from homebot import sim\n"},
            ["homebot.robot.arm (line 1) imports homebot.sim"],
        ),
    ],
)
def test_a_broken_layering_is_named(
    tmp_path: Path, files: dict[str, str], expected: list[str]
) -> None:
    problems = "\n".join(layer_problems(_write(tmp_path, files)))
    for text in expected:
        assert text in problems, problems


def test_downward_imports_are_fine(tmp_path: Path) -> None:
    files = {
        "sim/kinematic.py": "from homebot.skills import SKILLS\nfrom homebot.nav import drive\n",
        "skills/motion.py": "from homebot.body.rig import Rig\nfrom homebot.robot import spec\n",
        "nav/drive.py": "from homebot.body.result import NavResult\nimport homebot.world.model\n",
    }
    assert layer_problems(_write(tmp_path, files)) == []
