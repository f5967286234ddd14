"""The episode's hang guard is cooperative (issue 12) and counts CPU time (issue 12b).

The old guard raised from a ``SIGALRM`` handler; inside a clingo solve the
exception was lost, or clingo aborted the process. Now the guard is a
budget checked at safe points, and a running solve is stopped with
clingo's own interrupt. It counts the CPU time of the episode's thread:
an episode that waits is not hung, one that works past it is.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time
from pathlib import Path

import clingo
import pytest

from homebot import hang_guard
from homebot.cpu_clock import CpuDeadline
from homebot.errors import InputError
from homebot.eval.episode import EpisodeSpec, run_scenario
from homebot.eval.scenario import loads_scenario
from homebot.planning import clingo_planner as cp
from homebot.planning.lang.ast import Domain
from homebot.planning.plan import GroundAction, NoPlan, NoPlanReason
from homebot.planning.planner import Limits, Planner
from homebot.planning.problem import Problem

#: 12 pigeons in 11 holes: about 85 000 conflicts a second, unsatisfiable far past this
#: limit, so a solve that the guard fails to interrupt ends SEARCH_LIMIT, never hangs.
_BACKSTOP = 3_000_000


def _pigeons(limit: int) -> clingo.Control:
    ctl = clingo.Control(["--warn=none", f"--solve-limit={limit}"])
    ctl.add("base", [], "p(1..12). h(1..11). 1 {a(P,H): h(H)} 1 :- p(P). :- a(P,H), a(Q,H), P<Q.")
    ctl.ground([("base", [])])
    return ctl


class _HardPlanner(Planner):
    """A planner whose one solve is very hard: it runs the ASP planner's solve and watchdog."""

    name = "hard"

    def __init__(self) -> None:
        self.limits: list[Limits] = []

    def _plan(
        self, domain: Domain, problem: Problem, limits: Limits
    ) -> tuple[GroundAction, ...] | NoPlan:
        self.limits.append(limits)
        ctl = _pigeons(_BACKSTOP)
        deadline = None if limits.timeout is None else CpuDeadline.after(limits.timeout)
        watchdog = None if deadline is None else cp._Watchdog(ctl, deadline)
        try:
            found = cp._solve_once(ctl, deadline)
        finally:
            if watchdog is not None:
                watchdog.cancel()
        assert isinstance(found, NoPlanReason), "12 pigeons never fit 11 holes"
        return NoPlan(found, f"stopped: {found}", self.name, 0.0)


def _empty() -> tuple[Domain, Problem]:
    from homebot.planning.domain import load_domain

    return load_domain("kejia"), Problem(frozenset(), frozenset(), frozenset())


def test_the_guard_stops_a_running_clingo_solve_and_is_then_reported() -> None:
    domain, problem = _empty()
    planner = _HardPlanner()
    with hang_guard.hang_guard(0.3) as guard:
        result = planner.plan(domain, problem)
        # the solve was interrupted (clingo's own interrupt), not spent to its backstop
        assert isinstance(result, NoPlan) and result.reason is NoPlanReason.TIMEOUT
        with pytest.raises(hang_guard.HangGuardHit, match=r"CPU-time guard of 0\.3 s hit"):
            hang_guard.check()
    assert guard is not None and guard.hit
    assert hang_guard.current() is None  # the guard ends with its block
    hang_guard.check()  # and nothing is guarded outside it


def test_a_planner_gets_the_guards_time_left_as_its_cpu_limit() -> None:
    domain, problem = _empty()
    planner = _HardPlanner()

    class _Seen(_HardPlanner):
        def _plan(self, domain: Domain, problem: Problem, limits: Limits) -> NoPlan:
            self.limits.append(limits)
            return NoPlan(NoPlanReason.UNSATISFIABLE, "", self.name, 0.0)

    planner = _Seen()
    planner.plan(domain, problem)  # no guard: no limit
    with hang_guard.hang_guard(50.0):
        planner.plan(domain, problem)
        planner.plan(domain, problem, Limits(timeout=2.0))  # the caller's, when smaller
        with hang_guard.hang_guard(500.0):  # an inner guard never outlasts the outer one
            planner.plan(domain, problem)
    none, guarded, asked, inner = (lim.timeout for lim in planner.limits)
    assert none is None
    assert guarded is not None and 0 < guarded <= 50.0
    assert asked == 2.0
    assert inner is not None and inner <= 50.0


