"""Compare two planners on a suite: the same episodes, side by side.

python examples/compare_planners.py smoke asp fd
"""

from __future__ import annotations

import sys

import homebot


def main(suite: str = "smoke", *planners: str, limit: int | None = 6) -> dict[str, float]:
    planners = planners or ("asp", "fd")
    res = homebot.bench(suite, planners=list(planners), limit=limit)
    rates: dict[str, float] = {}
    print(f"{'planner':<8} {'episodes':>8} {'success':>8} {'median planning ms':>19}")
    for name, s in res.summary["by_planner"].items():
        rates[name] = s["success_rate"]
        print(
            f"{name:<8} {s['episodes']:>8} {s['success_rate']:>8.2f} "
            f"{1000 * s['median_planning_time']:>19.1f}"
        )
    return rates


if __name__ == "__main__":
    args = sys.argv[1:]
    main(*(args or ["smoke"]), limit=None)
