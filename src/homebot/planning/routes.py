"""Routes for ``@route`` actions, computed outside the solver.

Long chains of room-to-room moves are what makes naive ASP encodings blow
up with the horizon. For an action annotated ``@route(from: R1, to: R2)``
we ground its preconditions other than the position (``door(D,R1,R2),
open(D)``) against the initial state, run a breadth-first search over the
resulting graph, give the solver one ``reach(action,R1,R2,Cost)`` fact per
pair of connected places, and expand each chosen route step back into the
real steps afterwards.

``places`` keeps only the routes between some places (the rooms a shortest
plan can enter, :func:`homebot.planning.relevance.relevant_rooms`); a kept
route is still a shortest path of the whole graph. Tables are cached per
(domain, statics, the initial facts the edges read, places): replanning with
the same doors reuses them.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass

from homebot.planning.lang.ast import ActionDecl, Domain
from homebot.planning.plan import GroundAction
from homebot.planning.semantics import Model, State

__all__ = ["RouteTable", "route_tables"]


@dataclass(frozen=True)
class RouteTable:
    """Shortest chains of one route action between every pair of connected places."""

    action: str
    # (src, dst) -> the steps, in order
    paths: dict[tuple[str, str], tuple[GroundAction, ...]]

    def costs(self) -> dict[tuple[str, str], int]:
        """(src, dst) → number of real steps."""
        return {k: len(v) for k, v in self.paths.items()}

    def expand(self, src: str, dst: str) -> tuple[GroundAction, ...]:
        """The real steps of the route from ``src`` to ``dst``."""
        return self.paths[(src, dst)]


#: Cached tables: key → tables (a few entries; a key names its statics and facts).
_CACHE: dict[tuple[object, ...], tuple[Domain, dict[str, RouteTable]]] = {}
_CACHE_SIZE = 16


def route_tables(
    domain: Domain, model: Model, init: State, *, places: frozenset[str] | None = None
) -> dict[str, RouteTable]:
    """A :class:`RouteTable` for every ``@route`` action of ``domain``.

    Args:
        domain: the checked domain.
        model: the domain with the problem's statics.
        init: the initial state (the fluents the edges need, e.g. ``open``).
        places: when given, only routes that start and end in these places.
    """
    fluents = model.fluent_predicates
    used = {lit.atom.pred for a in domain.actions if a.route is not None for lit in a.pre}
    read = frozenset(f for f in init if f.pred in used and f.pred in fluents)
    key = (id(domain), model.statics, read, places)  # the domain by identity, checked below
    hit = _CACHE.get(key)
    if hit is not None and hit[0] is domain:
        return dict(hit[1])
    out: dict[str, RouteTable] = {}
    for a in domain.actions:
        if a.route is not None:
            out[a.name] = _table(a, model, init, places)
    if len(_CACHE) >= _CACHE_SIZE:
        _CACHE.pop(next(iter(_CACHE)))
    _CACHE[key] = (domain, out)
    return dict(out)


def _table(a: ActionDecl, model: Model, init: State, places: frozenset[str] | None) -> RouteTable:
    r = a.route
    assert r is not None
    fluents = {p.name for p in model.domain.predicates if p.fluent}
    lits = tuple(
        lit
        for lit in a.pre
        if not (lit.positive and r.source in lit.atom.names and lit.atom.pred in fluents)
    )
    edges: dict[str, list[tuple[str, GroundAction]]] = {}
    for b in model.solutions(lits, {}, init):
        if not all(p.name in b for p in a.params):
            continue
        args = tuple(b[p] for p in a.param_names)
        edges.setdefault(b[r.source], []).append((b[r.target], GroundAction(a.name, args)))
    for v in edges.values():
        v.sort(key=lambda e: (e[0], e[1].args))
    paths: dict[tuple[str, str], tuple[GroundAction, ...]] = {}
    for src in sorted(edges):
        if places is not None and src not in places:
            continue
        parent: dict[str, tuple[str, GroundAction]] = {}
        seen = {src}
        queue = deque([src])
        while queue:
            cur = queue.popleft()
            for nxt, step in edges.get(cur, ()):
                if nxt not in seen:
                    seen.add(nxt)
                    parent[nxt] = (cur, step)
                    queue.append(nxt)
        for dst in parent:
            if places is not None and dst not in places:
                continue
            chain: list[GroundAction] = []
            node = dst
            while node != src:
                prev, step = parent[node]
                chain.append(step)
                node = prev
            paths[(src, dst)] = tuple(reversed(chain))
    return RouteTable(a.name, paths)
