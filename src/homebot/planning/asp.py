"""Translate a checked domain and a problem into ASP for clingo's multi-shot solving.

The program has three parts, in the form of clingo's incremental examples:

* ``#program base.``  type hierarchy, constants, ``holds(F,0) :- init(F).``
* ``#program step(t).``  for every action a ``possible/2`` rule (its typed
  parameters and preconditions at ``t-1``), exactly one ``occ/2`` per step
  while ``#external active(t)`` is true, ``add/2``/``del/2`` effects
  (conditional ones test ``t-1``; an effect that needs only some of the
  action's parameters joins on a projection ``ACTION__PARAMS/n``), inertia.
  ``active/1`` lets the planner ground several steps in one call and still
  solve for any horizon up to them (later steps stay inactive: no action,
  the state carries over).
* ``#program check(t).``  ``#external query(t).`` and the goal test.

A route action (``@route(from: R1, to: R2)``) may be *compressed*: the solver
then sees one ``NAME_route(R2,V)`` step to any place the ``reach/5`` facts
(computed outside it, :mod:`homebot.planning.routes`) join to the robot's
position, in variant ``V`` (a shortest chain through the edges it
``needs``, e.g. doors to open first); ``route(NAME,R1,R2,V,t)`` names the
pair, and ``#minimize`` the real steps beyond one per route step (``C-1``):
at a fixed horizon that is the real length of the plan.
"""

from __future__ import annotations

from collections.abc import Mapping

from homebot.planning.atoms import Atom, is_variable
from homebot.planning.lang.ast import ActionDecl, Domain, Effect, Literal
from homebot.planning.lang.check import ASSUME
from homebot.planning.problem import Problem
from homebot.planning.routes import RouteTable

__all__ = ["AspProgram", "translate_domain", "facts_to_asp", "route_term"]


class AspProgram:
    """The three program parts of a translated domain."""

    def __init__(self, base: str, step: str, check: str) -> None:
        self.base = base
        self.step = step
        self.check = check

    def text(self) -> str:
        """The whole program as one readable file."""
        return (
            "#program base.\n"
            + self.base
            + "\n#program step(t).\n"
            + self.step
            + "\n#program check(t).\n"
            + self.check
        )


def route_term(action: str) -> str:
    """The name of the compressed route step of ``action``."""
    return f"{action}_route"


def translate_domain(domain: Domain, *, compress_routes: bool = False) -> AspProgram:
    """Translate ``domain`` (checked) into an :class:`AspProgram`."""
    fluents = {p.name for p in domain.predicates if p.fluent}
    base: list[str] = [f"% domain {domain.name}, compiled by homebot from {domain.source}"]
    base.append("% type hierarchy")
    for t in domain.types:
        for parent in t.parents:
            base.append(f"{parent}(X) :- {t.name}(X).")
    base.append("% constants")
    for c in domain.constants:
        base.append(f"{c.type}({c.name}).")
    base.append("% the initial state")
    base.append("holds(F,0) :- init(F).")

    step: list[str] = []
    for a in domain.actions:
        if compress_routes and a.route is not None:
            step.extend(_route_rules(domain, a, fluents))
        else:
            step.extend(_action_rules(domain, a, fluents))
    step.append("% one action per step while the step is active (the horizon reaches it)")
    step.append("#external active(t).")
    step.append("1 { occ(A,t) : possible(A,t) } 1 :- active(t).")
    step.append("% effects and inertia")
    step.append("holds(F,t) :- add(F,t).")
    step.append("holds(F,t) :- holds(F,t-1), not del(F,t).")

    check = [
        "#external query(t).",
        ":- query(t), goal(F), not holds(F,t).",
        ":- query(t), goal_not(F), holds(F,t).",
    ]
    return AspProgram("\n".join(base) + "\n", "\n".join(step) + "\n", "\n".join(check) + "\n")


def facts_to_asp(problem: Problem, routes: Mapping[str, RouteTable] | None = None) -> str:
    """The problem as ASP facts: statics, ``init/1``, ``goal/1``, ``goal_not/1``, routes.

    A route table gives ``reach(Action,From,To,Variant,Cost)`` and, for
    every fluent a variant needs that is false now, ``needs(Action,From,To,Variant,F)``.
    """
    lines = [f"{a}." for a in sorted(problem.statics)]
    lines += [f"init({a})." for a in sorted(problem.init)]
    lines += [f"goal({a})." for a in sorted(problem.goal)]
    lines += [f"goal_not({a})." for a in sorted(problem.goal_not)]
    for action, table in sorted((routes or {}).items()):
        for (src, dst, v), steps in sorted(table.paths.items()):
            lines.append(f"reach({action},{src},{dst},{v},{len(steps)}).")
            for f in sorted(table.needs[(src, dst, v)], key=str):
                lines.append(f"needs({action},{src},{dst},{v},{f}).")
    return "\n".join(lines) + "\n"


# ---- rules --------------------------------------------------------------------
def _term(action: str, args: tuple[str, ...]) -> str:
    return f"{action}({','.join(args)})" if args else action


