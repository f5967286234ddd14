"""The truth/belief guard: planner, beliefs and executive never reach the world's truth.

Two checks, each shown to catch a mutant that breaks the rule:

* **statically**, over ``planning/``, ``knowledge/``, ``tasks/`` and
  ``executive/``: no import of what holds the truth (absolute, relative —
  ``from ..world import io`` — and dynamic: ``importlib.import_module``,
  ``__import__``, with a computed name refused outright), and no read of an
  attribute called ``truth`` or ``snapshot``;
* **at run time**, through the real episode paths (``homebot.eval.episode``
  and ``homebot.session``, both via ``homebot.pipeline.execute``):
  everything the executive holds, the task and
  beliefs it is given, and every domain and problem the planner is handed
  are walked over their public attributes, and none reaches a
  :class:`~homebot.world.model.World`, a backend, or a module of the truth.
  The executive holds a :class:`~homebot.sim.port.RobotPort`: actions and
  observations only.
"""

from __future__ import annotations

import ast
import dataclasses
import enum
import shutil
import types
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

import homebot
import homebot.pipeline as pipeline_mod
import homebot.session as session_mod
from homebot.eval.episode import EpisodeSpec, run_one
from homebot.eval.suites import expand, load_suite
from homebot.executive.loop import Executive
from homebot.sim.port import RobotPort
from homebot.world.model import World

ROOT = Path(homebot.__file__).parent

#: package → module prefixes it may not import, and the exceptions to them.
RULES: dict[str, tuple[tuple[str, ...], tuple[str, ...]]] = {
    "planning": (
        ("homebot.world", "homebot.sim", "homebot.executive", "homebot.session",
         "homebot.eval", "homebot.maps", "homebot.knowledge.policies", "homebot.api"),
        (),
    ),
    "knowledge": (
        ("homebot.world", "homebot.sim", "homebot.executive", "homebot.session",
         "homebot.eval", "homebot.maps", "homebot.api"),
        ("homebot.world.model",),  # value types (DoorState, CategoryTree, World for policies)
    ),
    "tasks": (
        ("homebot.world", "homebot.sim", "homebot.executive", "homebot.session",
         "homebot.eval", "homebot.maps", "homebot.knowledge.policies", "homebot.api"),
        (),
    ),
    "executive": (
        ("homebot.world", "homebot.sim", "homebot.session", "homebot.eval", "homebot.maps",
         "homebot.knowledge.policies", "homebot.api"),
        ("homebot.sim.backend",),  # the protocols and ActionContext, no backend
    ),
}  # fmt: skip

#: Attribute reads that reach the truth, wherever they appear in those packages.
TRUTH_ATTRIBUTES = frozenset({"truth", "snapshot", "_truth", "world_now"})


def _module_name(path: Path) -> str:
    rel = path.relative_to(ROOT.parent).with_suffix("")
    parts = list(rel.parts)
    if parts[-1] == "__init__":
        parts = parts[:-1]
    return ".".join(parts)


def _resolve(module: str, node: ast.ImportFrom) -> list[str]:
    """The absolute names an ``ImportFrom`` brings in (relative levels resolved)."""
    if node.level:
        package = module.split(".")
        is_pkg = False  # the module's own package is one level up, unless it is __init__
        base = package[: len(package) - node.level + (1 if is_pkg else 0)]
        prefix = ".".join(base)
        head = f"{prefix}.{node.module}" if node.module else prefix
    else:
        head = node.module or ""
    return [head] + [f"{head}.{a.name}" for a in node.names]


