"""Every ground action applicable in a state, by the domain's own semantics.

What a step-by-step agent may do next (:mod:`homebot.env`, the random
baseline of :mod:`homebot.agents`): each action's preconditions are matched
against the state (:meth:`homebot.planning.semantics.Model.solutions`), and a
parameter no precondition binds ranges over the objects of its type.
"""

from __future__ import annotations

from itertools import product

from homebot.planning.atoms import Atom
from homebot.planning.lang.ast import Domain
from homebot.planning.plan import GroundAction
from homebot.planning.semantics import model_for

__all__ = ["applicable_actions"]


def applicable_actions(
    domain: Domain, statics: frozenset[Atom], state: frozenset[Atom]
) -> list[GroundAction]:
    """The applicable ground actions of ``domain`` in ``state``, sorted by their text."""
    model = model_for(domain, statics)
    typed: dict[str, list[str]] = {}
    for a in model.statics:
        if len(a.args) == 1 and isinstance(a.args[0], str):
            typed.setdefault(a.pred, []).append(a.args[0])
    found: set[GroundAction] = set()
    for decl in domain.actions:
        names = decl.param_names
        for b in model.solutions(decl.pre, {}, state):
            free = [p for p in decl.params if p.name not in b]
            choices = [sorted(typed.get(p.type, ())) for p in free]
            for values in product(*choices):
                full = {**b, **{p.name: v for p, v in zip(free, values, strict=True)}}
                args = tuple(str(full[n]) for n in names)
                if model.check(decl.name, args, state).ok:
                    found.add(GroundAction(decl.name, args))
    return sorted(found, key=str)
