"""Routes for ``@route`` actions, computed outside the solver, including through doors to open.

Long chains of room-to-room moves are what makes naive ASP encodings blow
up with the horizon. For an action annotated ``@route(from: R1, to: R2)``
we ground its preconditions other than the position (``door(D,R1,R2),
open(D)``): the static ones against the problem's statics, the fluent ones
against the initial state. An edge whose fluent preconditions hold now is
*open*; one whose missing fluents some action can still add (a closed door:
``open(D)`` adds ``open(D)``) *needs* them; one with a fluent no action can
add (a door known locked: ``open`` requires ``not locked(D)`` and nothing
deletes ``locked``) is left out.

Every pair of connected places gets one or more *variants*: the shortest
chain over the open edges plus the edges a set ``X`` of needed fluents
enables, for every subset ``X`` of the *enablers* (the needed fluents worth
considering, at most :data:`MAX_ENABLERS`), keeping only variants no other
variant dominates (needs a subset, no longer). The solver sees
``reach(action,R1,R2,V,Cost)`` and ``needs(action,R1,R2,V,F)``: a route
step may take variant ``V`` only while every fluent ``F`` it needs holds,
so it picks the shortest chain the current state allows, whatever the plan
has opened so far. That is what makes route steps exact with doors: the
fluents a route reads are never changed by a route (checked), and an
enabler is made true by its own solver step (``open``), so any real plan's
run of moves between two other actions is one route step of the same length.

``places`` keeps only the routes between some places (the rooms a shortest
plan can enter, :func:`homebot.planning.relevance.relevant_rooms`); a kept
route is still a shortest chain of the whole graph. Tables are cached per
(domain, statics, the initial facts the edges read, places, enablers).
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass
from itertools import combinations

from homebot.planning.atoms import Atom, is_variable
from homebot.planning.lang.ast import ActionDecl, Domain, Literal
from homebot.planning.plan import GroundAction
from homebot.planning.semantics import Model, State, unify

__all__ = ["RouteTable", "Edge", "MAX_ENABLERS", "route_edges", "route_tables", "routable"]

#: At most this many needed fluents (closed doors) get variants: 2**n shortest-path
#: searches per source. With more the planner uses the plain encoding (exact).
MAX_ENABLERS = 6


@dataclass(frozen=True)
class Edge:
    """One ground route action: from, to, the step, and the fluents it needs that are false now."""

    src: str
    dst: str
    step: GroundAction
    needs: frozenset[Atom]


@dataclass(frozen=True)
class RouteTable:
    """Shortest chains of one route action between connected places, in variants.

    ``paths[(src, dst, v)]`` are the steps of variant ``v``; ``needs`` the
    fluents (false at the start) that variant's steps need.
    """

    action: str
    paths: dict[tuple[str, str, int], tuple[GroundAction, ...]]
    needs: dict[tuple[str, str, int], frozenset[Atom]]

    def costs(self) -> dict[tuple[str, str, int], int]:
        """(src, dst, variant) → number of real steps."""
        return {k: len(v) for k, v in self.paths.items()}

    def expand(self, src: str, dst: str, variant: int = 0) -> tuple[GroundAction, ...]:
        """The real steps of variant ``variant`` of the route from ``src`` to ``dst``."""
        return self.paths[(src, dst, variant)]

    def shortest(self, src: str, dst: str) -> int | None:
        """The fewest real steps of any variant from ``src`` to ``dst`` (``None``: no route)."""
        best = [len(p) for (s, d, _), p in self.paths.items() if s == src and d == dst]
        return min(best) if best else None


def _position(a: ActionDecl, fluents: frozenset[str]) -> Literal:
    r = a.route
    assert r is not None
    return next(
        lit
        for lit in a.pre
        if lit.positive and r.source in lit.atom.names and lit.atom.pred in fluents
    )


def routable(domain: Domain) -> bool:
    """True when route compression is exact for every ``@route`` action of ``domain``.

    Its preconditions other than the position must be positive, and no
    action may delete a fluent they read other than the position (so the
    state a route reads stays as the route found it while the robot walks).
    """
    fluents = frozenset(p.name for p in domain.predicates if p.fluent)
    for a in domain.actions:
        if a.route is None:
            continue
        at = _position(a, fluents)
        read = {lit.atom.pred for lit in a.pre if lit is not at and lit.atom.pred in fluents}
        if any(not lit.positive for lit in a.pre if lit.atom.pred in fluents):
            return False
        for b in domain.actions:
            if any(not e.add and e.atom.pred in read for e in b.effects):
                return False
    return True


def achievable(model: Model, init: State, fact: Atom) -> bool:
    """Whether some action could add ``fact`` (an over-approximation, sound for leaving edges out).

    ``False`` only when every action that adds it has a negative
    precondition that holds now and that no action deletes (``not locked(D)``
    for a door known locked).
    """
    domain = model.domain
    fluents = model.fluent_predicates
    deleted = {e.atom.pred for a in domain.actions for e in a.effects if not e.add}
    for a in domain.actions:
        for e in a.effects:
            if not e.add:
                continue
            b = unify(e.atom, fact, {})
            if b is None:
                continue
            blocked = False
            for lit in a.pre:
                if lit.positive or lit.atom.pred not in fluents or lit.atom.pred in deleted:
                    continue
                ground = lit.atom.substitute(b)
                if not any(is_variable(n) for n in ground.names) and ground in init:
                    blocked = True
            if not blocked:
                return True
    return False


def route_edges(domain: Domain, model: Model, init: State) -> dict[str, tuple[Edge, ...]]:
    """Every ground edge of every ``@route`` action that is open now or can be opened."""
    fluents = model.fluent_predicates
    out: dict[str, tuple[Edge, ...]] = {}
    for a in domain.actions:
        if a.route is None:
            continue
        at = _position(a, fluents)
        static = tuple(lit for lit in a.pre if lit is not at and lit.atom.pred not in fluents)
        needed = tuple(lit for lit in a.pre if lit is not at and lit.atom.pred in fluents)
        edges: list[Edge] = []
        ok: dict[Atom, bool] = {}
        for b in model.solutions(static, {}, frozenset()):
            if not all(p.name in b for p in a.params):
                continue
            missing = frozenset(lit.atom.substitute(b) for lit in needed) - init
            if any(not ok.setdefault(f, achievable(model, init, f)) for f in missing):
                continue
            step = GroundAction(a.name, tuple(b[p] for p in a.param_names))
            edges.append(Edge(b[a.route.source], b[a.route.target], step, missing))
        edges.sort(key=lambda e: (e.src, e.dst, e.step.args))
        out[a.name] = tuple(edges)
    return out


#: Cached tables: key → tables (a few entries; a key names its statics and facts).
_CACHE: dict[tuple[object, ...], tuple[Domain, dict[str, RouteTable]]] = {}
_CACHE_SIZE = 16


def route_tables(
    domain: Domain,
    model: Model,
    init: State,
    *,
    places: frozenset[str] | None = None,
    enablers: frozenset[Atom] | None = None,
) -> dict[str, RouteTable]:
    """A :class:`RouteTable` for every ``@route`` action of ``domain``.

    Args:
        domain: the checked domain.
        model: the domain with the problem's statics.
        init: the initial state (the fluents the edges need, e.g. ``open``).
        places: when given, only routes that start and end in these places.
        enablers: the needed fluents that get variants (default: every one
            the edges need); edges needing others are left out.
    """
    fluents = model.fluent_predicates
    used = {lit.atom.pred for a in domain.actions if a.route is not None for lit in a.pre}
    read = frozenset(f for f in init if f.pred in used and f.pred in fluents)
    key = (id(domain), model.statics, read, places, enablers)  # domain by identity, checked below
    hit = _CACHE.get(key)
    if hit is not None and hit[0] is domain:
        return dict(hit[1])
    out: dict[str, RouteTable] = {}
    for name, edges in route_edges(domain, model, init).items():
        out[name] = _table(name, edges, places, enablers)
    if len(_CACHE) >= _CACHE_SIZE:
        _CACHE.pop(next(iter(_CACHE)))
    _CACHE[key] = (domain, out)
    return dict(out)


def needed_fluents(edges: tuple[Edge, ...]) -> frozenset[Atom]:
    """Every fluent some edge needs."""
    return frozenset(f for e in edges for f in e.needs)


def _table(
    name: str,
    edges: tuple[Edge, ...],
    places: frozenset[str] | None,
    enablers: frozenset[Atom] | None,
) -> RouteTable:
    allowed = needed_fluents(edges) if enablers is None else enablers
    keys = sorted(allowed, key=str)
    found: dict[tuple[str, str], list[tuple[tuple[GroundAction, ...], frozenset[Atom]]]] = {}
    for size in range(len(keys) + 1):
        for subset in combinations(keys, size):
            on = frozenset(subset)
            adj: dict[str, list[Edge]] = {}
            for e in edges:
                if e.needs <= on:
                    adj.setdefault(e.src, []).append(e)
            for src, paths in _shortest(adj, places):
                for dst, chain in paths.items():
                    need = frozenset(f for e in chain for f in e.needs)
                    steps = tuple(e.step for e in chain)
                    variants = found.setdefault((src, dst), [])
                    if any(n <= need and len(s) <= len(steps) for s, n in variants):
                        continue  # dominated: a variant needing less is no longer
                    variants[:] = [
                        (s, n) for s, n in variants if not (need <= n and len(steps) <= len(s))
                    ]
                    variants.append((steps, need))
    paths_out: dict[tuple[str, str, int], tuple[GroundAction, ...]] = {}
    needs_out: dict[tuple[str, str, int], frozenset[Atom]] = {}
    for (src, dst), variants in sorted(found.items()):
        variants.sort(key=lambda v: (len(v[0]), len(v[1]), [str(s) for s in v[0]]))
        for i, (steps, need) in enumerate(variants):
            paths_out[(src, dst, i)] = steps
            needs_out[(src, dst, i)] = need
    return RouteTable(name, paths_out, needs_out)


def _shortest(
    adj: dict[str, list[Edge]], places: frozenset[str] | None
) -> list[tuple[str, dict[str, list[Edge]]]]:
    """Breadth-first shortest chains from every (kept) source to every (kept) place."""
    out: list[tuple[str, dict[str, list[Edge]]]] = []
    for src in sorted(adj):
        if places is not None and src not in places:
            continue
        parent: dict[str, Edge] = {}
        seen = {src}
        queue = deque([src])
        while queue:
            cur = queue.popleft()
            for e in adj.get(cur, ()):
                if e.dst not in seen:
                    seen.add(e.dst)
                    parent[e.dst] = e
                    queue.append(e.dst)
        paths: dict[str, list[Edge]] = {}
        for dst in parent:
            if places is not None and dst not in places:
                continue
            chain: list[Edge] = []
            node = dst
            while node != src:
                e = parent[node]
                chain.append(e)
                node = e.src
            paths[dst] = list(reversed(chain))
        out.append((src, paths))
    return out
