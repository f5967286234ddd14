"""Planning latency of the clingo planner: the paper's plans and generated homes.

Prints one JSON object (times in milliseconds) and writes nothing else::

    python benchmarks/planning.py            # the figures in docs/benchmarks.md
    python benchmarks/planning.py --quick    # fewer repetitions, smaller homes

* ``table3`` / ``table4``: the paper's Table 3 and Table 4 plans from the
  demo's beliefs (``map_and_people``), in process, median of ``--repeat``
  calls after one warm-up call.
* ``homes``: ``generate_home(rooms, objects, seed)`` with omniscient beliefs
  (every object known, so the planner's pruning meets all of them) and one
  or two hypothetical beers assumed on the placement furniture farthest
  from the robot (two different rooms for two), each to be handed to the
  speaker. Median of ``--home-repeat`` calls.
* ``homes_unpruned``: the largest home's goals again without the room
  pruning (``prune_rooms=False``, the search over every room), median of 3.
* ``cpu_median_ms`` is the process CPU time (the solver runs in this
  thread): on a shared machine it moves less than the wall time.
* ``first_ms`` is the first call on a problem: the route tables and the
  replay's model are cached per problem facts, so later calls skip them.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import sys
import time
from collections import deque
from collections.abc import Callable

import clingo

from homebot.eval.homes import generate_home
from homebot.knowledge.observations import RobotAt
from homebot.knowledge.policies import make_beliefs
from homebot.planning.atoms import Atom
from homebot.planning.clingo_planner import ClingoPlanner
from homebot.planning.domain import load_domain
from homebot.planning.lang.ast import Domain
from homebot.planning.plan import Plan
from homebot.planning.problem import Problem
from homebot.world.io import load_world
from homebot.world.model import World

SIZES = ((7, 20), (15, 100), (30, 400), (50, 1000))
QUICK_SIZES = ((7, 20), (20, 200))
GOAL = Atom("isHeld", ("o_a3_1", "jamie"))


def _time(planner: ClingoPlanner, domain: Domain, problem: Problem, n: int) -> dict[str, object]:
    t0 = time.perf_counter()
    first = planner.plan(domain, problem)
    first_ms = (time.perf_counter() - t0) * 1000.0
    if not isinstance(first, Plan):
        return {"error": first.message}
    times: list[float] = []
    cpu: list[float] = []
    for _ in range(n):
        t, c = time.perf_counter(), time.process_time()
        planner.plan(domain, problem)
        times.append((time.perf_counter() - t) * 1000.0)
        cpu.append((time.process_time() - c) * 1000.0)
    return {
        "median_ms": round(statistics.median(times), 2),
        "cpu_median_ms": round(statistics.median(cpu), 2),
        "min_ms": round(min(times), 2),
        "max_ms": round(max(times), 2),
        "first_ms": round(first_ms, 2),
        "n": n,
        "steps": len(first.steps),
    }


def _room_distances(world: World) -> dict[str, int]:
    adj: dict[str, list[str]] = {}
    for d in world.doors:
        a, b = d.rooms
        adj.setdefault(a, []).append(b)
        adj.setdefault(b, []).append(a)
    dist = {world.robot_room: 0}
    queue = deque([world.robot_room])
    while queue:
        cur = queue.popleft()
        for nxt in adj.get(cur, ()):
            if nxt not in dist:
                dist[nxt] = dist[cur] + 1
                queue.append(nxt)
    return dist


def home_problem(rooms: int, objects: int, n_goals: int, seed: int = 1) -> Problem:
    """The benchmark problem on a generated home: ``n_goals`` far beers to the speaker."""
    world = generate_home(rooms, objects, seed)
    dist = _room_distances(world)
    far = sorted(
        (loc for loc in world.locations if loc.placement),
        key=lambda loc: (-dist.get(loc.room, -1), loc.name),
    )
    chosen: list[str] = []
    used_rooms: set[str] = set()
    for loc in far:
        if loc.room not in used_rooms:
            chosen.append(loc.name)
            used_rooms.add(loc.room)
        if len(chosen) == n_goals:
            break
    beliefs = make_beliefs(world, "omniscient")
    goal = []
    for i, loc_name in enumerate(chosen):
        beliefs = beliefs.assume(f"h_beer{i + 1}", "beer", loc_name)
        goal.append(Atom("isHeld", (f"h_beer{i + 1}", world.speaker)))
    return beliefs.problem(goal)


def main(argv: list[str] | None = None) -> int:
    """Run the benchmark and print its JSON figures."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=21, help="calls per paper plan (median)")
    ap.add_argument("--home-repeat", type=int, default=7, help="calls per generated home")
    ap.add_argument("--quick", action="store_true", help="fewer calls, small homes only")
    args = ap.parse_args(argv)
    repeat, home_repeat = (5, 3) if args.quick else (args.repeat, args.home_repeat)
    domain = load_domain("kejia")
    world = load_world("kejia_home")
    planner = ClingoPlanner()
    base = make_beliefs(world, "map_and_people")
    t3 = base.assume("o_a3_1", "beer", "kitchen_table").problem([GOAL])
    t4 = (
        base.observe(RobotAt(5.0, "kitchen", "kitchen_table"))
        .assume("o_a3_1", "beer", "cupboard")
        .problem([GOAL])
    )
    out: dict[str, object] = {
        "cpu_count": os.cpu_count(),
        "python": platform.python_version(),
        "clingo": clingo.__version__,
        "table3": _time(planner, domain, t3, repeat),
        "table4": _time(planner, domain, t4, repeat),
        "table3_plain": _time(ClingoPlanner(compress_routes=False), domain, t3, repeat),
    }
    homes: list[dict[str, object]] = []
    for rooms, objects in QUICK_SIZES if args.quick else SIZES:
        for n_goals in (1, 2):
            problem = home_problem(rooms, objects, n_goals)
            row: dict[str, object] = {"rooms": rooms, "objects": objects, "goals": n_goals}
            row.update(_time(planner, domain, problem, home_repeat))
            homes.append(row)
    out["homes"] = homes
    rooms, objects = (QUICK_SIZES if args.quick else SIZES)[-1]
    unpruned = ClingoPlanner(prune_rooms=False)
    out["homes_unpruned"] = [
        {
            "rooms": rooms,
            "objects": objects,
            "goals": n_goals,
            **_time(
                unpruned, domain, home_problem(rooms, objects, n_goals), 1 if args.quick else 3
            ),
        }
        for n_goals in (1, 2)
    ]
    out["targets"] = _targets(out)
    print(json.dumps(out, indent=1))
    return 0


