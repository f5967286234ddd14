"""Machine-independent budgets: how much search the bundled suites need, and load checks.

Usage (prints one JSON document)::

    python benchmarks/budgets.py conflicts [--suite smoke --suite standard] [--out DIR]
    python benchmarks/budgets.py load [--episodes 10]

* ``conflicts``: runs every episode of each suite in this process (the
  bench itself, ``bench(suite, workers=1)``; with ``--out DIR`` it writes
  the bench folder ``DIR/<suite>``, the same folder ``homebot bench SUITE
  --workers 1 --out DIR/<suite>`` writes, and ``--resume`` finishes one)
  and records the clingo conflicts of every solve (the unit of
  ``Limits.max_conflicts``, a budget per solve). For every ASP planning call
  that found a plan, the conflicts of its hardest solve are what that plan
  *needs*: the largest of them over the suite, beside the default budget
  (``DEFAULT_MAX_CONFLICTS``), says how far the default is from deciding a
  verdict. Calls the budget ended (``NoPlan(search_limit)``) are listed by
  row: each is a verdict the default decided.
* ``load``: runs a spread of ``standard`` episodes alone and beside two busy
  processes (a CPU hog on each of two cores) and reports whether every row
  and trace is identical, with the CPU and wall time of each pass.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

import homebot.eval.episode as episode_mod
import homebot.planning.clingo_planner as cp
from homebot.eval.bench import bench, episodes_of
from homebot.eval.episode import run_scenario
from homebot.planning.plan import NoPlan, NoPlanReason, Plan
from homebot.planning.planner import DEFAULT_MAX_CONFLICTS


class _Meter:
    """Conflicts of every solve, grouped by planning call and episode (patches clingo_planner)."""

    def __init__(self) -> None:
        self.episode = ""
        self.solves: list[int] = []  # of the running planning call
        self.found: list[tuple[int, str]] = []  # (hardest solve of a call with a plan, row id)
        self.all_solves: list[int] = []
        self.stopped: list[str] = []  # row ids of calls ended by the conflict budget
        self.calls = 0

    def install(self) -> None:
        solve_once, plan, run = cp._solve_once, cp.ClingoPlanner.plan, episode_mod.run_scenario
        meter = self

        def counting(ctl: Any, deadline: float | None, *rest: Any) -> Any:
            out = solve_once(ctl, deadline, *rest)  # the same arguments, whatever they are
            n = int(ctl.statistics["solving"]["solvers"]["conflicts"])
            meter.solves.append(n)
            meter.all_solves.append(n)
            return out

        def planning(self: Any, domain: Any, problem: Any, limits: Any = None) -> Any:
            meter.solves = []
            result = plan(self, domain, problem, limits)
            meter.calls += 1
            if isinstance(result, Plan):
                meter.found.append((max(meter.solves, default=0), meter.episode))
            elif isinstance(result, NoPlan) and result.reason is NoPlanReason.SEARCH_LIMIT:
                meter.stopped.append(meter.episode)
            return result

        def episode(spec: Any) -> Any:
            meter.episode = spec.id
            return run(spec)

        cp._solve_once = counting
        cp.ClingoPlanner.plan = planning  # type: ignore[method-assign]
        episode_mod.run_scenario = episode


def conflicts(suites: list[str], out: str | None, resume: bool) -> dict[str, Any]:
    """Every episode of ``suites`` in this process, with the conflicts each plan needed."""
    doc: dict[str, Any] = {"default_budget": DEFAULT_MAX_CONFLICTS, "suites": {}}
    for suite in suites:
        meter = _Meter()
        meter.install()
        t0, c0 = time.perf_counter(), time.process_time()
        folder = None if out is None else Path(out) / suite
        result = bench(suite, workers=1, out=folder, resume=resume, progress=True)
        statuses: dict[str, int] = {}
        for row in result.rows:
            statuses[row.status] = statuses.get(row.status, 0) + 1
        needed = np.array([n for n, _ in meter.found] or [0])
        hardest = max(meter.found, default=(0, ""))
        doc["suites"][suite] = {
            "episodes": len(result.rows),
            "statuses": statuses,
            "asp_calls": meter.calls,
            "calls_with_a_plan": len(meter.found),
            "solves": len(meter.all_solves),
            "plan_needs_conflicts_max": int(needed.max()),
            "plan_needs_conflicts_p99": float(np.percentile(needed, 99)),
            "plan_needs_conflicts_median": float(np.median(needed)),
            "hardest_plan_row": hardest[1],
            "any_solve_conflicts_max": max(meter.all_solves, default=0),
            "budget_over_hardest_plan": round(DEFAULT_MAX_CONFLICTS / max(1, hardest[0]), 1),
            "calls_stopped_by_the_budget": len(meter.stopped),
            "rows_stopped_by_the_budget": sorted(set(meter.stopped)),
            "folder": None if folder is None else str(folder),
            "cpu_s": round(time.process_time() - c0, 1),
            "wall_s": round(time.perf_counter() - t0, 1),
        }
        cp._solve_once, cp.ClingoPlanner.plan = _ORIGINAL[0], _ORIGINAL[1]  # type: ignore[method-assign]
        episode_mod.run_scenario = _ORIGINAL[2]
    return doc


_ORIGINAL = (cp._solve_once, cp.ClingoPlanner.plan, episode_mod.run_scenario)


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
    c.add_argument("--suite", action="append", default=None, help="smoke, standard or a file")
    c.add_argument("--out", default=None, help="write the bench folders DIR/<suite>")
    c.add_argument("--resume", action="store_true", help="finish the folders in --out")
    lo = sub.add_parser("load")
    lo.add_argument("--episodes", type=int, default=10)
    args = ap.parse_args()
    if args.mode == "conflicts":
        doc = conflicts(args.suite or ["smoke", "standard"], args.out, args.resume)
    else:
        doc = load(args.episodes)
    json.dump(doc, sys.stdout, indent=2)
    sys.stdout.write("\n")


if __name__ == "__main__":
    main()
