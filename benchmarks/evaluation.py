"""Evaluation benchmarks: smoke time, robustness, throughput and a planner comparison (JSON).

Usage (each mode prints one JSON document on stdout; progress bars on stderr)::

    python benchmarks/evaluation.py smoke [--workers 2]
    python benchmarks/evaluation.py robustness [--episodes 2000] [--workers 2] [--out DIR]
    python benchmarks/evaluation.py throughput [--episodes 400] [--kinematic-episodes 40]
    python benchmarks/evaluation.py compare --planners asp up [--episodes 100] [--out DIR]

* ``smoke``: wall time of ``bench("smoke")`` (the target is under a minute).
* ``robustness``: ``standard`` with every uncertainty on (level ``all``),
  enough seeds for ``--episodes`` episodes; counts crashes, hangs and
  episodes past their budgets (the target is zero of each).
* ``throughput``: episodes per hour of ``standard`` episodes with 1 and 2
  workers on the symbolic backend, and on the kinematic backend.
* ``compare``: the same ``standard`` scenarios (graded levels, spread over the suite) with each
  planner named, in one run: success, median planning time, plan length.
"""

from __future__ import annotations

import argparse
import json
import math
import platform
import sys
import time
from typing import Any

import numpy as np

from homebot.cpu_clock import wall_backstop
from homebot.eval.bench import bench, episodes_of
from homebot.eval.metrics import by_planner
from homebot.eval.runner import GRACE, run_local
from homebot.eval.suites import load_suite
from homebot.planning.planner import planner_names


def _machine() -> dict[str, Any]:
    import os

    return {"python": platform.python_version(), "cpus": os.cpu_count(), "shared": True}


def smoke(args: argparse.Namespace) -> dict[str, Any]:
    t0 = time.perf_counter()
    r = bench("smoke", workers=args.workers, progress=True)
    return {
        "mode": "smoke",
        "workers": args.workers,
        "episodes": len(r.rows),
        "wall_time_s": round(time.perf_counter() - t0, 2),
        "success_rate": r.summary["total"]["success_rate"],
        "statuses": r.summary["total"]["statuses"],
    }


def robustness(args: argparse.Namespace) -> dict[str, Any]:
    suite = load_suite("standard")
    seeds = math.ceil(args.episodes / len(suite.scenarios))
    r = bench(
        suite, workers=args.workers, level="all", seeds=seeds, limit=args.episodes,
        out=args.out, progress=True,
    )  # fmt: skip
    limits = {s.name: s.limits for s in suite.scenarios}
    over_sim = [row for row in r.rows if row.sim_time > limits[row.scenario].max_sim_time + 1e-6]
    # the guard counts CPU time; wall time decides only at the backstop (a stuck worker)
    over_wall = [
        row
        for row in r.rows
        if row.wall_time > wall_backstop(limits[row.scenario].cpu_time + GRACE)
    ]
    named = all(row.success or row.reason for row in r.rows)
    return {
        "mode": "robustness",
        "suite": "standard",
        "level": "all",
        "episodes": len(r.rows),
        "workers": args.workers,
        "wall_time_s": r.summary["wall_time"],
        "crashed": r.summary["total"]["crashed"],
        "hangs": r.summary["total"]["hangs"],
        "past_sim_budget": len(over_sim),
        "past_wall_backstop": len(over_wall),
        "every_failure_named": named,
        "max_wall_time_s": max(row.wall_time for row in r.rows),
        "max_sim_time_s": max(row.sim_time for row in r.rows),
        "success_rate": r.summary["total"]["success_rate"],
        "statuses": r.summary["total"]["statuses"],
    }


def _rate(eps: list[Any], workers: int) -> dict[str, Any]:
    t0 = time.perf_counter()
    rows = run_local(eps, workers)
    wall = time.perf_counter() - t0
    return {
        "workers": workers,
        "episodes": len(rows),
        "wall_time_s": round(wall, 2),
        "episodes_per_hour": round(len(rows) / wall * 3600.0),
        "crashed": sum(1 for r in rows if r.status == "crashed"),
        "successes": sum(1 for r in rows if r.success),
    }


def throughput(args: argparse.Namespace) -> dict[str, Any]:
    out: dict[str, Any] = {"mode": "throughput", "suite": "standard"}
    _, eps = episodes_of("standard")
    pick = sorted(np.random.default_rng(0).permutation(len(eps))[: args.episodes].tolist())
    sample = [eps[i] for i in pick]  # a fixed spread over homes and all four levels
    run_local(sample[:4], 1)  # warm up: language model, domain, homes
    sym = [_rate(sample, w) for w in (1, 2)]
    out["symbolic"] = sym
    out["symbolic_speedup_1_to_2"] = round(
        sym[1]["episodes_per_hour"] / sym[0]["episodes_per_hour"], 2
    )
    if args.kinematic_episodes > 0:
        _, keps = episodes_of("standard", backend="kinematic")
        ksample = [keps[i] for i in pick[: args.kinematic_episodes]]
        kin = [_rate(ksample, w) for w in (1, 2)]
        out["kinematic"] = kin
        out["kinematic_speedup_1_to_2"] = round(
            kin[1]["episodes_per_hour"] / kin[0]["episodes_per_hour"], 2
        )
    return out


def compare(args: argparse.Namespace) -> dict[str, Any]:
    missing = [p for p in args.planners if p not in planner_names()]
    if missing:
        return {"mode": "compare", "error": f"planners not registered: {missing}",
                "registered": planner_names()}  # fmt: skip
    suite = load_suite("standard")
    _, eps = episodes_of(suite, args.planners)
    pick = np.random.default_rng(0).permutation(len(suite.scenarios))[: args.episodes]
    names = {suite.scenarios[int(i)].name for i in pick}  # a fixed spread over homes and levels
    chosen = [e for e in eps if e.scenario.name in names]
    t0 = time.perf_counter()
    rows = run_local(chosen, args.workers)
    table = {
        p: {
            "episodes": s.episodes,
            "success_rate": s.success_rate,
            "median_planning_time_ms": round(1000 * s.median_planning_time, 1),
            "median_plan_length": s.median_plan_length,
            "mean_replans": s.mean_replans,
            "statuses": s.statuses,
        }
        for p, s in by_planner(rows).items()
    }
    if args.out:
        from homebot.eval.results import write_rows

        write_rows(rows, args.out)
    return {
        "mode": "compare",
        "levels": sorted({e.scenario.level for e in chosen}),
        "scenarios": len(names),
        "workers": args.workers,
        "wall_time_s": round(time.perf_counter() - t0, 1),
        "planners": table,
    }


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("mode", choices=["smoke", "robustness", "throughput", "compare"])
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--episodes", type=int, default=None)
    ap.add_argument("--kinematic-episodes", type=int, default=40)
    ap.add_argument("--planners", nargs="+", default=["asp", "up"])
    ap.add_argument("--out", default=None)
    args = ap.parse_args(argv)
    defaults = {"robustness": 2000, "throughput": 400, "compare": 100, "smoke": 0}
    if args.episodes is None:
        args.episodes = defaults[args.mode]
    fn = {"smoke": smoke, "robustness": robustness, "throughput": throughput, "compare": compare}
    result = fn[args.mode](args)
    result["machine"] = _machine()
    json.dump(result, sys.stdout, indent=2)
    sys.stdout.write("\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
