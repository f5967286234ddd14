"""What a shortest plan can need: the objects and the rooms, found before solving.

Two prunings of the Kejia domain, each with the argument that makes it safe.

Objects (:func:`relevant_problem`). Objects interact only through the
gripper, so an object that is neither in the goal nor in the robot's hand
can never be part of a shortest plan. Grounding 1000 objects a step is what
this saves.

Rooms (:func:`relevant_rooms`), used in route mode. A route step deletes
every ``isNear(robot, _)``; after it the only applicable actions are another
route step, ``moveTo`` and ``open``. In a plan with the fewest solver steps:

* two route steps in a row are one route step (A→B→C is A→C, which is in
  the route table because routes are the closure of the door graph; C = A
  cannot happen as the second step would then be A→A, which is no route, so
  A→B→A only drops the robot's ``isNear``, and dropping both steps leaves a
  state in which a shorter plan exists: the only action that needs
  ``not isNear(robot, L)`` is ``moveTo(L, _)``, which is then not needed);
* ``open`` is useless: routes follow the doors believed open at the start
  and a door opened later changes no route (so only a goal about doors may
  need it, and such a goal switches the pruning off);
* so a route step into room R is followed by ``moveTo(L, R)``, and that
  ``moveTo`` by an action that needs ``isNear(robot, L)`` (otherwise the
  next ``moveTo``/route step deletes it unused and the ``moveTo`` can go):
  ``pickup``/``findObj`` at a place where a kept object is or is assumed,
  ``give``/``findPerson`` at a person, or ``putdown`` at a placement.
* With one gripper and every kept object named by the goal (the objects
  :func:`relevant_problem` keeps are the goal's and the held ones), a
  ``give`` to a person no goal names, or a ``putdown`` at a place no goal
  names, only parks an object: a person never hands it back, and picking
  it up again later adds a ``putdown``, a ``pickup`` and a ``moveTo``
  without removing any trip the gripper has to make (the rooms visited in
  order are a super-sequence of those of a plan that carries each object
  straight to its goal), so no plan with the fewest solver steps needs it.

Hence the rooms a shortest plan enters are the robot's room, the rooms the
goal names, and the rooms of the places the goal's names and the kept
objects' facts mention. When the premises fail (a held object the goal
does not name, not exactly one gripper, a goal predicate other than
``isHeld``/``isPlaced``/``inRoom``/``isNear``, a ``goal_not``, a domain
whose actions are not exactly the bundled Kejia ones) there is no pruning.
The argument is about solver steps (the planner's first criterion); among
plans with the fewest solver steps the planner minimises the real length
over the kept rooms, and a route through any room still takes the
shortest path of the whole door graph.
"""

from __future__ import annotations

from functools import cache

from homebot.planning.atoms import Atom
from homebot.planning.domain import load_domain
from homebot.planning.lang.ast import Domain
from homebot.planning.problem import Problem

__all__ = ["relevant_problem", "relevant_rooms", "restrict_to_rooms", "is_bundled_kejia"]

#: Goal predicates the room argument covers.
_GOALS = frozenset({"isHeld", "isPlaced", "inRoom", "isNear"})


def relevant_problem(domain: Domain, problem: Problem) -> Problem:
    """Drop objects the goal cannot need: not in the goal, not held, not assumed for the goal."""
    objects = {str(a.args[0]) for a in problem.statics if a.pred == "object" and len(a.args) == 1}
    if not objects:
        return problem
    keep = {n for g in problem.goal | problem.goal_not for n in g.names}
    grippers = {a.args[0] for a in problem.statics if a.pred == "gripper" and len(a.args) == 1}
    holders = grippers | {"robot"}
    for f in problem.init:
        if f.pred in ("inHand", "isHeld"):
            names = set(f.names)
            if names & holders:
                keep |= names & objects
    drop = objects - keep
    if not drop:
        return problem

    return Problem(
        frozenset(a for a in problem.statics if not _mentions(a, drop)),
        frozenset(a for a in problem.init if not _mentions(a, drop)),
        problem.goal,
        problem.goal_not,
        problem.hypotheses,
    )


def _mentions(atom: Atom, names: set[str]) -> bool:
    """True when ``atom`` (nested atoms included) names one of ``names``."""
    for x in atom.args:
        if isinstance(x, str):
            if x in names:
                return True
        elif _mentions(x, names):
            return True
    return False


@cache
def _bundled_kejia() -> Domain:
    return load_domain("kejia")


def is_bundled_kejia(domain: Domain) -> bool:
    """True when ``domain`` has the bundled Kejia domain's types, predicates and actions.

    The room argument is about those actions' exact preconditions and
    effects, so an edited copy (even one that keeps the names) is not pruned.
    """
    ref = _bundled_kejia()
    return domain is ref or (
        domain.actions == ref.actions
        and domain.predicates == ref.predicates
        and domain.types == ref.types
        and domain.constants == ref.constants
    )


def relevant_rooms(domain: Domain, problem: Problem) -> frozenset[str] | None:
    """The rooms a plan with the fewest solver steps may enter, or ``None`` (no bound known).

    ``problem`` should already be :func:`relevant_problem`'s (only kept
    objects); the module docstring gives the argument and its premises.
    """
    if problem.goal_not or not is_bundled_kejia(domain):
        return None
    if any(g.pred not in _GOALS for g in problem.goal):
        return None
    grippers = [a for a in problem.statics if a.pred == "gripper" and len(a.args) == 1]
    objects = {str(a.args[0]) for a in problem.statics if a.pred == "object" and len(a.args) == 1}
    goal_names = {n for g in problem.goal for n in g.names}
    if len(grippers) != 1 or objects - goal_names:
        return None
    rooms = {str(a.args[0]) for a in problem.statics if a.pred == "room" and len(a.args) == 1}
    where: dict[str, set[str]] = {}
    for f in problem.init:
        if f.pred == "inRoom" and len(f.args) == 2:
            thing, room = (str(x) for x in f.args)
            where.setdefault(thing, set()).add(room)
    start = where.get("robot", set())
    if len(start) != 1:
        return None
    seeds = goal_names | objects
    names = set(seeds)
    for f in problem.init:
        fnames = set(f.names)
        if fnames & seeds:
            names |= fnames
    out = set(start)
    for n in names:
        if n in rooms:
            out.add(n)
        out |= where.get(n, set())
    return frozenset(out & rooms)


def restrict_to_rooms(problem: Problem, keep: frozenset[str]) -> Problem:
    """Drop rooms outside ``keep`` and every place in them from the facts the solver sees.

    The plan is still checked against the whole problem; the solver only no
    longer grounds ``moveTo`` and ``open`` for places it will never enter.
    """
    rooms = {str(a.args[0]) for a in problem.statics if a.pred == "room" and len(a.args) == 1}
    gone = rooms - keep
    if not gone:
        return problem
    for f in problem.init:
        if f.pred == "inRoom" and len(f.args) == 2 and str(f.args[1]) in gone:
            thing = str(f.args[0])
            if thing != "robot":
                gone.add(thing)
    goal_names = {n for g in problem.goal for n in g.names}
    gone -= goal_names

    return Problem(
        frozenset(a for a in problem.statics if not _mentions(a, gone)),
        frozenset(a for a in problem.init if not _mentions(a, gone)),
        problem.goal,
        problem.goal_not,
        problem.hypotheses,
    )
