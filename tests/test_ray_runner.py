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
