"""Batch runs: deterministic rows, isolation of crashes and hangs, results file and report."""

from __future__ import annotations

import time
from dataclasses import replace
from pathlib import Path

import pytest

import homebot.pipeline as pipeline_mod
from homebot.errors import InputError
from homebot.eval.bench import bench, episodes_of
from homebot.eval.episode import EpisodeSpec, Row, run_one
from homebot.eval.report import report
from homebot.eval.results import read_rows, write_rows
from homebot.eval.runner import run_local
from homebot.planning.plan import NoPlan, NoPlanReason
from homebot.planning.planner import Planner, get_planner


@pytest.fixture(scope="module")
def sample() -> list[EpisodeSpec]:
    _, eps = episodes_of("smoke", limit=12)
    return eps


def _comparable(rows: list[Row]) -> list[dict[str, object]]:
    return [r.comparable() for r in rows]


def test_the_same_suite_and_seeds_give_identical_rows(sample: list[EpisodeSpec]) -> None:
    a = run_local(sample, workers=1)
    b = run_local(sample, workers=1)
    assert len(a) == len(sample)
    assert _comparable(a) == _comparable(b)
    c = run_local(sample, workers=2)  # a pool gives the same rows as one process
    assert _comparable(c) == _comparable(a)
    assert sum(r.success for r in a) >= len(a) // 2


class _Crash(Planner):
    name = "crash"

    def _plan(self, domain, problem, limits):  # type: ignore[no-untyped-def]
        raise RuntimeError("the planner fell over")


def _burn(seconds: float) -> None:
    """Use ``seconds`` of this thread's CPU time."""
    end = time.thread_time() + seconds
    while time.thread_time() < end:
        pass


class _Slow(Planner):
    """A planner that works until its CPU limit is spent (where the episode's guard reaches it)."""

    name = "slow"

    def _plan(self, domain, problem, limits):  # type: ignore[no-untyped-def]
        assert limits.timeout is not None and limits.timeout <= 0.5  # the guard's CPU time left
        _burn(limits.timeout)
        return NoPlan(NoPlanReason.TIMEOUT, "out of time", self.name, 0.0)


class _Deaf(Planner):
    """Works for ever, ignoring its limit: only the pool's CPU watchdog can end it."""

    name = "deaf"

    def _plan(self, domain, problem, limits):  # type: ignore[no-untyped-def]
        while True:
            _burn(1.0)


class _Waits(Planner):
    """Waits (no CPU) far past its episode's guard plus the pool's grace, then plans."""

    name = "asp"  # the same row as the ASP planner's: the wait must change nothing

    def _plan(self, domain, problem, limits):  # type: ignore[no-untyped-def]
        time.sleep(WAIT)
        return get_planner("asp")._plan(domain, problem, limits)


class _Stuck(Planner):
    """Blocks without using CPU for longer than the wall-clock backstop (a deadlock)."""

    name = "stuck"

    def _plan(self, domain, problem, limits):  # type: ignore[no-untyped-def]
        time.sleep(600)
        raise AssertionError("not reached")


WAIT = 2.5
"""Wall seconds ``_Waits`` waits: more than the 0.5 s guard + 1 s grace below."""


def _fake_planners(monkeypatch: pytest.MonkeyPatch, waits: bool = False) -> None:
    fakes: dict[str, type[Planner]] = {
        "crash": _Crash,
        "slow": _Slow,
        "deaf": _Deaf,
        "stuck": _Stuck,
    }
    if waits:
        fakes["asp"] = _Waits
    monkeypatch.setattr(
        pipeline_mod,  # the one episode path makes every episode's planner
        "get_planner",
        lambda name: fakes[name]() if name in fakes else get_planner(name),
    )


def _with(spec: EpisodeSpec, planner: str, cpu: float = 60.0) -> EpisodeSpec:
    s = replace(spec.scenario, limits=replace(spec.scenario.limits, cpu_time=cpu))
    return EpisodeSpec(s, planner, spec.seed)


def test_a_crash_or_a_hang_is_that_episodes_failure(
    sample: list[EpisodeSpec], monkeypatch: pytest.MonkeyPatch
) -> None:
    _fake_planners(monkeypatch)
    crash = run_one(_with(sample[0], "crash"))
    assert crash.status == "crashed" and "the planner fell over" in crash.reason
    slow = run_one(_with(sample[0], "slow", cpu=0.5))
    assert slow.status == "hang" and slow.reason == "CPU-time guard of 0.5 s hit"


