"""Batch evaluation on a Ray cluster: the same episodes, run by Ray actors.

``run_ray(episodes, address)`` connects with ``ray.init(address=...)``
(unless Ray is already initialised in this process, as in the tests that
start a local instance) and starts one actor per CPU of the cluster (at
most one per episode). Each actor is one worker process that runs episodes
one at a time through :func:`homebot.eval.episode.run_one`, so isolation
is the same as locally.

Why actors rather than plain tasks: the watchdog must read the CPU time of
the process that runs the episode (:mod:`homebot.eval.watchdog`), and on a
cluster that process may be on another machine. An actor answers
:meth:`_EpisodeActor.used` (the CPU seconds its process has spent on the
running episode) from a second thread while the episode runs
(``max_concurrency=2``), wherever it is. An episode whose actor has used
more than its guard plus a grace period is ``hang``, one whose actor gives
no result within the wall-clock backstop (ten times that) is ``stalled``;
either way the actor is killed and replaced. An actor that dies gives a
``crashed`` row. The cluster's nodes need homebot installed (the same
version).

Ray is imported only when this module's functions run.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

from homebot.cpu_clock import reaped_children_cpu
from homebot.errors import InputError
from homebot.eval.episode import EpisodeSpec, Row, _row, run_one
from homebot.eval.runner import GRACE, Progress, warm_up
from homebot.eval.watchdog import Watch

__all__ = ["run_ray"]

_POLL = 1.0
"""Wall seconds between the watchdog's looks at the running episodes (and the longest
wait for the actors' CPU readings)."""


def _import_ray() -> Any:
    try:
        import ray
    except ImportError:
        raise InputError(
            "--ray", "Ray is not installed", "pip install 'homebot[ray]' (or 'ray>=2.9')"
        ) from None
    return ray


def _process_cpu() -> float:
    return time.process_time() + reaped_children_cpu()


class _EpisodeActor:
    """One Ray worker process: runs episodes one at a time, reports its CPU meanwhile."""

    def __init__(self, setup: Callable[[], object] | None = None) -> None:
        self._start: float | None = None
        # as the local pool does before it forks: loading the language model and the domain
        # is no episode's work, so no episode's CPU-time guard counts it
        warm_up()
        if setup is not None:
            setup()

    def run(self, spec: EpisodeSpec) -> Row:
        """The episode's row (:func:`run_one`)."""
        self._start = _process_cpu()
        try:
            return run_one(spec)
        finally:
            self._start = None

    def used(self) -> float:
        """CPU seconds this process has spent on the running episode (0 between episodes)."""
        start = self._start
        return 0.0 if start is None else _process_cpu() - start


@dataclass
class _Running:
    spec: EpisodeSpec
    actor: Any
    watch: Watch


def run_ray(
    episodes: Sequence[EpisodeSpec],
    address: str | None = None,
    progress: Progress | None = None,
    grace: float = GRACE,
    worker_setup: Callable[[], object] | None = None,
) -> list[Row]:
    """Run ``episodes`` on Ray actors on the cluster at ``address``.

    Args:
        episodes: what to run.
        address: a Ray address (``"auto"``, ``"ray://host:10001"``, ``"host:6379"``);
            ignored when Ray is already initialised in this process.
        progress: called with each row as it finishes.
        grace: CPU seconds past an episode's guard (``cpu_time``) before it is ended as hung.
        worker_setup: called once in each actor's process before its first
            episode (e.g. to register a plug-in planner there); it must pickle.

    Returns:
        One row per episode, sorted by (scenario, planner, seed).
    """
    ray = _import_ray()
    if not ray.is_initialized():
        try:
            ray.init(address=address, log_to_driver=False)
        except (ConnectionError, ValueError, RuntimeError) as exc:
            raise InputError("--ray", f"cannot connect to Ray at {address!r}: {exc}") from None
    actor_cls = ray.remote(num_cpus=1, max_concurrency=2, max_restarts=0)(_EpisodeActor)
    slots = min(max(1, int(ray.cluster_resources().get("CPU", 1))), len(episodes))
    queue = list(reversed(episodes))
    free = [actor_cls.remote(worker_setup) for _ in range(slots)]
    running: dict[Any, _Running] = {}
    rows: list[Row] = []

    def done(row: Row) -> None:
        rows.append(row)
        if progress is not None:
            progress(row)

    def replace_actor(actor: Any) -> None:
        ray.kill(actor, no_restart=True)
        free.append(actor_cls.remote(worker_setup))

    try:
        while queue or running:
            while queue and free:
                spec, actor = queue.pop(), free.pop()
                limit = spec.scenario.limits.cpu_time + grace
                # ``used`` counts from the episode's start: the reading at the start is 0
                watch = Watch(limit, 0.0, time.monotonic())
                running[actor.run.remote(spec)] = _Running(spec, actor, watch)
            ready, _ = ray.wait(list(running), num_returns=1, timeout=_POLL)
            for ref in ready:
                r = running.pop(ref)
                try:
                    done(ray.get(ref))
                    free.append(r.actor)
                except Exception as exc:  # noqa: BLE001 - a Ray-level failure is this episode's
                    done(_row(r.spec, "crashed", f"{type(exc).__name__}: {exc}"))
                    replace_actor(r.actor)
            _watch(ray, running, done, replace_actor)
    finally:
        for r in running.values():
            ray.kill(r.actor, no_restart=True)
        for actor in free:
            ray.kill(actor, no_restart=True)
    return sorted(rows, key=lambda r: (r.scenario, r.planner, r.seed))


def _watch(
    ray: Any,
    running: dict[Any, _Running],
    done: Callable[[Row], None],
    replace_actor: Callable[[Any], None],
) -> None:
    """End every running episode whose actor's CPU time (or the wall backstop) says so."""
    if not running:
        return
    asks = {ref: r.actor.used.remote() for ref, r in running.items()}
    answered, _ = ray.wait(list(asks.values()), num_returns=len(asks), timeout=_POLL)
    got = set(answered)
    now = time.monotonic()
    for ref, ask in asks.items():
        cpu: float | None = None
        if ask in got:
            try:
                cpu = float(ray.get(ask))
            except Exception:  # noqa: BLE001 - a dead actor: its result ref reports it
                cpu = None
        r = running[ref]
        verdict = r.watch.verdict(cpu, now, "Ray actor")
        if verdict is not None:
            running.pop(ref)
            done(_row(r.spec, verdict.status, verdict.reason))
            replace_actor(r.actor)
