"""Start-up: what the CLI imports, and the one-time note before numba compiles."""

from __future__ import annotations

import subprocess
import sys

import pytest

from homebot.sim import compile_note


def test_cli_import_and_help_stay_light() -> None:
    code = (
        "import sys; from homebot.cli import main; main(['--help']);"
        "heavy = [m for m in ('spacy', 'numpy', 'numba', 'rich.console', 'gymnasium',"
        " 'homebot.session', 'homebot.sim.kinematic') if m in sys.modules];"
        "print('HEAVY', heavy)"
    )
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert "HEAVY []" in r.stdout, r.stdout[-300:]


def test_world_check_loads_no_language_or_backend() -> None:
    code = (
        "import sys; from homebot.cli import main; main(['world', 'check', 'kejia_home']);"
        "print('HEAVY', [m for m in ('spacy', 'homebot.sim.kinematic', 'homebot.session')"
        " if m in sys.modules])"
    )
    # (numba may load: since #11 world check runs the body's own costmap, a compiled EDT)
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert "HEAVY []" in r.stdout, r.stdout[-300:]


def test_compile_note_once(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    monkeypatch.setattr(compile_note, "_said", False)
    monkeypatch.setattr(compile_note, "cold_modules", lambda: ["nav.dijkstra", "nav.raycast"])
    assert compile_note.note_if_cold() is True
    assert compile_note.note_if_cold() is False  # once per process
    compile_note.note_done()
    compile_note.note_done()
    err = capsys.readouterr().err
    assert err.count("numba compiles") == 1 and "nav.dijkstra, nav.raycast" in err
    assert err.count("the first run took") == 1


def test_warm_cache_says_nothing(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    monkeypatch.setattr(compile_note, "_said", False)
    monkeypatch.setattr(compile_note, "cold_modules", lambda: [])
    assert compile_note.note_if_cold() is False
    assert capsys.readouterr().err == ""