def test_the_pool_goes_on_past_crashes_and_hangs(
    sample: list[EpisodeSpec], monkeypatch: pytest.MonkeyPatch
) -> None:
    _fake_planners(monkeypatch)
    eps = [_with(sample[0], "deaf", cpu=0.5), _with(sample[1], "crash")] + sample[2:6]
    rows = run_local(eps, workers=2, grace=1.0)
    by = {(r.scenario, r.planner): r for r in rows}
    assert len(rows) == 6
    deaf = by[(sample[0].scenario.name, "deaf")]
    # the pool read the worker's CPU time: 0.5 s guard + 1 s grace
    assert (
        deaf.status == "hang" and deaf.reason == "no result within 1.5 s of the worker's CPU time"
    )
    assert by[(sample[1].scenario.name, "crash")].status == "crashed"
    normal = [by[(e.scenario.name, e.planner)] for e in sample[2:6]]
    assert _comparable(normal) == _comparable([run_one(e) for e in sample[2:6]])


def test_a_worker_that_waits_past_its_limit_is_not_hung(
    sample: list[EpisodeSpec], monkeypatch: pytest.MonkeyPatch
) -> None:
    # a smoke episode needs well under 0.5 s of CPU in a warm worker; it waits 2.5 s in
    # its first planning call: a wall-clock watchdog (0.5 + 1 s) would have killed it
    reference = run_one(_with(sample[2], "asp", cpu=0.5))
    assert reference.status != "hang"
    _fake_planners(monkeypatch, waits=True)
    rows = run_local([_with(sample[2], "asp", cpu=0.5), _with(sample[3], "crash")], 2, grace=1.0)
    waited = next(r for r in rows if r.planner == "asp")
    assert waited.wall_time > WAIT
    assert waited.comparable() == reference.comparable()


@pytest.mark.slow  # waits for the wall-clock backstop: 10 x (0.3 s + 0.7 s) = 10 s
def test_a_worker_stuck_without_cpu_is_stalled_not_hung(
    sample: list[EpisodeSpec], monkeypatch: pytest.MonkeyPatch
) -> None:
    _fake_planners(monkeypatch)
    rows = run_local([_with(sample[0], "stuck", cpu=0.3), sample[1]], workers=2, grace=0.7)
    stuck = next(r for r in rows if r.planner == "stuck")
    assert stuck.status == "stalled" and stuck.reason.startswith("infrastructure:")
    assert "wall-clock backstop of 10 s" in stuck.reason
    other = next(r for r in rows if r.planner != "stuck")
    assert other.comparable() == run_one(sample[1]).comparable()


def test_bench_writes_rows_summary_and_report(tmp_path: Path) -> None:
    seen: list[Row] = []
    result = bench("smoke", workers=1, out=tmp_path, limit=6, progress=seen.append)
    assert len(result.rows) == 6 and len(seen) == 6
    assert result.summary["episodes"] == 6 and result.summary["total"]["crashed"] == 0
    back = read_rows(tmp_path)
    assert back == list(result.rows)
    path = report(tmp_path)
    text = path.read_text()
    assert "| asp | 6 |" in text and "success_per_level.png" in text
    for png in ("success_per_planner", "success_per_level", "planning_time", "replans"):
        assert (tmp_path / f"{png}.png").stat().st_size > 1000


def test_bad_bench_arguments_fail_before_running(tmp_path: Path) -> None:
    with pytest.raises(InputError, match="unknown planner 'aps'"):
        bench("smoke", ["aps"], out=tmp_path)
    with pytest.raises(InputError, match="unknown suite 'smok'"):
        bench("smok")
    with pytest.raises(InputError, match="unknown uncertainty level"):
        bench("smoke", level="extreme")
    assert not (tmp_path / "results.csv").exists()


def test_a_damaged_results_file_names_its_line(tmp_path: Path, sample: list[EpisodeSpec]) -> None:
    path = write_rows([run_one(sample[0])], tmp_path)
    text = path.read_text().replace(",True,", ",yes,").replace(",False,", ",yes,")
    path.write_text(text)
    with pytest.raises(InputError, match=r"results\.csv:2: column 'success'"):
        read_rows(tmp_path)


def test_warm_up_moves_what_it_loaded_out_of_the_collectors_reach() -> None:
    import gc

    from homebot.eval.runner import warm_up

    gc.unfreeze()
    assert gc.get_freeze_count() == 0
    warm_up()
    try:
        assert gc.get_freeze_count() > 10_000  # the language model and the domain, at least
    finally:
        gc.unfreeze()
