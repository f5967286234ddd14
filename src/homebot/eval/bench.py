"""``bench``: run a suite (locally or on Ray), write the rows and a summary.

This is the library behind ``homebot bench SUITE``; the CLI only maps
options onto :func:`bench`'s arguments and prints the summary.
"""

from __future__ import annotations

import json
import os
import time
from collections.abc import Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

from homebot.errors import InputError
from homebot.eval.episode import EpisodeSpec, Row
from homebot.eval.folder import (
    TRACES_DIR,
    RunRecord,
    check_traces,
    suite_ref,
    write_run,
    write_worlds,
)
from homebot.eval.journal import Journal
from homebot.eval.metrics import by_level, by_planner, summarise
from homebot.eval.results import write_rows
from homebot.eval.runner import Progress, run_local
from homebot.eval.suites import Suite, expand, load_suite
from homebot.eval.watchdog import INFRASTRUCTURE_STATUSES
from homebot.world.io import atomic_write_text

__all__ = ["BenchResult", "bench", "episodes_of", "SUMMARY_FILE"]

SUMMARY_FILE = "summary.json"


@dataclass(frozen=True)
class BenchResult:
    """The rows of a batch, where they were written and its summary."""

    rows: tuple[Row, ...]
    out: Path | None
    summary: dict[str, Any]


def episodes_of(
    suite: Suite | str,
    planners: Sequence[str] = (),
    *,
    seeds: int | Sequence[int] | None = None,
    level: str | None = None,
    backend: str | None = None,
    limit: int | None = None,
    domain: str | None = None,
) -> tuple[Suite, list[EpisodeSpec]]:
    """The suite and its episodes with the overrides applied (checked before anything runs)."""
    s = load_suite(suite) if isinstance(suite, str) else suite
    if level is not None:
        s = s.at_level(level)
    if backend is not None:
        from homebot.session import check_backend

        check_backend(backend)
        s = replace(s, scenarios=tuple(replace(sc, backend=backend) for sc in s.scenarios))
    if domain is not None:
        from homebot.planning.domain import load_domain

        load_domain(domain)  # a bad domain is refused before anything runs
        s = replace(s, scenarios=tuple(replace(sc, domain=domain) for sc in s.scenarios))
    from homebot.planning.planner import check_planner

    for p in planners:
        if p.startswith("agent:"):  # a closed-loop agent (homebot.agents), scored alike
            from homebot.agents import check_agent

            check_agent(p)
        else:
            check_planner(p)  # a name, a plug-in or package.module:Class
    seed_list: tuple[int, ...] | None
    if seeds is None:
        seed_list = None
    elif isinstance(seeds, int):
        if seeds < 1:
            raise InputError("--seeds", f"{seeds} seeds", "use 1 or more")
        seed_list = tuple(range(seeds))
    else:
        seed_list = tuple(seeds)
    eps = expand(s, tuple(planners) or None, seed_list)
    if limit is not None:
        eps = eps[:limit]
    return s, eps


def _prepare_folder(
    folder: Path,
    suite_arg: Suite | str,
    s: Suite,
    eps: list[EpisodeSpec],
    planners: Sequence[str],
    traces: str,
    seeds: int | Sequence[int] | None,
    level: str | None,
    backend: str | None,
    limit: int | None,
    domain: str | None,
) -> list[EpisodeSpec]:
    """Make the folder (run record, generated worlds); episodes that keep their traces there."""
    folder.mkdir(parents=True, exist_ok=True)
    if isinstance(suite_arg, str):  # a Suite value has no file to find again: no replay
        ref, sha = suite_ref(suite_arg)
        seed_list = tuple(range(seeds)) if isinstance(seeds, int) else seeds
        record = RunRecord(
            suite=ref,
            suite_sha256=sha,
            planners=tuple(planners) or s.planners,
            seeds=None if seed_list is None else tuple(seed_list),
            level=level,
            backend=backend,
            limit=limit,
            traces=traces,
            domain=domain,
        )
        write_run(folder, record)
    write_worlds(folder, eps)
    if traces == "none":
        return eps
    trace_dir = folder / TRACES_DIR
    trace_dir.mkdir(parents=True, exist_ok=True)
    return [replace(e, trace_dir=str(trace_dir), traces=traces) for e in eps]


class _Bar:
    """A tqdm bar: episodes done, successes and ETA (stderr)."""

    def __init__(self, total: int, desc: str) -> None:
        from tqdm import tqdm  # type: ignore[import-untyped]

        tqdm.monitor_interval = 0  # no monitor thread before the pool forks
        self.bar = tqdm(total=total, desc=desc, unit="ep", dynamic_ncols=True)
        self.ok = 0

    def __call__(self, row: Row) -> None:
        self.ok += int(row.success)
        self.bar.set_postfix(ok=self.ok, refresh=False)
        self.bar.update(1)

    def close(self) -> None:
        self.bar.close()


