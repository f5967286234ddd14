"""One isolated evaluation episode: scenario × planner × seed → one result row.

:func:`run_one` never raises for what happens inside the episode: bad input
in the command becomes status ``rejected``, an exception anywhere becomes
``crashed`` with the exception's message, a CPU-time overrun (the
cooperative guard of :mod:`homebot.hang_guard`, checked between actions and
planning calls and stopping a running solve, never a signal) becomes
``hang``, a planner process ended by a wall-clock backstop because it was
stuck without using CPU (:class:`homebot.cpu_clock.Stalled`) becomes
``stalled`` (an infrastructure failure, not a verdict), and a sim-time
overrun is a ``timeout``. Success is checked
against the scenario's expected goal in the backend's *truth* at the end;
an executive that reports success while the truth disagrees (a false
detection handed over the wrong thing) gives ``goal_not_met``.

Seeds: one :class:`numpy.random.SeedSequence` of ``(scenario seed, run
seed)`` is split into a stream that realises the uncertainty and a stream
for the backend, so one (scenario, seed) pair always gives one trace.

The episode itself runs through the one episode path,
:func:`homebot.pipeline.execute` (what ``homebot run`` runs too); this
module only derives its inputs from the scenario and the run seed
(:func:`inputs_for`) and turns the result into a row. :func:`run_scenario`
gives the row and the trace (``homebot run --scenario``, ``homebot
replay``); with ``EpisodeSpec.trace_dir`` set, :func:`run_one` writes the
trace of a failed episode (of every one with ``traces="all"``) there as
``<row id>.json``, from the process that ran it.
"""

from __future__ import annotations

import json
import re
import time
from dataclasses import asdict, dataclass, fields
from functools import lru_cache
from pathlib import Path
from typing import Any

import numpy as np

from homebot.cpu_clock import Stalled
from homebot.errors import InputError
from homebot.eval.expect import check_expects
from homebot.eval.scenario import HomeSpec, Scenario, _world_cached, world_of
from homebot.executive.trace import Trace
from homebot.fileio import atomic_write_text
from homebot.hang_guard import Guard, HangGuardHit, hang_guard
from homebot.language.frames import Frame
from homebot.pipeline import EpisodeInputs, execute
from homebot.planning.domain import load_domain
from homebot.planning.lang.ast import Domain
from homebot.sim.faults import realise

__all__ = [
    "EpisodeSpec",
    "Row",
    "ROW_FIELDS",
    "TIMING_FIELDS",
    "TRACE_POLICIES",
    "run_one",
    "run_scenario",
    "inputs_for",
    "row_id",
    "trace_file",
    "seeds_for",
]

#: Which traces ``run_one`` keeps in ``EpisodeSpec.trace_dir``.
TRACE_POLICIES = ("failed", "all", "none")


def row_id(scenario: str, planner: str, seed: int) -> str:
    """The name of a row: ``scenario/planner/seed`` (how ``homebot replay`` finds it)."""
    return f"{scenario}/{planner}/{seed}"


def trace_file(scenario: str, planner: str, seed: int) -> str:
    """The file name of a row's kept trace (``scenario__planner__seed.json``, file-safe)."""
    safe = re.sub(r"[^A-Za-z0-9_.-]", "-", f"{scenario}__{planner}__{seed}")
    return f"{safe}.json"


@dataclass(frozen=True)
class EpisodeSpec:
    """What one episode runs (and where its trace goes, if anywhere)."""

    scenario: Scenario
    planner: str
    seed: int
    trace_dir: str | None = None
    traces: str = "failed"
    record: bool = False
    """Also write each kept trace as a ROS 2 recording (``<trace>.mcap``)."""

    @property
    def key(self) -> tuple[str, str, int]:
        """The sort key of its row."""
        return (self.scenario.name, self.planner, self.seed)

    @property
    def id(self) -> str:
        """The row's name (:func:`row_id`)."""
        return row_id(self.scenario.name, self.planner, self.seed)


