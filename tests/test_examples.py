"""The examples/ scripts run as documented (each one's main() is called in this process)."""

from __future__ import annotations

import runpy
from pathlib import Path

import pytest

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"


def _main(name: str) -> object:
    return runpy.run_path(str(EXAMPLES / f"{name}.py"), run_name=f"example_{name}")["main"]


def test_run_command(capsys: pytest.CaptureFixture[str]) -> None:
    assert _main("run_command")("Bring me two cokes") == "success"  # type: ignore[operator]
    assert "plan 0:" in capsys.readouterr().out


def test_compare_planners(capsys: pytest.CaptureFixture[str]) -> None:
    rates = _main("compare_planners")("smoke", "asp", "fd", limit=4)  # type: ignore[operator]
    assert set(rates) == {"asp", "fd"}
    out = capsys.readouterr().out
    assert "asp" in out and "fd" in out


def test_add_planner(capsys: pytest.CaptureFixture[str]) -> None:
    assert _main("add_planner")() == "success"  # type: ignore[operator]
    out = capsys.readouterr().out
    assert "moveTo(kitchen_table,kitchen)" in out


def test_add_action(capsys: pytest.CaptureFixture[str]) -> None:
    assert _main("add_action")() == "success"  # type: ignore[operator]
    out = capsys.readouterr().out
    assert "wipe(kitchen_table)" in out
    assert "kinematic backend cannot run" in out and "wipe" in out


def test_agent_demo(capsys: pytest.CaptureFixture[str]) -> None:
    assert _main("agent_demo")() == "success"  # type: ignore[operator]
    out = capsys.readouterr().out
    assert "findObj(o_a3_1,kitchen_table)" in out and "not_found" in out  # it replanned
    assert "give(o_a3_1,jamie,gripper)" in out
