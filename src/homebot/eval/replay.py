"""``homebot replay DIR ROW``: run one row of a bench folder again and compare.

The folder's ``run.json`` names the suite and the batch's arguments; the
suite is expanded again (generation is seeded, so it gives the same
episodes), the row's episode is found by its id (``scenario/planner/seed``)
or its 1-based position in ``results.csv``, and run through the same
function the batch ran (:func:`homebot.eval.episode.run_scenario`). The
new row is compared with the recorded one and the new trace with the kept
trace file, both without wall-clock figures.

:func:`replay_failed` (``homebot replay DIR --all``) does that for every
failed row of the folder, in this process or in ``workers`` worker
processes (the suite expanded once per process): each must have its kept
trace, and both row and trace must come out identical. A row recorded as
an infrastructure failure (``stalled``: a worker stuck past the wall-clock
backstop, :mod:`homebot.eval.watchdog`) is no verdict: it is run again and
its new row reported (:attr:`Replay.rerun`), not compared.
"""

from __future__ import annotations

import json
import os
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from homebot.errors import InputError, UnknownNameError
from homebot.eval.episode import EpisodeSpec, Row, row_id, run_scenario, trace_file, trace_json
from homebot.eval.folder import TRACES_DIR, read_run, suite_ref
from homebot.eval.results import read_rows
from homebot.eval.watchdog import INFRASTRUCTURE_STATUSES
from homebot.executive.trace import comparable

__all__ = ["Replay", "replay", "replay_failed", "find_episode", "read_trace"]


@dataclass(frozen=True)
class Replay:
    """A row run again, beside what the folder recorded for it.

    Attributes:
        id: the row's id.
        row: the new row.
        trace: the new trace (JSON, as a trace file holds it).
        recorded_row: the row in ``results.csv`` (``None`` when the folder has none).
        recorded_trace: the kept trace file's content (``None`` when none was kept).
    """

    id: str
    row: Row
    trace: dict[str, Any]
    recorded_row: Row | None
    recorded_trace: dict[str, Any] | None

    @property
    def rerun(self) -> bool:
        """The recorded row is an infrastructure failure (``stalled``): run again, not compared."""
        return self.recorded_row is not None and self.recorded_row.status in INFRASTRUCTURE_STATUSES

    @property
    def same_row(self) -> bool | None:
        """The new row equals the recorded one without wall-clock figures (``None``: none).

        ``None`` for a :attr:`rerun` row too: its recorded row is no verdict to reproduce.
        """
        if self.recorded_row is None or self.rerun:
            return None
        return self.row.comparable() == self.recorded_row.comparable()

    @property
    def same_trace(self) -> bool | None:
        """The new trace equals the kept one without wall-clock figures (``None``: none kept)."""
        if self.recorded_trace is None or self.rerun:
            return None
        return comparable(self.trace) == comparable(self.recorded_trace)

    @property
    def identical(self) -> bool:
        """Every recorded part was reproduced."""
        return self.same_row is not False and self.same_trace is not False

    def differences(self) -> list[str]:
        """What differs, one line each (row columns; the first differing trace part)."""
        out: list[str] = []
        if self.recorded_row is not None and not self.rerun:
            new, old = self.row.comparable(), self.recorded_row.comparable()
            out += [
                f"row {k}: recorded {old[k]!r}, now {new[k]!r}" for k in new if new[k] != old[k]
            ]
        if self.recorded_trace is not None and not self.same_trace:
            new_t, old_t = comparable(self.trace), comparable(self.recorded_trace)
            for key in new_t.keys() | old_t.keys():
                if new_t.get(key) != old_t.get(key):
                    out.append(f"trace {key} differs")
        return out


def read_trace(path: Path) -> dict[str, Any]:
    """A trace file's JSON."""
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except OSError as exc:
        raise InputError(str(path), f"cannot read the trace ({exc.strerror})") from None
    except json.JSONDecodeError as exc:
        raise InputError(f"{path}:{exc.lineno}", f"not JSON: {exc.msg}") from None
    if not isinstance(data, dict):
        raise InputError(str(path), "a trace is a JSON object")
    return data


def _episodes(folder: Path) -> tuple[dict[str, EpisodeSpec], list[Row]]:
    """The folder's episodes by row id (the suite expanded again) and its recorded rows."""
    from homebot.eval.bench import episodes_of

    rec = read_run(folder)
    ref, sha = suite_ref(rec.suite)
    if sha != rec.suite_sha256:
        raise InputError(
            f"{folder / 'run.json'}: suite",
            f"the suite {ref} changed since the batch ran (its SHA-256 differs)",
            "restore the suite file the batch ran, or run the batch again",
        )
    rows = read_rows(folder) if (folder / "results.csv").exists() else []
    _, eps = episodes_of(
        rec.suite, rec.planners, seeds=rec.seeds, level=rec.level, backend=rec.backend,
        limit=rec.limit, domain=rec.domain,
    )  # fmt: skip
    return {e.id: e for e in eps}, rows


