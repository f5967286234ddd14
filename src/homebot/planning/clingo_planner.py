"""The ASP planner: the domain translated to ASP, solved with clingo's multi-shot API.

Search. Steps are grounded in chunks (``FIRST_CHUNK`` then ``CHUNK`` steps a
ground call, far cheaper than one call a step); ``#external active(t)``
keeps steps past the horizon empty and ``#external query(t)`` asks for the
goal at one horizon. Solving starts at the first step whose ground program
contains every goal fluent (the grounder derives only what the delete
relaxation can reach, so no plan is shorter: an admissible bound for free)
and grows one step at a time, so the first horizon with a model is the
fewest solver steps. The budget does not depend on the machine: a solve of
one horizon may use ``Limits.max_conflicts`` conflicts (clingo's
``--solve-limit``; past it ``NoPlan`` ``search_limit``) and ``max_horizon``
gives ``horizon``, so one problem gets one answer however busy the machine
is. Only when a caller asks for a wall-clock ``Limits.timeout`` does a
timer interrupt the solve at the deadline (``NoPlan`` ``timeout``). Goals
of several atoms are solved with SAT preprocessing (``MULTI_GOAL_OPTIONS``).

Route compression (the default). A chain of ``moveIn`` steps is one solver
step to any room the door graph joins to the robot's room (routes are
computed outside the solver, :mod:`homebot.planning.routes`, and expanded
back into ``moveIn`` steps). At a fixed horizon ``#minimize`` counts the
real steps beyond one per route step, which is the real plan length minus
the horizon, so among plans with the fewest solver steps the planner returns
one with the fewest real steps. What this is, honestly:

* Real length = non-move actions + the routes' lengths; solver steps =
  non-move actions + route steps. The planner minimises solver steps first,
  real length second. That is the real shortest plan when no shorter real
  plan has more solver steps, i.e. needs more non-move actions or more
  separate trips. For fetch-and-deliver goals (the paper's Tables 3 and 4,
  the benchmark's homes) every plan needs the same non-move actions and,
  by the triangle inequality of shortest routes, an extra trip never
  shortens the walk, so the plans are real shortest. In general it is not a
  theorem: a plan with an extra action that saves a long detour has more
  solver steps and is not found. The plain encoding
  (``compress_routes=False``) is exact, at a higher cost.
* Routes use doors believed open only: a plan must not need ``open`` in
  route mode. If route mode finds no plan the planner falls back to the plain
  encoding, which may open doors; if it finds a plan through open doors
  while opening a closed one would be shorter, the longer plan is returned.
* Room pruning (``prune_rooms``, the default, Kejia domain only): route
  steps may only enter the rooms a plan with the fewest solver steps can
  need (the robot's, the goal's, those of the kept objects' places), and
  the solver sees no place in the other rooms; routes between kept rooms
  still follow the shortest path of the whole door graph.
  :mod:`homebot.planning.relevance` gives the argument and its premises
  (one gripper, no held object the goal does not name, goals about
  ``isHeld``/``isPlaced``/``inRoom``/``isNear`` only, no ``goal_not``);
  outside them nothing is pruned. This is what makes two-object goals in
  large homes fast: the unsatisfiable horizons are proved over a handful
  of rooms instead of all of them.
* With several shortest plans the one returned is whichever clingo finds
  first; the tests pin the paper's exact plans.

Caches (keyed on the domain object and on fact values, so replanning with
the same facts reuses them): the translated and parsed domain program, the
route tables per (statics, the facts the routes read, kept rooms), and the
replay's :class:`~homebot.planning.semantics.Model` per statics. The replay itself
always runs (:meth:`Planner.plan <homebot.planning.planner.Planner.plan>`).
"""

from __future__ import annotations

import os
import threading
import time
from collections.abc import Callable, Iterable, Sequence

import clingo
import clingo.ast