def _targets(out: dict[str, object]) -> dict[str, object]:
    """The issue's targets: Table 3 ≤ 20 ms; 50 rooms one object ≤ 0.5 s, two ≤ 1 s.

    Each on the wall-time median and, as ``..._cpu``, on the CPU-time median
    (what a shared machine disturbs least).
    """

    def median(pick: Callable[[dict[str, object]], bool], key: str) -> float | None:
        for row in out["homes"]:  # type: ignore[attr-defined]
            if pick(row):
                value = row.get(key)
                return float(value) if value is not None else None
        return None

    t3 = out["table3"]
    assert isinstance(t3, dict)
    flags: dict[str, object] = {}
    for key, suffix in (("median_ms", ""), ("cpu_median_ms", "_cpu")):
        one = median(lambda r: r["rooms"] == 50 and r["goals"] == 1, key)
        two = median(lambda r: r["rooms"] == 50 and r["goals"] == 2, key)
        flags[f"table3_le_20ms{suffix}"] = t3.get(key, 1e9) <= 20.0
        flags[f"rooms50_one_object_le_500ms{suffix}"] = None if one is None else one <= 500.0
        flags[f"rooms50_two_objects_le_1000ms{suffix}"] = None if two is None else two <= 1000.0
    return flags


if __name__ == "__main__":
    sys.exit(main())