def violations(path: Path, module: str, package: str) -> list[str]:
    """Every forbidden import or truth read in one source file."""
    forbidden, allowed = RULES[package]
    tree = ast.parse(path.read_text(encoding="utf-8"))
    found: list[str] = []

    def check(name: str, line: int) -> None:
        if name.startswith(allowed):
            return
        if any(name == f or name.startswith(f + ".") for f in forbidden):
            found.append(f"{path.name}:{line}: imports {name}")

    literal_loops: dict[str, list[str]] = {}  # `for name in ("a.b", "c.d"):` gives name's values
    for node in ast.walk(tree):
        if (
            isinstance(node, ast.For)
            and isinstance(node.target, ast.Name)
            and isinstance(node.iter, ast.Tuple | ast.List)
            and all(
                isinstance(e, ast.Constant) and isinstance(e.value, str) for e in node.iter.elts
            )
        ):
            values = [e.value for e in node.iter.elts if isinstance(e, ast.Constant)]
            values = [v for v in values if isinstance(v, str)]
            literal_loops.setdefault(node.target.id, []).extend(values)
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for a in node.names:
                check(a.name, node.lineno)
        elif isinstance(node, ast.ImportFrom):
            names = _resolve(module, node)
            if path.name == "__init__.py" and node.level:
                names = _resolve(module + ".__init__", node)
            head, *members = names
            if not head.startswith(allowed):
                check(head, node.lineno)
            for m in members:  # `from homebot import world`
                check(m, node.lineno)
        elif isinstance(node, ast.Call):
            fn = node.func
            dynamic = (isinstance(fn, ast.Name) and fn.id == "__import__") or (
                isinstance(fn, ast.Attribute) and fn.attr in ("import_module", "__import__")
            )
            if dynamic:
                arg = node.args[0] if node.args else None
                if isinstance(arg, ast.Constant) and isinstance(arg.value, str):
                    literals = [arg.value]
                elif isinstance(arg, ast.Name) and arg.id in literal_loops:
                    literals = literal_loops[arg.id]
                else:
                    literals = []
                for name in literals:
                    if name.startswith("."):
                        name = module.rsplit(".", 1)[0] + name
                    check(name, node.lineno)
                if not literals:
                    found.append(f"{path.name}:{node.lineno}: imports a computed module name")
            if isinstance(fn, ast.Name) and fn.id == "getattr" and len(node.args) >= 2:
                arg = node.args[1]
                if isinstance(arg, ast.Constant) and arg.value in TRUTH_ATTRIBUTES:
                    found.append(f"{path.name}:{node.lineno}: reads .{arg.value}")
        elif isinstance(node, ast.Attribute) and node.attr in TRUTH_ATTRIBUTES:
            own_field = (
                path.name == "trace.py"
                and isinstance(node.value, ast.Name)
                and node.value.id == "self"
            )  # the trace serialising its own record of the truth (filled by the session)
            if isinstance(node.ctx, ast.Load) and not own_field:
                found.append(f"{path.name}:{node.lineno}: reads .{node.attr}")
    return found


def _package_files(package: str) -> Iterator[tuple[Path, str]]:
    for path in sorted((ROOT / package).rglob("*.py")):
        yield path, _module_name(path)


@pytest.mark.parametrize("package", sorted(RULES))
def test_the_belief_side_never_imports_or_reads_the_truth(package: str) -> None:
    problems = [v for path, mod in _package_files(package) for v in violations(path, mod, package)]
    assert problems == []


MUTANTS = {
    "from ..world import io\n": "imports homebot.world.io",
    "from .. import sim\n": "imports homebot.sim",
    "from ...homebot.world.model import World\n": "",  # beyond the top: not a homebot name
    "import importlib\nm = importlib.import_module('homebot.sim.kinematic')\n": (
        "imports homebot.sim.kinematic"
    ),
    "w = __import__('homebot.world.io')\n": "imports homebot.world.io",
    "import importlib\nname = 'homebot.' + 'world'\nimportlib.import_module(name)\n": (
        "imports a computed module name"
    ),
    "def peek(backend):\n    return backend.truth\n": "reads .truth",
    "def peek(backend):\n    return getattr(backend, 'truth')\n": "reads .truth",
    "def peek(b):\n    return b.snapshot()\n": "reads .snapshot",
}


