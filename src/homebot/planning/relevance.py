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
* ``open`` is useful only for a door the goal names or one a later route
  step passes (see below for the rooms that keeps);
* so a route step into room R is followed by ``open`` or ``moveTo(L, R)``, and that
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
objects' facts mention. Every step of the argument removes steps or
merges route steps into no longer ones, so it holds for the real length
too, which the planner minimises. Three more kinds of goal keep it:

* ``open(D)`` in the goal: the route step before the ``open`` ends on a
  side of ``D``; both sides are kept.
* A closed door that could shorten a route (:func:`useful_enablers`): a
  route step may end beside it for the ``open``; the planner adds the rooms
  from which it can be opened (:func:`enabler_places`) until nothing changes.
* A held object the goal does not name, or a ``goal_not isPlaced(O, L)``:
  the object has to be parked. Parking costs a ``moveTo`` and a ``putdown``
  wherever it happens, so when the robot's room (for a held object) or the
  object's room (for ``goal_not``, a placement other than ``L``) has a
  placement, parking there is no longer than parking in any other room on
  the way, and no other room is needed; else there is no pruning.

A ``goal_not inHand(O, G)`` of an object the goal puts into a room (the
task layer's "put ... in the living room") is implied by the goal when
``O`` starts at one place and not in hand (:func:`_implied_by_the_goal`),
so it changes no plan and no room.

When the premises fail (not exactly one gripper, another goal or
``goal_not`` predicate, no spare placement, a domain that is not Kejia's
up to renaming after backward relevance) there is no pruning. A route
through any room still takes the shortest path of the whole door graph.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Mapping
from functools import cache

from homebot.planning.atoms import Atom, is_variable
from homebot.planning.domain import load_domain
from homebot.planning.lang.ast import Domain
from homebot.planning.problem import Problem
from homebot.planning.routes import Edge
from homebot.planning.semantics import Model, unify

__all__ = [
    "relevant_problem",
    "relevant_rooms",
    "restrict_to_rooms",
    "is_bundled_kejia",
    "useful_enablers",
    "enabler_places",
]

#: Goal predicates the room argument covers.
_GOALS = frozenset({"isHeld", "isPlaced", "inRoom", "isNear"})


def relevant_problem(domain: Domain, problem: Problem) -> Problem:
    """Drop objects the goal cannot need: not in the goal, not held, not assumed for the goal.

    The argument is the Kejia actions' (objects meet only through the
    gripper), so it applies to a domain whose relevant actions are those up
    to renaming (:func:`~homebot.planning.schema.kejia_renaming`); any other
    domain's problem is returned as it is.
    """
    from homebot.planning.schema import kejia_renaming, relevant_domain, rename_problem

    renaming = kejia_renaming(relevant_domain(domain, problem))
    if renaming is None:
        return problem
    if renaming:
        back = {v: k for k, v in renaming.items()}
        kejia = relevant_problem(_bundled_kejia(), rename_problem(problem, renaming))
        return rename_problem(kejia, back)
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


def kejia_domain() -> Domain:
    """The bundled Kejia domain (loaded once): the names the room argument is written in."""
    return _bundled_kejia()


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
    """The rooms a shortest plan may need to enter, or ``None`` (no bound known).

    ``problem`` should already be :func:`relevant_problem`'s (only kept
    objects); the module docstring gives the argument and its premises.
    The rooms from which a useful closed door can be opened are added by
    the planner (:func:`useful_enablers`, :func:`enabler_places`).
    """
    if not is_bundled_kejia(domain):
        return None
    grippers = [a for a in problem.statics if a.pred == "gripper" and len(a.args) == 1]
    if len(grippers) != 1:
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
    (start_room,) = start
    placements = {
        str(a.args[0])
        for a in problem.statics
        if a.pred == "isPlacement" and len(a.args) == 2 and a.args[1] == "true"
    }
    out = set(start)
    for g in problem.goal:
        if g.pred in _GOALS:
            continue
        if g.pred == "open" and len(g.args) == 1:  # opened from either side of the door
            out |= _door_rooms(problem, str(g.args[0]))
            continue
        return None
    for g in problem.goal_not:
        if _implied_by_the_goal(problem, g):
            continue
        # the object must leave the place: a spare placement in its room parks it at no extra cost
        if not (g.pred == "isPlaced" and len(g.args) == 2):
            return None
        obj, loc = (str(x) for x in g.args)
        spare = {p for p in placements if p != loc and where.get(p) == where.get(obj)}
        if not spare or len(where.get(obj, set())) != 1:
            return None
    objects = {str(a.args[0]) for a in problem.statics if a.pred == "object" and len(a.args) == 1}
    goal_names = {n for g in problem.goal | problem.goal_not for n in g.names}
    if objects - goal_names and not any(where.get(p) == start for p in placements):
        return None  # a held object no goal names is parked in the robot's room, if it can be
    seeds = goal_names | objects
    names = set(seeds)
    for f in problem.init:
        fnames = set(f.names)
        if fnames & seeds:
            names |= fnames
    for n in names:
        if n in rooms:
            out.add(n)
        out |= where.get(n, set())
    out.add(start_room)
    return frozenset(out & rooms)


def _implied_by_the_goal(problem: Problem, g: Atom) -> bool:
    """``goal_not inHand(O, G)`` that every state reaching ``inRoom(O, R)`` of the goal keeps.

    With ``O`` not in hand now and at one place (placed or assumed there,
    not both), ``O`` is in a gripper or in one room, never both: ``pickup``
    deletes its room, ``putdown`` and the one ``findObj`` add one. So the
    goal's ``inRoom(O, R)`` already makes ``inHand(O, G)`` false, and the
    plans are those of the goal alone: the room argument holds unchanged.
    """
    if g.pred != "inHand" or len(g.args) != 2 or g in problem.init:
        return False
    obj = g.args[0]
    if not any(x.pred == "inRoom" and x.args[0] == obj for x in problem.goal):
        return False
    places = {
        a.args[1]
        for a in problem.init
        if a.pred == "isPlaced" and len(a.args) == 2 and a.args[0] == obj
    }
    assumed = [
        a.args[0]
        for a in problem.init
        if a.pred == "assume" and a.args and isinstance(a.args[0], Atom)
        if a.args[0].pred == "isPlaced" and a.args[0].args[0] == obj
    ]
    in_hand = any(a.pred == "inHand" and a.args[0] == obj for a in problem.init)
    return not in_hand and len(places) + len(assumed) == 1


def _door_rooms(problem: Problem, door: str) -> set[str]:
    return {
        str(a.args[1])
        for a in problem.statics
        if a.pred == "door" and len(a.args) == 3 and a.args[0] == door
    }


def useful_enablers(
    domain: Domain,
    model: Model,
    problem: Problem,
    edges: Mapping[str, tuple[Edge, ...]],
    places: frozenset[str] | None,
) -> frozenset[Atom]:
    """The fluents (closed doors) whose edges could shorten a route between ``places``.

    An edge from ``a`` to ``b`` that needs ``f`` can shorten the way from
    ``u`` to ``v`` only if ``d(u,a) + 1 + d(b,v)`` is less than the way
    through the edges open now, with ``d`` the distance when every edge
    that can be opened is open (a lower bound). A fluent no such pair
    gains from is never worth its enabling step: a plan through it is
    never shorter, whichever other fluents are made true. Fluents the goal
    names are kept too (``places`` ``None``: every place counts).
    """
    out: set[Atom] = set()
    goal = problem.goal | problem.goal_not
    for action_edges in edges.values():
        needed = {f for e in action_edges for f in e.needs}
        if not needed:
            continue
        every = _distances(action_edges)
        now = _distances(tuple(e for e in action_edges if not e.needs))
        nodes = sorted({e.src for e in action_edges} | {e.dst for e in action_edges})
        ends = nodes if places is None else [n for n in nodes if n in places]
        for e in action_edges:
            if not e.needs or e.needs <= out:
                continue
            if e.needs & goal or any(
                _d(every, u, e.src) + 1 + _d(every, e.dst, v) < _d(now, u, v)
                for u in ends
                for v in ends
            ):
                out |= e.needs
    return frozenset(out)


def _d(dist: dict[str, dict[str, int]], u: str, v: str) -> float:
    if u == v:
        return 0
    return dist.get(u, {}).get(v, float("inf"))


def _distances(edges: tuple[Edge, ...]) -> dict[str, dict[str, int]]:
    adj: dict[str, list[str]] = {}
    for e in edges:
        adj.setdefault(e.src, []).append(e.dst)
    out: dict[str, dict[str, int]] = {}
    for src in adj:
        dist = {src: 0}
        queue = deque([src])
        while queue:
            cur = queue.popleft()
            for nxt in adj.get(cur, ()):
                if nxt not in dist:
                    dist[nxt] = dist[cur] + 1
                    queue.append(nxt)
        out[src] = dist
    return out


def enabler_places(domain: Domain, model: Model, enablers: frozenset[Atom]) -> frozenset[str]:
    """The places from which an action can make an enabler true (the rooms beside a door).

    For every action that adds the fluent, its position precondition (the
    fluent the route actions hold the robot's position in) bound through the
    action's static preconditions; an action with no position precondition
    adds nothing (it can run anywhere).
    """
    fluents = model.fluent_predicates
    positions: list[Atom] = []
    for a in domain.actions:
        if a.route is not None:
            src = a.route.source
            for lit in a.pre:
                if lit.positive and src in lit.atom.names and lit.atom.pred in fluents:
                    positions.append(lit.atom.substitute({src: "POS__"}))
    out: set[str] = set()
    for f in enablers:
        for a in domain.actions:
            for e in a.effects:
                b = unify(e.atom, f, {}) if e.add else None
                if b is None:
                    continue
                statics = tuple(lit for lit in a.pre if lit.atom.pred not in fluents)
                at = [
                    (lit, pb)
                    for lit in a.pre
                    if lit.positive
                    for pos in positions
                    if (pb := unify(pos, lit.atom.substitute(b), {})) is not None
                ]
                for _lit, pb in at:
                    var = pb["POS__"]
                    for sol in model.solutions(statics, b, frozenset()):
                        if var in sol:
                            out.add(sol[var])
                        elif not is_variable(var):
                            out.add(var)
    return frozenset(out)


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
