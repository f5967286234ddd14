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


class _Slow(Planner):
    """A slow planner that keeps to its wall limit (where the episode's hang guard reaches it)."""

    name = "slow"

    def _plan(self, domain, problem, limits):  # type: ignore[no-untyped-def]
        assert limits.timeout is not None and limits.timeout <= 0.5  # the guard's time left
        time.sleep(limits.timeout)
        return NoPlan(NoPlanReason.TIMEOUT, "out of time", self.name, 0.0)


class _Deaf(Planner):
    name = "deaf"

    def _plan(self, domain, problem, limits):  # type: ignore[no-untyped-def]
        time.sleep(30)  # ignores its wall limit: only the pool can end it
        raise AssertionError("not reached")


def _fake_planners(monkeypatch: pytest.MonkeyPatch) -> None:
    fakes = {"crash": _Crash, "slow": _Slow, "deaf": _Deaf}
    monkeypatch.setattr(
        pipeline_mod,  # the one episode path makes every episode's planner
        "get_planner",
        lambda name: fakes[name]() if name in fakes else get_planner(name),
    )


def _with(spec: EpisodeSpec, planner: str, wall: float = 60.0) -> EpisodeSpec:
    s = replace(spec.scenario, limits=replace(spec.scenario.limits, wall_time=wall))
    return EpisodeSpec(s, planner, spec.seed)


def test_a_crash_or_a_hang_is_that_episodes_failure(
    sample: list[EpisodeSpec], monkeypatch: pytest.MonkeyPatch
) -> None:
    _fake_planners(monkeypatch)
    crash = run_one(_with(sample[0], "crash"))
    assert crash.status == "crashed" and "the planner fell over" in crash.reason
    slow = run_one(_with(sample[0], "slow", wall=0.5))
    assert slow.status == "hang" and slow.wall_time < 5.0


def test_the_pool_goes_on_past_crashes_and_hangs(
    sample: list[EpisodeSpec], monkeypatch: pytest.MonkeyPatch
) -> None:
    _fake_planners(monkeypatch)
    eps = [_with(sample[0], "deaf", wall=0.5), _with(sample[1], "crash")] + sample[2:6]
    rows = run_local(eps, workers=2, grace=1.0)
    by = {(r.scenario, r.planner): r for r in rows}
    assert len(rows) == 6
    assert by[(sample[0].scenario.name, "deaf")].status == "hang"
    assert by[(sample[1].scenario.name, "crash")].status == "crashed"
    normal = [by[(e.scenario.name, e.planner)] for e in sample[2:6]]
    assert _comparable(normal) == _comparable([run_one(e) for e in sample[2:6]])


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