@pytest.mark.parametrize("source", sorted(MUTANTS))
def test_the_static_guard_catches_relative_dynamic_and_attribute_mutants(
    tmp_path: Path, source: str
) -> None:
    f = tmp_path / "loop.py"
    f.write_text(source)
    found = violations(f, "homebot.executive.loop", "executive")
    want = MUTANTS[source]
    if want:
        assert any(want in v for v in found), found
    else:
        assert found == []


def test_a_mutated_executive_module_that_reads_the_truth_fails_the_static_guard(
    tmp_path: Path,
) -> None:
    """The real executive, with one line added that looks at the truth to place hypotheses."""
    mutant = tmp_path / "loop.py"
    shutil.copy(ROOT / "executive" / "loop.py", mutant)
    assert violations(mutant, "homebot.executive.loop", "executive") == []
    text = mutant.read_text()
    sig = "self, task: Task, beliefs: Beliefs, trace: Trace | None = None"
    anchor = f"    def run({sig}) -> RunResult:\n"
    assert anchor in text
    body = anchor + '        """Carry out every sub-goal of ``task`` in order."""\n'
    cheat = body + "        truth = self.backend.truth  # where the beer really is\n"
    mutant.write_text(text.replace(body, cheat))
    assert any(
        "reads .truth" in v for v in violations(mutant, "homebot.executive.loop", "executive")
    )


# ---- at run time ----------------------------------------------------------------------

_ATOMS = (str, bytes, int, float, bool, complex, type(None), enum.Enum, range)
_TRUTH_MODULES = ("homebot.world.io", "homebot.sim", "homebot.session", "homebot.eval")


def reaches_truth(*roots: Any, limit: int = 500_000) -> list[str]:
    """Paths from ``roots`` over public attributes to a World, a backend or a truth module."""
    found: list[str] = []
    seen: set[int] = set()
    todo: list[tuple[Any, str]] = [(r, f"root{i}") for i, r in enumerate(roots)]
    while todo and len(seen) < limit:
        obj, where = todo.pop()
        if isinstance(obj, _ATOMS) or id(obj) in seen:
            continue
        seen.add(id(obj))
        if isinstance(obj, World):
            found.append(f"{where}: a World")
            continue
        if isinstance(obj, types.ModuleType):
            if obj.__name__.startswith(_TRUTH_MODULES):
                found.append(f"{where}: module {obj.__name__}")
            continue
        if isinstance(obj, type | types.FunctionType | types.BuiltinFunctionType):
            continue
        if not isinstance(obj, RobotPort) and hasattr(type(obj), "truth"):
            found.append(f"{where}: {type(obj).__name__} with .truth")
            continue
        if isinstance(obj, types.MethodType):
            todo.append((obj.__self__, f"{where}.__self__"))
            continue
        if isinstance(obj, dict | types.MappingProxyType):
            for k, v in obj.items():
                todo.append((k, f"{where}[key]"))
                todo.append((v, f"{where}[{k!r}]"))
            continue
        if isinstance(obj, list | tuple | set | frozenset):
            for i, v in enumerate(obj):
                todo.append((v, f"{where}[{i}]"))
            continue
        names: list[str] = []
        if dataclasses.is_dataclass(obj):
            names += [f.name for f in dataclasses.fields(obj)]
        names += list(getattr(obj, "__dict__", {}))
        for cls in type(obj).__mro__:
            names += [s for s in getattr(cls, "__slots__", ()) if isinstance(s, str)]
        for name in dict.fromkeys(names):
            if name.startswith("_"):
                continue  # private: RobotPort keeps its backend there
            try:
                value = object.__getattribute__(obj, name)
            except AttributeError:
                continue
            todo.append((value, f"{where}.{name}"))
    return found


