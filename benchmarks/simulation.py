"""Measure the 2D simulation's speed on kejia_home; prints one JSON object.

Run: ``PYTHONPATH=src python benchmarks/simulation.py``. Everything is warmed
up first (the numba kernels are compiled or loaded from their cache, spaCy's
model loaded), then timed; figures are medians. Figures:

* ``path_query_ms``: median wall time of one global path query
  (:meth:`GlobalPlanner.plan`) over every ordered pair of furniture standoffs.
  The planner runs Dijkstra from a goal over the whole grid once and caches it
  per goal (until the costmap changes), so most queries are a walk along
  predecessors; ``path_query_cold_ms`` is the median first query to a goal (the
  full Dijkstra), ``navigation_function_ms`` the navigator's query (warm).
* ``scan_ms``: median wall time of one full 683-beam laser scan (ray cast plus
  noise) from every standoff; ``nav_scan_ms`` is the partial scan the navigator
  casts when a person is in range (only the beams that can matter).
* ``rtf``: real-time factor (sim time / CPU time of this process, i.e. on one
  core) of driving from the study to the kitchen table through the paper's
  doors (three ``move_in`` and one ``go_to``), controller at 10 Hz; median of 7
  runs (``rtf_best`` the fastest, ``rtf_wall`` over wall time, which a shared
  machine inflates); plus the sim time, distance and CPU time per control tick.
* ``demo_rtf``: the whole kinematic demo (``homebot demo --backend kinematic``:
  :func:`homebot.session.run_episode`: parse, plan, replan, drive, search,
  grasp, hand over), sim time over the CPU time of ``run_episode`` (median of
  5); ``demo_rtf_wall`` over its wall time; ``demo_executive_rtf_wall`` over
  the executive's own wall time (the trace's ``wall_time``: no command
  parsing); ``demo_planning_s`` the clingo time in it; ``demo_nav_cpu_s`` the
  CPU time inside ``KinematicBody.go_to`` (every drive: Dijkstra, control
  loop, sensing) and ``demo_other_cpu_s`` the rest of ``run_episode`` (parse,
  plans, the executive's checks, manipulation, set-up).
* The laser runs at 30 Hz in the model, but a scan nobody reads is never cast:
  the navigator reads it once per control tick (10 Hz), and casts only the
  beams that could add or clear a mark (none when nothing the map does not
  explain is in range). ``laser_casts_per_sim_s`` and ``laser_beams_per_cast``
  count what the demo really cast.

* ``ik_*``, ``elevator_searches_per_s``, ``camera_*``: the arm's IK solves per second
  (scalar and vectorised) and the camera's look times, from
  ``benchmarks/manipulation.py`` (which also times each skill).

Targets on one core: path query <= 5 ms, scan <= 0.5 ms, real-time factor >= 1000 (the
demo's, manipulation included), IK >= 50,000 solves/s vectorised or >= 20,000 scalar.
"""

from __future__ import annotations

import itertools
import json
import os
import statistics
import time
from collections.abc import Callable
from typing import Any

import numpy as np
from manipulation import ik_and_camera  # benchmarks/manipulation.py, next to this script

from homebot.body.result import NavResult
from homebot.nav.planner import GlobalPlanner
from homebot.session import DEMO_COMMAND, Episode, run_episode
from homebot.sim.body import KinematicBody
from homebot.sim.laser import mount_pose
from homebot.world.io import load_world


def _median_ms(fn: Callable[[], object], repeat: int) -> float:
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return statistics.median(times) * 1e3


