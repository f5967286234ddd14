"""Batch evaluation on this machine: episodes in a process pool, isolated and guarded.

Each episode runs through :func:`homebot.eval.episode.run_one`, which turns
every failure into a row. Two more guards sit here:

* at most ``workers`` episodes are in flight, each submitted when a worker
  is free, so its submission time is its start time; an episode that has not
  come back within its wall-clock limit plus a grace period is recorded as
  ``hang``, the pool is torn down (its processes killed) and a new pool goes
  on with the other in-flight episodes resubmitted (they are deterministic,
  so running them again gives the same row);
* a worker process that dies (a segfault in a C library) breaks the pool:
  the in-flight episodes are recorded as ``crashed`` and a new pool goes on.

``workers=1`` runs in this process (no pool), which is what tests and the
determinism check use. Results come back sorted by (scenario, planner, seed).
"""

from __future__ import annotations

import gc
import multiprocessing
import os
import time
from collections.abc import Callable, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool

from homebot.eval.episode import EpisodeSpec, Row, _row, run_one

__all__ = ["run_local", "Progress", "warm_up", "GRACE"]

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
    procs = list(getattr(pool, "_processes", {}).values())  # no public handle on the workers
    for p in procs:
        if p.is_alive():
            p.kill()
    pool.shutdown(wait=False, cancel_futures=True)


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
    pool = ProcessPoolExecutor(max_workers=workers, mp_context=ctx)
    inflight: dict[Future[Row], tuple[EpisodeSpec, float]] = {}
    try:
        while queue or inflight:
            while queue and len(inflight) < workers:
                spec = queue.pop()
                inflight[pool.submit(run_one, spec)] = (spec, time.monotonic())
            finished, _ = wait(list(inflight), timeout=1.0, return_when=FIRST_COMPLETED)
            broken = False
            for fut in finished:
                spec, _t0 = inflight.pop(fut)
                try:
                    done(fut.result())
                except BrokenProcessPool:
                    broken = True
                    done(_row(spec, "crashed", "the worker process died"))
                except Exception as exc:  # noqa: BLE001 - e.g. an unpicklable result
                    done(_row(spec, "crashed", f"{type(exc).__name__}: {exc}"))
            now = time.monotonic()
            hung = [
                f
                for f, (spec, t0) in inflight.items()
                if now - t0 > spec.scenario.limits.wall_time + grace
            ]
            if hung or broken:
                for f in hung:
                    spec, _t0 = inflight.pop(f)
                    limit = spec.scenario.limits.wall_time
                    done(_row(spec, "hang", f"no result within {limit + grace:g} s wall clock"))
                if broken:  # the others in flight died with the pool
                    for spec, _t0 in list(inflight.values()):
                        done(_row(spec, "crashed", "the worker process died"))
                    inflight.clear()
                queue.extend(spec for spec, _t0 in inflight.values())  # rerun, deterministic
                inflight.clear()
                _kill(pool)
                pool = ProcessPoolExecutor(max_workers=workers, mp_context=ctx)
    finally:
        if inflight:
            _kill(pool)
        else:
            pool.shutdown(wait=True)
    return _sorted(rows)
