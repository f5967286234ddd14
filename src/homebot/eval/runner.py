"""Batch evaluation on this machine: episodes in a process pool, isolated and guarded.

Each episode runs through :func:`homebot.eval.episode.run_one`, which turns
every failure into a row. Two more guards sit here:

* at most ``workers`` episodes are in flight, each submitted when a worker
  is free, so its submission time is its start time; an episode that has not
  come back within its wall-clock limit plus a grace period is recorded as
  ``hang``, the pool is torn down (its processes killed) and a new pool goes
  on with the other in-flight episodes resubmitted (they are deterministic,
  so running them again gives the same row);
* a worker process that dies (a segfault in a C library, the OOM killer)
  breaks the pool. Each worker says which episode it starts (a queue), so
  the episode that was running in the dead worker is known: it is run once
  more, and recorded ``crashed`` only if its worker dies again; the other
  in-flight episodes are simply resubmitted to the new pool.

Workers die with the batch: each sets ``PR_SET_PDEATHSIG`` (Linux), so a
parent killed with ``kill -9`` leaves no orphaned workers running.

``workers=1`` runs in this process (no pool), which is what tests and the
determinism check use. Results come back sorted by (scenario, planner, seed).
"""

from __future__ import annotations

import ctypes
import gc
import multiprocessing
import os
import signal
import sys
import time
from collections.abc import Callable, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from typing import Any

from homebot.eval.episode import EpisodeSpec, Row, _row, run_one

__all__ = ["run_local", "Progress", "warm_up", "GRACE", "ATTEMPTS"]

ATTEMPTS = 2
"""Runs of an episode whose worker process died, before it is recorded ``crashed``."""

Progress = Callable[[Row], None]
"""Called once per finished episode (in the parent), e.g. to advance a progress bar."""

GRACE = 30.0
"""Seconds past an episode's own wall-clock guard before the pool declares it hung."""


def warm_up() -> None:
    """Load the language model and the domain once, so forked workers inherit them.

    Then everything loaded so far is moved out of the garbage collector's reach
    (``gc.freeze``): the model's hundreds of thousands of objects are never
    freed, yet every full collection would walk them again (≈ 70 ms, about
    once per ten episodes), and forked workers would copy the pages the
    collector touches.
    """
    from homebot.eval.episode import _domain

    _domain("kejia")
    try:
        from homebot.language.nlp import analyse

        analyse("bring me a cup", 0)
    except Exception:  # noqa: BLE001 - warming is an optimisation; episodes report real errors
        pass
    gc.collect()
    gc.freeze()


def _sorted(rows: list[Row]) -> list[Row]:
    return sorted(rows, key=lambda r: (r.scenario, r.planner, r.seed))


def _kill(pool: ProcessPoolExecutor) -> None:
    for p in _processes(pool).values():
        if p.is_alive():
            p.kill()
    pool.shutdown(wait=False, cancel_futures=True)


def _processes(pool: ProcessPoolExecutor) -> dict[int, multiprocessing.process.BaseProcess]:
    return dict(getattr(pool, "_processes", None) or {})  # no public handle on the workers


_PR_SET_PDEATHSIG = 1
_started: Any = None  # the worker's end of the "episode started" queue


def _init_worker(started: Any, parent: int) -> None:
    """In each worker: die with the parent, and keep the queue for :func:`_work`."""
    global _started
    _started = started
    if sys.platform.startswith("linux"):
        try:
            libc = ctypes.CDLL(None, use_errno=True)
            libc.prctl(_PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)
        except (OSError, AttributeError):  # pragma: no cover - no prctl: orphans are possible
            pass
    if os.getppid() != parent:  # the parent died before the signal was armed
        os._exit(1)


def _work(spec: EpisodeSpec) -> Row:
    """Run one episode in a worker, first telling the parent which worker runs it."""
    if _started is not None:
        _started.put((spec.key, os.getpid()))
    return run_one(spec)


def _drain(started: Any, running: dict[tuple[str, str, int], int]) -> None:
    while not started.empty():
        key, pid = started.get()
        running[key] = pid


