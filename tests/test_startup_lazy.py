"""What a fresh ``homebot`` process imports (start-up, #19 and #13).

Start-up time is measured by ``benchmarks/startup.py``, never asserted here;
these tests fail if a heavy import creeps back onto a path that does not need
it. Each runs one fresh interpreter and reads its ``sys.modules``.
"""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

HEAVY = (
    "spacy",
    "thinc",
    "numpy",
    "numba",
    "clingo",
    "scipy",
    "matplotlib",
    "rich.console",
    "gymnasium",
    "ray",
    "mujoco",
)
"""Libraries no command but the ones that need them may import."""

RUN_MACHINERY = (
    "homebot.language",
    "homebot.session",
    "homebot.planning",
    "homebot.sim",
    "homebot.executive",
    "homebot.nav",
    "homebot.body",
)


def _modules_after(code: str) -> set[str]:
    """The modules loaded after running ``code`` in a fresh interpreter."""
    probe = (
        "import json, sys\n"
        f"{code}\n"
        "sys.stdout.write('\\nMODULES ' + json.dumps(sorted(sys.modules)) + '\\n')\n"
    )
    r = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, check=True)
    line = next(x for x in r.stdout.splitlines() if x.startswith("MODULES "))
    return set(json.loads(line.removeprefix("MODULES ")))


def _cli(*argv: str) -> str:
    return (
        "from homebot.cli import main\n"
        f"assert main({list(argv)!r}) == 0\n"  # the command itself must succeed
    )


def _loaded(mods: set[str], names: tuple[str, ...]) -> list[str]:
    return [n for n in names if n in mods or any(m.startswith(n + ".") for m in mods)]


def test_import_homebot_cli_is_light() -> None:
    mods = _modules_after("import homebot.cli")
    assert _loaded(mods, (*HEAVY, "pydantic", "yaml", *RUN_MACHINERY, "homebot.world")) == []


def test_help_imports_nothing_heavy() -> None:
    for argv in (["--help"], ["run", "--help"], ["bench", "--help"]):
        mods = _modules_after(_cli(*argv))
        assert _loaded(mods, (*HEAVY, *RUN_MACHINERY)) == [], argv


def test_world_check_needs_no_language_no_backend() -> None:
    mods = _modules_after(_cli("world", "check", "kejia_home"))
    # pydantic neither: typer's coercion of plain values is replaced (homebot.cli_coerce)
    # World check runs the robot's physical feasibility with the body's own geometry
    # (#11: costmap, stances, arm IK, camera), so numpy, numba, scipy, homebot.sim and
    # homebot.nav load; language, planning, the episode path and the backends do not.
    body = {"numpy", "numba", "scipy", "homebot.sim", "homebot.nav", "homebot.body"}
    allowed = tuple(m for m in (*HEAVY, *RUN_MACHINERY) if m not in body)
    assert _loaded(mods, (*allowed, "pydantic", "pydantic_core")) == []
    assert _loaded(mods, ("homebot.sim.kinematic", "homebot.sim.symbolic")) == []


def test_parse_loads_spacy_without_its_cli_or_the_run_machinery() -> None:
    code = _cli("parse", "bring me the cup from the kitchen table") + (
        "from homebot.language.nlp import load_model\n"
        "print('PIPES', load_model().component_names)\n"
    )
    probe = code + "import sys, json; print('MODULES ' + json.dumps(sorted(sys.modules)))\n"
    r = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, check=True)
    # only the components a Token reads are loaded (not ner, not the disabled senter)
    assert "PIPES ['tok2vec', 'tagger', 'parser', 'attribute_ruler', 'lemmatizer']" in r.stdout
    mods = set(json.loads(r.stdout.split("MODULES ", 1)[1]))
    assert "spacy" in mods and "homebot.language.parse" in mods
    # spaCy's command-line package and what only it needs (nlp.import_spacy)
    assert _loaded(mods, ("spacy.cli", "requests", "weasel", "jinja2", "httpx2")) == []
    assert _loaded(mods, ("numba", "clingo", "scipy", "matplotlib", "gymnasium")) == []
    assert _loaded(mods, ("homebot.session", "homebot.planning", "homebot.sim")) == []
    # every word is known: no typo repair, so no edit-distance library
    assert _loaded(mods, ("rapidfuzz",)) == []


@pytest.mark.slow  # imports spaCy and then all of spaCy's CLI: ~3 s CPU
def test_spacy_stays_whole_after_the_lazy_import() -> None:
    # spacy.info and spaCy's CLI still work in a process that imported spaCy lazily
    code = (
        "from homebot.language.nlp import import_spacy\n"
        "import sys\n"
        "spacy = import_spacy()\n"
        "assert 'spacy.cli' not in sys.modules and 'spacy.cli.info' not in sys.modules\n"
        "assert 'spacy_version' in spacy.info()\n"
        "import spacy.cli\n"
        "from spacy.cli._util import app\n"
        "names = {c.name or c.callback.__name__ for c in app.registered_commands}\n"
        "assert 'info' in names and 'download' in names, names\n"
        "assert callable(spacy.cli.info) and callable(spacy.cli.download)\n"
        "print('WHOLE')\n"
    )
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert "WHOLE" in r.stdout
