"""The ASP planner: the domain translated to ASP, solved with clingo's multi-shot API.

Search. Steps are grounded in chunks (``FIRST_CHUNK`` then ``CHUNK`` steps a
ground call, far cheaper than one call a step); ``#external active(t)``
keeps steps past the horizon empty and ``#external query(t)`` asks for the
goal at one horizon. Solving starts at the first step whose ground program
contains every goal fluent (the grounder derives only what the delete
relaxation can reach, so no plan is shorter: an admissible bound for free)
and grows one step at a time. A goal the relaxation never reaches (the
grounder adds nothing new and still lacks it) is ``unsatisfiable``. There is
no fixed horizon: ``Limits.max_horizon`` caps it when given, else the first
plan bounds the rest of the search and the time budget ends a search that
finds none (``HORIZON_CAP`` is a safety net). The budget does not depend
on the machine: a solve of one horizon may use ``Limits.max_conflicts``
conflicts (clingo's ``--solve-limit``; past it ``NoPlan`` ``search_limit``),
so one problem gets one answer however busy the machine is. Only when a
caller asks for a ``Limits.timeout`` (CPU seconds; the episode's hang guard
hands over its time left) does a watchdog interrupt the solve once the
solving thread's CPU time passes it (``NoPlan`` ``timeout``). Goals of several atoms are
solved with SAT preprocessing (``MULTI_GOAL_OPTIONS``).

Route compression (the default). A chain of ``moveIn`` steps is one solver
step to any room the door graph joins to the robot's room (routes are
computed outside the solver, :mod:`homebot.planning.routes`, and expanded
back into ``moveIn`` steps), in *variants* through doors that are closed
now: a variant may be taken only while the doors it needs are open, and
``open`` stays an ordinary solver step. At a fixed horizon ``#minimize``
counts the real steps beyond one per route step, which is the real plan
length minus the horizon. What is exact, and why:

* Real length = non-move actions + the routes' lengths; solver steps =
  non-move actions + route steps. A shorter real plan may have *more*
  solver steps (open a door instead of a detour, park an object elsewhere),
  so the search does not stop at the first horizon with a plan: it goes on,
  each solve bounded to real lengths below the best so far, until the
  horizon reaches the best real length (every solver step is at least one
  real step, so no plan with more solver steps can be shorter). The first
  plan returned is a shortest one, or the planner says it found a plan but
  could not prove it shortest within its limits (``timeout``).
* Any run of real moves between two other actions is one route step of the
  same length: the doors it passes were opened by earlier steps, and the
  variants hold the shortest chain for every set of open doors. Route
  compression is used only when that holds (:func:`~homebot.planning.routes.routable`:
  no action deletes what a route reads) and at most
  :data:`~homebot.planning.routes.MAX_ENABLERS` closed doors could shorten
  a route; otherwise the plain encoding (exact, slower) runs.
* Room pruning (``prune_rooms``, the default, for the Kejia domain up to a
  renaming of predicates and actions, after dropping the actions backward
  relevance from the goal excludes: :mod:`homebot.planning.schema`): route
  steps may only enter the rooms a shortest plan can need (the robot's, the
  goal's, those of the kept objects' places, the sides of a door the goal
  names or of a closed door that could shorten a route), and the solver
  sees no place in the other rooms; routes between kept rooms still follow
  shortest paths of the whole door graph. :mod:`homebot.planning.relevance`
  gives the argument and its premises; outside them nothing is pruned.
* Dominated pairs (:mod:`homebot.planning.dominance`): two adjacent solver
  steps that a strictly shorter prefix (or one route step no longer) can
  replace are forbidden; some shortest plan has none, so the search above
  still returns a shortest plan, and its proofs that none is shorter get
  cheaper.
* Length bounds (:mod:`homebot.planning.bounds`, Kejia up to renaming):
  admissible lower bounds on the real and the solver length from the tour
  the goal forces on the robot. The search starts at the solver bound and
  stops at a plan of the real bound (also inside a solve), so the proofs
  that no shorter plan exists are skipped when the bound is reached; hints
  (``#heuristic``) steer clingo toward the bound's tour for goals of
  several atoms. Neither cuts a plan.
* With several shortest plans the one returned is whichever clingo finds
  first; the tests pin the paper's exact plans.

Caches (keyed on the domain object and on fact values, so replanning with
the same facts reuses them): the translated and parsed domain program, the
route tables per (statics, the facts the routes read, kept rooms, enablers), the
relevant domain per goal predicates, and the
replay's :class:`~homebot.planning.semantics.Model` per statics. The replay itself
always runs (:meth:`Planner.plan <homebot.planning.planner.Planner.plan>`).
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence

import clingo
import clingo.ast

from homebot.cpu_clock import CpuDeadline
from homebot.cpu_watchdog import TIMER
from homebot.planning.asp import AspProgram, facts_to_asp, route_term, translate_domain
from homebot.planning.atoms import Atom, parse_atom
from homebot.planning.bounds import LengthBounds, length_bounds
from homebot.planning.dominance import dominance_rules
from homebot.planning.lang.ast import Domain
from homebot.planning.plan import GroundAction, NoPlan, NoPlanReason
from homebot.planning.planner import Limits, Planner, register_planner
from homebot.planning.problem import Problem
from homebot.planning.relevance import (
    enabler_places,
    kejia_domain,
    relevant_problem,
    relevant_rooms,
    restrict_to_rooms,
    useful_enablers,
)
from homebot.planning.routes import MAX_ENABLERS, RouteTable, routable, route_edges, route_tables
from homebot.planning.schema import kejia_renaming, relevant_domain, rename_problem
from homebot.planning.semantics import Model, model_for

__all__ = ["ClingoPlanner", "decode_answer", "relevant_problem", "compressed_problem"]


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
    clingo.ast.parse_string(prog.text() + "\n#show occ/2.\n#show route/5.\n", statements.append)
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

    A route step ``occ(moveIn_route(R2,V),T)`` comes with ``route(moveIn,R1,R2,V,T)``
    naming where it starts; it is expanded through ``routes`` (variant ``V``)
    into the real ``moveIn`` steps.

    >>> steps = decode_answer(["occ(moveTo(cupboard,kitchen),1)", "occ(findObj(o1,cupboard),2)"])
    >>> [str(s) for s in steps]
    ['moveTo(cupboard,kitchen)', 'findObj(o1,cupboard)']
    """
    timed: list[tuple[int, Atom]] = []
    sources: dict[tuple[str, str, str, int], str] = {}
    for s in symbols:
        atom = parse_atom(s) if isinstance(s, str) else _atom_of(s)
        if atom.pred == "route" and len(atom.args) == 5:
            name, src, dst, variant, when = (str(x) for x in atom.args)
            sources[(name, dst, variant, int(when))] = src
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
            target, variant = args
            src = sources[(route_name, target, variant, t)]
            steps.extend(table.expand(src, target, int(variant)))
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
        deadline = None if limits.timeout is None else CpuDeadline.after(limits.timeout)
        # the routes read doors only; the whole problem's model is the one the replay shares
        model = model_for(domain, problem.statics)
        if self.prune:
            domain = relevant_domain(domain, problem)  # actions no shortest plan contains go
            problem = relevant_problem(domain, problem)
        # admissible bounds of the whole (object-pruned) problem: room pruning keeps its optimum
        bounds = length_bounds(domain, problem)
        if self.compress_routes and any(a.route is not None for a in domain.actions):
            compressed = compressed_problem(domain, model, problem, prune_rooms=self.prune_rooms)
            if compressed is not None:
                solver_problem, routes = compressed
                return _solve(domain, solver_problem, limits, deadline, routes, bounds)
        plain = None if bounds is None else LengthBounds(bounds.real, bounds.real)
        return _solve(domain, problem, limits, deadline, None, plain)