from homebot.planning.asp import AspProgram, facts_to_asp, route_term, translate_domain
from homebot.planning.atoms import Atom, parse_atom
from homebot.planning.lang.ast import Domain
from homebot.planning.plan import GroundAction, NoPlan, NoPlanReason
from homebot.planning.planner import Limits, Planner, register_planner
from homebot.planning.problem import Problem
from homebot.planning.relevance import relevant_problem, relevant_rooms, restrict_to_rooms
from homebot.planning.routes import RouteTable, route_tables
from homebot.planning.semantics import model_for

__all__ = ["ClingoPlanner", "decode_answer", "relevant_problem"]


_PROGRAMS: dict[tuple[int, bool], tuple[Domain, AspProgram, tuple[clingo.ast.AST, ...]]] = {}


def _program(domain: Domain, compress: bool) -> tuple[AspProgram, tuple[clingo.ast.AST, ...]]:
    """The translated domain and its statements, parsed once (adding parsed ones is cheaper).

    Cached per domain object (by identity: hashing a domain costs more than
    the lookup saves; the entry keeps the domain alive, so its id stays its).
    """
    hit = _PROGRAMS.get((id(domain), compress))
    if hit is not None and hit[0] is domain:
        return hit[1], hit[2]
    prog = translate_domain(domain, compress_routes=compress)
    statements: list[clingo.ast.AST] = []
    clingo.ast.parse_string(prog.text() + "\n#show occ/2.\n#show route/4.\n", statements.append)
    if len(_PROGRAMS) >= 32:
        _PROGRAMS.pop(next(iter(_PROGRAMS)))
    _PROGRAMS[(id(domain), compress)] = (domain, prog, tuple(statements))
    return prog, tuple(statements)


def _atom_of(symbol: clingo.Symbol) -> Atom:
    """``parse_atom(str(symbol))`` without the text, for functions of names and numbers."""
    out = _symbol_atom(symbol)
    return out if isinstance(out, Atom) else parse_atom(str(symbol))


def _symbol_atom(symbol: clingo.Symbol) -> Atom | str | None:
    """The atom (a name when it has no arguments), or ``None`` for what only text says."""
    if symbol.type is clingo.SymbolType.Number:
        n = symbol.number
        return str(n) if n >= 0 else None
    if symbol.type is not clingo.SymbolType.Function or not symbol.name or not symbol.positive:
        return None
    args: list[Atom | str] = []
    for a in symbol.arguments:
        sub = _symbol_atom(a)
        if sub is None:
            return None
        args.append(sub)
    return Atom(symbol.name, tuple(args)) if args else symbol.name


def decode_answer(
    symbols: Iterable[str | clingo.Symbol], routes: dict[str, RouteTable] | None = None
) -> tuple[GroundAction, ...]:
    """Answer set (the shown ``occ/2`` and ``route/4`` atoms) → the plan's steps.

    The atoms come as text or as clingo symbols (read the same way).

    A route step ``occ(moveIn_route(R2),T)`` comes with ``route(moveIn,R1,R2,T)``
    naming where it starts; it is expanded through ``routes`` into the real
    ``moveIn`` steps.

    >>> steps = decode_answer(["occ(moveTo(cupboard,kitchen),1)", "occ(findObj(o1,cupboard),2)"])
    >>> [str(s) for s in steps]
    ['moveTo(cupboard,kitchen)', 'findObj(o1,cupboard)']
    """
    timed: list[tuple[int, Atom]] = []
    sources: dict[tuple[str, str, int], str] = {}
    for s in symbols:
        atom = parse_atom(s) if isinstance(s, str) else _atom_of(s)
        if atom.pred == "route" and len(atom.args) == 4:
            name, src, dst, when = (str(x) for x in atom.args)
            sources[(name, dst, int(when))] = src
            continue
        if atom.pred != "occ" or len(atom.args) != 2:
            continue
        act, step = atom.args
        if not isinstance(step, str) or not step.isdigit():
            raise ValueError(f"{atom}: the step of an occ/2 atom must be a number")
        timed.append((int(step), act if isinstance(act, Atom) else Atom(act)))
    timed.sort(key=lambda x: x[0])
    by_route = {route_term(name): (name, table) for name, table in (routes or {}).items()}
    steps: list[GroundAction] = []
    for t, act in timed:
        args = tuple(str(a) for a in act.args)
        entry = by_route.get(act.pred)
        if entry is not None:
            route_name, table = entry
            (target,) = args
            steps.extend(table.expand(sources[(route_name, target, t)], target))
        else:
            steps.append(GroundAction(act.pred, args))
    return tuple(steps)


