"""Batch evaluation on a Ray cluster: the same episodes, submitted as Ray tasks.

``run_ray(episodes, address)`` connects with ``ray.init(address=...)``
(unless Ray is already initialised in this process, as in the tests that
start a local instance), keeps at most as many tasks in flight as the
cluster has CPUs, and collects rows as they finish. Each task calls
:func:`homebot.eval.episode.run_one`, so isolation is the same as locally;
in addition a task that fails at the Ray level (its worker died) is
recorded as ``crashed`` and a task past its wall-clock limit plus a grace
period is cancelled and recorded as ``hang``. The cluster's nodes need
homebot installed (the same version).

Ray is imported only when this module's functions run.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from typing import Any

from homebot.errors import InputError
from homebot.eval.episode import EpisodeSpec, Row, _row, run_one
from homebot.eval.runner import GRACE, Progress

__all__ = ["run_ray"]


def _import_ray() -> Any:
    try:
        import ray
    except ImportError:
        raise InputError(
            "--ray", "Ray is not installed", "pip install 'homebot[ray]' (or 'ray>=2.9')"
        ) from None
    return ray


def _remote_run(spec: EpisodeSpec) -> Row:
    return run_one(spec)


def run_ray(
    episodes: Sequence[EpisodeSpec],
    address: str | None = None,
    progress: Progress | None = None,
    grace: float = GRACE,
) -> list[Row]:
    """Run ``episodes`` as Ray tasks on the cluster at ``address``.

    Args:
        episodes: what to run.
        address: a Ray address (``"auto"``, ``"ray://host:10001"``, ``"host:6379"``);
            ignored when Ray is already initialised in this process.
        progress: called with each row as it finishes.
        grace: seconds past an episode's wall-clock limit before it is cancelled as hung.

    Returns:
        One row per episode, sorted by (scenario, planner, seed).
    """
    ray = _import_ray()
    if not ray.is_initialized():
        try:
            ray.init(address=address, log_to_driver=False)
        except (ConnectionError, ValueError, RuntimeError) as exc:
            raise InputError("--ray", f"cannot connect to Ray at {address!r}: {exc}") from None
    task = ray.remote(num_cpus=1, max_retries=0)(_remote_run)
    slots = max(1, int(ray.cluster_resources().get("CPU", 1)))
    queue = list(reversed(episodes))
    inflight: dict[Any, tuple[EpisodeSpec, float]] = {}
    rows: list[Row] = []

    def done(row: Row) -> None:
        rows.append(row)
        if progress is not None:
            progress(row)

    while queue or inflight:
        while queue and len(inflight) < slots:
            spec = queue.pop()
            inflight[task.remote(spec)] = (spec, time.monotonic())
        ready, _ = ray.wait(list(inflight), num_returns=1, timeout=1.0)
        for ref in ready:
            spec, _t0 = inflight.pop(ref)
            try:
                done(ray.get(ref))
            except Exception as exc:  # noqa: BLE001 - a Ray-level failure is this episode's
                done(_row(spec, "crashed", f"{type(exc).__name__}: {exc}"))
        now = time.monotonic()
        for ref, (spec, t0) in list(inflight.items()):
            limit = spec.scenario.limits.wall_time + grace
            if now - t0 > limit:
                ray.cancel(ref, force=True)
                inflight.pop(ref)
                done(_row(spec, "hang", f"no result within {limit:g} s wall clock (cancelled)"))
    return sorted(rows, key=lambda r: (r.scenario, r.planner, r.seed))