def compressed_problem(
    domain: Domain, model: Model, problem: Problem, *, prune_rooms: bool = True
) -> tuple[Problem, dict[str, RouteTable]] | None:
    """The problem the route encoding solves and its route tables, or ``None`` (use plain).

    ``None`` when compression would not be exact: a route reads a fluent
    some action deletes (:func:`~homebot.planning.routes.routable`), or more
    than :data:`~homebot.planning.routes.MAX_ENABLERS` closed doors could
    shorten a route. With ``prune_rooms`` the kept rooms grow by the rooms
    from which a useful closed door can be opened until nothing changes
    (:func:`~homebot.planning.relevance.useful_enablers`).
    """
    if not routable(domain):
        return None
    edges = route_edges(domain, model, problem.init)
    names = kejia_renaming(domain) if prune_rooms else None
    back = {v: k for k, v in (names or {}).items()}
    kejia = rename_problem(problem, names or {})
    rooms = None if names is None else relevant_rooms(kejia_domain(), kejia)
    while True:
        enablers = useful_enablers(domain, model, problem, edges, rooms)
        if len(enablers) > MAX_ENABLERS:
            return None
        if rooms is None:
            break
        more = rooms | enabler_places(domain, model, enablers)
        if more == rooms:
            break
        rooms = more
    routes = route_tables(domain, model, problem.init, places=rooms, enablers=enablers)
    if rooms is None:
        return problem, routes
    return rename_problem(restrict_to_rooms(kejia, rooms), back), routes


