"""Machine-independent budgets: how much search the ``standard`` suite needs, and load checks.

Usage (prints one JSON document)::

    python benchmarks/budgets.py conflicts [--episodes 200] [--level high]
    python benchmarks/budgets.py load [--episodes 10]

* ``conflicts``: runs ``standard`` episodes in this process and records the
  clingo conflicts of every solved horizon (the unit of
  ``Limits.max_conflicts``): max, 99th percentile, median, and how far the
  default budget (``DEFAULT_MAX_CONFLICTS``) is above the hardest solve.
* ``load``: runs the same episodes alone and beside two busy processes (a
  CPU hog on each of two cores) and reports whether every row and trace is
  identical, with the CPU and wall time of each pass.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import time
from typing import Any

import numpy as np

import homebot.planning.clingo_planner as cp
from homebot.eval.bench import episodes_of
from homebot.eval.episode import run_scenario
from homebot.planning.planner import DEFAULT_MAX_CONFLICTS


def conflicts(n: int, level: str | None) -> dict[str, Any]:
    """Conflicts per solved horizon over the first ``n`` episodes (spread over the suite)."""
    seen: list[int] = []
    original = cp._solve_once

    def counting(ctl: Any, deadline: float | None) -> Any:
        out = original(ctl, deadline)
        seen.append(int(ctl.statistics["solving"]["solvers"]["conflicts"]))
        return out

    cp._solve_once = counting
    _, eps = episodes_of("standard", level=level)
    step = max(1, len(eps) // n)
    sample = eps[::step][:n]
    t0 = time.process_time()
    statuses: dict[str, int] = {}
    for e in sample:
        row, _ = run_scenario(e)
        statuses[row.status] = statuses.get(row.status, 0) + 1
    cpu = time.process_time() - t0
    cp._solve_once = original
    arr = np.array(seen or [0])
    return {
        "episodes": len(sample),
        "level": level or "suite levels",
        "solves": len(seen),
        "conflicts_max": int(arr.max()),
        "conflicts_p99": float(np.percentile(arr, 99)),
        "conflicts_median": float(np.median(arr)),
        "default_budget": DEFAULT_MAX_CONFLICTS,
        "budget_over_max": round(DEFAULT_MAX_CONFLICTS / max(1, int(arr.max())), 1),
        "statuses": statuses,
        "cpu_s": round(cpu, 2),
    }


def load(n: int) -> dict[str, Any]:
    """The first ``n`` episodes alone and beside a CPU hog on each of two cores."""
    _, eps = episodes_of("standard")
    sample = eps[:: max(1, len(eps) // n)][:n]

    def one_pass() -> tuple[list[Any], float, float]:
        t0, c0 = time.perf_counter(), time.process_time()
        out = []
        for e in sample:
            row, trace = run_scenario(e)
            out.append((row.comparable(), trace.comparable()))
        return out, time.perf_counter() - t0, time.process_time() - c0

    alone, wall_a, cpu_a = one_pass()
    hogs = [subprocess.Popen([sys.executable, "-c", "while True: pass"]) for _ in range(2)]
    try:
        busy, wall_b, cpu_b = one_pass()
    finally:
        for h in hogs:
            h.kill()
            h.wait()
    return {
        "episodes": len(sample),
        "identical": alone == busy,
        "alone": {"wall_s": round(wall_a, 2), "cpu_s": round(cpu_a, 2)},
        "beside_hog": {"wall_s": round(wall_b, 2), "cpu_s": round(cpu_b, 2)},
    }


def main() -> None:
    """Parse the mode and print its JSON."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="mode", required=True)
    c = sub.add_parser("conflicts")
    c.add_argument("--episodes", type=int, default=200)
    c.add_argument("--level", default=None)
    lo = sub.add_parser("load")
    lo.add_argument("--episodes", type=int, default=10)
    args = ap.parse_args()
    doc = conflicts(args.episodes, args.level) if args.mode == "conflicts" else load(args.episodes)
    json.dump(doc, sys.stdout, indent=2)
    sys.stdout.write("\n")


if __name__ == "__main__":
    main()
