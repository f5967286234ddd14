"""Classical planners over the PDDL export: Fast Downward directly, and unified-planning.

Two registry entries, both optimal by default:

* ``"fd"`` (:class:`FastDownwardPlanner`) writes :func:`~homebot.planning.pddl.domain_to_pddl`
  and :func:`~homebot.planning.pddl.problem_to_pddl` to a temporary folder
  (or ``pddl_dir/plan_NNN`` to keep every call's files) and runs the Fast
  Downward build that ``up-fast-downward`` ships on *those files*: homebot's
  own PDDL goes through a real planner.
* ``"up"`` (:class:`UnifiedPlanner`) reads the same PDDL with
  unified-planning's ``PDDLReader`` and solves it with a ``OneshotPlanner``
  of a named engine (default ``fast-downward``). ``pyperplan`` works for
  STRIPS domains only: the Kejia domain has conditional effects and negative
  preconditions, so there it is refused with a message naming them; it
  also ignores the timeout.

Both keep Fast Downward's intermediate ``output.sas`` out of the caller's
working directory (``fd`` runs in its own folder, ``up`` gets ``--sas-file``
in unified-planning's per-call folder): parallel planning processes in one
folder would otherwise read each other's translations (issue 7).

Search: A* with the h^max heuristic (``astar(hmax())``). h^max is
admissible and, unlike LM-cut (unified-planning's ``fast-downward-opt``),
supports conditional effects, so with unit action costs the plans are
shortest: the same length as the ASP planner's plain encoding. The search
has no depth bound, so a dead end is *proven* (``unsatisfiable``, where the
ASP planner can only say ``horizon``); an optimal plan longer than
``Limits.max_horizon`` gives ``horizon``. A search string may still carry
``{bound}`` (replaced by ``max_horizon + 1``, Fast Downward's exclusive cost
bound); then "none within the bound" is ``horizon`` too.

Budgets that do not depend on the machine: ``fd`` runs the translator and
the search under ``Limits.max_memory_mb`` (Fast Downward's own memory
limits; running out gives ``search_limit``), and the search space is finite,
so every call ends with the same answer on every machine. Only when the
caller sets a ``Limits.timeout`` (CPU seconds; the episode's hang guard
hands over its time left) does Fast Downward run under its own CPU-time
limit (``--overall-time-limit``, whole seconds, counted over the driver and
its components; ``timeout``). A wall-clock backstop ten times that limit
(:func:`homebot.cpu_clock.wall_backstop`) kills a process stuck without
using CPU and raises :class:`~homebot.cpu_clock.Stalled` (an infrastructure
failure, not a verdict).

Open-world goals need nothing special: ``assume_*`` predicates are
ordinary PDDL predicates, and :meth:`~homebot.planning.planner.Planner.plan`
replays every plan through homebot's semantics.
"""

from __future__ import annotations

import importlib.util
import math
import os
import signal
import subprocess
import sys
import tempfile
import threading
import time
import warnings
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from importlib import resources
from pathlib import Path
from typing import Any

import unified_planning  # noqa: F401 - without the library these planners do not register

from homebot.cpu_clock import Stalled, wall_backstop
from homebot.errors import HomebotError, InputError, UnknownNameError
from homebot.planning.lang.ast import Domain
from homebot.planning.pddl import PlanDecoder, domain_to_pddl, problem_to_pddl, write_pddl
from homebot.planning.plan import GroundAction, NoPlan, NoPlanReason
from homebot.planning.planner import Limits, Planner, register_planner
from homebot.planning.problem import Problem

__all__ = [
    "FastDownwardPlanner",
    "UnifiedPlanner",
    "ClassicalPlannerError",
    "OPTIMAL_SEARCH",
    "fast_downward_script",
]

#: The Fast Downward search both planners use by default (optimal; see the module docstring).
OPTIMAL_SEARCH = "astar(hmax())"  # no spaces: unified-planning splits on them


class ClassicalPlannerError(HomebotError):
    """The external planner failed in a way that is not "no plan" (a crash, out of memory)."""