@register_planner
class ClingoPlanner(Planner):
    """Shortest plans by incremental ASP solving with clingo (the paper's planner).

    Args:
        compress_routes: one solver step per chain of ``@route`` steps
            (see the module docstring for what is exact).
        prune: drop objects the goal cannot need
            (:func:`~homebot.planning.relevance.relevant_problem`).
        prune_rooms: in route mode, let route steps enter only the rooms a
            shortest plan can need
            (:func:`~homebot.planning.relevance.relevant_rooms`).
    """

    name = "asp"

    def __init__(
        self, *, compress_routes: bool = True, prune: bool = True, prune_rooms: bool = True
    ) -> None:
        self.compress_routes = compress_routes
        self.prune = prune
        self.prune_rooms = prune_rooms

    def _plan(
        self, domain: Domain, problem: Problem, limits: Limits
    ) -> tuple[GroundAction, ...] | NoPlan:
        deadline = None if limits.timeout is None else time.perf_counter() + limits.timeout
        # the routes read doors only; the whole problem's model is the one the replay shares
        model = model_for(domain, problem.statics)
        if self.prune:
            problem = relevant_problem(domain, problem)
        has_routes = any(a.route is not None for a in domain.actions)
        if self.compress_routes and has_routes:
            rooms = relevant_rooms(domain, problem) if self.prune_rooms else None
            routes = route_tables(domain, model, problem.init, places=rooms)
            solver_problem = problem if rooms is None else restrict_to_rooms(problem, rooms)
            res = _solve(domain, solver_problem, limits, deadline, routes)
            if not isinstance(res, NoPlan) or res.reason in _FINAL:
                return res
        return _solve(domain, problem, limits, deadline, None)


#: No-plan reasons after which the plain encoding is not tried (a budget is spent).
_FINAL = frozenset({NoPlanReason.TIMEOUT, NoPlanReason.SEARCH_LIMIT})


#: Steps grounded by the first ground call, and by each later one. One call
#: for several steps costs far less than one call a step (clingo's fixed cost
#: per call dominates small problems); steps past the horizon stay inactive.
FIRST_CHUNK = 8
CHUNK = 4
#: Extra clingo options (measured in benchmarks/planning.py).
SOLVER_OPTIONS: tuple[str, ...] = ()
#: Options for goals of several atoms, whose solving is dominated by the
#: unsatisfiable horizons: SAT preprocessing took a fifth to a third off
#: the two-object homes and cost ~2 ms on Table 3 (CPU time, see
#: docs/benchmarks.md), so one-atom goals go without it.
MULTI_GOAL_OPTIONS: tuple[str, ...] = ("--sat-prepro=2",)


