"""One isolated evaluation episode: scenario × planner × seed → one result row.

:func:`run_one` never raises for what happens inside the episode: bad input
in the command becomes status ``rejected``, an exception anywhere becomes
``crashed`` with the exception's message, a wall-clock overrun (guarded by
``SIGALRM`` where available) becomes ``hang``, and a sim-time overrun is a
``timeout``. Success is checked against the scenario's expected goal in the
backend's *truth* at the end; an executive that reports success while the
truth disagrees (a false detection handed over the wrong thing) gives
``goal_not_met``.

Seeds: one :class:`numpy.random.SeedSequence` of ``(scenario seed, run
seed)`` is split into a stream that realises the uncertainty and a stream
for the backend, so one (scenario, seed) pair always gives one trace.
"""

from __future__ import annotations

import signal
import threading
import time
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import asdict, dataclass, fields
from functools import lru_cache
from typing import Any

import numpy as np

from homebot.errors import InputError
from homebot.eval.expect import check_expects
from homebot.eval.scenario import HomeSpec, Scenario, _world_cached, world_of
from homebot.executive.loop import Budget, Executive
from homebot.executive.trace import Trace
from homebot.knowledge.policies import make_beliefs
from homebot.language.frames import Frame
from homebot.planning.domain import load_domain
from homebot.planning.lang.ast import Domain
from homebot.planning.planner import Limits as PlanLimits
from homebot.planning.planner import get_planner
from homebot.sim.faults import realise
from homebot.sim.port import RobotPort
from homebot.tasks.goals import make_task

__all__ = ["EpisodeSpec", "Row", "ROW_FIELDS", "TIMING_FIELDS", "run_one", "seeds_for"]


@dataclass(frozen=True)
class EpisodeSpec:
    """What one episode runs."""

    scenario: Scenario
    planner: str
    seed: int

    @property
    def key(self) -> tuple[str, str, int]:
        """The sort key of its row."""
        return (self.scenario.name, self.planner, self.seed)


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


class _WallClock(Exception):
    pass


@contextmanager
def _wall_guard(seconds: float) -> Iterator[None]:
    """Raise :class:`_WallClock` inside the block after ``seconds`` (main thread only)."""
    usable = hasattr(signal, "setitimer") and threading.current_thread() is threading.main_thread()
    if not usable:
        yield
        return

    def _alarm(signum: int, frame: Any) -> None:
        raise _WallClock()

    outer, _interval = signal.getitimer(signal.ITIMER_REAL)  # an enclosing timer, kept running
    t0 = time.monotonic()
    old = signal.signal(signal.SIGALRM, _alarm)
    signal.setitimer(signal.ITIMER_REAL, seconds if outer <= 0 else min(seconds, outer))
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0.0)
        signal.signal(signal.SIGALRM, old)
        if outer > 0:
            signal.setitimer(signal.ITIMER_REAL, max(1e-3, outer - (time.monotonic() - t0)))


@lru_cache(maxsize=4)
def _domain(name: str) -> Domain:
    return load_domain(name)


@lru_cache(maxsize=256)
def _parsed(world: str | HomeSpec, command: str, speaker: str | None) -> tuple[Frame, ...]:
    # a suite runs one command at several levels, seeds and planners: parse it once
    from homebot.language import parse_command

    return tuple(parse_command(command, _world_cached(world), speaker=speaker))


def _frames(s: Scenario) -> list[Frame]:
    if s.goal:
        return list(s.goal)
    assert s.command is not None
    return list(_parsed(s.world, s.command, s.speaker))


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


def _run(spec: EpisodeSpec) -> Row:
    s = spec.scenario
    world = world_of(s)
    real_ss, backend_ss = np.random.SeedSequence([s.seed, spec.seed]).spawn(2)
    truth, faults = realise(world, s.uncertainty, np.random.default_rng(real_ss))
    backend_seed = int(backend_ss.generate_state(1)[0])
    try:
        frames = _frames(s)
        beliefs = make_beliefs(world, s.beliefs)
        task, beliefs = make_task(frames, beliefs)
    except InputError as exc:
        return _row(spec, "rejected", str(exc))
    from homebot.session import make_backend

    backend = make_backend(s.backend, truth, backend_seed, faults)
    from homebot.sim.capability import check_backend_can_run

    domain = _domain(s.domain)
    try:
        check_backend_can_run(backend, domain)
    except InputError as exc:
        return _row(spec, "rejected", str(exc))
    lim = s.limits
    budget = Budget(
        max_replans=lim.max_replans,
        max_consecutive_failures=lim.max_consecutive_failures,
        max_sim_time=lim.max_sim_time,
        planning=PlanLimits(timeout=lim.planning_timeout),
    )
    trace = Trace(command=s.command or "", frames=[str(f) for f in frames])
    port = RobotPort(backend)  # the executive never holds the backend, so never the truth
    result = Executive(domain, get_planner(spec.planner), port, budget).run(task, beliefs, trace)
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
    if str(result.status) != "success":
        return _row(spec, str(result.status), result.reason, **figures)
    ok, why = check_expects(s.expect, backend.truth, backend.snapshot(), truth)
    if not ok:
        return _row(spec, "goal_not_met", why, **figures)
    return _row(spec, "success", "", success=True, **figures)


def run_one(spec: EpisodeSpec) -> Row:
    """Run one episode in isolation; every failure is a row, never an exception."""
    t0 = time.perf_counter()
    try:
        with _wall_guard(spec.scenario.limits.wall_time):
            row = _run(spec)
    except _WallClock:
        row = _row(spec, "hang", f"wall-clock guard of {spec.scenario.limits.wall_time:g} s hit")
    except Exception as exc:  # noqa: BLE001 - isolation: any crash is this episode's failure
        row = _row(spec, "crashed", f"{type(exc).__name__}: {exc}")
    wall = round(time.perf_counter() - t0, 6)
    return Row(**{**row.as_dict(), "wall_time": wall})
