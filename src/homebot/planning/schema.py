"""Relevance from the action schemas: what any domain's goal can need, and Kejia up to renaming.

Two analyses on the domain's schemas (no ground facts), as classical
planners' translators do before grounding:

* **Backward relevance** (:func:`relevant_domain`). A predicate is relevant
  when the goal (or ``goal_not``) names it, or a relevant action reads it
  (precondition or effect condition); an action is relevant when one of its
  effects changes a relevant predicate. An irrelevant action changes only
  what no relevant action reads and the goal does not name, so dropping it
  from any plan leaves a valid plan that reaches the goal, with fewer
  steps: no shortest plan contains one, and the solver need not ground it.
* **Structure up to renaming** (:func:`kejia_renaming`). The room argument
  of :mod:`homebot.planning.relevance` is about the Kejia actions' exact
  preconditions and effects. A domain whose relevant actions are those
  actions with predicates and actions renamed (literals in the same order,
  the same types and constants) gets a renaming into the bundled names, so
  the argument applies to it through :func:`rename_problem`.
"""

from __future__ import annotations

from dataclasses import replace
from functools import cache

from homebot.planning.atoms import Atom
from homebot.planning.domain import load_domain
from homebot.planning.lang.ast import ActionDecl, Domain, Effect, Literal
from homebot.planning.lang.check import ASSUME
from homebot.planning.problem import Problem

__all__ = [
    "relevant_domain",
    "kejia_renaming",
    "kejia_actions",
    "rename_problem",
    "relevant_predicates",
]


def _preds_of(atom: Atom) -> set[str]:
    """The predicate of ``atom`` and, under ``assume(...)``, of the atom inside."""
    out = {atom.pred}
    for x in atom.args:
        if isinstance(x, Atom):
            out |= _preds_of(x)
    return out


def relevant_predicates(domain: Domain, goal_preds: frozenset[str]) -> frozenset[str]:
    """The predicates a plan for goals over ``goal_preds`` can need (backward relevance)."""
    relevant = set(goal_preds)
    changed = True
    while changed:
        changed = False
        for a in domain.actions:
            if not any(_preds_of(e.atom) & relevant for e in a.effects):
                continue
            reads = {p for lit in a.pre for p in _preds_of(lit.atom)}
            reads |= {p for e in a.effects for c in e.condition for p in _preds_of(c.atom)}
            if not reads <= relevant:
                relevant |= reads
                changed = True
    return frozenset(relevant)


_RELEVANT: dict[tuple[int, frozenset[str]], tuple[Domain, Domain]] = {}


def relevant_domain(domain: Domain, problem: Problem) -> Domain:
    """``domain`` without the actions no shortest plan for ``problem``'s goal contains.

    The same object when every action is relevant (cached per domain and goal predicates).
    """
    goal_preds = frozenset(p for g in problem.goal | problem.goal_not for p in _preds_of(g))
    key = (id(domain), goal_preds)
    hit = _RELEVANT.get(key)
    if hit is not None and hit[0] is domain:
        return hit[1]
    relevant = relevant_predicates(domain, goal_preds)
    keep = tuple(a for a in domain.actions if any(_preds_of(e.atom) & relevant for e in a.effects))
    out = domain if len(keep) == len(domain.actions) else replace(domain, actions=keep)
    if len(_RELEVANT) >= 64:
        _RELEVANT.pop(next(iter(_RELEVANT)))
    _RELEVANT[key] = (domain, out)
    return out


@cache
def _kejia() -> Domain:
    return load_domain("kejia")


def _shape_atom(atom: Atom, names: dict[str, str]) -> tuple[object, ...]:
    args = tuple(_shape_atom(x, names) if isinstance(x, Atom) else x for x in atom.args)
    return (names.get(atom.pred, atom.pred), args)


def _shape_action(a: ActionDecl, names: dict[str, str]) -> tuple[object, ...]:
    def lit(x: Literal) -> tuple[object, ...]:
        return (x.positive, _shape_atom(x.atom, names))

    def eff(e: Effect) -> tuple[object, ...]:
        return (e.add, _shape_atom(e.atom, names), tuple(lit(c) for c in e.condition))

    route = None if a.route is None else (a.route.source, a.route.target)
    return (
        names.get(a.name, a.name),
        tuple((p.name, p.type) for p in a.params),
        tuple(lit(x) for x in a.pre),
        tuple(eff(e) for e in a.effects),
        route,
    )


def _fixed(atom: Atom, fixed: set[str]) -> bool:
    """A type test (``human(H)``) or ``assume(...)``: names that are not renamed."""
    return atom.pred == ASSUME or (len(atom.args) == 1 and atom.pred in fixed)


def _align(mine: Atom, ref: Atom, names: dict[str, str], fixed: set[str]) -> bool:
    """Extend ``names`` so that ``mine`` renamed is ``ref``; False on a clash."""
    if len(mine.args) != len(ref.args):
        return False
    if _fixed(mine, fixed) or _fixed(ref, fixed):
        if mine.pred != ref.pred:
            return False
    elif names.setdefault(mine.pred, ref.pred) != ref.pred:
        return False
    for x, y in zip(mine.args, ref.args, strict=True):
        if isinstance(x, Atom) and isinstance(y, Atom):
            if not _align(x, y, names, fixed):
                return False
        elif isinstance(x, Atom) or isinstance(y, Atom) or x != y:
            return False
    return True


