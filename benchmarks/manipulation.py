"""Measure arm IK and camera perception speed; prints one JSON object.

Run: ``python benchmarks/manipulation.py``. Figures: IK solves per second
(scalar :func:`arm_reach` and vectorised :func:`arm_reach_many`, over random
targets in front of the robot, about 60 % reachable), elevator searches per
second, and the median wall time of one camera observation and one location
search on kejia_home from a standoff pose in front of the kitchen table.

Manipulation in the kinematic backend: the wall time of one ``plan_reach``
(base shift × elevator × four arm poses, vectorised), of ``findObj``,
``pickup`` and ``putdown`` run through the backend at each placement surface
(sim seconds per action too), and the real-time factor of the paper's demo
(``Bring a beer from the kitchen for me``) on the kinematic backend with
manipulation: sim time over the executive's wall time (medians of a few runs;
the episode's parse and set-up are reported apart).
"""

from __future__ import annotations

import json
import math
import statistics
import time
from collections.abc import Callable

import numpy as np

from homebot.planning.plan import GroundAction
from homebot.robot.arm import arm_reach
from homebot.robot.arm_batch import arm_reach_many, reach_with_elevator
from homebot.session import Episode, run_episode
from homebot.sim.backend import ActionContext
from homebot.sim.camera import look_at, observe, search_location, surface_point
from homebot.sim.kinematic import KinematicBackend
from homebot.skills.reach import plan_reach
from homebot.world.io import load_world
from homebot.world.model import Pose, World


def _median_ms(fn: Callable[[], object], repeat: int) -> float:
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return statistics.median(times) * 1e3


def main() -> None:
    """Time the IK (scalar, vectorised, elevator search), the camera and the skills; print JSON."""
    world = load_world("kejia_home")
    out = ik_and_camera(world)
    out.update(_manipulation(world))
    print(json.dumps(out, indent=2))


def ik_and_camera(world: World) -> dict[str, object]:
    """IK solves per second (scalar, vectorised, elevator search) and camera look times."""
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
    return out


def _manipulation(world: World) -> dict[str, object]:
    """Skill wall and sim times per action, and the demo's real-time factor."""
    from dataclasses import replace

    ctx = ActionContext()
    reach_ms = _median_ms(
        lambda: plan_reach(Pose(0.0, 0.0, 0.0), (0.8, 0.1, 0.8), elevator=0.7, shifts=(-0.3, 0.3)),
        50,
    )
    walls: dict[str, list[float]] = {"findObj": [], "pickup": [], "putdown": []}
    sims: dict[str, list[float]] = {"findObj": [], "pickup": [], "putdown": []}
    for o in world.objects:
        loc = world.location(o.location)
        pose = KinematicBackend(world, seed=0).body.standoff(loc.name)
        b = KinematicBackend(replace(world, robot_pose=pose, robot_room=loc.room), seed=0)
        b.execute(GroundAction.parse(f"moveTo({loc.name},{loc.room})"), ctx)
        for name in ("findObj", "pickup", "putdown"):
            args = f"{o.name},{loc.name}" + ("" if name == "findObj" else ",gripper")
            start = time.perf_counter()
            res = b.execute(GroundAction.parse(f"{name}({args})"), ctx)
            wall = time.perf_counter() - start
            if not res.ok:
                break
            walls[name].append(wall)
            sims[name].append(res.duration)
    rtf, sim, ex_wall, ep_wall = [], 0.0, [], []
    for _ in range(3):
        start = time.perf_counter()
        result, _b = run_episode(
            Episode(world, "Bring a beer from the kitchen for me", backend="kinematic", seed=0)
        )
        ep_wall.append(time.perf_counter() - start)
        m = result.trace.metrics
        sim = float(m["sim_time"])
        ex_wall.append(float(m["wall_time"]))
        rtf.append(sim / float(m["wall_time"]))
    # the demo's executed actions replayed on a fresh backend, timed by kind
    executed = [str(e.data["action"]) for e in result.trace.events if e.kind == "action_end"]
    replay = KinematicBackend(world, seed=0)
    bound = ActionContext({"o_a3_1": "beer1"}, {"o_a3_1": "beer"})
    by_kind: dict[str, list[float]] = {}
    for text in executed:
        step = GroundAction.parse(text)
        start = time.perf_counter()
        res = replay.execute(step, bound)
        kind = "navigation" if step.name in ("moveIn", "moveTo") else "manipulation_and_looking"
        acc = by_kind.setdefault(kind, [0.0, 0.0])
        acc[0] += time.perf_counter() - start
        acc[1] += res.duration
    out: dict[str, object] = {"plan_reach_median_ms": round(reach_ms, 3)}
    for kind, (wall, simt) in by_kind.items():
        out[f"demo_{kind}_wall_s"] = round(wall, 4)
        out[f"demo_{kind}_sim_s"] = round(simt, 2)
        out[f"demo_{kind}_real_time_factor"] = round(simt / wall, 1)
    for name in walls:
        out[f"{name}_median_ms"] = round(statistics.median(walls[name]) * 1e3, 2)
        out[f"{name}_median_sim_s"] = round(statistics.median(sims[name]), 2)
        out[f"{name}_actions_timed"] = len(walls[name])
    out.update(
        {
            "demo_kinematic_sim_s": round(sim, 2),
            "demo_kinematic_executive_wall_s": round(statistics.median(ex_wall), 3),
            "demo_kinematic_episode_wall_s": round(statistics.median(ep_wall), 3),
            "demo_kinematic_real_time_factor": round(statistics.median(rtf), 1),
            "demo_real_time_factor_target": 1000,
        }
    )
    return out


if __name__ == "__main__":
    main()