def fast_downward_script() -> Path:
    """The ``fast-downward.py`` driver shipped inside the ``up-fast-downward`` wheel."""
    if importlib.util.find_spec("up_fast_downward") is None:  # pragma: no cover - install
        raise InputError(
            "--planner fd", "Fast Downward is not installed", "pip install up-fast-downward"
        )
    return Path(str(resources.files("up_fast_downward") / "downward" / "fast-downward.py"))


def _prune(domain: Domain, problem: Problem, prune: bool) -> Problem:
    if not prune:
        return problem
    # the ASP planner's relevance filter: objects the goal cannot need
    from homebot.planning.clingo_planner import relevant_problem

    return relevant_problem(domain, problem)


# ---- Fast Downward on homebot's own PDDL files ---------------------------------
#: Fast Downward exit codes (https://www.fast-downward.org/ExitCodes) → NoPlan reasons.
_FD_NO_PLAN = {
    10: NoPlanReason.UNSATISFIABLE,  # the translator proved it unsolvable
    11: NoPlanReason.UNSATISFIABLE,  # search proved it unsolvable
    12: NoPlanReason.UNSATISFIABLE,  # an incomplete search gave up
    13: NoPlanReason.HORIZON,  # unsolvable within the cost bound
    20: NoPlanReason.SEARCH_LIMIT,  # the translator ran out of memory
    21: NoPlanReason.TIMEOUT,
    22: NoPlanReason.SEARCH_LIMIT,  # the search ran out of memory
    23: NoPlanReason.TIMEOUT,
    24: NoPlanReason.SEARCH_LIMIT,  # out of memory (and time)
}


@register_planner
class FastDownwardPlanner(Planner):
    """Optimal classical planning: Fast Downward run on the exported PDDL files.

    Args:
        search: a Fast Downward ``--search`` string; ``{bound}`` in it is
            replaced by ``max_horizon + 1``. The default is optimal (A* with h^max).
        prune: drop objects the goal cannot need first (as the ASP planner does).
        pddl_dir: when set, every call keeps its files in ``pddl_dir/plan_NNN/``
            (``domain.pddl``, ``problem.pddl``, and Fast Downward's ``sas_plan``
            when it found one): the per-plan problem files of a run.
    """

    name = "fd"

    def __init__(
        self,
        *,
        search: str = OPTIMAL_SEARCH,
        prune: bool = True,
        pddl_dir: str | Path | None = None,
    ) -> None:
        self.search = search
        self.prune = prune
        self.pddl_dir = pddl_dir
        self.calls = 0

    def _plan(
        self, domain: Domain, problem: Problem, limits: Limits
    ) -> tuple[GroundAction, ...] | NoPlan:
        if _spent(limits):
            return NoPlan(
                NoPlanReason.TIMEOUT,
                _message(NoPlanReason.TIMEOUT, limits, "Fast Downward"),
                self.name,
                0.0,
            )
        problem = _prune(domain, problem, self.prune)
        decoder = PlanDecoder(domain, problem)
        self.calls += 1
        with _folder(self.pddl_dir, self.calls) as tmp:
            dom, prob = write_pddl(domain, problem, tmp)
            if prob is None:  # write_pddl writes a problem whenever it is given one
                raise ClassicalPlannerError("no problem file was written")
            plan_file = Path(tmp) / "sas_plan"
            cmd = [
                sys.executable,
                str(fast_downward_script()),
                "--plan-file",
                str(plan_file),
                "--log-level",
                "warning",
                "--translate-memory-limit",
                f"{limits.max_memory_mb}M",
                "--search-memory-limit",
                f"{limits.max_memory_mb}M",
                *_cpu_limit_args(limits),
                str(dom),
                str(prob),
                "--search",
                _bounded(self.search, limits),
            ]
            backstop = _backstop(limits)
            code, log = _run(cmd, tmp, backstop)
            if code is None:
                raise Stalled(
                    f"Fast Downward gave no answer within the wall-clock backstop of "
                    f"{backstop:g} s (its CPU-time limit is {limits.timeout or 0:g} s): "
                    "stuck, not out of time"
                )
            if code == 0 and plan_file.exists():
                steps = decoder.lines(plan_file.read_text(encoding="utf-8"))
                return _within(steps, limits, self.name, "Fast Downward")
        reason = _FD_NO_PLAN.get(code)
        if reason is None and code in (30, 31) and "MemoryError" in log:
            reason = NoPlanReason.SEARCH_LIMIT  # the translator died of the memory limit
        if reason is None:
            tail = "\n".join(log.strip().splitlines()[-8:])
            raise ClassicalPlannerError(f"Fast Downward failed (exit code {code}):\n{tail}")
        return NoPlan(reason, _message(reason, limits, "Fast Downward"), self.name, 0.0)


