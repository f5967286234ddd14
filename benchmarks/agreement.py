"""Outcome agreement between the symbolic and the kinematic backend.

Run: ``PYTHONPATH=src python benchmarks/agreement.py`` (default: every episode
of ``smoke`` plus the first 300 of ``standard``, uncertainty level ``none``)
or ``... agreement.py SUITE[:N] ... [--level L] [--workers W] [--json FILE]``;
``--level ''`` keeps each scenario's own uncertainty level, and the figures are
then also given per level (``by_level``: episodes, symbolic and kinematic successes).

Every episode runs on both backends with the same seed. An episode *agrees*
when both end with the same success (both succeed, or both fail). Each
disagreement is printed with both reasons and with what ``world check``
(:func:`homebot.world.check.check_world`, physical feasibility included)
reports for that episode's world, so a failure the body cannot help (the
world makes the task physically impossible) is told apart from a bug.
The figures are printed as one JSON object at the end.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from dataclasses import replace

from homebot.eval.bench import episodes_of
from homebot.eval.episode import EpisodeSpec, Row
from homebot.eval.runner import run_local
from homebot.eval.scenario import world_of
from homebot.sim.feasible import check_all

DEFAULT = ("smoke", "standard:300")


def _episodes(item: str, level: str | None) -> list[EpisodeSpec]:
    name, _, n = item.partition(":")
    _, eps = episodes_of(name, level=level, limit=int(n) if n else None)
    return eps


def _on(eps: list[EpisodeSpec], backend: str) -> list[EpisodeSpec]:
    return [replace(e, scenario=replace(e.scenario, backend=backend)) for e in eps]


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("suites", nargs="*", default=list(DEFAULT), help="SUITE or SUITE:N (first N)")
    ap.add_argument("--level", default="none", help="uncertainty level ('' keeps the suite's)")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--json", default="", help="also write the figures and rows here")
    a = ap.parse_args(argv)
    level = a.level or None
    per: dict[str, dict[str, object]] = {}
    disagreements: list[dict[str, object]] = []
    total = agree = 0
    t0 = time.process_time()
    w0 = time.perf_counter()
    for item in a.suites:
        eps = _episodes(item, level)
        sym = run_local(_on(eps, "symbolic"), a.workers)
        kin = run_local(_on(eps, "kinematic"), a.workers)
        key = {(r.scenario, r.planner, r.seed): r for r in kin}
        n_agree = 0
        for s in sym:
            k: Row = key[(s.scenario, s.planner, s.seed)]
            if s.success == k.success:
                n_agree += 1
                continue
            spec = next(e for e in eps if e.scenario.name == s.scenario)
            problems = [f"{p.severity}: {p}" for p in check_all(world_of(spec.scenario))]
            disagreements.append(
                {
                    "suite": item,
                    "scenario": s.scenario,
                    "seed": s.seed,
                    "world": s.world,
                    "symbolic": f"{s.status}: {s.reason}",
                    "kinematic": f"{k.status}: {k.reason}",
                    "world_check": problems,
                }
            )
        total += len(sym)
        agree += n_agree
        levels = {e.scenario.name: e.scenario.level for e in eps}
        by_level: dict[str, dict[str, int]] = {}
        for s in sym:
            k = key[(s.scenario, s.planner, s.seed)]
            row = by_level.setdefault(
                levels.get(s.scenario, "?"), {"episodes": 0, "sym": 0, "kin": 0}
            )
            row["episodes"] += 1
            row["sym"] += int(s.success)
            row["kin"] += int(k.success)
        per[item] = {
            "episodes": len(sym),
            "agree": n_agree,
            "symbolic_success": sum(r.success for r in sym),
            "kinematic_success": sum(r.success for r in kin),
            "by_level": by_level,
        }
        print(f"{item}: {json.dumps(per[item])}", file=sys.stderr, flush=True)
    for d in disagreements:
        print(f"DISAGREE {d['suite']} {d['scenario']} seed {d['seed']} ({d['world']})")
        print(f"  symbolic : {d['symbolic']}")
        print(f"  kinematic: {d['kinematic']}")
        for p in d["world_check"] or ["(world check reports nothing)"]:
            print(f"  world check: {p}")
    explained = sum(1 for d in disagreements if d["world_check"])
    figures = {
        "level": level,
        "episodes": total,
        "agree": agree,
        "agreement": round(agree / total, 4) if total else None,
        "disagreements": len(disagreements),
        "explained_by_world_check": explained,
        "per_suite": per,
        "cpu_s": round(time.process_time() - t0, 1),
        "wall_s": round(time.perf_counter() - w0, 1),
    }
    print(json.dumps(figures, indent=1))
    if a.json:
        from homebot.fileio import atomic_write_text

        atomic_write_text(a.json, json.dumps({**figures, "rows": disagreements}, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