def _body_literal(lit: Literal, fluents: set[str]) -> str:
    return ("" if lit.positive else "not ") + _atom(lit.atom, fluents)


def _atom(atom: Atom, fluents: set[str]) -> str:
    if atom.pred in fluents or atom.pred == ASSUME:
        return f"holds({atom},t-1)"
    return str(atom)


def _typed_params(a: ActionDecl) -> list[str]:
    return [f"{p.type}({p.name})" for p in a.params]


def _action_rules(domain: Domain, a: ActionDecl, fluents: set[str]) -> list[str]:
    term = _term(a.name, a.param_names)
    out = [f"% {a.name}  ({a.pos})"]
    pos_pre = [lit for lit in a.pre if lit.positive]
    neg_pre = [lit for lit in a.pre if not lit.positive]
    body = _typed_params(a) + [_body_literal(x, fluents) for x in pos_pre + neg_pre]
    out.append(f"possible({term},t) :- {', '.join(body)}.")
    out.extend(_effect_rules(a.effects, f"occ({term},t)", a.param_names, fluents, a.name))
    return out


def _effect_rules(
    effects: tuple[Effect, ...],
    occ: str,
    params: tuple[str, ...],
    fluents: set[str],
    prefix: str,
) -> list[str]:
    """Effect rules; an effect that needs only some parameters joins on a projection.

    ``del(isNear(robot,L),t) :- occ(moveTo(L0,R),t), holds(isNear(robot,L),t-1)``
    grounds once per pair of moveTo and place; through
    ``moveTo__(t) :- occ(moveTo(L0,R),t)`` it grounds once per place.
    ``del X if X`` is written ``del X`` (deleting a false fluent changes nothing).
    """
    out: list[str] = []
    projections: dict[tuple[str, ...], str] = {}
    for e in effects:
        head = "add" if e.add else "del"
        cond = [] if _self_delete(e) else list(e.condition)
        if not e.add and not cond and any(is_variable(n) and n not in params for n in e.atom.names):
            cond = [Literal(e.atom, True, e.pos)]  # binds the free variables
        used = set(e.atom.names) | {n for c in cond for n in c.atom.names}
        keep = tuple(p for p in params if p in used)
        if not cond or len(keep) == len(params):
            trigger = occ
        else:
            name = f"{prefix}__{'_'.join(keep)}" if keep else f"{prefix}__"
            trigger = _term(name, (*keep, "t"))
            if keep not in projections:
                projections[keep] = f"{trigger} :- {occ}."
                out.append(projections[keep])
        body = ", ".join([trigger, *(_body_literal(c, fluents) for c in cond)])
        out.append(f"{head}({e.atom},t) :- {body}.")
    return out


def _self_delete(e: Effect) -> bool:
    return (
        not e.add
        and len(e.condition) == 1
        and e.condition[0].positive
        and e.condition[0].atom == e.atom
    )


#: The ASP variable of a route step's variant (upper case, unlike any domain's own).
_V = "VARIANT__"


def _route_rules(domain: Domain, a: ActionDecl, fluents: set[str]) -> list[str]:
    """One solver step to any place the route action reaches from the robot's position.

    The step names its target and variant (``moveIn_route(R2,V)``): the
    source is the position the robot holds, so a step grounds once per
    target and variant, not once per pair of places. A variant may be taken
    only while every fluent it ``needs`` holds (the doors it goes through are
    open). ``route(moveIn,R1,R2,V,t)`` records the pair for the cost and for
    decoding.
    """
    r = a.route
    assert r is not None
    src, dst = r.source, r.target
    term = f"{route_term(a.name)}({dst},{_V})"
    at = next(
        lit for lit in a.pre if lit.positive and src in lit.atom.names and lit.atom.pred in fluents
    )
    here = _atom(at.atom, fluents)
    blocked = f"{route_term(a.name)}__blocked({src},{dst},{_V},t)"
    out = [f"% {a.name}, compressed into routes from {src} to {dst}  ({a.pos})"]
    out.append(f"{blocked} :- {here}, needs({a.name},{src},{dst},{_V},F__), not holds(F__,t-1).")
    out.append(f"possible({term},t) :- {here}, reach({a.name},{src},{dst},{_V},_), not {blocked}.")
    effects = tuple(
        e
        if src not in set(e.atom.names) | {n for c in e.condition for n in c.atom.names}
        else Effect(e.atom, e.add, (at, *e.condition), e.pos)
        for e in a.effects
    )
    occ = f"occ({term},t)"
    out.extend(_effect_rules(effects, occ, (dst,), fluents, route_term(a.name)))
    out.append(f"route({a.name},{src},{dst},{_V},t) :- occ({term},t), {here}.")
    key = f"{a.name},{src},{dst},{_V}"
    out.append(f"#minimize {{ C-1,t : route({key},t), reach({key},C) }}.")
    return out


def variables(atom: Atom) -> set[str]:
    """The variables of ``atom``."""
    return {n for n in atom.names if is_variable(n)}
