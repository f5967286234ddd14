"""Pairs of adjacent solver steps no shortest plan needs, as constraints for the route encoding.

A constraint here forbids an action at step ``t-1`` followed by another at
step ``t`` when, from any state where both can run, some *strictly
shorter* plan prefix reaches the same state (or the pair can be replaced by
one step of no greater real length). Then a shortest plan that contains the
pair can be rewritten into one, just as short or shorter in real steps,
without it; repeating this ends (each rewrite removes a solver step), so
some shortest plan has no forbidden pair, and the search, which looks at
every number of solver steps up to the best real length
(:mod:`homebot.planning.clingo_planner`), still returns a shortest plan.
The constraints only cut the proofs that no shorter plan exists, which are
where the solver spends its time.

* **Two route steps in a row** (any domain with a compressed ``@route``
  action), ``A → B`` then ``B → C`` with ``C ≠ A``: the route tables hold,
  for every set of doors the two steps need, a variant ``A → C`` needing
  no more of them and no longer than the two together
  (:mod:`homebot.planning.routes`; the doors the second step needs were
  open before the first, since no step of a route changes what routes read,
  :func:`~homebot.planning.routes.routable`). It reaches the state the two
  reach: that a run of moves is one route step with the effects of its ends
  is the premise of route compression itself. ``A → B → A`` is kept (no
  route step goes from a room to itself).
* For the Kejia domain up to a renaming of predicates and actions
  (:func:`~homebot.planning.schema.kejia_actions`):

  * ``moveTo`` then a route step: ``moveTo`` changes only ``isNear(robot,·)``,
    which no route precondition reads and the route step deletes whatever
    it is, so the route step alone reaches the same state.
  * ``moveTo(L1)`` then ``moveTo(L2)``: both delete every ``isNear(robot,·)``
    and add their own, so ``moveTo(L2)`` alone reaches the same state, or,
    when the robot was near ``L2`` already (``moveTo(L2)`` not applicable),
    the pair leads back to the state before it (the robot is near at most
    one place: checked on the initial state; only ``moveTo`` adds
    ``isNear(robot,·)``, deleting the others, because ``findPerson`` adds
    ``isNear(H,·)`` for a human ``H`` and the robot is no human: checked).

Nothing is added for another domain, or without routes.
"""

from __future__ import annotations

from homebot.planning.asp import route_term
from homebot.planning.lang.ast import Domain
from homebot.planning.problem import Problem
from homebot.planning.schema import kejia_actions, kejia_renaming, rename_problem

__all__ = ["dominance_rules"]


def dominance_rules(domain: Domain, problem: Problem, route_actions: frozenset[str]) -> str:
    """Constraints of the ``step(t)`` program that forbid dominated adjacent pairs (see module).

    ``route_actions`` are the ``@route`` actions compressed into route steps.
    """
    rules: list[str] = []
    for name in sorted(route_actions):
        rules.append(f":- route({name},A,B,_,t-1), route({name},B,C,_,t), C != A.")
    acts = kejia_actions(domain)
    if acts is not None and acts.get("moveIn") in route_actions and _one_place(domain, problem):
        move, route = acts["moveTo"], route_term(acts["moveIn"])
        rules.append(f":- occ({move}(_,_),t-1), occ({route}(_,_),t).")
        rules.append(f":- occ({move}(_,_),t-1), occ({move}(_,_),t).")
    return "".join(rule + "\n" for rule in rules)


def _one_place(domain: Domain, problem: Problem) -> bool:
    """The robot is near at most one place initially and is not a human (Kejia's names)."""
    kejia = rename_problem(problem, kejia_renaming(domain) or {})
    near = [a for a in kejia.init if a.pred == "isNear" and a.args[:1] == ("robot",)]
    return len(near) <= 1 and not any(
        a.pred == "human" and a.args == ("robot",) for a in kejia.statics
    )