#: Steps grounded by the first ground call, and by each later one. One call
#: for several steps costs far less than one call a step (clingo's fixed cost
#: per call dominates small problems); steps past the horizon stay inactive.
FIRST_CHUNK = 10
CHUNK = 4
#: Extra clingo options (measured in benchmarks/planning.py).
SOLVER_OPTIONS: tuple[str, ...] = ()
#: Options for goals of several atoms, whose solving is dominated by the
#: unsatisfiable horizons: SAT preprocessing took a fifth to a third off
#: the two-object homes and cost ~2 ms on Table 3 (CPU time, see
#: docs/benchmarks.md), so one-atom goals go without it.
MULTI_GOAL_OPTIONS: tuple[str, ...] = ("--sat-prepro=2",)
#: Without ``Limits.max_horizon`` no more solver steps than this are tried
#: before the first plan (a safety net: the time budget ends a search first).
HORIZON_CAP = 400


def _solve(
    domain: Domain,
    problem: Problem,
    limits: Limits,
    deadline: CpuDeadline | None,
    routes: dict[str, RouteTable] | None,
    bounds: LengthBounds | None = None,
) -> tuple[GroundAction, ...] | NoPlan:
    _, statements = _program(domain, routes is not None)
    costly = any(len(p) > 1 for table in (routes or {}).values() for p in table.paths.values())
    args = ["--warn=none", "--opt-mode=opt" if costly else "--opt-mode=ignore", *SOLVER_OPTIONS]
    multi = len(problem.goal) + len(problem.goal_not) > 1
    if multi:
        args += MULTI_GOAL_OPTIONS
    # steer the route encoding to the bound's cheapest event sequence (goals of several atoms)
    hints = bounds.hints if bounds is not None and routes and multi else ()
    if hints:
        args.append("--heuristic=Domain")
    if limits.max_conflicts is not None:
        args.append(f"--solve-limit={max(1, limits.max_conflicts)}")  # per solve call
    ctl = clingo.Control(args)
    with clingo.ast.ProgramBuilder(ctl) as builder:
        for stm in statements:
            builder.add(stm)
    ctl.add("base", [], facts_to_asp(problem, routes))
    if routes:
        ctl.add("step", ["t"], dominance_rules(domain, problem, frozenset(routes)))
    if hints:
        ctl.add("step", ["t"], "\n".join(hints) + "\n")
    ctl.ground([("base", []), ("check", [clingo.Number(0)])])
    if deadline is None:
        return _search(ctl, problem, limits, None, routes, costly, bounds)
    watchdog = _Watchdog(ctl, deadline)
    try:
        return _search(ctl, problem, limits, deadline, routes, costly, bounds)
    finally:
        watchdog.cancel()