def bench(
    suite: Suite | str,
    planners: Sequence[str] = (),
    workers: int = 1,
    ray_address: str | None = None,
    out: str | os.PathLike[str] | None = None,
    *,
    seeds: int | Sequence[int] | None = None,
    level: str | None = None,
    backend: str | None = None,
    limit: int | None = None,
    progress: bool | Progress = False,
    traces: str = "failed",
    domain: str | None = None,
    record: bool = False,
    resume: bool = False,
) -> BenchResult:
    """Run every scenario × planner × seed of ``suite``.

    Args:
        suite: a bundled suite name (``smoke``), a suite file path, or a :class:`Suite`.
        planners: planner names (default: the suite's).
        workers: local worker processes (``0``: one per CPU); ignored with ``ray_address``.
        ray_address: run on the Ray cluster at this address instead of locally.
        out: a folder for ``results.csv``, ``summary.json``, the kept traces, the
            generated worlds and ``run.json`` (:mod:`homebot.eval.folder`; nothing
            written when ``None``).
        seeds: number of run seeds (0..N-1) or the seeds themselves (default: the suite's).
        level: run every scenario at this named uncertainty level (e.g. ``all``).
        backend: run every scenario on this backend (e.g. ``kinematic``).
        limit: run only the first ``limit`` episodes.
        progress: ``True`` for a progress bar on stderr, or a callable per finished row.
        traces: with ``out``, which episodes' traces to keep in ``out/traces``:
            ``failed`` (the default), ``all`` or ``none``.
        domain: run every scenario with this domain (a bundled name or a ``.hbd`` path).
        record: with ``out``, also write every kept trace as a ROS 2 recording
            (``traces/<row>.mcap``, :mod:`homebot.viz.mcap_record`).

        resume: continue the interrupted run in ``out``: its finished rows are kept
            and their episodes skipped (see :mod:`homebot.eval.journal`), except
            ``stalled`` rows (infrastructure failures), which run again. Without
            it, an ``out`` that holds results is refused.

    Returns:
        The rows (sorted), the output folder and the summary.

    Raises:
        InputError: a bad suite, planner, level, backend or seed count (before anything runs).
    """
    s, eps = episodes_of(
        suite, planners, seeds=seeds, level=level, backend=backend, limit=limit, domain=domain
    )
    check_traces(traces)
    if resume and out is None:
        raise InputError("--resume", "needs the folder of the run to finish", "add --out DIR")
    # before the folder is touched: a previous run there needs --resume
    journal = Journal.open(out, s.name, eps, resume=resume) if out is not None else None
    done = dict(journal.done) if journal is not None else {}
    # a stalled row (a worker stuck past the wall-clock backstop) is no verdict: run it again
    done = {k: r for k, r in done.items() if r.status not in INFRASTRUCTURE_STATUSES}
    out_dir: Path | None = None
    if out is not None:
        out_dir = Path(out)
        eps = _prepare_folder(
            out_dir, suite, s, eps, planners, traces, seeds, level, backend, limit, domain
        )
        if record:
            eps = [replace(e, record=True) for e in eps]
    todo = [e for e in eps if e.key not in done]
    bar = _Bar(len(todo), s.name) if progress is True else None
    shown: Progress | None = bar if bar is not None else (progress or None)  # type: ignore[assignment]

    def callback(row: Row) -> None:
        if journal is not None:
            journal.append(row)  # on disk before anything else happens
        if shown is not None:
            shown(row)

    t0 = time.perf_counter()
    try:
        if ray_address is not None:
            from homebot.eval.ray_runner import run_ray

            fresh = run_ray(todo, ray_address, callback) if todo else []
        else:
            fresh = run_local(todo, workers, callback) if todo else []
    finally:
        if bar is not None:
            bar.close()
        if journal is not None:
            journal.close()
    wall = time.perf_counter() - t0
    rows = sorted([*done.values(), *fresh], key=lambda r: (r.scenario, r.planner, r.seed))
    total = summarise(rows)
    summary: dict[str, Any] = {
        "suite": s.name,
        "episodes": len(rows),
        "planners": sorted({r.planner for r in rows}),
        "workers": "ray" if ray_address is not None else workers,
        "level": level,
        "backend": backend or "scenario",
        "wall_time": round(wall, 3),
        "resumed": len(done),
        "episodes_per_hour": round(len(fresh) / wall * 3600.0, 1) if wall > 0 else 0.0,
        "total": total.as_dict(),
        "by_planner": {k: v.as_dict() for k, v in by_planner(rows).items()},
        "by_level": {f"{p}/{lv}": v.as_dict() for (p, lv), v in by_level(rows).items()},
    }
    if out_dir is not None:
        write_rows(rows, out_dir)
        atomic_write_text(out_dir / SUMMARY_FILE, json.dumps(summary, indent=2) + "\n")
    return BenchResult(tuple(rows), out_dir, summary)