def find_episode(folder: Path, row: str) -> tuple[EpisodeSpec, Row | None]:
    """The episode of ``row`` (an id or a 1-based position) and its recorded row."""
    by_id, rows = _episodes(folder)
    wanted = row
    if row.isdigit():
        n = int(row)
        if not 1 <= n <= len(rows):
            raise InputError(
                "ROW", f"row {n} is not in {folder / 'results.csv'} ({len(rows)} rows)"
            )
        r = rows[n - 1]
        wanted = row_id(r.scenario, r.planner, r.seed)
    if wanted not in by_id:
        raise UnknownNameError("ROW", "row", wanted, by_id)
    recorded = {row_id(r.scenario, r.planner, r.seed): r for r in rows}
    return by_id[wanted], recorded.get(wanted)


def replay(directory: str | os.PathLike[str], row: str) -> Replay:
    """Run ``row`` of the bench folder ``directory`` again.

    Args:
        directory: a folder written by ``homebot bench SUITE --out DIR``.
        row: ``scenario/planner/seed`` (as the trace files and the report name
            rows) or the row's 1-based position in ``results.csv``.

    Raises:
        InputError: no run record, a changed suite, an unknown row.
    """
    folder = Path(directory)
    spec, recorded = find_episode(folder, row)
    return _run_again(folder, spec, recorded)


def _run_again(folder: Path, spec: EpisodeSpec, recorded: Row | None) -> Replay:
    new_row, trace = run_scenario(spec)
    kept = folder / TRACES_DIR / trace_file(spec.scenario.name, spec.planner, spec.seed)
    return Replay(
        id=spec.id,
        row=new_row,
        trace=trace_json(new_row, trace),
        recorded_row=recorded,
        recorded_trace=read_trace(kept) if kept.exists() else None,
    )


def replay_failed(
    directory: str | os.PathLike[str],
    *,
    progress: Callable[[int, int], None] | None = None,
    workers: int = 1,
) -> Iterator[Replay]:
    """Run every failed row of the bench folder ``directory`` again, in ``results.csv`` order.

    A failed row is one that is not ``success``; each one's kept trace is
    read (a missing one makes :attr:`Replay.same_trace` ``None``: the caller
    counts it as not reproduced, since ``--traces failed`` keeps them all).
    ``progress(done, total)`` is called before each row is yielded.

    Args:
        directory: a folder written by ``homebot bench SUITE --out DIR``.
        progress: called with (rows yielded so far, failed rows).
        workers: worker processes (1: this process). A row's outcome does not
            depend on which process runs it, so the replays are the same.

    Raises:
        InputError: no run record, a changed suite, a row the suite no longer has.
    """
    folder = Path(directory).resolve()
    by_id, rows = _episodes(folder)
    failed = [r for r in rows if not r.success]
    for r in failed:
        ident = row_id(r.scenario, r.planner, r.seed)
        if ident not in by_id:
            raise UnknownNameError(f"{folder / 'results.csv'}", "row", ident, by_id)
    if workers <= 1 or not failed:
        replays: Iterator[Replay] = (
            _run_again(folder, by_id[row_id(r.scenario, r.planner, r.seed)], r) for r in failed
        )
    else:
        replays = _in_workers(str(folder), by_id, failed, workers)
    for i, one in enumerate(replays):
        if progress is not None:
            progress(i, len(failed))
        yield one


_SHARED: dict[str, dict[str, EpisodeSpec]] = {}
"""The episodes of the folder a pool is replaying, set while the pool runs (forked workers
inherit it; a spawned worker expands the suite itself, once)."""


def _replay_row(folder: str, row: Row) -> Replay:
    """One failed row again, in a worker process."""
    by_id = _SHARED.get(folder)
    if by_id is None:
        by_id = _SHARED[folder] = _episodes(Path(folder))[0]
    return _run_again(Path(folder), by_id[row_id(row.scenario, row.planner, row.seed)], row)


def _in_workers(
    folder: str, by_id: dict[str, EpisodeSpec], failed: list[Row], workers: int
) -> Iterator[Replay]:
    """The replays of ``failed`` from a pool of ``workers`` processes, in order."""
    from concurrent.futures import ProcessPoolExecutor

    from homebot.eval.runner import mp_context

    _SHARED[folder] = by_id
    try:
        with ProcessPoolExecutor(max_workers=workers, mp_context=mp_context()) as pool:
            yield from pool.map(_replay_row, [folder] * len(failed), failed)
    finally:
        _SHARED.pop(folder, None)