@dataclass(frozen=True)
class Row:
    """One episode's result (one line of the results file)."""

    scenario: str
    level: str
    kind: str
    world: str
    planner: str
    backend: str
    seed: int
    status: str
    reason: str
    success: bool
    exec_status: str
    plan_length: int
    actions: int
    plans: int
    replans: int
    planning_time: float
    sim_time: float
    wall_time: float
    distance: float

    def as_dict(self) -> dict[str, Any]:
        """The row as a plain dict in column order."""
        return asdict(self)

    def comparable(self) -> dict[str, Any]:
        """The row without wall-clock figures (for determinism checks)."""
        return {k: v for k, v in asdict(self).items() if k not in TIMING_FIELDS}


ROW_FIELDS: tuple[str, ...] = tuple(f.name for f in fields(Row))
TIMING_FIELDS = frozenset({"planning_time", "wall_time"})


def seeds_for(base: int, n: int) -> list[int]:
    """``n`` run seeds starting at ``base``."""
    return list(range(base, base + n))


@lru_cache(maxsize=4)
def _domain(name: str) -> Domain:
    return load_domain(name)


@lru_cache(maxsize=256)
def _parsed(world: str | HomeSpec, command: str, speaker: str | None) -> tuple[Frame, ...]:
    # a suite runs one command at several levels, seeds and planners: parse it once
    from homebot.language import parse_command

    return tuple(parse_command(command, _world_cached(world), speaker=speaker))


def _frames(s: Scenario) -> tuple[Frame, ...]:
    if s.goal:
        return s.goal
    if s.command is None:  # scenario_from_fields refuses this; a hand-built value may not
        raise InputError(f"scenario {s.name!r}", "has neither a command nor a goal")
    return _parsed(s.world, s.command, s.speaker)


def _row(spec: EpisodeSpec, status: str, reason: str, **kw: Any) -> Row:
    s = spec.scenario
    base: dict[str, Any] = {
        "success": False,
        "exec_status": "",
        "plan_length": 0,
        "actions": 0,
        "plans": 0,
        "replans": 0,
        "planning_time": 0.0,
        "sim_time": 0.0,
        "wall_time": 0.0,
        "distance": 0.0,
    }
    base.update(kw)
    return Row(
        scenario=s.name,
        level=s.level,
        kind=s.kind,
        world=str(s.world),
        planner=spec.planner,
        backend=s.backend,
        seed=spec.seed,
        status=status,
        reason=" ".join("".join(c if c.isprintable() else " " for c in reason).split())[:300],
        **base,
    )


def inputs_for(spec: EpisodeSpec) -> EpisodeInputs:
    """The episode path's inputs for a scenario and a run seed.

    The uncertainty is realised into the truth and the faults from one seed
    stream, the backend gets the other; the frames are parsed in the
    declared world (once per process and command).

    Raises:
        InputError: the command cannot be understood (the row is ``rejected``).
    """
    s = spec.scenario
    world = world_of(s)
    real_ss, backend_ss = np.random.SeedSequence([s.seed, spec.seed]).spawn(2)
    truth, faults = realise(world, s.uncertainty, np.random.default_rng(real_ss))
    return EpisodeInputs(
        declared=world,
        truth=truth,
        command=s.command or "",
        frames=_frames(s),
        backend=s.backend,
        backend_seed=int(backend_ss.generate_state(1)[0]),
        faults=faults,
        planner=spec.planner,
        domain=s.domain,
        beliefs=s.beliefs,
        speaker=s.speaker,
        budget=s.limits.budget(),
    )


