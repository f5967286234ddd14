"""The same episodes as Ray tasks on a local Ray instance give the same rows as locally."""

from __future__ import annotations

import signal
from collections.abc import Iterator
from typing import Any

import pytest
import ray  # a dependency of the test extra: the test fails, never skips, without it

from homebot.eval.bench import bench, episodes_of
from homebot.eval.runner import run_local

pytestmark = [pytest.mark.ray, pytest.mark.slow]  # a local Ray instance takes ~10 s to start


_TIMEOUT = 180  # seconds: the whole Ray test fails rather than hangs


def _too_long(signum: int, frame: Any) -> None:
    raise TimeoutError(f"the Ray test took more than {_TIMEOUT} s")


@pytest.fixture(scope="module")
def local_ray() -> Iterator[Any]:
    old = signal.signal(signal.SIGALRM, _too_long)
    signal.alarm(_TIMEOUT)
    ray.init(
        num_cpus=2,
        include_dashboard=False,
        _node_ip_address="127.0.0.1",
        log_to_driver=False,
        configure_logging=False,
    )
    try:
        yield ray
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, old)
        ray.shutdown()


def test_ray_rows_equal_local_rows(local_ray: Any) -> None:
    _, eps = episodes_of("smoke", limit=6)
    seen: list[object] = []
    result = bench("smoke", limit=6, ray_address="127.0.0.1", progress=seen.append)
    assert local_ray.is_initialized()
    assert result.summary["workers"] == "ray" and len(seen) == 6
    local = run_local(eps, workers=1)
    assert [r.comparable() for r in result.rows] == [r.comparable() for r in local]


def _install_fakes(warm: Any) -> None:
    """In each Ray actor: a planner that works for ever, and an ASP planner that waits first.

    ``warm`` runs first, so the actor has made the episode's home and parsed its command
    (work a first episode in a fresh process pays, against its guard of 0.5 s).
    """
    import time as _time

    import homebot.pipeline as pipeline
    from homebot.eval.episode import run_one

    run_one(warm)
    from homebot.planning.planner import Planner, get_planner

    class _Deaf(Planner):
        name = "deaf"

        def _plan(self, domain, problem, limits):  # type: ignore[no-untyped-def]
            while True:  # ignores its limit: only the watchdog can end it
                end = _time.thread_time() + 1.0
                while _time.thread_time() < end:
                    pass

    class _Waits(Planner):
        name = "asp"

        def _plan(self, domain, problem, limits):  # type: ignore[no-untyped-def]
            _time.sleep(2.5)  # longer than guard + grace (1.5 s), in wall time only
            return get_planner("asp")._plan(domain, problem, limits)

    fakes: dict[str, type[Planner]] = {"deaf": _Deaf, "asp": _Waits}
    pipeline.get_planner = lambda name: fakes[name]() if name in fakes else get_planner(name)  # type: ignore[assignment]


def test_the_ray_watchdog_reads_the_actors_cpu_time(local_ray: Any) -> None:
    import sys
    from dataclasses import replace
    from functools import partial

    from homebot.eval.episode import EpisodeSpec, run_one
    from homebot.eval.ray_runner import run_ray

    local_ray.cloudpickle.register_pickle_by_value(sys.modules[__name__])
    _, eps = episodes_of("smoke", limit=3)

    def guarded(e: EpisodeSpec, planner: str) -> EpisodeSpec:
        s = replace(e.scenario, limits=replace(e.scenario.limits, cpu_time=0.5))
        return EpisodeSpec(s, planner, e.seed)

    rows = run_ray([guarded(eps[0], "deaf"), guarded(eps[2], "asp")], grace=1.0,
                   worker_setup=partial(_install_fakes, eps[2]))  # fmt: skip
    deaf = next(r for r in rows if r.planner == "deaf")
    assert deaf.status == "hang"
    assert deaf.reason == "no result within 1.5 s of the Ray actor's CPU time"
    waited = next(r for r in rows if r.planner == "asp")
    assert waited.wall_time > 2.5  # a wall-clock watchdog (1.5 s) would have cancelled it
    assert waited.comparable() == run_one(guarded(eps[2], "asp")).comparable()
