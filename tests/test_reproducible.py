"""Verdicts you can reproduce (issue 12): one episode path, and failures you can open.

* bench rows (local pool) and ``homebot replay`` / ``homebot run --scenario``
  (this process) give the same rows and the same traces;
* ``homebot run`` (:func:`homebot.session.run_episode`) and a bench row run
  the same function with the same inputs (the same search rounds included);
* a bench folder keeps the traces of failed episodes and every generated
  home as a world file ``--world`` takes.
"""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path
from typing import Any

import pytest

from homebot.cli import main
from homebot.errors import InputError
from homebot.eval.bench import BenchResult, bench, episodes_of
from homebot.eval.episode import EpisodeSpec, Row, row_id, run_one, trace_file
from homebot.eval.replay import replay_failed
from homebot.eval.report import render_markdown
from homebot.eval.scenario import Scenario, load_scenario, loads_scenario
from homebot.executive.trace import comparable
from homebot.language.frames import Frame, FrameAction
from homebot.session import Episode, run_episode
from homebot.sim.faults import Faults
from homebot.world.io import load_world

DEMO = "Bring a beer from the kitchen for me"


@pytest.fixture(scope="module")
def smoke_all(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, BenchResult]:
    folder = tmp_path_factory.mktemp("smoke_all")
    return folder, bench("smoke", workers=2, out=folder, traces="all")


@pytest.fixture(scope="module")
def smoke12(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, BenchResult]:
    folder = tmp_path_factory.mktemp("smoke12")
    # traces of failed rows: the first 18 of smoke hold one (g001_1_deliver_medium)
    return folder, bench("smoke", workers=2, out=folder, limit=18)


def _json_of(capsys: pytest.CaptureFixture[str], argv: list[str]) -> tuple[int, Any]:
    code = main(argv)
    return code, json.loads(capsys.readouterr().out)


def _replays_identically(
    folder: Path, rows: tuple[Row, ...], capsys: pytest.CaptureFixture[str]
) -> None:
    for row in rows:
        ident = row_id(row.scenario, row.planner, row.seed)
        code, doc = _json_of(capsys, ["replay", str(folder), ident, "--json"])
        assert code == 0, doc["differences"]
        assert doc["same_row"] is True
        assert Row(**doc["row"]).comparable() == row.comparable()
        kept = folder / "traces" / trace_file(row.scenario, row.planner, row.seed)
        if kept.exists():
            assert doc["same_trace"] is True
            assert comparable(doc["trace"]) == comparable(json.loads(kept.read_text()))
        assert doc["trace"]["plans"] or doc["row"]["status"] == "rejected", ident


def _homebot_run_gives_the_kept_trace(
    folder: Path, row: Row, capsys: pytest.CaptureFixture[str]
) -> None:
    """``homebot run COMMAND --world <the folder's world file> --seed <backend seed>``
    gives the bench row's kept trace (a row without uncertainty: its truth is the
    declared world, as in ``homebot run``)."""
    kept = json.loads(
        (folder / "traces" / trace_file(row.scenario, row.planner, row.seed)).read_text()
    )
    world_file = folder / "worlds" / f"{row.world}.yaml"
    world = str(world_file) if world_file.exists() else row.world
    argv = ["run", kept["command"], "--world", world, "--json"]
    code, trace = _json_of(capsys, [*argv, "--seed", str(kept["metrics"]["backend_seed"])])
    assert code == (0 if row.exec_status == "success" else 1)
    a, b = comparable(kept), comparable(trace)
    for d in (a, b):
        for k in ("scenario", "planner", "seed"):
            d["metrics"].pop(k, None)
        for k in ("row_status", "row_reason"):  # the bench's verdict beside the executive's
            d["outcome"].pop(k, None)
    assert a == b, row_id(row.scenario, row.planner, row.seed)


