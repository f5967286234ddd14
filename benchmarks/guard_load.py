"""Does machine load change a verdict? The hang guard beside a CPU hog (issue 12b).

Runs the first ``--episodes`` rows of ``smoke`` in this process, each first
with a generous guard to measure its CPU need, then with a *tight* guard of
``--factor`` times that need, once on the machine as it is and once beside
``--hogs`` busy processes. With a guard that counts CPU time (this code)
the tight rows are the same alone and beside the hog; with the old
wall-clock guard, load turns rows into ``hang``. The script runs on both:
it sets the guard through whichever field the code has (``cpu_time``, or
the old ``wall_time``), so the old code can be measured side by side::

    python benchmarks/guard_load.py                     # this code
    git archive ca66a10 | tar -x -C /tmp/old && \\
      PYTHONPATH=/tmp/old/src python benchmarks/guard_load.py   # before 12b

It prints one JSON object: the episodes, how many rows were ``hang`` alone
and beside the hog, and how many rows (without measured time fields) were
identical. No figure here is a timing target.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import subprocess
import sys
import time
from typing import Any

from homebot.eval.bench import episodes_of
from homebot.eval.episode import EpisodeSpec, run_scenario


def _guard_field(spec: EpisodeSpec) -> str:
    names = {f.name for f in dataclasses.fields(spec.scenario.limits)}
    return "cpu_time" if "cpu_time" in names else "wall_time"


def _guarded(spec: EpisodeSpec, seconds: float) -> EpisodeSpec:
    limits = dataclasses.replace(spec.scenario.limits, **{_guard_field(spec): seconds})
    return dataclasses.replace(spec, scenario=dataclasses.replace(spec.scenario, limits=limits))


def _rows(eps: list[EpisodeSpec]) -> list[dict[str, Any]]:
    return [run_scenario(e)[0].comparable() for e in eps]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--episodes", type=int, default=12)
    ap.add_argument("--factor", type=float, default=3.0, help="tight guard = factor x CPU need")
    ap.add_argument("--hogs", type=int, default=4, help="busy processes beside the second run")
    args = ap.parse_args()
    _, eps = episodes_of("smoke", limit=args.episodes)
    run_scenario(eps[0])  # warm the process (language model, domain): no episode's work
    need: list[float] = []
    for e in eps:
        t0 = time.thread_time()
        run_scenario(_guarded(e, 600.0))
        need.append(time.thread_time() - t0)
    tight = [_guarded(e, max(0.02, args.factor * n)) for e, n in zip(eps, need, strict=True)]
    alone = _rows(tight)
    hogs = [subprocess.Popen([sys.executable, "-c", "while True: pass"]) for _ in range(args.hogs)]
    try:
        time.sleep(0.3)
        w0, c0 = time.perf_counter(), time.process_time()
        busy = _rows(tight)
        wall, cpu = time.perf_counter() - w0, time.process_time() - c0
    finally:
        for h in hogs:
            h.kill()
            h.wait()
    print(
        json.dumps(
            {
                "guard": _guard_field(eps[0]),
                "episodes": len(eps),
                "factor": args.factor,
                "hogs": args.hogs,
                "cpu_need_s": round(sum(need), 3),
                "hang_alone": sum(r["status"] == "hang" for r in alone),
                "hang_beside_hog": sum(r["status"] == "hang" for r in busy),
                "identical_rows": sum(a == b for a, b in zip(alone, busy, strict=True)),
                "beside_hog_wall_s": round(wall, 2),
                "beside_hog_cpu_s": round(cpu, 2),
            },
            indent=1,
        )
    )


if __name__ == "__main__":
    main()