def _solve(
    domain: Domain,
    problem: Problem,
    limits: Limits,
    deadline: float | None,
    routes: dict[str, RouteTable] | None,
) -> tuple[GroundAction, ...] | NoPlan:
    _, statements = _program(domain, routes is not None)
    reach = {name: t.costs() for name, t in (routes or {}).items()}
    costly = any(c > 1 for table in reach.values() for c in table.values())
    args = ["--warn=none", "--opt-mode=opt" if costly else "--opt-mode=ignore", *SOLVER_OPTIONS]
    if len(problem.goal) + len(problem.goal_not) > 1:
        args += MULTI_GOAL_OPTIONS
    if limits.max_conflicts is not None:
        args.append(f"--solve-limit={max(1, limits.max_conflicts)}")  # per solve call
    ctl = clingo.Control(args)
    with clingo.ast.ProgramBuilder(ctl) as builder:
        for stm in statements:
            builder.add(stm)
    ctl.add("base", [], facts_to_asp(problem, reach))
    ctl.ground([("base", []), ("check", [clingo.Number(0)])])
    if deadline is None:
        return _search(ctl, problem, limits, None, routes)
    watchdog = _Watchdog(ctl, deadline)
    try:
        return _search(ctl, problem, limits, deadline, routes)
    finally:
        watchdog.cancel()


def _search(
    ctl: clingo.Control,
    problem: Problem,
    limits: Limits,
    deadline: float | None,
    routes: dict[str, RouteTable] | None,
) -> tuple[GroundAction, ...] | NoPlan:
    """Grow the horizon from the grounder's bound until a horizon has a plan."""
    max_horizon = limits.max_horizon
    goal = [clingo.parse_term(str(g)) for g in sorted(problem.goal)]
    horizons = _Horizons(ctl, goal)
    h = 0
    while h <= max_horizon:
        if h > horizons.grounded:
            horizons.ground(
                min(
                    max_horizon,
                    horizons.grounded + (FIRST_CHUNK if horizons.grounded == 0 else CHUNK),
                )
            )
        # no plan is shorter than the first step at which the grounder can derive the goal
        h = horizons.first_reachable(h)
        if h > horizons.grounded:
            continue
        horizons.select(h)
        found = _solve_once(ctl, deadline)
        if isinstance(found, NoPlanReason) and found is NoPlanReason.TIMEOUT:
            return NoPlan(
                NoPlanReason.TIMEOUT,
                f"planning timed out at horizon {h} (wall-clock limit of {limits.timeout:g} s)",
                "asp",
                0.0,
            )
        if isinstance(found, NoPlanReason):  # the conflict budget
            return NoPlan(
                NoPlanReason.SEARCH_LIMIT,
                f"search budget of {limits.max_conflicts} conflicts spent at horizon {h}",
                "asp",
                0.0,
            )
        sat, atoms = found
        if sat:
            return decode_answer(atoms, routes)
        h += 1
    return NoPlan(
        NoPlanReason.HORIZON,
        f"no plan of at most {max_horizon} steps" + (" (route steps count once)" if routes else ""),
        "asp",
        0.0,
    )


class _Horizons:
    """The grounded steps of one control and the externals that pick a horizon."""

    def __init__(self, ctl: clingo.Control, goal: list[clingo.Symbol]) -> None:
        self.ctl = ctl
        self.goal = goal
        self.grounded = 0
        self.horizon: int | None = None

    def ground(self, upto: int) -> None:
        parts: list[tuple[str, Sequence[clingo.Symbol]]] = []
        for t in range(self.grounded + 1, upto + 1):
            parts += [("step", [clingo.Number(t)]), ("check", [clingo.Number(t)])]
        self.ctl.ground(parts)  # new externals start false: inactive, not queried
        self.grounded = upto

    def first_reachable(self, h: int) -> int:
        """The first grounded step from ``h`` at which every goal fluent may hold."""
        atoms = self.ctl.symbolic_atoms
        while h <= self.grounded:
            t = clingo.Number(h)
            if all(atoms[clingo.Function("holds", [g, t])] is not None for g in self.goal):
                return h
            h += 1
        return h

    def select(self, h: int) -> None:
        """Make steps ``1..h`` active and ask for the goal at ``h``."""
        ctl = self.ctl
        old = self.horizon if self.horizon is not None else 0
        if self.horizon is not None:
            ctl.assign_external(clingo.Function("query", [clingo.Number(self.horizon)]), False)
        for t in range(old + 1, h + 1):
            ctl.assign_external(clingo.Function("active", [clingo.Number(t)]), True)
        ctl.assign_external(clingo.Function("query", [clingo.Number(h)]), True)
        self.horizon = h


