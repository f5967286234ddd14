"""Measure arm IK and camera perception speed; prints one JSON object.

Run: ``python benchmarks/manipulation.py``. Figures: IK solves per second
(scalar :func:`arm_reach` and vectorised :func:`arm_reach_many`, over random
targets in front of the robot, about 60 % reachable), elevator searches per
second, and the median wall time of one camera observation and one location
search on kejia_home from a standoff pose in front of the kitchen table.
"""

from __future__ import annotations

import json
import math
import statistics
import time
from collections.abc import Callable

import numpy as np

from homebot.robot.arm import arm_reach
from homebot.robot.arm_batch import arm_reach_many, reach_with_elevator
from homebot.sim.camera import look_at, observe, search_location, surface_point
from homebot.world.io import load_world
from homebot.world.model import Pose


def _median_ms(fn: Callable[[], object], repeat: int) -> float:
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return statistics.median(times) * 1e3


def main() -> None:
    """Time the IK (scalar, vectorised, elevator search) and the camera; print JSON."""
    rng = np.random.default_rng(0)
    n = 200_000
    targets = np.column_stack(
        [rng.uniform(0.3, 0.9, n), rng.uniform(-0.4, 0.4, n), rng.uniform(0.8, 1.5, n)]
    )
    scalar = targets[:50_000].tolist()
    start = time.perf_counter()
    ok = sum(arm_reach(x, y, z).ok for x, y, z in scalar)
    scalar_s = time.perf_counter() - start
    start = time.perf_counter()
    batch = arm_reach_many(targets)
    vector_s = time.perf_counter() - start
    searches = targets[:2_000].tolist()
    start = time.perf_counter()
    for x, y, _ in searches:
        reach_with_elevator(x, y, 0.5, current_elevator=0.7)
    search_s = time.perf_counter() - start

    world = load_world("kejia_home")
    table = world.location("kitchen_table")
    base = Pose(table.rect.center[0], table.rect.y2 + 0.7, -math.pi / 2)
    pan, tilt = look_at(base, surface_point(table))
    cam_rng = np.random.default_rng(1)
    observe_ms = _median_ms(
        lambda: observe(world, base, pan, tilt, rng=cam_rng, miss_prob=0.1), 500
    )
    search_ms = _median_ms(
        lambda: search_location(world, "kitchen_table", base, rng=cam_rng, looked_for="beer"), 500
    )
    out = {
        "ik_scalar_solves_per_s": round(len(scalar) / scalar_s),
        "ik_scalar_reachable_fraction": round(ok / len(scalar), 3),
        "ik_vectorised_solves_per_s": round(n / vector_s),
        "ik_vectorised_reachable_fraction": round(float(batch.ok.mean()), 3),
        "elevator_searches_per_s": round(len(searches) / search_s),
        "camera_observe_median_ms": round(observe_ms, 3),
        "camera_search_location_median_ms": round(search_ms, 3),
        "camera_objects_in_world": len(world.objects),
    }
    print(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