def _try(a: ActionDecl, r: ActionDecl, names: dict[str, str], fixed: set[str]) -> bool:
    if len(a.pre) != len(r.pre) or len(a.effects) != len(r.effects):
        return False
    for x, y in zip(a.pre, r.pre, strict=True):
        if x.positive != y.positive or not _align(x.atom, y.atom, names, fixed):
            return False
    for e, f in zip(a.effects, r.effects, strict=True):
        if e.add != f.add or len(e.condition) != len(f.condition):
            return False
        if not _align(e.atom, f.atom, names, fixed):
            return False
        for c, d in zip(e.condition, f.condition, strict=True):
            if c.positive != d.positive or not _align(c.atom, d.atom, names, fixed):
                return False
    return True


_RENAMINGS: dict[int, tuple[Domain, dict[str, str] | None]] = {}


def kejia_renaming(domain: Domain) -> dict[str, str] | None:
    """The renaming of ``domain``'s predicates into the bundled Kejia ones, or ``None``.

    ``None`` unless ``domain`` has exactly the Kejia actions (any order) up
    to the names of predicates and actions, with the same types, constants
    and assumable predicates. Type names (``human(H)``) and ``assume`` are
    not renamed. The identity for the bundled domain itself.
    """
    names = _renaming(domain)
    if names is None:
        return None
    return {k: v for k, v in names.items() if not k.startswith("action:") and k != v}


def kejia_actions(domain: Domain) -> dict[str, str] | None:
    """Under :func:`kejia_renaming`: each bundled Kejia action's name → ``domain``'s action."""
    names = _renaming(domain)
    if names is None:
        return None
    if not names:
        return {a.name: a.name for a in domain.actions}
    return {v: k.removeprefix("action:") for k, v in names.items() if k.startswith("action:")}


def _renaming(domain: Domain) -> dict[str, str] | None:
    hit = _RENAMINGS.get(id(domain))
    if hit is not None and hit[0] is domain:
        return hit[1]
    out = _find_renaming(domain)
    if len(_RENAMINGS) >= 32:
        _RENAMINGS.pop(next(iter(_RENAMINGS)))
    _RENAMINGS[id(domain)] = (domain, out)
    return out


def _find_renaming(domain: Domain) -> dict[str, str] | None:
    """Predicates (and ``action:NAME`` keys for actions) → Kejia's names; ``{}`` for Kejia."""
    ref = _kejia()
    if domain is ref:
        return {}
    strip = [(t.name, t.parents) for t in domain.types]
    if strip != [(t.name, t.parents) for t in ref.types]:
        return None
    if [(c.name, c.type) for c in domain.constants] != [(c.name, c.type) for c in ref.constants]:
        return None
    if len(domain.actions) != len(ref.actions):
        return None
    fixed = set(domain.type_names)

    def search(i: int, used: frozenset[str], names: dict[str, str]) -> dict[str, str] | None:
        if i == len(ref.actions):
            return names
        r = ref.actions[i]
        for a in domain.actions:
            if a.name in used or (a.route is None) != (r.route is None):
                continue
            if [p.type for p in a.params] != [p.type for p in r.params]:
                continue
            trial = dict(names)
            if _try(a, r, trial, fixed):
                trial[f"action:{a.name}"] = r.name
                found = search(i + 1, used | {a.name}, trial)
                if found is not None:
                    return found
        return None

    names = search(0, frozenset(), {})
    if names is None:
        return None
    preds = {p.name: p for p in domain.predicates}
    ref_preds = {p.name: p for p in ref.predicates}
    for mine, theirs in names.items():
        if mine.startswith("action:") or mine == ASSUME:
            continue
        p, q = preds.get(mine), ref_preds.get(theirs)
        if p is None or q is None or (p.arg_types, p.fluent) != (q.arg_types, q.fluent):
            return None
    if {names.get(n, n) for n in domain.assumable} != set(ref.assumable):
        return None
    preds_only = {k: v for k, v in names.items() if not k.startswith("action:") and k != v}
    if len(set(preds_only.values())) != len(preds_only):
        return None  # two predicates onto one
    return names


def rename_problem(problem: Problem, names: dict[str, str]) -> Problem:
    """``problem`` with every predicate renamed by ``names`` (nested atoms too)."""
    if not names:
        return problem

    def atom(a: Atom) -> Atom:
        args = tuple(atom(x) if isinstance(x, Atom) else x for x in a.args)
        return Atom(names.get(a.pred, a.pred), args)

    def atoms(s: frozenset[Atom]) -> frozenset[Atom]:
        return frozenset(atom(a) for a in s)

    return Problem(
        atoms(problem.statics),
        atoms(problem.init),
        atoms(problem.goal),
        atoms(problem.goal_not),
        problem.hypotheses,
    )