def main() -> None:
    """Time path queries, laser scans and a navigation run; print JSON."""
    world = load_world("kejia_home")
    body = KinematicBody(world, np.random.default_rng(0))
    standoffs = {loc.name: body.standoff(loc.name) for loc in world.locations}
    planner = GlobalPlanner(body.costmap)
    planner.plan((0.0, 0.0), (0.1, 0.1))  # build the graph once, as the navigator does

    cold_times: list[float] = []
    starts = list(standoffs.values())
    for i, goal in enumerate(starts):
        planner._fields.clear()  # the first query to a goal: a full Dijkstra from it
        a = starts[i - 1]
        start = time.perf_counter()
        planner.plan((a.x, a.y), (goal.x, goal.y))
        cold_times.append(time.perf_counter() - start)
    query_times: list[float] = []
    found = 0
    for a, b in itertools.permutations(standoffs.values(), 2):
        start = time.perf_counter()
        path = planner.plan((a.x, a.y), (b.x, b.y))
        query_times.append(time.perf_counter() - start)
        found += path is not None
    nav_fn = _median_ms(
        lambda: planner.navigation_function(
            (2.5, 3.6), (standoffs["kitchen_table"].x, standoffs["kitchen_table"].y)
        ),
        10,
    )

    rng = np.random.default_rng(1)
    scan_times: list[float] = []
    for pose in standoffs.values():
        for _ in range(20):
            start = time.perf_counter()
            _ = body.laser.scan(pose, 0.0, rng, body.people_circles()).ranges
            scan_times.append(time.perf_counter() - start)
    body.pose = world.robot_pose
    lp = mount_pose(body.pose, body.spec.laser)
    beams = body._beams_that_matter(lp)
    nav_scan = _median_ms(
        lambda: body.laser.cast_from(
            lp.x,
            lp.y,
            lp.yaw,
            body.people_circles(),
            beams=beams,
            max_range=body.costmap.obstacle_range + 0.5,
        ),
        200,
    )

    legs = [
        ("study_corridor1", "study", "corridor1"),
        ("living_room_corridor1", "corridor1", "living_room"),
        ("living_room_kitchen", "living_room", "kitchen"),
    ]
    walls: list[float] = []
    cpus: list[float] = []
    results: list[NavResult] = []
    for _ in range(8):  # the first run warms the kernels up and is not counted
        run = KinematicBody(world, np.random.default_rng(2))
        start, cpu0 = time.perf_counter(), time.process_time()
        results = [run.move_in(d, a, b) for d, a, b in legs]
        results.append(run.go_to(run.standoff("kitchen_table")))
        walls.append(time.perf_counter() - start)
        cpus.append(time.process_time() - cpu0)
    wall = statistics.median(walls[1:])
    cpu = statistics.median(cpus[1:])
    sim = sum(r.duration for r in results)
    ticks = sum(max(1, len(r.trajectory) - 1) for r in results)

    demo = Episode(world=world, command=DEMO_COMMAND, backend="kinematic")
    run_episode(demo)  # warm-up: spaCy, clingo, kernels
    demo_walls: list[float] = []
    demo_cpus: list[float] = []
    exec_walls: list[float] = []
    planning: list[float] = []
    nav_cpus: list[float] = []
    drive_cpu = [0.0]
    go_to = KinematicBody.go_to

    def timed_go_to(self: KinematicBody, *args: Any, **kwargs: Any) -> NavResult:
        cpu0 = time.process_time()
        try:
            return go_to(self, *args, **kwargs)
        finally:
            drive_cpu[0] += time.process_time() - cpu0

    KinematicBody.go_to = timed_go_to  # type: ignore[method-assign]
    for _ in range(5):
        drive_cpu[0] = 0.0
        start, cpu0 = time.perf_counter(), time.process_time()
        result, backend = run_episode(demo)
        demo_walls.append(time.perf_counter() - start)
        demo_cpus.append(time.process_time() - cpu0)
        nav_cpus.append(drive_cpu[0])
        exec_walls.append(float(result.trace.metrics["wall_time"]))
        planning.append(float(result.trace.metrics["planning_time"]))
    KinematicBody.go_to = go_to  # type: ignore[method-assign]
    demo_sim = float(result.trace.metrics["sim_time"])
    laser = backend.body.laser  # type: ignore[attr-defined]

    out = {
        "path_query_ms": round(statistics.median(query_times) * 1e3, 3),
        "path_query_max_ms": round(max(query_times) * 1e3, 3),
        "path_query_cold_ms": round(statistics.median(cold_times) * 1e3, 3),
        "path_pairs": len(query_times),
        "path_found": found,
        "navigation_function_ms": round(nav_fn, 3),
        "scan_ms": round(statistics.median(scan_times) * 1e3, 3),
        "scan_beams": body.spec.laser.beams,
        "nav_scan_ms": round(nav_scan, 3),
        "nav_scan_beams": int(beams.shape[0]),
        "demo_status": result.status,
        "demo_sim_s": round(demo_sim, 2),
        "demo_cpu_s": round(statistics.median(demo_cpus), 4),
        "demo_wall_s": round(statistics.median(demo_walls), 4),
        "demo_rtf": round(demo_sim / statistics.median(demo_cpus), 1),
        "demo_rtf_wall": round(demo_sim / statistics.median(demo_walls), 1),
        "demo_rtf_best": round(demo_sim / min(demo_cpus), 1),
        "demo_executive_rtf_wall": round(demo_sim / statistics.median(exec_walls), 1),
        "demo_planning_s": round(statistics.median(planning), 4),
        "demo_nav_cpu_s": round(statistics.median(nav_cpus), 4),
        "demo_other_cpu_s": round(
            statistics.median(c - n for c, n in zip(demo_cpus, nav_cpus, strict=True)), 4
        ),
        "laser_casts_per_sim_s": round(laser.casts / demo_sim, 2),
        "laser_beams_per_cast": round(laser.beams_cast / max(1, laser.casts), 1),
        "rtf": round(sim / cpu, 1),
        "rtf_wall": round(sim / wall, 1),
        "rtf_best": round(sim / min(cpus[1:]), 1),
        "nav_sim_s": round(sim, 2),
        "nav_cpu_s": round(cpu, 4),
        "nav_wall_s": round(wall, 4),
        "nav_distance_m": round(sum(r.distance for r in results), 2),
        "nav_status": [str(r.status) for r in results],
        "tick_ms": round(cpu / ticks * 1e3, 4),
        "ticks": ticks,
        "load_average_1min": round(os.getloadavg()[0], 2),
        "cpus": os.cpu_count(),
    }
    out.update(ik_and_camera(world))
    out["targets"] = {
        "path_query_ms": 5.0,
        "scan_ms": 0.5,
        "rtf": 1000.0,
        "demo_rtf": 1000.0,
        "ik_vectorised_solves_per_s": 50_000,
        "ik_scalar_solves_per_s": 20_000,
    }
    print(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