def _search(
    ctl: clingo.Control,
    problem: Problem,
    limits: Limits,
    deadline: CpuDeadline | None,
    routes: dict[str, RouteTable] | None,
    costly: bool,
    bounds: LengthBounds | None = None,
) -> tuple[GroundAction, ...] | NoPlan:
    """Grow the horizon from the grounder's bound; with routes, until no plan can be shorter.

    Without route steps of several real steps the first horizon with a
    model is a shortest plan. With them a horizon's best model is the
    shortest plan *of that many solver steps*; a plan of more solver steps
    may be shorter in real steps (a door opened instead of a detour), but
    every solver step is at least one real step, so the search goes on,
    each solve bounded to plans shorter than the best so far, until the
    horizon reaches the best real length: then no plan is shorter.

    With ``bounds`` (:mod:`homebot.planning.bounds`, admissible) the search
    starts at ``bounds.solver`` (no plan has fewer solver steps) and stops
    at a plan of ``bounds.real`` real steps (none is shorter), also inside
    a solve: its optimisation ends at the first model of that length, which
    is the model it would have ended with (clingo reports models of strictly
    decreasing cost).
    """
    max_horizon = limits.max_horizon
    goal = [clingo.parse_term(str(g)) for g in sorted(problem.goal)]
    horizons = _Horizons(ctl, goal)
    cap = HORIZON_CAP if max_horizon is None else max_horizon
    best: tuple[int, tuple[GroundAction, ...]] | None = None
    floor = 0 if bounds is None else bounds.real
    h = 0 if bounds is None else bounds.solver

    def attempt(h: int) -> NoPlan | tuple[GroundAction, ...] | None:
        """Solve at horizon ``h``: a limit's ``NoPlan``, a first plan (no costs), or ``None``."""
        nonlocal best
        horizons.select(h)
        if costly:
            # real length = h + the cost; ask only for plans shorter than the best
            bound = "" if best is None else f",{best[0] - 1 - h}"
            ctl.configuration.solve.opt_mode = f"opt{bound}"  # type: ignore[union-attr]
        found = _solve_once(ctl, deadline, floor - h if costly else None)
        if isinstance(found, NoPlanReason):
            return _stopped(found, limits, best, h)
        sat, atoms = found
        if sat:
            steps = decode_answer(atoms, routes)
            if not costly:
                return steps
            best = (len(steps), steps)
        return None

    tried = -1
    jump = _first_horizon(bounds, h, cap) if costly else None
    if jump is not None:
        # the hinted plan's horizon first: a plan of the real bound there ends the search
        horizons.ground(jump)
        if horizons.goal_at(jump):
            out = attempt(jump)
            if out is not None:
                return out
            tried = jump
    while h <= cap and (best is None or (h < best[0] and best[0] > floor)):
        if h > horizons.grounded:
            if not horizons.goal_at(horizons.grounded) and horizons.saturated():
                break  # the goal is out of reach even of the delete relaxation
            if horizons.grounded == 0 and bounds is not None:
                upto = h  # up to the bound, where a plan is likely: later steps cost grounding
            else:
                upto = horizons.grounded + (FIRST_CHUNK if horizons.grounded == 0 else CHUNK)
            upto = max(upto, h)  # one ground call up to the bound
            # past a plan of ``best`` real steps only horizons below it are looked at
            horizons.ground(min(cap, upto, cap if best is None else best[0] - 1))
        # no plan is shorter than the first step at which the grounder can derive the goal
        h = horizons.first_reachable(h)
        if h > horizons.grounded:
            continue
        if best is not None and h >= best[0]:
            break
        if h == tried or (best is not None and bounds is not None and bounds.real_at(h) >= best[0]):
            h += 1  # solved already, or no plan of h solver steps can be shorter than the best
            continue
        out = attempt(h)
        if out is not None:
            return out
        h += 1
    if best is not None:
        if max_horizon is not None and best[0] > max_horizon:
            return NoPlan(
                NoPlanReason.HORIZON,
                f"the shortest plan has {best[0]} steps, more than {max_horizon}",
                "asp",
                0.0,
            )
        return best[1]
    if h <= cap and not horizons.goal_at(horizons.grounded) and horizons.saturated():
        return NoPlan(
            NoPlanReason.UNSATISFIABLE,
            "the goal cannot be reached from the beliefs (not even ignoring deletions)",
            "asp",
            0.0,
        )
    return NoPlan(
        NoPlanReason.HORIZON,
        f"no plan of at most {cap} steps" + (" (route steps count once)" if routes else ""),
        "asp",
        0.0,
    )


def _first_horizon(bounds: LengthBounds | None, start: int, cap: int) -> int | None:
    """The hinted plan's horizon when it lies past ``start`` and can hold a plan of the bound."""
    if bounds is None or bounds.hint_horizon is None or not bounds.hints:
        return None
    h = bounds.hint_horizon
    if not start < h <= cap or bounds.real_at(h) != bounds.real:
        return None
    return h