def _solve_once(
    ctl: clingo.Control, deadline: float | None
) -> tuple[bool, Sequence[clingo.Symbol]] | NoPlanReason:
    """(satisfiable, the best model's shown atoms), or the limit that stopped it.

    ``SEARCH_LIMIT`` when the solve spent its conflict budget before it knew;
    ``TIMEOUT`` only under a wall-clock deadline. Solving runs in this thread
    (an asynchronous solve hands over to a solver thread and back at every
    call, which on a loaded machine waits for the scheduler);
    :class:`_Watchdog` interrupts it at the deadline.
    """
    if deadline is not None and deadline - time.perf_counter() <= 0:
        return NoPlanReason.TIMEOUT
    best: list[clingo.Symbol] = []

    def on_model(m: clingo.Model) -> None:
        best[:] = m.symbols(shown=True)  # symbols are values: they outlive the model

    result = ctl.solve(on_model=on_model)
    if result.interrupted:
        return NoPlanReason.TIMEOUT
    if result.unknown:
        return NoPlanReason.SEARCH_LIMIT
    return bool(result.satisfiable), best


class _Watchdog:
    """Calls ``ctl.interrupt()`` at the deadline, from the one timer thread of :data:`_TIMER`.

    An interrupt between solves interrupts the next one, so a deadline that
    passes while grounding still ends planning. The timer holds the control
    until :meth:`cancel`, so it cannot be freed under a late interrupt; after
    :meth:`cancel` returns it is never interrupted by this watchdog.
    """

    def __init__(self, ctl: clingo.Control, deadline: float) -> None:
        self._key = _TIMER.add(deadline, ctl.interrupt)

    def cancel(self) -> None:
        """Stop the timer (a no-op once it fired)."""
        _TIMER.remove(self._key)


class _SharedTimer:
    """Calls functions at their ``time.perf_counter()`` deadlines from one daemon thread.

    One thread for every solve instead of one new timer thread per solve
    (starting a thread cost a planning call about 0.2 ms of CPU). Functions
    run with the lock held, so :meth:`remove` returns only when the function
    has run or never will. A forked child starts its own thread.
    """

    def __init__(self) -> None:
        self._reset()
        if hasattr(os, "register_at_fork"):
            os.register_at_fork(after_in_child=self._reset)

    def _reset(self) -> None:
        self._cond = threading.Condition()
        self._due: dict[int, tuple[float, Callable[[], object]]] = {}
        self._count = 0
        self._thread: threading.Thread | None = None

    def add(self, when: float, fn: Callable[[], object]) -> int:
        """Call ``fn`` at ``when`` (at once if it has passed); returns a key for :meth:`remove`."""
        with self._cond:
            if self._thread is None or not self._thread.is_alive():
                self._thread = threading.Thread(
                    target=self._run, args=(self._cond,), name="clingo-watchdog", daemon=True
                )
                self._thread.start()
            self._count += 1
            self._due[self._count] = (when, fn)
            self._cond.notify()
            return self._count

    def remove(self, key: int) -> None:
        """Do not call the function of ``key`` (nothing when it has run)."""
        with self._cond:
            self._due.pop(key, None)

    def _run(self, cond: threading.Condition) -> None:
        with cond:
            while cond is self._cond:
                now = time.perf_counter()
                for key in [k for k, (when, _) in self._due.items() if when <= now]:
                    self._due.pop(key)[1]()
                nxt = min((when for when, _ in self._due.values()), default=None)
                cond.wait(None if nxt is None else max(0.0, nxt - now))


_TIMER = _SharedTimer()
