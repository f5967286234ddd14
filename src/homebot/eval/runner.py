"""Batch evaluation on this machine: episodes in worker processes, isolated and guarded.

Each episode runs through :func:`homebot.eval.episode.run_one`, which turns
every failure into a row. The pool here is a few lines of our own (one
process and one pipe per worker) rather than ``concurrent.futures``, because
its failures must stay with the episode that caused them:

* at most ``workers`` episodes are in flight, each sent when a worker is
  free, so its sending time is its start time; an episode whose worker has
  used more CPU time on it than its guard plus a grace period is recorded
  as ``hang``, one whose worker is stuck without using CPU past a
  wall-clock backstop ten times that as ``stalled``
  (:mod:`homebot.eval.watchdog`; the CPU time is read from
  ``/proc/PID/stat``), and *its* worker is killed and replaced; the others
  run on;
* a worker process that dies (a segfault in a C library, the OOM killer,
  ``kill -9``) costs only the episode it was running: that episode runs once
  more in a fresh worker, and is recorded ``crashed`` only if its worker dies
  again (:data:`ATTEMPTS`); the episodes in the other workers never notice;
* workers die with the batch: each sets ``PR_SET_PDEATHSIG`` (Linux), so a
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
from multiprocessing.connection import Connection, wait
from typing import Any

from homebot.cpu_clock import process_cpu
from homebot.eval.episode import EpisodeSpec, Row, _row, run_one
from homebot.eval.watchdog import Verdict, Watch

__all__ = ["run_local", "Progress", "warm_up", "GRACE", "ATTEMPTS"]

ATTEMPTS = 2
"""Runs of an episode whose worker process died, before it is recorded ``crashed``."""

Progress = Callable[[Row], None]
"""Called once per finished episode (in the parent), e.g. to advance a progress bar."""

GRACE = 30.0
"""CPU seconds past an episode's own guard before the pool declares it hung."""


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


_PR_SET_PDEATHSIG = 1


def _die_with(parent: int) -> None:
    """In a worker: be killed when the parent dies (Linux), or leave now if it already has."""
    if sys.platform.startswith("linux"):
        try:
            libc = ctypes.CDLL(None, use_errno=True)
            libc.prctl(_PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)
        except (OSError, AttributeError):  # pragma: no cover - no prctl: orphans are possible
            pass
    if os.getppid() != parent:  # the parent died before the signal was armed
        os._exit(1)


def _worker_main(conn: Connection, parent: int) -> None:
    """A worker: run the episodes the parent sends, one at a time, until told to stop."""
    _die_with(parent)
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the parent's to handle
    while True:
        try:
            spec = conn.recv()
        except (EOFError, OSError):
            return
        if spec is None:
            return
        row = run_one(spec)
        try:
            conn.send(row)
        except (EOFError, OSError):
            return


class _Worker:
    """One worker process, its pipe and the episode it is running."""

    def __init__(self, ctx: Any) -> None:
        self.conn, child = ctx.Pipe()
        self.proc = ctx.Process(target=_worker_main, args=(child, os.getpid()), daemon=True)
        self.proc.start()
        child.close()
        self.spec: EpisodeSpec | None = None
        self.watch: Watch | None = None

    def send(self, spec: EpisodeSpec, grace: float) -> None:
        limit = spec.scenario.limits.cpu_time + grace
        self.spec = spec
        self.watch = Watch(limit, self.cpu(), time.monotonic())
        self.conn.send(spec)

    def cpu(self) -> float | None:
        """The worker's CPU seconds so far (its own and its reaped children's)."""
        return None if self.proc.pid is None else process_cpu(self.proc.pid)

    def kill(self) -> None:
        if self.proc.is_alive():
            self.proc.kill()
        self.proc.join(timeout=10)
        self.conn.close()

    def stop(self) -> None:
        try:
            self.conn.send(None)
        except (EOFError, OSError):
            pass
        self.proc.join(timeout=10)
        self.kill()


def _verdict(w: _Worker, now: float) -> Verdict | None:
    return None if w.watch is None else w.watch.verdict(w.cpu(), now)


def mp_context() -> multiprocessing.context.BaseContext:
    """The start method of worker processes: fork where there is one, else spawn.

    Fork shares the warmed-up spaCy model and the domain with every worker
    (Linux); elsewhere spawn (each worker loads its own).
    """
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
        grace: CPU seconds past an episode's guard (``cpu_time``) before it counts as hung.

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
        for one in episodes:
            done(run_one(one))
        return _sorted(rows)

    warm_up()
    queue = list(reversed(episodes))  # popped from the end: the first episode first
    ctx = mp_context()
    pool = [_Worker(ctx) for _ in range(min(workers, len(episodes)))]
    deaths: dict[tuple[str, str, int], int] = {}  # episode → workers that died running it
    try:
        while queue or any(w.spec is not None for w in pool):
            for w in pool:
                if w.spec is None and queue:
                    w.send(queue.pop(), grace)
            busy = [w for w in pool if w.spec is not None]
            wait([w.conn for w in busy] + [w.proc.sentinel for w in busy], timeout=1.0)
            now = time.monotonic()
            for k, w in enumerate(pool):
                current = w.spec
                if current is None:
                    continue
                spec = current
                row: Row | None = None
                died = False
                try:
                    if w.conn.poll():
                        row = w.conn.recv()
                except (EOFError, OSError):
                    died = True
                except Exception as exc:  # noqa: BLE001 - e.g. an unpicklable result
                    row = _row(spec, "crashed", f"{type(exc).__name__}: {exc}")
                if row is not None:
                    w.spec = None
                    done(row)
                    continue
                if died or not w.proc.is_alive():
                    deaths[spec.key] = deaths.get(spec.key, 0) + 1
                    if deaths[spec.key] >= ATTEMPTS:
                        times = deaths[spec.key]
                        done(_row(spec, "crashed", f"the worker process died ({times} times)"))
                    else:
                        queue.append(spec)  # next in line, in a fresh worker
                elif (v := _verdict(w, now)) is not None:
                    done(_row(spec, v.status, v.reason))
                else:
                    continue
                w.spec = None
                w.kill()
                pool[k] = _Worker(ctx)
    finally:
        for w in pool:
            if w.spec is None:
                w.stop()
            else:
                w.kill()
    return _sorted(rows)
