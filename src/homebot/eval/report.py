"""``report``: a Markdown report with PNG plots from a results folder.

The library behind ``homebot report DIR``. It reads ``DIR/results.csv`` and
writes ``DIR/report.md`` with tables (per planner, per planner and
uncertainty level, failure reasons) and four plots: success rate per
planner, success rate per uncertainty level, planning-time distributions
and replans. Every file is written atomically; matplotlib runs headless.
"""

from __future__ import annotations

import io
import os
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from homebot.eval.episode import Row
from homebot.eval.metrics import by_level, by_planner, group, summarise
from homebot.eval.reasons import group_reasons
from homebot.eval.results import read_rows
from homebot.fileio import atomic_write_bytes
from homebot.world.io import atomic_write_text

__all__ = ["report", "REPORT_FILE", "render_markdown"]

REPORT_FILE = "report.md"
_LEVEL_ORDER = ("none", "low", "medium", "high", "all")


def _levels(rows: Sequence[Row]) -> list[str]:
    seen = {r.level for r in rows}
    return [lv for lv in _LEVEL_ORDER if lv in seen] + sorted(seen - set(_LEVEL_ORDER))


def _save(fig: Any, path: Path) -> None:
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=100, bbox_inches="tight")
    atomic_write_bytes(path, buf.getvalue())


def _plot(folder: Path, name: str, draw: Callable[[Any], None]) -> str:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.4, 3.6))
    try:
        draw(ax)
        _save(fig, folder / name)
    finally:
        plt.close(fig)
    return name


def _plots(rows: Sequence[Row], folder: Path) -> list[tuple[str, str]]:
    planners = sorted({r.planner for r in rows})
    levels = _levels(rows)
    per_p = by_planner(rows)
    per_l = by_level(rows)

    def success(ax: Any) -> None:
        ax.bar(planners, [per_p[p].success_rate for p in planners], color="tab:green")
        ax.set_ylim(0, 1)
        ax.set_ylabel("success rate")
        ax.set_title("Success rate per planner")

    def success_level(ax: Any) -> None:
        width = 0.8 / max(1, len(planners))
        for k, p in enumerate(planners):
            xs = [i + k * width for i in range(len(levels))]
            ys = [per_l[(p, lv)].success_rate if (p, lv) in per_l else 0.0 for lv in levels]
            ax.bar(xs, ys, width=width, label=p)
        ax.set_xticks([i + width * (len(planners) - 1) / 2 for i in range(len(levels))], levels)
        ax.set_ylim(0, 1)
        ax.set_xlabel("uncertainty level")
        ax.set_ylabel("success rate")
        ax.set_title("Success rate per uncertainty level")
        ax.legend()

    def planning(ax: Any) -> None:
        data = [
            [1000.0 * r.planning_time / r.plans for r in rows if r.planner == p and r.plans]
            or [0.0]
            for p in planners
        ]
        ax.boxplot(data, showfliers=True)
        ax.set_xticks(range(1, len(planners) + 1), planners)
        ax.set_yscale("log")
        ax.set_ylabel("ms per planning call")
        ax.set_title("Planning time")

    def replans(ax: Any) -> None:
        top = max([r.replans for r in rows], default=0)
        bins = list(range(0, top + 2))
        for p in planners:
            ax.hist([r.replans for r in rows if r.planner == p], bins=bins, alpha=0.6, label=p)
        ax.set_xlabel("replans per episode")
        ax.set_ylabel("episodes")
        ax.set_title("Replans")
        ax.legend()

    return [
        ("Success rate per planner", _plot(folder, "success_per_planner.png", success)),
        (
            "Success rate per uncertainty level",
            _plot(folder, "success_per_level.png", success_level),
        ),
        ("Planning time per call", _plot(folder, "planning_time.png", planning)),
        ("Replans per episode", _plot(folder, "replans.png", replans)),
    ]


def render_markdown(rows: Sequence[Row], images: Sequence[tuple[str, str]] = ()) -> str:
    """The report's Markdown for ``rows`` (with links to ``images``: (title, file))."""
    total = summarise(rows)
    stalled = total.statuses.get("stalled", 0)  # infrastructure failures, shown when there are any
    lines = [
        "# Evaluation report",
        "",
        f"{total.episodes} episodes, {total.successes} successes "
        f"({100 * total.success_rate:.1f} %), {total.crashed} crashed, {total.hangs} hung"
        + (f", {stalled} stalled (infrastructure: run them again)." if stalled else "."),
        "",
        "## Per planner",
        "",
        "| planner | episodes | success | median planning ms | median plan length "
        "| mean replans | median sim s |",
        "|---|---:|---:|---:|---:|---:|---:|",
    ]
    for p, s in by_planner(rows).items():
        lines.append(
            f"| {p} | {s.episodes} | {100 * s.success_rate:.1f} % | "
            f"{1000 * s.median_planning_time:.1f} | {s.median_plan_length:g} | "
            f"{s.mean_replans:.2f} | {s.median_sim_time:.0f} |"
        )
    lines += ["", "## Per uncertainty level", "", "| planner | level | episodes | success |"]
    lines.append("|---|---|---:|---:|")
    levels = _levels(rows)
    per_l = by_level(rows)
    for p in sorted({r.planner for r in rows}):
        for lv in levels:
            if (p, lv) in per_l:
                s = per_l[(p, lv)]
                lines.append(f"| {p} | {lv} | {s.episodes} | {100 * s.success_rate:.1f} % |")
    lines += ["", "## Per command kind", "", "| kind | episodes | success |", "|---|---:|---:|"]
    for kind, krows in group(rows, lambda r: r.kind or "-").items():
        s = summarise(krows)
        lines.append(f"| {kind} | {s.episodes} | {100 * s.success_rate:.1f} % |")
    lines += ["", "## Outcomes", "", "| status | episodes |", "|---|---:|"]
    for status, n in total.statuses.items():
        lines.append(f"| {status} | {n} |")
    groups = group_reasons(rows)
    if groups:
        lines += [
            "",
            "## Failure reasons",
            "",
            "Failed rows grouped by status and reason template, with one example each "
            "(`homebot replay DIR ROW` runs it again; its trace is in `traces/`).",
            "",
            "| status | reason | episodes | example row | example reason |",
            "|---|---|---:|---|---|",
        ]
        for g in groups:
            lines.append(
                f"| {g.status} | {_cell(g.template)} | {g.count} | `{g.example_id}` "
                f"| {_cell(g.example)} |"
            )
    for title, name in images:
        lines += ["", f"## {title}", "", f"![{title}]({name})"]
    return "\n".join(lines) + "\n"


def _cell(text: str) -> str:
    """Text safe inside a Markdown table cell."""
    return text.replace("|", "\\|")


def report(directory: str | os.PathLike[str]) -> Path:
    """Write ``report.md`` and its PNG plots into ``directory`` from its ``results.csv``.

    Returns:
        The path of the report.

    Raises:
        InputError: no readable results file in ``directory``.
    """
    folder = Path(directory)
    rows = read_rows(folder)
    images = _plots(rows, folder) if rows else []
    path = folder / REPORT_FILE
    atomic_write_text(path, render_markdown(rows, images))
    return path