@contextmanager
def _folder(keep: str | Path | None, call: int) -> Iterator[str]:
    """``keep/plan_NNN`` (made, and kept) when ``keep`` is set, else a temporary folder."""
    if keep is None:
        with tempfile.TemporaryDirectory(prefix="homebot-pddl-") as tmp:
            yield tmp
        return
    folder = Path(keep) / f"plan_{call:03d}"
    folder.mkdir(parents=True, exist_ok=True)
    yield str(folder)


def _spent(limits: Limits) -> bool:
    """No CPU time is left (Fast Downward's limit is whole seconds: it would get one)."""
    return limits.timeout is not None and limits.timeout <= 0


def _fd_seconds(limits: Limits) -> int | None:
    """Fast Downward's CPU-time limit for ``limits`` (whole seconds, at least 1), if any."""
    return None if limits.timeout is None else max(1, math.ceil(limits.timeout))


def _cpu_limit_args(limits: Limits) -> list[str]:
    """The driver's options for the CPU-time limit of ``limits`` (none without one)."""
    seconds = _fd_seconds(limits)
    return [] if seconds is None else ["--overall-time-limit", f"{seconds}s"]


def _backstop(limits: Limits) -> float | None:
    """Wall seconds after which a Fast Downward process counts as stuck (``None``: no limit)."""
    seconds = _fd_seconds(limits)
    return None if seconds is None else wall_backstop(seconds)


def _run(cmd: list[str], cwd: str, timeout: float | None) -> tuple[int | None, str]:
    """Run ``cmd`` in its own process group; ``(None, log)`` when it was killed at ``timeout``.

    ``timeout`` is the wall-clock backstop (the CPU-time limit is the
    process's own). ``None`` waits for the process however long it takes
    (its own memory limits and the finite search space end it).
    """
    proc = subprocess.Popen(
        cmd,
        cwd=cwd,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
        start_new_session=True,
    )
    try:
        out, _ = proc.communicate(timeout=None if timeout is None else max(timeout, 0.0))
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        out, _ = proc.communicate()
        return None, out or ""
    return proc.returncode, out or ""


def _bounded(search: str, limits: Limits) -> str:
    """``search`` with ``{bound}`` replaced by ``max_horizon + 1`` (``infinity`` without one)."""
    bound = "infinity" if limits.max_horizon is None else str(limits.max_horizon + 1)
    return search.replace("{bound}", bound)


def _within(
    steps: tuple[GroundAction, ...], limits: Limits, planner: str, who: str
) -> tuple[GroundAction, ...] | NoPlan:
    """``steps``, or a ``horizon`` NoPlan when they are more than ``max_horizon``."""
    if limits.max_horizon is None or len(steps) <= limits.max_horizon:
        return steps
    return NoPlan(
        NoPlanReason.HORIZON,
        f"{who}: the shortest plan found has {len(steps)} steps, more than {limits.max_horizon}",
        planner,
        0.0,
    )


def _message(reason: NoPlanReason, limits: Limits, who: str) -> str:
    if reason is NoPlanReason.HORIZON:
        return f"{who}: no plan of at most {limits.max_horizon} steps"
    if reason is NoPlanReason.TIMEOUT:
        return f"{who} ran out of CPU time ({limits.timeout or 0:g} s)"
    if reason is NoPlanReason.SEARCH_LIMIT:
        return f"{who} ran out of memory ({limits.max_memory_mb} MiB)"
    return f"{who}: the goal cannot be reached from the beliefs"


