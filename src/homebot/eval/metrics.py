"""Summaries of result rows: success rates, planning times, plan lengths, replans, failures.

Pure functions over :class:`~homebot.eval.episode.Row` values, used by the
report, the benchmarks and the summary file of a batch.
"""

from __future__ import annotations

import statistics
from collections import Counter
from collections.abc import Callable, Iterable, Sequence
from dataclasses import asdict, dataclass
from typing import Any

from homebot.eval.episode import Row

__all__ = ["Summary", "summarise", "group", "by_planner", "by_level", "FAILURE_STATUSES"]

FAILURE_STATUSES = ("crashed", "hang", "stalled")
"""Statuses that mean the harness, not the robot, failed (the robustness run wants none).

``stalled`` is an infrastructure failure (a worker stuck past the wall-clock
backstop without using CPU, :mod:`homebot.eval.watchdog`), not a verdict."""


@dataclass(frozen=True)
class Summary:
    """Figures of a group of episodes."""

    episodes: int
    successes: int
    success_rate: float
    median_planning_time: float
    median_plan_length: float
    mean_replans: float
    median_sim_time: float
    median_wall_time: float
    crashed: int
    hangs: int
    statuses: dict[str, int]

    def as_dict(self) -> dict[str, Any]:
        """A JSON-able dict."""
        return asdict(self)


def _median(xs: Sequence[float]) -> float:
    return float(statistics.median(xs)) if xs else 0.0


def summarise(rows: Iterable[Row]) -> Summary:
    """The figures of ``rows`` (medians over episodes that planned at least once)."""
    rs = list(rows)
    n = len(rs)
    ok = sum(1 for r in rs if r.success)
    planned = [r for r in rs if r.plans > 0]
    return Summary(
        episodes=n,
        successes=ok,
        success_rate=round(ok / n, 4) if n else 0.0,
        median_planning_time=round(_median([r.planning_time / r.plans for r in planned]), 6),
        median_plan_length=_median([r.plan_length for r in planned]),
        mean_replans=round(statistics.fmean([r.replans for r in rs]), 3) if rs else 0.0,
        median_sim_time=round(_median([r.sim_time for r in rs]), 3),
        median_wall_time=round(_median([r.wall_time for r in rs]), 6),
        crashed=sum(1 for r in rs if r.status == "crashed"),
        hangs=sum(1 for r in rs if r.status == "hang"),
        statuses=dict(sorted(Counter(r.status for r in rs).items())),
    )


def group(rows: Iterable[Row], key: Callable[[Row], str]) -> dict[str, list[Row]]:
    """Rows grouped by ``key``, groups in sorted order."""
    out: dict[str, list[Row]] = {}
    for r in rows:
        out.setdefault(key(r), []).append(r)
    return dict(sorted(out.items()))


def by_planner(rows: Iterable[Row]) -> dict[str, Summary]:
    """One summary per planner."""
    return {k: summarise(v) for k, v in group(rows, lambda r: r.planner).items()}


def by_level(rows: Iterable[Row]) -> dict[tuple[str, str], Summary]:
    """One summary per (planner, uncertainty level)."""
    out: dict[tuple[str, str], Summary] = {}
    for p, prow in group(rows, lambda r: r.planner).items():
        for lv, lrow in group(prow, lambda r: r.level).items():
            out[(p, lv)] = summarise(lrow)
    return out
