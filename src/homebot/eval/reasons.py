"""Failure reasons grouped like with like: a reason's template and the groups of a batch.

A row's reason names things (``no water found in kitchen after searching
kitchen_table, fridge``); its *template* names their roles instead (``no
{category} found in {room} after searching {places}``), so the report can
count failures of one kind together and show one example of each. The
executive's and the evaluator's own messages have known shapes
(:data:`KNOWN`); any other reason falls back to replacing numbers with
``{n}``, atoms (``held(beer,jamie)``) with ``{atom}`` and names (words with a
digit or an underscore, quoted words) with ``{name}``.

>>> reason_template("no water found in kitchen after searching kitchen_table, fridge")
'no {category} found in {source} after searching {places}'
>>> reason_template("no plan for isHeld(o_a3_1,jamie): no plan of at most 40 steps")
'no plan for {goal}: no plan of at most {n} steps'
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass

from homebot.eval.episode import Row

__all__ = ["KNOWN", "ReasonGroup", "reason_template", "group_reasons"]

#: (pattern, template) of the messages whose shape homebot knows, tried in order.
KNOWN: tuple[tuple[str, str], ...] = (
    (r"no \S+ found in \S+ after searching .+",
     "no {category} found in {source} after searching {places}"),
    (r"no \S+ found after searching .+", "no {category} found after searching {places}"),
    (r"\d+ consecutive action failures", "{n} consecutive action failures"),
    (r"gave up after \d+ replans", "gave up after {n} replans"),
    (r"sim time budget of [\d.e+]+ s (used|overrun)", "sim time budget of {n} s overrun"),
    (r"CPU-time guard of [\d.e+]+ s hit", "CPU-time guard of {n} s hit"),
    (r"no result within [\d.e+]+ s of the .+'s CPU time",
     "no result within {n} s of the worker's CPU time"),
    (r"infrastructure: .*", "infrastructure: stuck past the wall-clock backstop"),
    (r"wall-clock guard of [\d.e+]+ s hit", "wall-clock guard of {n} s hit"),
    (r"no result within [\d.e+]+ s wall clock.*", "no result within {n} s wall clock"),
    (r"planning timed out at horizon \d+.*",
     "planning timed out at horizon {n} (wall-clock limit)"),
    (r"search budget of \d+ conflicts spent at horizon \d+",
     "search budget of {n} conflicts spent"),
    (r"no plan of at most \d+ steps.*", "no plan of at most {n} steps"),
    (r"the worker process died", "the worker process died"),
)  # fmt: skip
_COMPILED = tuple((re.compile(p + r"\Z"), t) for p, t in KNOWN)
_NO_PLAN = re.compile(r"no plan for (.+?): (.+)\Z")
_CRASH = re.compile(r"([A-Z][A-Za-z]*(?:Error|Exception|Bug|Interrupt)): (.*)\Z")
_NUMBER = re.compile(r"^[-+]?\d+(\.\d+)?(e[-+]?\d+)?[A-Za-z%]*$")
_ATOM = re.compile(r"^\w+\(.*\)[,.;:]?$")
_MAX_WORDS = 14


def reason_template(reason: str) -> str:
    """The shape of ``reason`` with its names and numbers replaced by their roles."""
    text = " ".join(reason.split())
    if not text:
        return "(no reason)"
    m = _NO_PLAN.match(text)
    if m is not None:
        return f"no plan for {{goal}}: {reason_template(m.group(2))}"
    for pattern, template in _COMPILED:
        if pattern.match(text):
            return template
    m = _CRASH.match(text)
    if m is not None:
        return f"{m.group(1)}: {_generic(m.group(2))}"
    return _generic(text)


def _generic(text: str) -> str:
    out: list[str] = []
    for word in text.split()[:_MAX_WORDS]:
        core = word.strip(",.;:()[]'\"")
        if not core:
            out.append(word)
            continue
        if _ATOM.match(word):
            token = "{atom}"
            core = word.rstrip(",.;:")
        elif _NUMBER.match(core):
            token = "{n}"
        elif any(c.isdigit() or c == "_" for c in core) or (word[:1] in "'\"" and len(core) > 0):
            token = "{name}"
        else:
            out.append(word)
            continue
        if out and out[-1].rstrip(",") == token:  # a list of names is one {name}
            out[-1] = token
            continue
        out.append(word.replace(core, token, 1))
    return " ".join(out) or "(no reason)"


@dataclass(frozen=True)
class ReasonGroup:
    """The failed rows of one status and reason template.

    Attributes:
        status: the rows' status.
        template: the reason template.
        count: how many rows.
        example_id: one row's id (``scenario/planner/seed``, for ``homebot replay``).
        example: that row's reason.
    """

    status: str
    template: str
    count: int
    example_id: str
    example: str


def group_reasons(rows: Sequence[Row]) -> list[ReasonGroup]:
    """The failed rows grouped by (status, reason template), most frequent first."""
    from homebot.eval.episode import row_id

    groups: dict[tuple[str, str], list[Row]] = {}
    for r in rows:
        if r.success:
            continue
        groups.setdefault((r.status, reason_template(r.reason)), []).append(r)
    out = [
        ReasonGroup(
            status,
            template,
            len(members),
            row_id(members[0].scenario, members[0].planner, members[0].seed),
            members[0].reason,
        )
        for (status, template), members in groups.items()
    ]
    return sorted(out, key=lambda g: (-g.count, g.status, g.template))
