"""The bench's results journal: rows appended as episodes finish, so a killed run resumes.

A batch of hundreds of episodes should lose at most the episodes in flight
when it is killed. :class:`Journal` appends each row to ``results.csv`` the
moment it comes back — one ``write`` of one whole line, flushed and
``fsync``'d — so the file holds a header and complete rows, plus at most one
torn last line, which reading drops (and truncates away before appending).
Beside it, ``journal.json`` names the run (suite and the key of every episode),
so ``--resume`` continues only the run that wrote the folder:

* without ``resume``, a folder that already holds results is refused with a
  message that says how to continue it or where to start afresh;
* with ``resume``, rows already done are kept and skipped (each episode's
  row appears exactly once), and a folder of another run is refused.

When the batch ends, :func:`homebot.eval.bench.bench` rewrites the file
sorted, atomically, as before.
"""

from __future__ import annotations

import csv
import hashlib
import io
import json
import os
from collections.abc import Sequence
from pathlib import Path

from homebot.errors import InputError
from homebot.eval.episode import ROW_FIELDS, EpisodeSpec, Row
from homebot.eval.results import RESULTS_FILE, rows_from_csv
from homebot.fileio import atomic_write_text

__all__ = ["Journal", "JOURNAL_FILE", "run_fingerprint"]

JOURNAL_FILE = "journal.json"
"""What run wrote a results file (suite, episode keys); ``run.json`` is the run record."""

Key = tuple[str, str, int]


def run_fingerprint(suite: str, episodes: Sequence[EpisodeSpec]) -> dict[str, object]:
    """The identity of a run: its suite, how many episodes and a digest of their keys."""
    keys = sorted(e.key for e in episodes)
    digest = hashlib.sha256(json.dumps(keys).encode()).hexdigest()[:16]
    return {"suite": suite, "episodes": len(keys), "keys": digest}


def _row_line(row: Row) -> str:
    buf = io.StringIO()
    csv.DictWriter(buf, fieldnames=list(ROW_FIELDS), lineterminator="\n").writerow(row.as_dict())
    return buf.getvalue()


def _header() -> str:
    return ",".join(ROW_FIELDS) + "\n"


class Journal:
    """An append-only results file in a bench folder (see the module doc).

    Use :meth:`open`; then :meth:`append` each finished row.

    Attributes:
        path: the results file.
        done: the rows a previous, interrupted run of the same batch finished, by key.
    """

    def __init__(self, path: Path, done: dict[Key, Row]) -> None:
        self.path = path
        self.done = done
        self._fd = os.open(path, os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o644)

    @classmethod
    def open(
        cls,
        folder: str | os.PathLike[str],
        suite: str,
        episodes: Sequence[EpisodeSpec],
        *,
        resume: bool = False,
    ) -> Journal:
        """Start (or, with ``resume``, continue) the journal of a batch in ``folder``.

        Raises:
            InputError: the folder holds results and ``resume`` was not given, or
                ``resume`` was given for a folder written by another run.
        """
        out = Path(folder)
        out.mkdir(parents=True, exist_ok=True)
        path = out / RESULTS_FILE
        run_file = out / JOURNAL_FILE
        fingerprint = run_fingerprint(suite, episodes)
        previous = _read_fingerprint(run_file)
        has_rows = path.exists() and path.stat().st_size > 0
        if not resume:
            if has_rows or previous is not None:
                raise InputError(
                    f"--out {out}",
                    "holds the results of a previous run",
                    "add --resume to finish it, or give another folder",
                )
            done: dict[Key, Row] = {}
        else:
            if previous is not None and previous != fingerprint:
                raise InputError(
                    f"--out {out}",
                    f"holds a run of {previous.get('suite')!r} with other episodes "
                    f"({previous.get('episodes')}) than this one ({len(episodes)})",
                    "resume with the same suite and options, or give another folder",
                )
            done = _read_done(path) if has_rows else {}
            wanted = {e.key for e in episodes}
            done = {k: r for k, r in done.items() if k in wanted}
        atomic_write_text(run_file, json.dumps(fingerprint, indent=2) + "\n")
        journal = cls(path, done)
        if not has_rows or path.stat().st_size == 0:
            journal._write(_header())
        return journal

    def _write(self, text: str) -> None:
        data = text.encode("utf-8")
        written = os.write(self._fd, data)  # O_APPEND: one write, at the end
        if written != len(data):  # pragma: no cover - a full disk
            raise OSError(f"short write to {self.path}")
        os.fsync(self._fd)

    def append(self, row: Row) -> None:
        """Append one finished row, on disk before this returns."""
        self._write(_row_line(row))

    def close(self) -> None:
        """Close the file (the rows are already on disk)."""
        if self._fd >= 0:
            os.close(self._fd)
            self._fd = -1


def _read_fingerprint(path: Path) -> dict[str, object] | None:
    if not path.exists():
        return None
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return {"suite": "?", "episodes": "?", "keys": "unreadable"}
    return data if isinstance(data, dict) else {"suite": "?", "episodes": "?", "keys": "?"}


def _read_done(path: Path) -> dict[Key, Row]:
    """The complete rows of a journal; a torn last line is cut off the file."""
    data = path.read_bytes()
    end = data.rfind(b"\n") + 1
    if end < len(data):  # killed in the middle of a line: that row never finished
        with open(path, "r+b") as fh:
            fh.truncate(end)
            fh.flush()
            os.fsync(fh.fileno())
        data = data[:end]
    text = data.decode("utf-8")
    if not text.strip():
        return {}
    done: dict[Key, Row] = {}
    for row in rows_from_csv(text, str(path)):
        done[(row.scenario, row.planner, row.seed)] = row
    return done
