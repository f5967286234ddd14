"""The timeline of a run, like the paper's figure 6: actions, knowledge updates and
plan changes along sim time."""

from __future__ import annotations

import io
from pathlib import Path
from typing import Any

from homebot.fileio import atomic_write_bytes

__all__ = ["timeline_rows", "save_timeline"]

_COLORS = {"success": "#4c9a2a", "not_found": "#d9822b", "blocked": "#c23030"}


def timeline_rows(trace: dict[str, Any]) -> list[tuple[float, float, str, str]]:
    """(start, end, action, status) for every executed action of a JSON trace."""
    rows: list[tuple[float, float, str, str]] = []
    starts: dict[str, float] = {}
    for e in trace["events"]:
        if e["kind"] == "action_start":
            starts[e["action"]] = e["t"]
        elif e["kind"] == "action_end":
            t0 = starts.pop(e["action"], e["t"] - e.get("duration", 0.0))
            rows.append((t0, e["t"], e["action"], e["status"]))
    return rows


def save_timeline(trace: dict[str, Any], out: str | Path) -> Path:
    """Draw the timeline of ``trace`` to ``out`` (PNG, SVG or PDF), atomically."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows = timeline_rows(trace)
    notes = [e for e in trace["events"] if e["kind"] in ("assumption", "replan", "conflict")]
    n = len(rows)
    fig, ax = plt.subplots(figsize=(11, 0.36 * (n + len(notes)) + 2.0))
    for i, (t0, t1, label, status) in enumerate(rows):
        ax.barh(
            i,
            max(t1 - t0, 0.3),
            left=t0,
            color=_COLORS.get(status, "#888888"),
            edgecolor="black",
            linewidth=0.4,
        )
        ax.text(
            t1 + 0.5,
            i,
            label + ("" if status == "success" else f"  [{status}]"),
            va="center",
            fontsize=7,
        )
    for e in trace["events"]:
        if e["kind"] == "plan":
            ax.axvline(e["t"], color="#1f5fa8", linestyle="--", linewidth=1)
            ax.text(
                e["t"],
                -0.9,
                f" plan {e['index']} ({len(e['actions'])} actions)",
                color="#1f5fa8",
                fontsize=7,
            )
        elif e["kind"] == "belief":
            ax.plot([e["t"]], [-0.4], marker="|", color="#555555", markersize=6)
    # knowledge updates and plan changes, one line each under the actions
    for k, e in enumerate(notes):
        y = n + 0.6 + k
        if e["kind"] == "assumption":
            text, color = f"assumption {e['change']}: {e['atom']}", "#8e44ad"
        else:
            text, color = f"{e['kind']}: {e.get('cause') or e.get('reason', '')}", "#b9770e"
        ax.plot([e["t"]], [y], marker="v", color=color)
        ax.text(e["t"] + 0.8, y, text, fontsize=7, color=color, va="center")
    ax.set_yticks([])
    ax.invert_yaxis()
    ax.set_xlabel("sim time [s]   (| = a knowledge update)")
    end = max([r[1] for r in rows] + [1.0])
    ax.set_xlim(0, end * 1.35)
    ax.set_title(
        f"timeline: {trace.get('command', '')}  —  outcome {trace['outcome']['status']}", fontsize=9
    )
    fig.tight_layout()
    out = Path(out)
    buf = io.BytesIO()
    try:
        fig.savefig(buf, format=out.suffix.lstrip(".").lower() or "png")
    finally:
        plt.close(fig)
    atomic_write_bytes(out, buf.getvalue())
    return out
