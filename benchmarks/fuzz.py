"""The fuzz harness at a larger scale than CI: every input kind, many cases, figures.

Runs the targets of ``tests/fuzz_targets.py`` (world YAML, facts, the map
editor's text format, map YAML with images, ``.hbd`` domains, commands) and
prints, per target, the cases run, accepted and rejected, the broken
promises by kind (traceback, hang over 10 s, accepted-then-crashed, bad
message), CPU seconds and the slowest case. Prints one JSON object at the
end; exits 1 when any case broke a promise.

Usage: python benchmarks/fuzz.py [--cases N] [--target NAME ...]
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from collections import Counter
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tests"))

from fuzz_targets import TARGETS, run_target  # noqa: E402


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--cases", type=int, default=10_000, help="cases per target")
    parser.add_argument("--target", action="append", choices=sorted(TARGETS))
    args = parser.parse_args()
    figures: dict[str, dict[str, object]] = {}
    broken = 0
    wall0 = time.perf_counter()
    for name in args.target or list(TARGETS):
        t0 = time.perf_counter()
        tally = run_target(name, args.cases)
        kinds = Counter(kind for kind, _detail, _seed in tally["crashes"])
        broken += len(tally["crashes"])
        figures[name] = {
            "cases": tally["cases"],
            "accepted": tally["accepted"],
            "rejected": tally["rejected"],
            "tracebacks": kinds["traceback"],
            "hangs": kinds["hang"],
            "accepted_then_crashed": kinds["accepted-then-crashed"],
            "bad_messages": kinds["bad message"],
            "cpu_s": round(tally["cpu_s"], 1),
            "wall_s": round(time.perf_counter() - t0, 1),
            "slowest_case_cpu_s": round(tally["max_case_s"], 2),
            "first_broken": [f"seed {s}: {d}" for _k, d, s in tally["crashes"][:3]],
        }
        f = figures[name]
        print(
            f"{name:8} {f['cases']:>7} cases  accepted {f['accepted']:>6}  rejected "
            f"{f['rejected']:>6}  broken {len(tally['crashes'])}  cpu {f['cpu_s']} s  "
            f"slowest {f['slowest_case_cpu_s']} s CPU",
            flush=True,
        )
    total = sum(int(f["cases"]) for f in figures.values())  # type: ignore[call-overload]
    print(json.dumps({"total_cases": total, "broken": broken,
                      "wall_s": round(time.perf_counter() - wall0, 1), "targets": figures},
                     indent=2))  # fmt: skip
    return 1 if broken else 0


if __name__ == "__main__":
    sys.exit(main())