def _context() -> multiprocessing.context.BaseContext:
    # fork shares the warmed-up spaCy model and the domain with every worker (Linux);
    # elsewhere spawn (each worker loads its own).
    method = "fork" if "fork" in multiprocessing.get_all_start_methods() else "spawn"
    return multiprocessing.get_context(method)


def run_local(
    episodes: Sequence[EpisodeSpec],
    workers: int = 1,
    progress: Progress | None = None,
    grace: float = GRACE,
) -> list[Row]:
    """Run ``episodes`` with ``workers`` processes (1: in this process).

    Args:
        episodes: what to run.
        workers: worker processes; ``0`` or less means ``os.cpu_count()``.
        progress: called with each row as it finishes.
        grace: seconds past an episode's wall-clock limit before it counts as hung.

    Returns:
        One row per episode, sorted by (scenario, planner, seed).
    """
    if workers <= 0:
        workers = os.cpu_count() or 1
    rows: list[Row] = []

    def done(row: Row) -> None:
        rows.append(row)
        if progress is not None:
            progress(row)

    if workers == 1:
        for spec in episodes:
            done(run_one(spec))
        return _sorted(rows)

    warm_up()
    queue = list(reversed(episodes))
    ctx = _context()
    started = ctx.SimpleQueue()

    def new_pool() -> ProcessPoolExecutor:
        return ProcessPoolExecutor(
            max_workers=workers,
            mp_context=ctx,
            initializer=_init_worker,
            initargs=(started, os.getpid()),
        )

    pool = new_pool()
    inflight: dict[Future[Row], tuple[EpisodeSpec, float]] = {}
    running: dict[tuple[str, str, int], int] = {}  # episode → pid of the worker running it
    deaths: dict[tuple[str, str, int], int] = {}  # episode → workers that died running it
    try:
        while queue or inflight:
            while queue and len(inflight) < workers:
                spec = queue.pop()
                inflight[pool.submit(_work, spec)] = (spec, time.monotonic())
            finished, _ = wait(list(inflight), timeout=1.0, return_when=FIRST_COMPLETED)
            broken = False
            for fut in finished:
                spec, _t0 = inflight[fut]
                try:
                    row = fut.result()
                except BrokenProcessPool:
                    broken = True  # decided below, with the other episodes in flight
                    continue
                except Exception as exc:  # noqa: BLE001 - e.g. an unpicklable result
                    row = _row(spec, "crashed", f"{type(exc).__name__}: {exc}")
                del inflight[fut]
                running.pop(spec.key, None)
                done(row)
            now = time.monotonic()
            hung = [
                f
                for f, (spec, t0) in inflight.items()
                if now - t0 > spec.scenario.limits.wall_time + grace
            ]
            if hung or broken:
                procs = _processes(pool)
                # the worker that died has its own exit code; the pool ends the others
                # with SIGTERM (or they are still alive when we look)
                dead = {p for p, proc in procs.items() if proc.exitcode not in (None, -15)}
                _kill(pool)
                _drain(started, running)
                pids = {running.get(sp.key) for sp, _t in inflight.values()}
                if broken and not dead & pids:  # unknown: charge every episode in flight
                    dead = {pid for pid in pids if pid is not None}
                for f in hung:
                    spec, _t0 = inflight.pop(f)
                    running.pop(spec.key, None)
                    limit = spec.scenario.limits.wall_time
                    done(_row(spec, "hang", f"no result within {limit + grace:g} s wall clock"))
                retry: list[EpisodeSpec] = []
                for spec, _t0 in inflight.values():
                    pid = running.pop(spec.key, None)
                    if broken and pid is not None and pid in dead:
                        deaths[spec.key] = deaths.get(spec.key, 0) + 1
                        if deaths[spec.key] >= ATTEMPTS:
                            done(
                                _row(
                                    spec,
                                    "crashed",
                                    f"the worker process died ({deaths[spec.key]} times)",
                                )
                            )
                            continue
                    retry.append(spec)  # deterministic: running it again gives the same row
                inflight.clear()
                queue.extend(reversed(retry))
                pool = new_pool()
    finally:
        if inflight:
            _kill(pool)
        else:
            pool.shutdown(wait=True)
    return _sorted(rows)