def _kitchen_scenario(cpu: float, key: str = "cpu_time") -> str:
    return (
        "name: guarded\nworld: kejia_home\ncommand: Bring a beer from the kitchen for me\n"
        f"budget: {{{key}: {cpu}}}\n"
    )


def test_a_row_stopped_in_its_solve_is_a_hang_with_the_guards_reason(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    # every planning call of this episode is the very hard solve
    hard = _HardPlanner()
    monkeypatch.setattr(cp.ClingoPlanner, "_plan", lambda self, d, p, lim: hard._plan(d, p, lim))
    s = loads_scenario(_kitchen_scenario(1.0))
    row, trace = run_scenario(EpisodeSpec(s, "asp", 0))
    assert row.status == "hang" and row.reason == "CPU-time guard of 1 s hit"
    assert row.exec_status == "cancelled" and row.plans == 0
    assert trace.status == "cancelled" and trace.events[-1].kind == "task_end"
    # the trace says what the row says
    from homebot.eval.episode import trace_json

    out = trace_json(row, trace)["outcome"]
    assert out["row_status"] == "hang" and out["row_reason"] == row.reason


def test_without_a_hit_the_guard_changes_no_row() -> None:
    s = loads_scenario(_kitchen_scenario(600.0))
    row, trace = run_scenario(EpisodeSpec(s, "asp", 0))
    assert row.status == "success" and row.plans >= 1 and trace.status == "success"


@pytest.mark.slow  # a fresh process (~3 s of CPU); the fast variant is the in-process row above
def test_a_tiny_cpu_limit_ends_the_command_cleanly(tmp_path: Path) -> None:
    scen = tmp_path / "tiny.yaml"
    scen.write_text(
        "name: tiny\nworld: {rooms: 12, objects: 30, seed: 5}\n"
        "command: bring me a cup\nbudget: {cpu_time: 0.1}\n"
    )
    env = {**os.environ, "PYTHONPATH": str(Path(__file__).parents[1] / "src")}
    done = subprocess.run(
        [sys.executable, "-m", "homebot.cli", "run", "--scenario", str(scen), "--json"],
        capture_output=True,
        text=True,
        env=env,
        timeout=300,
    )
    assert done.returncode == 1, done.stderr  # a failed row, not a crash (-6) or an error (2)
    assert "terminate" not in done.stderr and "Traceback" not in done.stderr
    trace = json.loads(done.stdout)
    assert trace["outcome"]["status"] == "cancelled"
    assert trace["outcome"]["row_status"] == "hang"
    assert trace["outcome"]["row_reason"] == "CPU-time guard of 0.1 s hit"


def _burn(seconds: float) -> None:
    end = time.thread_time() + seconds
    while time.thread_time() < end:
        pass


def test_a_planner_that_waits_past_the_guard_gives_the_same_row(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    # the reference (a generous guard) also warms the process: the episode then needs
    # about 0.05 s of CPU, a tenth of the guard below
    s = loads_scenario(_kitchen_scenario(600.0))
    ref_row, ref_trace = run_scenario(EpisodeSpec(s, "asp", 0))
    assert ref_row.status == "success"
    real = cp.ClingoPlanner._plan
    calls = [0]

    def waits_first(
        self: cp.ClingoPlanner, d: Domain, p: Problem, lim: Limits
    ) -> tuple[GroundAction, ...] | NoPlan:
        calls[0] += 1
        if calls[0] == 1:
            time.sleep(0.8)  # longer than the whole guard, in wall time; no CPU
        return real(self, d, p, lim)

    monkeypatch.setattr(cp.ClingoPlanner, "_plan", waits_first)
    row, trace = run_scenario(EpisodeSpec(loads_scenario(_kitchen_scenario(0.5)), "asp", 0))
    assert calls[0] >= 1 and row.wall_time > 0.8
    assert row.status == "success"  # a wall-clock guard of 0.5 s would have said hang
    assert row.comparable() == ref_row.comparable()
    assert trace.comparable() == ref_trace.comparable()


def test_a_planner_that_works_past_the_guard_is_stopped_with_its_reason(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    def works_on(
        self: cp.ClingoPlanner, d: Domain, p: Problem, lim: Limits
    ) -> tuple[GroundAction, ...] | NoPlan:
        assert lim.timeout is not None and lim.timeout <= 0.3  # the guard's CPU time left
        _burn(lim.timeout + 0.05)  # ignores its limit: the next safe point stops the episode
        return NoPlan(NoPlanReason.UNSATISFIABLE, "made up", "asp", 0.0)

    monkeypatch.setattr(cp.ClingoPlanner, "_plan", works_on)
    row, trace = run_scenario(EpisodeSpec(loads_scenario(_kitchen_scenario(0.3)), "asp", 0))
    assert row.status == "hang" and row.reason == "CPU-time guard of 0.3 s hit"
    assert row.exec_status == "cancelled" and trace.status == "cancelled"


def test_wall_time_is_the_older_spelling_of_the_cpu_guard() -> None:
    old = loads_scenario(_kitchen_scenario(7.0, key="wall_time"))
    new = loads_scenario(_kitchen_scenario(7.0))
    assert old.limits.cpu_time == new.limits.cpu_time == 7.0
    both = _kitchen_scenario(7.0).replace("}", ", wall_time: 8}")
    with pytest.raises(InputError, match="not both"):
        loads_scenario(both)


def test_an_agent_that_waits_past_the_guard_gives_the_same_row(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    from homebot import agents

    spec = EpisodeSpec(loads_scenario(_kitchen_scenario(0.8)), "agent:asp_replan", 0)
    run_scenario(EpisodeSpec(loads_scenario(_kitchen_scenario(600.0)), "agent:asp_replan", 0))
    ref_row, ref_trace = run_scenario(spec)  # warm: about 0.15 s of CPU, 13 actions
    assert ref_row.status == "success" and ref_row.actions >= 8

    class _Waits(agents.ASPReplanAgent):  # type: ignore[misc, name-defined]
        def act(self, observation: dict[str, str], info: dict[str, object]) -> str | None:
            time.sleep(0.1)  # 0.1 s of wall time before every action, no CPU
            return super().act(observation, info)  # type: ignore[no-any-return]

    monkeypatch.setitem(agents.AGENTS, "asp_replan", _Waits)
    row, trace = run_scenario(spec)
    assert row.wall_time > 0.8  # past the guard in wall time: a wall-clock guard said hang
    assert row.comparable() == ref_row.comparable()
    assert trace.comparable() == ref_trace.comparable()


def test_an_agent_that_works_past_the_guard_is_a_hang(monkeypatch: pytest.MonkeyPatch) -> None:
    from homebot import agents

    class _Works(agents.ASPReplanAgent):  # type: ignore[misc, name-defined]
        def act(self, observation: dict[str, str], info: dict[str, object]) -> str | None:
            _burn(0.3)
            return super().act(observation, info)  # type: ignore[no-any-return]

    monkeypatch.setitem(agents.AGENTS, "asp_replan", _Works)
    s = loads_scenario(_kitchen_scenario(0.5))
    row, _ = run_scenario(EpisodeSpec(s, "agent:asp_replan", 0))
    assert row.status == "hang" and row.reason == "CPU-time guard of 0.5 s hit"