def _stopped(
    found: NoPlanReason,
    limits: Limits,
    best: tuple[int, tuple[GroundAction, ...]] | None,
    h: int,
) -> NoPlan:
    """The ``NoPlan`` of a solve a limit stopped at horizon ``h``."""
    what = (
        f"the CPU-time limit of {limits.timeout:g} s"
        if found is NoPlanReason.TIMEOUT and limits.timeout is not None
        else f"the search budget of {limits.max_conflicts} conflicts"
    )
    if best is not None:
        return NoPlan(
            found,
            f"a plan of {best[0]} steps was found, but no proof that none is shorter "
            f"within {what} (horizon {h})",
            "asp",
            0.0,
        )
    return NoPlan(found, f"planning stopped at horizon {h}: {what} was spent", "asp", 0.0)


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

    def saturated(self) -> bool:
        """True when the last grounded step derives no fluent the step before did not.

        The grounder derives what the delete relaxation reaches; once a step
        adds nothing new, no later step will, so a goal fluent missing then
        is unreachable.
        """
        if self.grounded < 2:
            return False
        count: dict[int, int] = {}
        last, prev = self.grounded, self.grounded - 1
        for sa in self.ctl.symbolic_atoms.by_signature("holds", 2):
            t = sa.symbol.arguments[1].number
            if t in (last, prev):
                count[t] = count.get(t, 0) + 1
        return count.get(last, 0) == count.get(prev, 0)

    def goal_at(self, h: int) -> bool:
        """True when the grounder derived every goal fluent at step ``h``."""
        atoms = self.ctl.symbolic_atoms
        t = clingo.Number(h)
        return all(atoms[clingo.Function("holds", [g, t])] is not None for g in self.goal)

    def first_reachable(self, h: int) -> int:
        """The first grounded step from ``h`` at which every goal fluent may hold."""
        while h <= self.grounded and not self.goal_at(h):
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
        for t in range(h + 1, old + 1):  # back to a lower horizon: its later steps are empty
            ctl.assign_external(clingo.Function("active", [clingo.Number(t)]), False)
        ctl.assign_external(clingo.Function("query", [clingo.Number(h)]), True)
        self.horizon = h


def _solve_once(
    ctl: clingo.Control, deadline: CpuDeadline | None, enough: int | None = None
) -> tuple[bool, Sequence[clingo.Symbol]] | NoPlanReason:
    """(satisfiable, the best model's shown atoms), or the limit that stopped it.

    With ``enough``, a model whose cost is at most that ends the solve (it
    is optimal: no plan is shorter than the admissible bound).

    ``SEARCH_LIMIT`` when the solve spent its conflict budget before it knew;
    ``TIMEOUT`` only under a CPU-time deadline. Solving runs in this thread
    (an asynchronous solve hands over to a solver thread and back at every
    call, which on a loaded machine waits for the scheduler);
    :class:`_Watchdog` interrupts it once this thread's CPU time passes the deadline.
    """
    if deadline is not None and deadline.left() <= 0:
        return NoPlanReason.TIMEOUT
    best: list[clingo.Symbol] = []

    stopped = [False]

    def on_model(m: clingo.Model) -> bool:
        best[:] = m.symbols(shown=True)  # symbols are values: they outlive the model
        if enough is not None and m.cost and m.cost[0] <= enough:
            stopped[0] = True
            return False  # optimal already: the rest of the solve would only prove it
        return True

    result = ctl.solve(on_model=on_model)
    if stopped[0]:
        return True, best
    if result.interrupted:
        return NoPlanReason.TIMEOUT
    if result.unknown:
        return NoPlanReason.SEARCH_LIMIT
    return bool(result.satisfiable), best


class _Watchdog:
    """Calls ``ctl.interrupt()`` once ``deadline`` (CPU time) passes, from :data:`TIMER`'s thread.

    An interrupt between solves interrupts the next one, so a deadline that
    passes while grounding still ends planning. The timer holds the control
    until :meth:`cancel`, so it cannot be freed under a late interrupt; after
    :meth:`cancel` returns it is never interrupted by this watchdog.
    """

    def __init__(self, ctl: clingo.Control, deadline: CpuDeadline) -> None:
        self._key = TIMER.add(deadline, ctl.interrupt)

    def cancel(self) -> None:
        """Stop the timer (a no-op once it fired)."""
        TIMER.remove(self._key)
