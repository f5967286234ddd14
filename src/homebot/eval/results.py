"""The results file: one CSV row per episode, written atomically, read back typed.

CSV keeps the batch free of heavy dependencies; the columns are
:data:`homebot.eval.episode.ROW_FIELDS` in that order.
"""

from __future__ import annotations

import csv
import io
import os
from collections.abc import Iterable
from dataclasses import fields
from pathlib import Path

from homebot.errors import InputError
from homebot.eval.episode import ROW_FIELDS, Row
from homebot.world.io import atomic_write_text

__all__ = ["RESULTS_FILE", "write_rows", "read_rows", "rows_to_csv", "rows_from_csv"]

RESULTS_FILE = "results.csv"
_TYPES = {f.name: f.type for f in fields(Row)}


def rows_to_csv(rows: Iterable[Row]) -> str:
    """The rows as CSV text with a header line."""
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=list(ROW_FIELDS), lineterminator="\n")
    w.writeheader()
    for r in rows:
        w.writerow(r.as_dict())
    return buf.getvalue()


def write_rows(rows: Iterable[Row], path: str | os.PathLike[str]) -> Path:
    """Write the rows to ``path`` (a file, or a folder that gets ``results.csv``) atomically."""
    p = Path(path)
    if p.is_dir() or not p.suffix:
        p.mkdir(parents=True, exist_ok=True)
        p = p / RESULTS_FILE
    atomic_write_text(p, rows_to_csv(rows))
    return p


def _value(name: str, text: str, where: str) -> object:
    kind = str(_TYPES[name])
    try:
        if kind == "bool":
            if text not in ("True", "False"):
                raise ValueError(text)
            return text == "True"
        if kind == "int":
            return int(text)
        if kind == "float":
            return float(text)
    except ValueError:
        raise InputError(where, f"column {name!r}: cannot read {text!r} as {kind}") from None
    return text


def read_rows(path: str | os.PathLike[str]) -> list[Row]:
    """Read a results file (or the ``results.csv`` in a folder)."""
    p = Path(path)
    if p.is_dir():
        p = p / RESULTS_FILE
    try:
        text = p.read_text(encoding="utf-8")
    except OSError as exc:
        raise InputError(str(p), f"cannot read the results ({exc.strerror})") from None
    return rows_from_csv(text, str(p))


def rows_from_csv(text: str, source: str = "<results>") -> list[Row]:
    """The rows of a results file's text (errors name ``source:LINE``)."""
    p = source
    reader = csv.DictReader(io.StringIO(text))
    missing = [c for c in ROW_FIELDS if c not in (reader.fieldnames or [])]
    if missing:
        raise InputError(f"{p}:1", f"missing columns: {', '.join(missing)}")
    rows = []
    for line, rec in enumerate(reader, start=2):
        where = f"{p}:{line}"
        values = {k: _value(k, rec[k] or "", where) for k in ROW_FIELDS}
        rows.append(Row(**values))  # type: ignore[arg-type]
    return rows