class _Spy:
    """Wraps a planner: every domain and problem it is handed is walked."""

    def __init__(self, planner: Any, log: list[str]) -> None:
        self.planner = planner
        self.name = planner.name
        self.log = log

    def plan(self, domain: Any, problem: Any, *args: Any, **kw: Any) -> Any:
        self.log.extend(reaches_truth(domain, problem))
        self.log.append("planned")
        return self.planner.plan(domain, problem, *args, **kw)

    def __getattr__(self, name: str) -> Any:
        return getattr(self.planner, name)


class GuardedExecutive(Executive):
    """The real executive, walked at the start of every run and at every plan call."""

    log: list[str] = []

    def run(self, task: Any, beliefs: Any, trace: Any = None) -> Any:
        self.planner = _Spy(self.planner, self.log)  # type: ignore[assignment]
        self.log.extend(reaches_truth(self, task, beliefs))
        self.log.append("ran")
        return super().run(task, beliefs, trace)


class TruthReadingExecutive(GuardedExecutive):
    """A mutant: looks where the things really are before it plans."""

    def run(self, task: Any, beliefs: Any, trace: Any = None) -> Any:
        truth = self.backend.truth  # type: ignore[attr-defined]
        self.cheat = truth.objects
        return super().run(task, beliefs, trace)


def _specs(n: int, backend: str) -> list[EpisodeSpec]:
    suite = load_suite("smoke")
    eps = expand(suite, None, None)[:n]
    return [
        EpisodeSpec(dataclasses.replace(e.scenario, backend=backend), e.planner, e.seed)
        for e in eps
    ]


@pytest.mark.parametrize("backend", ["symbolic", "kinematic"])
def test_at_run_time_nothing_the_belief_side_holds_reaches_the_truth(
    monkeypatch: pytest.MonkeyPatch, backend: str
) -> None:
    log: list[str] = []
    monkeypatch.setattr(GuardedExecutive, "log", log)
    monkeypatch.setattr(pipeline_mod, "Executive", GuardedExecutive)
    rows = [run_one(spec) for spec in _specs(3, backend)]
    assert all(r.status != "crashed" for r in rows), [r.reason for r in rows]
    assert log.count("ran") == 3 and log.count("planned") >= 3
    assert [entry for entry in log if entry not in ("ran", "planned")] == []


def test_the_session_path_hands_the_executive_a_port_too(monkeypatch: pytest.MonkeyPatch) -> None:
    log: list[str] = []
    monkeypatch.setattr(GuardedExecutive, "log", log)
    monkeypatch.setattr(pipeline_mod, "Executive", GuardedExecutive)
    from homebot.world.io import load_world

    result, _backend = session_mod.run_episode(
        session_mod.Episode(world=load_world("kejia_home"), command="go to the kitchen")
    )
    assert str(result.status) == "success"
    assert "ran" in log and [e for e in log if e not in ("ran", "planned")] == []


def test_the_runtime_guard_catches_a_raw_backend_and_an_executive_that_reads_the_truth(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    from homebot.planning.domain import load_domain
    from homebot.planning.planner import get_planner
    from homebot.session import make_backend
    from homebot.world.io import load_world

    world = load_world("kejia_home")
    raw = make_backend("symbolic", world, 0)
    # handed the backend itself, the executive would reach the truth
    leaks = reaches_truth(Executive(load_domain("kejia"), get_planner("asp"), raw))
    assert any("with .truth" in leak for leak in leaks), leaks
    assert reaches_truth(Executive(load_domain("kejia"), get_planner("asp"), RobotPort(raw))) == []
    with pytest.raises(AttributeError):
        RobotPort(raw).truth  # type: ignore[attr-defined]  # noqa: B018
    # the mutant, run through the real episode path: it cannot get at the truth
    monkeypatch.setattr(GuardedExecutive, "log", [])
    monkeypatch.setattr(pipeline_mod, "Executive", TruthReadingExecutive)
    row = run_one(_specs(1, "symbolic")[0])
    assert row.status == "crashed"
    assert "'RobotPort' object has no attribute 'truth'" in row.reason