# ---- unified-planning ------------------------------------------------------------
@contextmanager
def _quiet_environment() -> Iterator[Any]:
    """unified-planning's global environment with no credits printed and names allowed to repeat.

    (A private ``Environment`` would be cleaner, but the PDDL reader builds
    ``forall`` variables in the global one.) The two settings are restored.
    """
    from unified_planning.shortcuts import get_environment

    env = get_environment()
    saved = (env.credits_stream, env.error_used_name)
    env.credits_stream = None
    env.error_used_name = False  # PDDL lets an object share a predicate's name
    try:
        yield env
    finally:
        env.credits_stream, env.error_used_name = saved


@register_planner
class UnifiedPlanner(Planner):
    """Classical planning through unified-planning's ``OneshotPlanner``.

    Args:
        engine: a unified-planning engine name (``fast-downward``, ``pyperplan``, ...).
        params: engine parameters; ``None`` gives the optimal Fast Downward
            search for ``fast-downward`` (``{bound}`` in a string is replaced
            by ``max_horizon + 1``) and the engine's defaults otherwise.
        prune: drop objects the goal cannot need first (as the ASP planner does).
        pddl_dir: when set, every call writes ``pddl_dir/plan_NNN/domain.pddl``
            and ``problem.pddl`` (the files unified-planning reads).
    """

    name = "up"

    def __init__(
        self,
        *,
        engine: str = "fast-downward",
        params: dict[str, str] | None = None,
        prune: bool = True,
        pddl_dir: str | Path | None = None,
    ) -> None:
        self.engine = engine
        self.pddl_dir = pddl_dir
        self.calls = 0
        if params is None and engine == "fast-downward":
            params = {"fast_downward_search_config": OPTIMAL_SEARCH}
        self.params = dict(params or {})
        self.prune = prune

    def _plan(
        self, domain: Domain, problem: Problem, limits: Limits
    ) -> tuple[GroundAction, ...] | NoPlan:
        from unified_planning.engines import PlanGenerationResultStatus as Status
        from unified_planning.io import PDDLReader
        from unified_planning.shortcuts import OneshotPlanner

        if _spent(limits):
            who = f"unified-planning/{self.engine}"
            return NoPlan(
                NoPlanReason.TIMEOUT, _message(NoPlanReason.TIMEOUT, limits, who), self.name, 0.0
            )
        problem = _prune(domain, problem, self.prune)
        self.calls += 1
        if self.pddl_dir is not None:
            write_pddl(domain, problem, Path(self.pddl_dir) / f"plan_{self.calls:03d}")
        with _quiet_environment() as env:
            up_problem = PDDLReader(environment=env).parse_problem_string(
                domain_to_pddl(domain), problem_to_pddl(domain, problem)
            )
            params = {k: _bounded(v, limits) for k, v in self.params.items()}
            if self.engine not in _engine_names():
                raise UnknownNameError(
                    "--planner up", "unified-planning engine", self.engine, _engine_names()
                )
            with OneshotPlanner(name=self.engine, params=params) as engine:
                _private_sas_file(engine, _cpu_limit_args(limits))
                if not engine.supports(up_problem.kind):
                    raise InputError(
                        f"--planner up (engine {self.engine!r})",
                        f"the engine cannot handle this domain ({_kind_gap(engine, up_problem)})",
                        "use the default engine fast-downward",
                    )
                # unified-planning's timeout is wall-clock: only the backstop; Fast Downward's
                # engines get the CPU-time limit as a driver option (_private_sas_file)
                backstop = _backstop(limits)
                t0 = time.monotonic()
                with warnings.catch_warnings():
                    # pyperplan ignores timeouts and says so on every call
                    warnings.filterwarnings("ignore", "(?i).*does not support timeout")
                    with _private_cwd(engine):
                        result = engine.solve(up_problem, timeout=backstop)
                waited = time.monotonic() - t0
        if backstop is not None and result.status is Status.TIMEOUT and waited >= backstop:
            raise Stalled(
                f"unified-planning/{self.engine} gave no answer within the wall-clock backstop "
                f"of {backstop:g} s (its CPU-time limit is {limits.timeout or 0:g} s)"
            )
        bounded = "{bound}" in "".join(self.params.values())
        status = result.status
        who = f"unified-planning/{self.engine}"
        if status in (Status.SOLVED_SATISFICING, Status.SOLVED_OPTIMALLY):
            decoder = PlanDecoder(domain, problem)
            steps = tuple(
                decoder.step(a.action.name, [str(p) for p in a.actual_parameters])
                for a in result.plan.actions
            )
            return _within(steps, limits, self.name, who)
        reason = {
            Status.TIMEOUT: NoPlanReason.TIMEOUT,
            Status.UNSOLVABLE_PROVEN: NoPlanReason.UNSATISFIABLE,
            Status.UNSOLVABLE_INCOMPLETELY: (
                NoPlanReason.HORIZON if bounded else NoPlanReason.UNSATISFIABLE
            ),
        }.get(status)
        if reason is None:
            logs = "; ".join(m.message for m in result.log_messages or [])[-800:]
            raise ClassicalPlannerError(f"{who} failed with {status.name}: {logs}")
        return NoPlan(reason, _message(reason, limits, who), self.name, 0.0)