def _run(spec: EpisodeSpec, trace: Trace, guard: Guard | None) -> Row:
    s = spec.scenario
    lim = s.limits
    if spec.planner.startswith("agent:"):  # a closed-loop agent chooses every action
        from homebot.eval.agent_episode import agent_row

        try:
            agent_inputs = inputs_for(spec)
        except InputError as exc:
            return _row(spec, "rejected", str(exc))
        return agent_row(spec, agent_inputs)
    try:
        inputs = inputs_for(spec)
        result, backend = execute(inputs, trace)
    except InputError as exc:
        if trace.events:  # raised while running: not a rejected command
            raise
        return _row(spec, "rejected", str(exc))
    m = result.trace.metrics
    plans = result.trace.plans
    sim_time = round(float(m.get("sim_time", 0.0)), 3)
    figures: dict[str, Any] = {
        "exec_status": str(result.status),
        "plan_length": len(plans[0]) if plans else 0,
        "actions": int(m.get("actions", 0)),
        "plans": len(plans),
        "replans": int(m.get("replans", 0)),
        "planning_time": round(float(m.get("planning_time", 0.0)), 6),
        "sim_time": sim_time,
        "distance": round(float(m.get("distance", 0.0)), 3),
    }
    if sim_time > lim.max_sim_time:
        return _row(
            spec, "timeout", f"sim time budget of {lim.max_sim_time:g} s overrun", **figures
        )
    if guard is not None and guard.hit:  # the executive stopped at the hang guard
        return _row(spec, "hang", result.reason, **figures)
    if str(result.status) != "success":
        return _row(spec, str(result.status), result.reason, **figures)
    ok, why = check_expects(s.expect, backend.truth, backend.snapshot(), inputs.truth)
    if not ok:
        return _row(spec, "goal_not_met", why, **figures)
    return _row(spec, "success", "", success=True, **figures)


def run_scenario(spec: EpisodeSpec) -> tuple[Row, Trace]:
    """Run one episode in isolation: its row and its trace; never raises for the episode.

    The trace is the executive's, with ``metrics`` naming the row
    (``scenario``, ``planner``, ``seed``) and, when the row's status is not
    the executive's (``rejected``, ``crashed``, ``hang``, ``stalled``, ``timeout``,
    ``goal_not_met``), ``outcome`` ``row_status`` and ``row_reason``.
    """
    t0 = time.perf_counter()
    trace = Trace(command=spec.scenario.command or "")
    try:
        with hang_guard(spec.scenario.limits.cpu_time) as guard:
            row = _run(spec, trace, guard)
    except HangGuardHit as hit:  # a safe point outside the executive (an agent's loop)
        row = _row(spec, "hang", str(hit))
    except Stalled as stuck:  # a wall-clock backstop: the machine's failure, not the episode's
        row = _row(spec, "stalled", f"infrastructure: {stuck}")
    except Exception as exc:  # noqa: BLE001 - isolation: any crash is this episode's failure
        row = _row(spec, "crashed", f"{type(exc).__name__}: {exc}")
    wall = round(time.perf_counter() - t0, 6)
    row = Row(**{**row.as_dict(), "wall_time": wall})
    trace.metrics.update(
        {"scenario": spec.scenario.name, "planner": spec.planner, "seed": spec.seed}
    )
    return row, trace


def trace_json(row: Row, trace: Trace) -> dict[str, Any]:
    """The trace as JSON (the trace contract), with the row's verdict beside the executive's."""
    data = trace.to_json()
    if row.status != trace.status:
        data["outcome"] = {**data["outcome"], "row_status": row.status, "row_reason": row.reason}
    return data


def run_one(spec: EpisodeSpec) -> Row:
    """Run one episode in isolation; every failure is a row, never an exception.

    With ``spec.trace_dir`` set, the trace is written there (atomically) when
    the row failed, or always with ``spec.traces == "all"``; with ``spec.record``
    also as an MCAP recording beside it.
    """
    row, trace = run_scenario(spec)
    keep = spec.traces == "all" or (spec.traces == "failed" and not row.success)
    if spec.trace_dir is not None and keep:
        path = Path(spec.trace_dir) / trace_file(spec.scenario.name, spec.planner, spec.seed)
        data = trace_json(row, trace)
        try:
            atomic_write_text(path, json.dumps(data, indent=1) + "\n")
            if spec.record:
                from homebot.viz.mcap_record import write_mcap

                write_mcap(data, world_of(spec.scenario), path.with_suffix(".mcap"))
        except (OSError, InputError) as exc:  # the row stands; say why its trace is missing
            row = Row(**{**row.as_dict(), "reason": f"{row.reason} (trace not written: {exc})"})
    return row