def test_bench_rows_replay_identically(
    smoke12: tuple[Path, BenchResult], capsys: pytest.CaptureFixture[str]
) -> None:
    folder, result = smoke12
    assert len(result.rows) == len(episodes_of("smoke", limit=18)[1])
    _replays_identically(folder, result.rows, capsys)
    # a row by its number in results.csv names the same row
    code, doc = _json_of(capsys, ["replay", str(folder), "3", "--json"])
    assert code == 0 and doc["id"] == row_id(result.rows[2].scenario, "asp", 0)
    # every failed row at once: each has its trace, and each comes out identical
    assert main(["replay", str(folder), "--all"]) == 0
    failed = sum(not r.success for r in result.rows)
    assert f"{failed} of {failed} failed rows replayed identically" in capsys.readouterr().out
    assert main(["replay", str(folder), "3", "--all"]) == 2
    assert main(["replay", str(folder)]) == 2
    assert main(["replay", str(folder), "3", "--workers", "2"]) == 2
    capsys.readouterr()


def test_replay_all_in_worker_processes_gives_the_same_replays(
    smoke12: tuple[Path, BenchResult],
    capsys: pytest.CaptureFixture[str],
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    import homebot.eval.replay as replay_mod

    folder, result = smoke12
    failed = [r for r in result.rows if not r.success]
    assert failed, "the first 18 of smoke hold a failed row"
    here = list(replay_failed(folder))
    pools: list[int] = []
    in_workers = replay_mod._in_workers

    def counted(folder: str, by_id: Any, rows: list[Row], workers: int) -> Any:
        pools.append(workers)
        return in_workers(folder, by_id, rows, workers)

    monkeypatch.setattr(replay_mod, "_in_workers", counted)
    pooled = list(replay_failed(folder, workers=2))
    assert pools == [2]
    assert (
        [r.id for r in pooled]
        == [r.id for r in here]
        == [row_id(r.scenario, r.planner, r.seed) for r in failed]
    )
    assert [r.row.comparable() for r in pooled] == [r.row.comparable() for r in here]
    assert [comparable(r.trace) for r in pooled] == [comparable(r.trace) for r in here]
    assert all(r.identical and r.same_trace for r in pooled)
    code, doc = _json_of(capsys, ["replay", str(folder), "--all", "--workers", "2", "--json"])
    assert code == 0 and doc["identical"] == doc["failed_rows"] == len(failed)
    assert pools == [2, 2]


@pytest.mark.slow
def test_fifty_bench_rows_replay_with_identical_rows_and_traces(
    smoke_all: tuple[Path, BenchResult], capsys: pytest.CaptureFixture[str]
) -> None:
    folder, result = smoke_all
    assert len(result.rows) == 50
    kept = sorted(p.name for p in (folder / "traces").iterdir())
    assert kept == sorted(trace_file(r.scenario, r.planner, r.seed) for r in result.rows)
    _replays_identically(folder, result.rows, capsys)
    # the rows without uncertainty are `homebot run` with the folder's world file
    plain = [r for r in result.rows if r.level == "none"]
    assert len(plain) >= 20
    for row in plain:
        _homebot_run_gives_the_kept_trace(folder, row, capsys)


def test_a_bench_row_is_homebot_run_with_its_world_file(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # the fast variant of the fifty: one row without uncertainty in a generated home
    _, eps = episodes_of("smoke", limit=12)
    picked = [
        next(e for e in eps if e.scenario.level == "none" and not isinstance(e.scenario.world, str))
    ]
    from homebot.eval.folder import write_worlds

    write_worlds(tmp_path, picked)
    (tmp_path / "traces").mkdir()
    for e in picked:
        row = run_one(replace(e, trace_dir=str(tmp_path / "traces"), traces="all"))
        _homebot_run_gives_the_kept_trace(tmp_path, row, capsys)


def test_replay_says_when_a_row_differs(
    smoke12: tuple[Path, BenchResult], capsys: pytest.CaptureFixture[str]
) -> None:
    folder, result = smoke12
    row = next(r for r in result.rows if not r.success)
    path = folder / "traces" / trace_file(row.scenario, row.planner, row.seed)
    saved = path.read_text()
    try:
        doc = json.loads(saved)
        doc["plans"] = doc["plans"][:-1] + [["moveTo(nowhere,kitchen)"]]
        path.write_text(json.dumps(doc))
        code, out = _json_of(
            capsys, ["replay", str(folder), row_id(row.scenario, "asp", 0), "--json"]
        )
        assert (
            code == 1 and out["same_trace"] is False and "trace plans differs" in out["differences"]
        )
        code, out = _json_of(capsys, ["replay", str(folder), "--all", "--json"])
        ident = row_id(row.scenario, row.planner, row.seed)
        assert code == 1 and [d["id"] for d in out["differ"]] == [ident]
        assert out["identical"] == out["failed_rows"] - 1
    finally:
        path.write_text(saved)
    path.unlink()  # a failed row without its trace is not reproduced either
    try:
        code, out = _json_of(capsys, ["replay", str(folder), "--all", "--json"])
        assert code == 1 and out["no_trace"] == 1
    finally:
        path.write_text(saved)
    assert main(["replay", str(folder), "no_such_row/asp/0"]) == 2
    assert "unknown row" in capsys.readouterr().err


def _suite_with(tmp_path: Path, scenario_yaml: str, seeds: str) -> tuple[Path, Path]:
    scen = tmp_path / "beer.yaml"
    scen.write_text(scenario_yaml)
    suite = tmp_path / "suite.yaml"
    suite.write_text(f"name: mine\nseeds: {seeds}\nscenarios: [beer.yaml]\n")
    return scen, suite


_BEER = f"""name: beer_blurry
world: kejia_home
command: {DEMO}
expect: ["held(beer, jamie)"]
uncertainty:
  misplaced: [{{object: beer1, locations: {{refrigerator: 0.5}}}}]
  miss: 0.3
"""


def test_homebot_run_scenario_gives_the_bench_rows_trace(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    scen, suite = _suite_with(tmp_path, _BEER, seeds="[0, 4, 8]")
    result = bench(str(suite), workers=2, out=tmp_path / "out", traces="all")
    rounds = 0
    for row in result.rows:
        code, trace = _json_of(
            capsys, ["run", "--scenario", str(scen), "--seed", str(row.seed), "--json"]
        )
        assert code == (0 if row.success else 1)
        kept = json.loads(
            (tmp_path / "out" / "traces" / trace_file(row.scenario, "asp", row.seed)).read_text()
        )
        assert comparable(trace) == comparable(kept)
        rounds += sum(e["kind"] == "search_round" for e in trace["events"])
    # the camera misses 30 % of looks: rows search places again, as `homebot run` does
    # (seeds 4 and 8 find the beer in a second round; one round gave not_found)
    assert rounds > 0 and all(r.success for r in result.rows)


def test_run_episode_and_a_bench_row_run_the_same_function() -> None:
    # a scenario whose only uncertainty is the camera's misses: the truth is the
    # declared world, so run_episode with the row's backend seed and faults is the row
    s = loads_scenario(
        f"name: blurry\nworld: kejia_home\ncommand: {DEMO}\nuncertainty: {{miss: 0.3}}\n"
    )
    from homebot.eval.episode import run_scenario

    for seed in range(6):
        row, trace = run_scenario(EpisodeSpec(s, "asp", seed))
        ep = Episode(
            load_world("kejia_home"),
            DEMO,
            seed=int(trace.metrics["backend_seed"]),
            faults=Faults(miss_prob=0.3),
        )
        result, _ = run_episode(ep)
        a, b = comparable(trace.to_json()), comparable(result.trace.to_json())
        for d in (a, b):
            for k in ("scenario", "planner", "seed"):
                d["metrics"].pop(k, None)
        assert a == b, seed
        assert row.exec_status == str(result.status)


def test_bench_keeps_failed_traces_and_every_generated_home(
    smoke12: tuple[Path, BenchResult], capsys: pytest.CaptureFixture[str]
) -> None:
    tmp_path, result = smoke12
    failed = {trace_file(r.scenario, r.planner, r.seed) for r in result.rows if not r.success}
    assert failed, "the sample has a failure to keep"
    assert {p.name for p in (tmp_path / "traces").iterdir()} == failed
    _, eps = episodes_of("smoke", limit=18)
    homes = {str(e.scenario.world) for e in eps if not isinstance(e.scenario.world, str)}
    assert {p.stem for p in (tmp_path / "worlds").iterdir()} == homes
    for home in homes:  # each is a world file --world takes, and the same home
        path = tmp_path / "worlds" / f"{home}.yaml"
        assert load_world(str(path)) == load_world(str(path))
        from homebot.eval.scenario import home_by_name

        assert load_world(str(path)) == home_by_name(home)
        code, trace = _json_of(capsys, ["run", "bring me a cup", "--world", str(path), "--json"])
        assert code in (0, 1) and trace["outcome"]["status"]
    report = render_markdown(list(result.rows))
    assert "## Failure reasons" in report
    bad = next(r for r in result.rows if not r.success)
    assert f"`{row_id(bad.scenario, bad.planner, bad.seed)}`" in report


def test_a_goal_frame_without_its_object_is_refused_at_load_with_file_and_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = tmp_path / "bad.yaml"
    path.write_text(
        "name: bad\nworld: kejia_home\n"
        'goal: ["action(robot, get, none, kitchen, jamie)"]\n'
        'expect: ["held(beer, jamie)"]\n'
    )
    with pytest.raises(InputError, match=r"bad\.yaml:3.*'get' frame needs an object"):
        load_scenario(path)
    assert main(["run", "--scenario", str(path)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "bad.yaml:3" in err and "Traceback" not in err
    path.write_text(
        'name: bad\nworld: kejia_home\ngoal: ["action(robot, get, beer, kitchn, jamie)"]\n'
    )
    with pytest.raises(InputError, match=r"bad\.yaml:3.*unknown name 'kitchn'.*'kitchen'"):
        load_scenario(path)
    # a frame built by hand (no file) is a rejected row, never a crash
    s = Scenario("by_hand", "kejia_home", goal=(Frame(FrameAction.GET, None, "kitchen", "jamie"),))
    row = run_one(EpisodeSpec(s, "asp", 0))
    assert row.status == "rejected" and "needs an object" in row.reason


def test_the_cli_names_a_generated_home_and_refuses_mixed_options(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    code, trace = _json_of(
        capsys, ["run", "bring me a cup", "--world", "home_4r_8o_s1711717683", "--json"]
    )
    assert code in (0, 1) and trace["frames"]
    scen, _ = _suite_with(tmp_path, _BEER, seeds="1")
    assert main(["run", "--scenario", str(scen), "--world", "kejia_home"]) == 2
    assert "--world" in capsys.readouterr().err
    assert main(["run"]) == 2


def test_replay_runs_an_infrastructure_failure_again_instead_of_comparing(
    smoke12: tuple[Path, BenchResult], capsys: pytest.CaptureFixture[str]
) -> None:
    from homebot.eval.results import read_rows, write_rows

    folder, result = smoke12
    csv = folder / "results.csv"
    saved = csv.read_text()
    rows = read_rows(folder)
    k = next(i for i, r in enumerate(rows) if r.success)
    stuck = replace(rows[k], status="stalled", success=False, reason="infrastructure: stuck")
    try:
        write_rows([*rows[:k], stuck, *rows[k + 1 :]], csv)
        code, out = _json_of(capsys, ["replay", str(folder), "--all", "--json"])
        # the stalled row was no verdict: run again (now a success), not counted as differing
        assert out["rerun"] == [{"id": row_id(stuck.scenario, stuck.planner, stuck.seed),
                                 "status": "success", "reason": ""}]  # fmt: skip
        assert code == 0 and out["identical"] == out["failed_rows"] == len(
            [r for r in rows if not r.success]
        )
        assert main(["replay", str(folder), "--all"]) == 0
        assert "1 infrastructure failures run again" in capsys.readouterr().out
    finally:
        csv.write_text(saved)