#: ``--sas-file`` given to Fast Downward's driver: it otherwise writes its translation to
#: ``output.sas`` in the *caller's* working directory, where two planning processes
#: (an evaluation's workers) overwrite each other's file: crashes, a wrong "unreachable"
#: and even another problem's plan (issue 7).
_SAS_FILE = "--sas-file"
_CWD_LOCK = threading.Lock()


def _private_sas_file(engine: Any, extra: Sequence[str] = ()) -> None:
    """Make a Fast Downward engine write its SAS file next to its own plan file.

    ``extra`` driver options go with it (the CPU-time limit, :func:`_cpu_limit_args`).

    unified-planning runs the driver in a fresh temporary folder for each
    call but without a working directory, and names only the plan file in
    that folder. Its Fast Downward engines build every command from
    ``_base_cmd(plan_filename)``; the wrapper adds ``--sas-file`` in the
    same (private, removed afterwards) folder. Engines without that hook
    are run from a private working directory instead (:func:`_private_cwd`).
    """
    base = getattr(engine, "_base_cmd", None)
    if base is None or getattr(base, "_homebot_sas", False):
        return

    def with_sas_file(plan_filename: str) -> list[Any]:
        cmd = list(base(plan_filename))
        return [*cmd, _SAS_FILE, str(Path(plan_filename).parent / "output.sas"), *extra]

    with_sas_file._homebot_sas = True  # type: ignore[attr-defined]
    engine._base_cmd = with_sas_file


@contextmanager
def _private_cwd(engine: Any) -> Iterator[None]:
    """Run an engine without the ``_base_cmd`` hook from a private temporary working folder.

    Whatever files its process leaves in the working directory then cannot
    meet another process's. ``os.chdir`` is process-wide, hence the lock.
    """
    if getattr(getattr(engine, "_base_cmd", None), "_homebot_sas", False):
        yield
        return
    with _CWD_LOCK, tempfile.TemporaryDirectory(prefix="homebot-up-") as tmp:
        here = os.getcwd()
        os.chdir(tmp)
        try:
            yield
        finally:
            os.chdir(here)


def _kind_gap(engine: Any, problem: Any) -> str:
    """The features of ``problem`` that ``engine`` does not support, as text."""
    missing = set(problem.kind.features) - set(engine.supported_kind().features)
    return ", ".join(sorted(str(f).lower() for f in missing)) or "unsupported features"


def _engine_names() -> list[str]:
    from unified_planning.shortcuts import get_environment

    return sorted(get_environment().factory.engines)
