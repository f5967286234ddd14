"""Fast Downward as the optimal reference: its plan length, its CPU time, or a proven lower bound.

Runs the Fast Downward build of ``up-fast-downward`` on homebot's PDDL
export with A* and h^max (admissible, and unlike LM-cut it supports
conditional effects, so with unit costs the first plan is a shortest one)
under a CPU limit (the driver's ``--overall-time-limit`` is CPU time). The
log is read at ``info`` level: each ``f = N`` line means A* has expanded
every state of f-value below ``N``, so when the limit ends the search the
last ``N`` is a *proven lower bound* on the optimal plan length. The CPU
time is the child processes' (``resource.getrusage``).

Objects the goal cannot need are dropped first, as the ASP planner does
(:func:`~homebot.planning.relevance.relevant_problem`), so both planners
read the same problem.
"""

from __future__ import annotations

import re
import resource
import subprocess
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path

from homebot.planning.lang.ast import Domain
from homebot.planning.pddl import PlanDecoder, write_pddl
from homebot.planning.plan import GroundAction
from homebot.planning.problem import Problem
from homebot.planning.relevance import relevant_problem
from homebot.planning.up_planner import OPTIMAL_SEARCH, fast_downward_script

__all__ = ["FdResult", "fd_optimal"]

_F_LAYER = re.compile(r"f = (\d+)")


@dataclass(frozen=True)
class FdResult:
    """What Fast Downward found.

    Attributes:
        length: the optimal plan length, or ``None`` when the search did not finish.
        lower_bound: the length when it finished, else the last f-layer A* completed
            (0 when none).
        cpu: CPU seconds of the planner processes.
        steps: the plan, decoded into homebot's steps (empty when none).
        status: ``solved``, ``unsolvable``, ``limit`` or ``error: ...``.
    """

    length: int | None
    lower_bound: int
    cpu: float
    steps: tuple[GroundAction, ...]
    status: str


def _children_cpu() -> float:
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def fd_optimal(
    domain: Domain, problem: Problem, cpu_limit: float = 60.0, *, search: str = OPTIMAL_SEARCH
) -> FdResult:
    """Solve ``problem`` optimally with Fast Downward within ``cpu_limit`` CPU seconds."""
    problem = relevant_problem(domain, problem)
    decoder = PlanDecoder(domain, problem)
    with tempfile.TemporaryDirectory(prefix="homebot-fdref-") as tmp:
        dom, prob = write_pddl(domain, problem, tmp)
        assert prob is not None
        plan_file = Path(tmp) / "sas_plan"
        cmd = [
            sys.executable,
            str(fast_downward_script()),
            "--overall-time-limit",
            f"{max(1, int(cpu_limit))}s",
            "--plan-file",
            str(plan_file),
            "--sas-file",
            str(Path(tmp) / "output.sas"),
            "--log-level",
            "info",
            str(dom),
            str(prob),
            "--search",
            search,
        ]
        before = _children_cpu()
        try:
            proc = subprocess.run(
                cmd,
                cwd=tmp,
                stdout=subprocess.PIPE,
                stderr=subprocess.STDOUT,
                text=True,
                timeout=cpu_limit * 10 + 120,  # a wall-clock backstop; the limit is CPU time
                check=False,
            )
        except subprocess.TimeoutExpired as exc:
            out = exc.stdout.decode() if isinstance(exc.stdout, bytes) else (exc.stdout or "")
            bound = max((int(m) for m in _F_LAYER.findall(out)), default=0)
            return FdResult(None, bound, _children_cpu() - before, (), "limit")
        cpu = _children_cpu() - before
        log = proc.stdout or ""
        layers = [int(m) for m in _F_LAYER.findall(log)]
        bound = max(layers, default=0)
        if proc.returncode == 0 and plan_file.exists():
            steps = decoder.lines(plan_file.read_text(encoding="utf-8"))
            return FdResult(len(steps), len(steps), cpu, steps, "solved")
        if proc.returncode in (10, 11):
            return FdResult(None, bound, cpu, (), "unsolvable")
        if proc.returncode in (21, 22, 23, 24, -9):
            return FdResult(None, bound, cpu, (), "limit")
        tail = " | ".join(log.strip().splitlines()[-3:])
        return FdResult(None, bound, cpu, (), f"error {proc.returncode}: {tail}")
