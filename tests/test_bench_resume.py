"""The bench loses no work: rows on disk as they finish, --resume, workers that die with it.

* every row is in ``results.csv`` (fsync'd) before the next step of the batch;
* ``kill -9`` of the parent mid-run leaves complete rows and no workers;
  ``--resume`` then finishes with every row exactly once, the same rows as an
  uninterrupted run;
* a folder holding a previous run is refused without ``--resume``;
* a worker killed under an episode costs that episode one more run, and is
  recorded against it alone (``crashed`` only when its worker dies twice);
  the episode in flight beside it runs on undisturbed.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from collections import Counter
from dataclasses import replace
from pathlib import Path

import pytest

import homebot.pipeline as pipeline_mod
from homebot.errors import InputError
from homebot.eval.bench import bench, episodes_of
from homebot.eval.episode import EpisodeSpec, Row, run_one
from homebot.eval.journal import JOURNAL_FILE
from homebot.eval.results import RESULTS_FILE, read_rows, rows_to_csv
from homebot.eval.runner import run_local
from homebot.planning.planner import Planner, get_planner

N = 8  # episodes of the smoke suite used here


def _keys(rows: list[Row]) -> list[tuple[str, str, int]]:
    return [(r.scenario, r.planner, r.seed) for r in rows]


def _comparable(rows: list[Row]) -> list[dict[str, object]]:
    return [r.comparable() for r in sorted(rows, key=lambda r: _keys([r])[0])]


@pytest.fixture(scope="module")
def reference(tmp_path_factory: pytest.TempPathFactory) -> list[Row]:
    """The rows of an uninterrupted run."""
    return list(bench("smoke", limit=N, out=tmp_path_factory.mktemp("ref")).rows)


def test_each_row_is_on_disk_before_the_batch_goes_on(tmp_path: Path) -> None:
    on_disk: list[int] = []

    def seen(row: Row) -> None:
        rows = read_rows(tmp_path / RESULTS_FILE)
        assert _keys([row])[0] in _keys(rows)
        on_disk.append(len(rows))

    bench("smoke", limit=4, out=tmp_path, progress=seen)
    assert on_disk == [1, 2, 3, 4]


def test_a_previous_run_needs_resume_and_resume_reruns_nothing(
    tmp_path: Path, reference: list[Row]
) -> None:
    bench("smoke", limit=N, out=tmp_path)
    with pytest.raises(InputError, match="holds the results of a previous run.*--resume"):
        bench("smoke", limit=N, out=tmp_path)
    ran: list[Row] = []
    again = bench("smoke", limit=N, out=tmp_path, resume=True, progress=ran.append)
    assert ran == [] and again.summary["resumed"] == N
    assert _comparable(list(again.rows)) == _comparable(reference)
    with pytest.raises(InputError, match="other episodes"):
        bench("smoke", limit=N - 2, out=tmp_path, resume=True)
    with pytest.raises(InputError, match="--resume: needs"):
        bench("smoke", limit=N, resume=True)


def test_resume_drops_a_torn_row_and_runs_only_the_rest(
    tmp_path: Path, reference: list[Row]
) -> None:
    _, eps = episodes_of("smoke", limit=N)
    bench("smoke", limit=N, out=tmp_path)
    text = rows_to_csv(reference[:3])
    torn = rows_to_csv(reference[3:4]).splitlines()[1][:25]  # killed in the middle of a write
    (tmp_path / RESULTS_FILE).write_text(text + torn)
    ran: list[Row] = []
    result = bench("smoke", limit=N, out=tmp_path, resume=True, progress=ran.append)
    assert len(ran) == N - 3
    assert sorted(_keys(ran)) == sorted(_keys(reference[3:]))
    assert Counter(_keys(read_rows(tmp_path))) == Counter(e.key for e in eps)
    assert _comparable(list(result.rows)) == _comparable(reference)


def _children(pid: int) -> list[int]:
    out = []
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                stat = (entry / "stat").read_text()
            except OSError:
                continue
            if int(stat.rsplit(")", 1)[1].split()[1]) == pid:
                out.append(int(entry.name))
    return out


def _alive(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state != "Z"


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="uses /proc and prctl")
def test_kill_9_of_the_parent_then_resume_gives_every_row_once(
    tmp_path: Path, reference: list[Row]
) -> None:
    out = tmp_path / "run"
    cmd = [sys.executable, "-m", "homebot.cli", "bench", "smoke", "--limit", str(N),
           "--workers", "2", "--out", str(out)]  # fmt: skip
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(sys.path)}
    parent = subprocess.Popen(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    results = out / RESULTS_FILE
    workers: list[int] = []
    deadline = time.monotonic() + 300
    try:
        while True:  # wait until some rows are on disk, with more to come
            assert parent.poll() is None, "the batch ended before it could be killed"
            assert time.monotonic() < deadline, "no rows appeared"
            workers = _children(parent.pid)
            if results.exists() and len(read_rows(results)) >= 2 and workers:
                break
            time.sleep(0.05)
        parent.send_signal(signal.SIGKILL)
        parent.wait()
    finally:
        if parent.poll() is None:
            parent.kill()
    done = read_rows(results)
    assert 2 <= len(done) < N
    until = time.monotonic() + 60
    while any(_alive(w) for w in workers) and time.monotonic() < until:
        time.sleep(0.1)
    assert not [w for w in workers if _alive(w)], "workers outlived their parent"
    assert subprocess.run(cmd, env=env, capture_output=True).returncode == 2  # needs --resume
    finish = subprocess.run(cmd + ["--resume"], env=env, capture_output=True, text=True)
    assert finish.returncode == 0, finish.stderr[-500:]
    rows = read_rows(results)
    assert Counter(_keys(rows)).most_common(1)[0][1] == 1 and len(rows) == N
    assert _comparable(rows) == _comparable(reference)
    assert (out / JOURNAL_FILE).exists()


# ---- a worker killed under an episode ---------------------------------------------------

_MARKS: Path | None = None  # set by the tests below, inherited by the forked workers


class _Suicide(Planner):
    """Kills the worker process it runs in, the first ``times`` times for each episode."""

    name = "suicide"
    times = 1

    def _plan(self, domain, problem, limits):  # type: ignore[no-untyped-def]
        assert _MARKS is not None
        kills = len(list(_MARKS.glob("kill-*")))
        if kills < self.times:
            until = time.monotonic() + 60  # die while the neighbour is in the middle of its run
            while not list(_MARKS.glob("witness-*")) and time.monotonic() < until:
                time.sleep(0.01)
            (_MARKS / f"kill-{kills}-{os.getpid()}").touch()
            os.kill(os.getpid(), signal.SIGKILL)
        return get_planner("asp")._plan(domain, problem, limits)


class _Always(_Suicide):
    name = "always"
    times = 99


class _Witness(Planner):
    """The neighbour: notes the worker it plans in, and is slow enough to be in flight."""

    name = "witness"

    def _plan(self, domain, problem, limits):  # type: ignore[no-untyped-def]
        assert _MARKS is not None
        (_MARKS / f"witness-{os.getpid()}").touch()
        time.sleep(0.5)
        return get_planner("asp")._plan(domain, problem, limits)


def _with_planner(spec: EpisodeSpec, planner: str) -> EpisodeSpec:
    return EpisodeSpec(replace(spec.scenario), planner, spec.seed)


@pytest.mark.parametrize("killer", ["suicide", "always"])
def test_a_killed_worker_costs_its_own_episode_one_retry(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, killer: str
) -> None:
    global _MARKS
    _MARKS = tmp_path
    fakes = {"suicide": _Suicide, "always": _Always, "witness": _Witness}
    monkeypatch.setattr(
        pipeline_mod,  # the one episode path makes every episode's planner
        "get_planner",
        lambda name: fakes[name]() if name in fakes else get_planner(name),
    )
    _, eps = episodes_of("smoke", limit=4)
    victim = _with_planner(eps[0], killer)
    neighbour = _with_planner(eps[1], "witness")
    rows = run_local([victim, neighbour, *eps[2:]], workers=2)
    by = {(r.scenario, r.planner, r.seed): r for r in rows}
    assert len(rows) == 4
    healthy = [by[neighbour.key]] + [by[e.key] for e in eps[2:]]
    assert [r.status for r in healthy] == [run_one(e).status for e in eps[1:]]
    assert all(r.status != "crashed" for r in healthy)  # the neighbour is not blamed
    # ... nor run again: every plan of the neighbour came from one worker process
    assert len(list(tmp_path.glob("witness-*"))) == 1
    row = by[victim.key]
    kills = len(list(tmp_path.glob("kill-*")))
    if killer == "suicide":  # died once, then ran to its end in a new worker
        assert kills == 1
        assert row.status == run_one(eps[0]).status != "crashed"
        assert row.comparable() == {**run_one(eps[0]).comparable(), "planner": killer}
    else:  # died twice: recorded crashed, not retried a third time
        assert kills == 2
        assert row.status == "crashed" and "died (2 times)" in row.reason


def test_resume_runs_a_stalled_row_again(tmp_path: Path, reference: list[Row]) -> None:
    bench("smoke", limit=N, out=tmp_path)
    k = next(i for i, r in enumerate(reference) if r.success)
    stuck = replace(reference[k], status="stalled", success=False, reason="infrastructure: stuck")
    rows = [*reference[:k], stuck, *reference[k + 1 :]]
    (tmp_path / RESULTS_FILE).write_text(rows_to_csv(rows))
    ran: list[Row] = []
    result = bench("smoke", limit=N, out=tmp_path, resume=True, progress=ran.append)
    # an infrastructure failure is no verdict: only that row runs again, and its new row stands
    assert _keys(ran) == _keys([stuck])
    assert _comparable(list(result.rows)) == _comparable(reference)
    assert _comparable(read_rows(tmp_path)) == _comparable(reference)
