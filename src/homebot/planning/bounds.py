"""Admissible lower bounds on a plan's length, from the tour the goal forces on the robot.

For the Kejia domain up to a renaming of predicates and actions
(:func:`~homebot.planning.schema.kejia_renaming`), :func:`length_bounds`
gives two numbers that no plan beats: the fewest **real** steps
(``moveIn`` counted one by one) and the fewest **solver** steps of the
route encoding (a chain of ``moveIn`` counted once). The ASP search
(:mod:`homebot.planning.clingo_planner`) starts at the solver bound (no
horizon below it can have a plan) and stops as soon as it holds a plan of
the real bound (nothing shorter exists), so whole ranges of horizons are
discharged without a solve. Neither bound removes a plan; they only end
the search earlier, so the plan returned is still a shortest one.

**Events.** Each goal atom that is false now forces actions at places:

* ``isHeld(O, H)`` (``H`` a human) and ``isPlaced(O, L)``: the *first*
  ``pickup`` of ``O`` (event F, at a place where ``O`` is placed now, or is
  assumed to be: then a ``findObj`` there too, since only ``findObj`` and
  ``putdown`` add ``isPlaced`` and no ``putdown`` of ``O`` precedes its first
  ``pickup``), unless ``O`` is in a gripper now; and the last ``give``/
  ``putdown`` of ``O`` (event D, near ``H`` in one of the rooms ``H`` is or
  may be found in, or near ``L``). For ``isPlaced(O, L)`` with ``O``
  assumed at ``L`` the alternative is a ``findObj`` at ``L`` alone; the
  bound takes the smaller.
* ``goal_not isPlaced(O, L)`` with ``O`` placed at ``L`` now: a ``pickup``
  at ``L`` (the only action that deletes ``isPlaced``).
* ``open(D)``: an ``open(D)`` in a room beside ``D`` (no place needed).
* ``inRoom(O, R)`` (``O`` graspable): only ``putdown`` and ``findObj`` add
  an object's ``inRoom``, in the robot's room, and ``pickup`` deletes it.
  So either a ``findObj`` at a place of ``R`` where ``O`` is assumed, or a
  transport: the first ``pickup`` of ``O`` as above, and the last
  ``putdown`` of ``O``, on a placement of ``R``. A ``goal_not`` that is
  false now (``inHand(O, G)`` of the same command) forces no event.

Objects of different goal atoms must differ (else there is no bound).

**Cost of a sequence of events.** Take the events of any plan in the order
the plan does them. Between two consecutive ones the plan does at least
``dist(r, r')`` ``moveIn`` steps (each passes one door; ``dist`` is taken
in the door graph of the doors that can ever be passed: open now or not
locked, as only ``open`` adds ``open`` and it needs ``not locked``, which
nothing deletes), or in the route encoding at least one route step when
``r ≠ r'``. An event at a place ``p`` needs ``isNear(robot, p)``; unless the
previous event was at ``p`` in the same room with no room change in
between, a ``moveTo`` lies strictly between the two (only ``moveTo`` adds
``isNear(robot, ·)``, ``moveIn`` and ``moveTo`` delete the others, so the
robot is near at most one place, which is checked on the initial state).
These moves and ``moveTo`` steps lie in disjoint intervals, and each event's
own actions (``pickup``, ``findObj``, ``give``/``putdown``, ``open``) are
distinct actions of distinct objects and doors. So the plan is at least as
long as the cheapest sequence of events that obeys the constraints below,
which :func:`_tour` finds by Dijkstra over (position, status of each goal
atom): at most a few hundred states for four objects.

**Grippers.** An object between its last ``pickup`` and its D occupies a
gripper, and a gripper holds one object. If an object is released between
its F and its D (put down and picked up again), that costs at least two
more actions (the release and the later ``pickup``, neither of them F or D):
the search may *park* a carried object for +2, after which it occupies no
gripper. An object that is never released occupies a gripper from F to D,
so at most as many unparked objects are carried at once as there are
grippers. A ``goal_not`` object may stay in hand to the end (occupying its
gripper) or be released for +1. If no gripper is empty now, every object in
one is no goal's, and some event needs a ``pickup``, a release of one of
them precedes the first ``pickup``: +1.

**Deliveries to one person need no parking.** When the goal only hands
objects to one human ``H`` (known in one room ``R``), none is in a gripper
now, and the robot has one gripper, empty now, the real bound forbids
parking; no plan is shorter than that. Let ``d`` be the door distance to
``R`` and, at any moment, ``Φ = 2·Σ d(room of o) − d(room of the robot)``
over the objects not yet handed over (an object is where its first
``pickup`` is until then, and with the robot while carried). A ``moveIn``
changes ``Φ`` by at most one: carrying the one object the gripper holds,
``2Δ − Δ``; carrying none, ``−Δ``; ``|Δ| ≤ 1``. From the first ``pickup``
(of object ``j``, robot and objects where they start) to the last hand-over
(``Φ = 0``) a plan thus makes at least ``2·Σ d(L_o) − d(L_j)`` moves, and
before it at least ``dist(start, L_j)``: exactly the moves of the tour that
fetches ``j`` first and then each other object in its own trip from ``H``.
Its ``moveTo`` steps are ``2k − [the robot starts near L_j]`` for ``k``
objects. A plan that parks ``p ≥ 1`` times does ``2p`` more gripper
actions, and its ``moveTo`` steps are at least ``2k − 1`` (in the
alternating sequence of pickups and releases every hand-over at ``H``
differs in place from the pickup before it and from the pickup after it,
never at ``H``), so it is longer than that tour as well.

**Transports into one room need no parking either.** The same holds when
every goal atom is ``inRoom(O, R)`` for one room ``R``, each object's first
``pickup`` can only be outside ``R`` (else the goal held already, or a
``findObj`` alone would do, which the premise excludes), and every
``goal_not`` is false now. The moves: ``Φ`` as above over every goal
object (``d`` its room's distance to ``R``) changes by at most one per
``moveIn`` and ends at ``−d(robot) ≤ 0``, since the last ``putdown`` of
each object is in ``R``; so again at least ``dist(start, L_j) + 2·Σ d(L_o)
− d(L_j)``. The ``moveTo`` steps: in the order of a plan's first pickups
(F) and last putdowns (D), consecutive events at different places have a
``moveTo`` between them, as does the first event unless the robot starts
near it. F and D never share a place (F is outside ``R``). Two consecutive
F at one place need a release of the first object in between, which is
not its last (its D comes later); two consecutive D at one place (of
``a`` then ``b``) need a ``pickup`` of ``b`` in between that is not its
first, so an earlier release of ``b`` that is not its last. Charge each
such pair to that release: a release is charged at most once as an F pair
(its object's F is the pair's first event) and once as a D pair (the
pair's second event is its object's D). Each such release and the
``pickup`` after it are two gripper actions beyond the tour's ``2k``, so
the plan's ``moveTo`` steps fall short of ``2k − [start near L_j]`` by at
most its extra gripper actions, and it is no shorter than the tour.

**Closed doors.** A plan opens no door but the goal's ``open(D)`` ones (it
moves only through doors open now and the goal's: distances in that
graph), or it opens another door (one more action, distances in the graph
of every passable door). The bound is the smaller of the two. Each kind
keeps its own pair of bounds (:attr:`LengthBounds.modes`): a plan of
exactly ``h`` solver steps is of a kind whose solver bound is at most
``h``, so it has at least that kind's real bound
(:meth:`LengthBounds.real_at`); the planner skips every horizon whose bound
is no better than a plan it holds.

**Hints.** The real bound's cheapest sequence, when it parks nothing, is
also written as ``#heuristic`` lines (:attr:`LengthBounds.hints`): its
``moveTo``, ``findObj``, ``pickup``, ``give``/``putdown`` and ``open`` at
the solver steps they would take. When the cheapest sequence opens another
door (its distances go through a door closed now), the ``open`` of the one
closed door on its ways is placed too, in the room on the near side
(:meth:`_Facts.hints`); :attr:`LengthBounds.hint_horizon` is the number of
solver steps of the hinted plan, the horizon the planner tries first.
The planner passes them (with ``--heuristic=Domain``) for goals of several
atoms. A domain heuristic only orders clingo's decisions; the search stays
complete and its constraints unchanged, so no plan is cut. When the
sequence is a plan, clingo's first model is it and, having the real
bound's length, ends the search.

Outside these premises (another domain, goal predicate or ``goal_not``
predicate, an object named twice, a robot near several places or in
several rooms, a gripper state that is not consistent) there is no bound
and the search runs as it would without one.
"""

from __future__ import annotations

import heapq
from collections import deque
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field
from itertools import product

from homebot.planning.atoms import Atom
from homebot.planning.lang.ast import Domain
from homebot.planning.problem import Problem
from homebot.planning.schema import kejia_actions, kejia_renaming, rename_problem

__all__ = ["LengthBounds", "length_bounds"]

_INF = 10**9

#: A position: (place the robot is near or None, room).
_Pos = tuple[str | None, str]


@dataclass(frozen=True)
class LengthBounds:
    """No plan has fewer real steps than ``real``, or fewer route-encoding steps than ``solver``."""

    real: int
    solver: int
    #: ``#heuristic`` lines that steer clingo to a plan of the cheapest event
    #: sequence (guidance only: they change which model is tried first).
    hints: tuple[str, ...] = field(default=(), compare=False, repr=False)
    #: the solver steps of the hinted plan: the horizon at which it can be found
    hint_horizon: int | None = field(default=None, compare=False, repr=False)
    #: ``(solver, real)`` per kind of plan (opens no door but the goal's, opens
    #: another): a plan of that kind has at least ``solver`` solver and
    #: ``real`` real steps (:meth:`real_at`)
    modes: tuple[tuple[int, int], ...] = field(default=(), compare=False, repr=False)

    def real_at(self, horizon: int) -> int:
        """No plan of exactly ``horizon`` solver steps has fewer real steps than this.

        A plan is of one of the kinds of :attr:`modes`, and has at least as
        many real steps as solver steps; with no kinds known, :attr:`real`.
        """
        if not self.modes:
            return max(horizon, self.real)
        return max(horizon, min((r for s, r in self.modes if s <= horizon), default=_INF))


@dataclass(frozen=True)
class _Option:
    """Where an event may happen, and the actions it costs there."""

    place: str | None
    room: str
    actions: int


@dataclass(frozen=True)
class _Item:
    """What one goal atom forces: a transport (F then D), a single visit, or a ``goal_not`` pickup.

    ``first`` is empty for a transport whose object is in a gripper now.
    """

    kind: str  # "transport" | "visit" | "remove"
    first: tuple[_Option, ...]
    last: tuple[_Option, ...] = ()
    carried: bool = False
    #: the goal atom's object (or door) and its predicate, for the hints
    obj: str = ""
    goal: str = ""


_TODO, _CARRY, _PARKED, _DONE = 0, 1, 2, 3

#: One event of a cheapest sequence: (goal atom's index, what, where); what is
#: "first", "last", "visit", "release" or "park".
_Step = tuple[int, str, "_Option | None"]


def length_bounds(domain: Domain, problem: Problem) -> LengthBounds | None:
    """Lower bounds on the real and the solver length of every plan (module docstring), or ``None``.

    The paper's Table 3 (a beer assumed on the kitchen table, for Jamie in
    the study) has an 11-step plan, and no plan is shorter:

    >>> from homebot.knowledge.policies import make_beliefs
    >>> from homebot.planning.domain import load_domain
    >>> from homebot.world.io import load_world
    >>> beliefs = make_beliefs(load_world("kejia_home"), "map_and_people")
    >>> beliefs = beliefs.assume("o_a3_1", "beer", "kitchen_table")
    >>> problem = beliefs.problem([Atom("isHeld", ("o_a3_1", "jamie"))])
    >>> length_bounds(load_domain("kejia"), problem)
    LengthBounds(real=11, solver=7)
    """
    names = kejia_renaming(domain)
    if names is None:
        return None
    facts = _Facts(rename_problem(problem, names))
    if not facts.ok:
        return None
    variants = facts.items()
    if variants is None:
        return None
    if not variants:
        return LengthBounds(0, 0)
    goal_doors = facts.goal_doors
    passable = facts.passable_doors()
    closed_only = facts.open_doors | goal_doors
    out: list[int] = []
    modes: list[tuple[int, int]] = []  # (no door opened, another door opened): real, solver
    opens = facts.doors_to_open(variants, closed_only)
    for solver in (False, True):
        park = solver or not facts.one_delivery(variants)
        a, items, path = facts.tour(variants, facts.distances(closed_only), solver, park)
        b, b_items, b_path = facts.tour(variants, facts.distances(passable), solver, park)
        b = b + opens if b < _INF else _INF
        best = min(a, b)
        if not solver:
            # a cheapest sequence, a hint for the solver: doors are opened on its way if needed
            witness = (items, path, False) if a == best else (b_items, b_path, True)
            modes = [(a, a), (b, b)]
        else:
            modes = [(a, modes[0][0]), (b, modes[1][0])]
        if best >= _INF:
            return None  # unreachable even relaxed: the solver says so itself
        out.append(best)
    hints: tuple[str, ...] = ()
    horizon = None
    if witness[1]:
        found = facts.hints(witness[0], witness[1], domain, opens=opens if witness[2] else 0)
        if found is not None:
            hints, horizon = found
    kinds = tuple(m for m in modes if m[0] < _INF and m[1] < _INF)
    return LengthBounds(out[0], out[1], hints, horizon, kinds)


class _Facts:
    """The initial state read in Kejia's names, and the events of the goal."""

    def __init__(self, problem: Problem) -> None:
        self.problem = problem
        init, statics = problem.init, problem.statics
        self.ok = True
        rooms = [str(a.args[1]) for a in init if a.pred == "inRoom" and a.args[0] == "robot"]
        near = [str(a.args[1]) for a in init if a.pred == "isNear" and a.args[0] == "robot"]
        if len(rooms) != 1 or len(near) > 1:
            self.ok = False
            rooms = rooms or [""]
        self.start: _Pos = (near[0] if near else None, rooms[0])
        self.grippers = {
            str(a.args[0]) for a in statics if a.pred == "gripper" and len(a.args) == 1
        }
        self.humans = {str(a.args[0]) for a in statics if a.pred == "human" and len(a.args) == 1}
        self.graspable = {str(a.args[0]) for a in statics if a.pred == "graspable"}
        self.placements = {
            str(a.args[0])
            for a in statics
            if a.pred == "isPlacement" and len(a.args) == 2 and a.args[1] == "true"
        }
        self.doors: dict[str, tuple[str, str]] = {}
        for a in statics:
            if a.pred == "door" and len(a.args) == 3:
                self.doors[str(a.args[0])] = (str(a.args[1]), str(a.args[2]))
        self.room_of: dict[str, set[str]] = {}
        self.placed: dict[str, set[str]] = {}
        self.assumed: dict[str, set[str]] = {}
        self.in_hand: dict[str, str] = {}
        self.empty = {str(a.args[0]) for a in init if a.pred == "empty"}
        self.open_doors = {str(a.args[0]) for a in init if a.pred == "open"}
        self.locked = {str(a.args[0]) for a in init if a.pred == "locked"}
        maybe_near: dict[str, set[str]] = {}
        for a in init:
            if a.pred == "inRoom" and len(a.args) == 2:
                self.room_of.setdefault(str(a.args[0]), set()).add(str(a.args[1]))
            elif a.pred == "isPlaced":
                self.placed.setdefault(str(a.args[0]), set()).add(str(a.args[1]))
            elif a.pred == "inHand":
                obj, grip = str(a.args[0]), str(a.args[1])
                if grip in self.in_hand.values() or grip in self.empty or obj in self.in_hand:
                    self.ok = False
                self.in_hand[obj] = grip
            elif a.pred == "assume" and a.args and isinstance(a.args[0], Atom):
                inner = a.args[0]
                if inner.pred == "isPlaced":
                    self.assumed.setdefault(str(inner.args[0]), set()).add(str(inner.args[1]))
                elif inner.pred == "isNear":
                    maybe_near.setdefault(str(inner.args[0]), set()).add(str(inner.args[1]))
        # a human is found where it is now or, by findPerson, in the room of a place it may be near
        self.human_rooms = {
            h: set(self.room_of.get(h, set()))
            | {r for p in maybe_near.get(h, set()) for r in self.room_of.get(p, set())}
            for h in self.humans
        }
        self.goal_doors: set[str] = set()

    def location_rooms(self, place: str) -> set[str]:
        """The rooms of a place (a location's is fixed; a human's: every room it may be in)."""
        if place in self.humans:
            return self.human_rooms.get(place, set())
        return self.room_of.get(place, set())

    def items(self) -> list[list[_Item]] | None:
        """Each goal atom's alternatives (false now), or ``None`` outside the premises."""
        p = self.problem
        out: list[list[_Item]] = []
        objects: list[str] = []
        for g in sorted(p.goal, key=str):
            if g in p.init:
                continue
            if g.pred == "open" and len(g.args) == 1:
                door = str(g.args[0])
                if door not in self.doors or door in self.locked:
                    return None
                self.goal_doors.add(door)
                sides = self.doors[door]
                opts = tuple(_Option(None, r, 1) for r in sorted(set(sides)))
                out.append([_Item("visit", opts, obj=door, goal="open")])
                continue
            if len(g.args) == 2 and g.pred == "inRoom" and str(g.args[0]) in self.graspable:
                into = self._into_room(str(g.args[0]), str(g.args[1]))
                if not into:
                    return None
                objects.append(str(g.args[0]))
                out.append(into)
                continue
            if len(g.args) != 2 or g.pred not in ("isHeld", "isPlaced"):
                return None
            obj, where = str(g.args[0]), str(g.args[1])
            objects.append(obj)
            if g.pred == "isHeld" and where not in self.humans:
                return None
            if g.pred == "isPlaced" and where in self.humans:
                return None
            alts: list[_Item] = []
            if g.pred == "isPlaced" and where in self.assumed.get(obj, set()):
                alts.append(_Item("visit", self._at(where, 1), obj=obj, goal="find"))
            if g.pred == "isHeld" or where in self.placements:
                last = self._at(where, 1)
                if obj in self.in_hand:
                    alts.append(_Item("transport", (), last, True, obj, g.pred))
                elif obj in self.graspable:
                    alts.append(_Item("transport", self._firsts(obj), last, False, obj, g.pred))
            alts = [a for a in alts if (a.first or a.carried) and (a.kind == "visit" or a.last)]
            if not alts:
                return None
            out.append(alts)
        for g in sorted(p.goal_not, key=str):
            if g not in p.init:
                continue  # false now: a plan keeps it false (checked by the solver), no event
            if g.pred != "isPlaced" or len(g.args) != 2:
                return None
            obj, where = str(g.args[0]), str(g.args[1])
            objects.append(obj)
            first = self._at(where, 1)
            if not first:
                return None
            out.append([_Item("remove", first, obj=obj)])
        if len(set(objects)) != len(objects):
            return None
        return out

    def one_delivery(self, variants: Sequence[Sequence[_Item]]) -> bool:
        """Only transports to one destination room, no object in hand, one empty gripper.

        The destination is one human known in one room (``isHeld``) or one
        room (``inRoom``, every first pickup outside it); a ``goal_not`` must
        be false now (it forces no event). The premise of the real bound
        without parking (module docstring).
        """
        if len(self.grippers) != 1 or self.in_hand or not self.empty >= self.grippers:
            return False
        goal, init = self.problem.goal, self.problem.init
        if any(g in init for g in self.problem.goal_not):
            return False
        if not all(len(alts) == 1 and alts[0].kind == "transport" for alts in variants):
            return False
        if all(g.pred == "inRoom" for g in goal):
            rooms = {str(g.args[1]) for g in goal}
            return len(rooms) == 1 and all(
                o.room not in rooms for alts in variants for o in alts[0].first
            )
        if any(g.pred != "isHeld" for g in goal):
            return False
        humans = {str(g.args[1]) for g in goal}
        return len(humans) == 1 and len(self.human_rooms.get(next(iter(humans)), set())) == 1

    def doors_to_open(self, variants: Sequence[Sequence[_Item]], doors: set[str]) -> int:
        """The fewest doors beyond ``doors`` a plan that opens one must open (at least 1).

        Rooms joined through ``doors`` form components. The start's, and for a
        goal atom with one alternative each component holding every option
        of one of its events, are visited by any plan; its walk joins them through the
        doors it opens, each joining at most two components: ``k`` of them
        need ``k − 1`` doors.
        """
        comp: dict[str, int] = {}
        adj: dict[str, list[str]] = {}
        for d in doors:
            a, b = self.doors[d]
            adj.setdefault(a, []).append(b)
            adj.setdefault(b, []).append(a)

        def component(room: str) -> int:
            if room not in comp:
                mark = len(set(comp.values())) + 1
                stack = [room]
                comp[room] = mark
                while stack:
                    for nxt in adj.get(stack.pop(), ()):
                        if nxt not in comp:
                            comp[nxt] = mark
                            stack.append(nxt)
            return comp[room]

        forced = {component(self.start[1])}
        for alts in variants:
            if len(alts) != 1:
                continue  # several ways to reach this goal atom: none is forced
            for opts in (alts[0].first, alts[0].last):
                rooms = {component(o.room) for o in opts}
                if len(rooms) == 1:
                    forced |= rooms
        return max(1, len(forced) - 1)

    def hints(
        self, items: Sequence[_Item], path: Sequence[_Step], domain: Domain, *, opens: int = 0
    ) -> tuple[tuple[str, ...], int] | None:
        """``#heuristic`` lines (``step(t)`` program) for the route encoding's plan of ``path``.

        Each event's ``moveTo`` and actions at the solver step they would take
        (a route step first when the room changes), and the number of solver
        steps of that plan; ``None`` when the sequence parks or releases an
        object (no single action to name). With ``opens`` (the doors the bound
        counts, :meth:`doors_to_open`) the sequence's
        distances were taken through doors closed now: each way then follows
        a shortest path with the fewest closed doors, and before the first
        closed door of a way the plan goes to the room on this side (a route
        step) and opens it; ``None`` unless exactly ``opens`` doors are opened so
        (then the plan has the bound's length: ``opens`` ``open`` steps more).
        """
        acts = kejia_actions(domain)
        if acts is None:
            return None
        t = 0
        pos = self.start
        out: list[str] = []
        opened: set[str] = set()
        usable = self.passable_doors() if opens else self.open_doors | self.goal_doors

        def at(action: str, args: tuple[str, ...]) -> None:
            nonlocal t
            t += 1
            body = ", ".join(a for a in args if a == "G")
            term = f"{acts[action]}({','.join(args)})"
            cond = "gripper(G), " if body else ""
            out.append(f"#heuristic occ({term},t) : {cond}t = {t}. [1,true]")

        for k, what, opt in path:
            item = items[k]
            if opt is None:
                return None
            if opens and opt.room != pos[1]:
                for door, side in self._closed_on_way(pos[1], opt.room, usable, opened):
                    if door in self.goal_doors:
                        return None  # its own visit opens it: no single order to name
                    if side != pos[1]:
                        t += 1  # the route step to this side of the door
                        pos = (None, side)
                    at("open", (door,))
                    opened.add(door)
            if opt.room != pos[1]:
                t += 1  # the route step: the solver picks its variant
            if opt.place is not None and (opt.place, opt.room) != pos:
                at("moveTo", (opt.place, opt.room))
            pos = (opt.place if opt.place is not None else pos[0], opt.room)
            if opt.place is None and what == "visit":
                at("open", (item.obj,))
                opened.add(item.obj)
            elif what == "visit" or (what == "first" and opt.actions == 2):
                at("findObj", (item.obj, str(opt.place)))
            if what == "first":
                at("pickup", (item.obj, str(opt.place), "G"))
            elif what == "last":
                verb = "give" if item.goal == "isHeld" else "putdown"
                at(verb, (item.obj, str(opt.place), "G"))
        if opens and len(opened - self.goal_doors) != opens:
            return None
        return tuple(out), t

    def _closed_on_way(
        self, src: str, dst: str, doors: set[str], opened: set[str]
    ) -> list[tuple[str, str]]:
        """The doors closed now (and not in ``opened``) on a shortest way from ``src`` to ``dst``.

        Each with the room on the near side. Of the shortest ways through
        ``doors`` the one passing the fewest such doors (Dijkstra on
        (length, closed doors), ties by name).
        """
        adj: dict[str, list[tuple[str, str]]] = {}
        for d in sorted(doors):
            a, b = self.doors[d]
            adj.setdefault(a, []).append((b, d))
            adj.setdefault(b, []).append((a, d))
        seen: dict[str, tuple[int, int]] = {src: (0, 0)}
        back: dict[str, tuple[str, str]] = {}
        heap: list[tuple[int, int, str]] = [(0, 0, src)]
        while heap:
            n, c, room = heapq.heappop(heap)
            if seen.get(room, (_INF, _INF)) < (n, c):
                continue
            if room == dst:
                break
            for nxt, d in adj.get(room, ()):
                shut = d not in self.open_doors and d not in opened
                key = (n + 1, c + (1 if shut else 0))
                if key < seen.get(nxt, (_INF, _INF)):
                    seen[nxt] = key
                    back[nxt] = (room, d)
                    heapq.heappush(heap, (key[0], key[1], nxt))
        if dst not in back and dst != src:
            return []
        way: list[tuple[str, str]] = []
        room = dst
        while room != src:
            prev, d = back[room]
            if d not in self.open_doors and d not in opened:
                way.append((d, prev))
            room = prev
        return list(reversed(way))

    def _into_room(self, obj: str, room: str) -> list[_Item]:
        """The alternatives of ``inRoom(obj, room)`` (false now) for a graspable object.

        Only ``putdown`` and ``findObj`` add ``inRoom`` of an object, in the
        robot's room: a ``findObj`` at a place of ``room`` where ``obj`` is
        assumed, or the object carried there (its first ``pickup``, then a
        ``putdown`` on a placement of ``room``: the last one, as a ``pickup``
        deletes ``inRoom``).
        """
        alts: list[_Item] = []
        found = [o for L in sorted(self.assumed.get(obj, set())) for o in self._at(L, 1)]
        found = [o for o in found if o.room == room]
        if found:
            alts.append(_Item("visit", tuple(found), obj=obj, goal="find"))
        last = tuple(
            _Option(L, room, 1)
            for L in sorted(self.placements)
            if room in self.room_of.get(L, set())
        )
        first = () if obj in self.in_hand else self._firsts(obj)
        if last and (first or obj in self.in_hand):
            alts.append(_Item("transport", first, last, obj in self.in_hand, obj, "inRoom"))
        return alts

    def _at(self, place: str, actions: int) -> tuple[_Option, ...]:
        return tuple(_Option(place, r, actions) for r in sorted(self.location_rooms(place)))

    def _firsts(self, obj: str) -> tuple[_Option, ...]:
        """Where the first pickup of ``obj`` may be: placed now (1 action), assumed (+ findObj)."""
        placed = self.placed.get(obj, set())
        out = [o for place in sorted(placed) for o in self._at(place, 1)]
        out += [
            o for place in sorted(self.assumed.get(obj, set()) - placed) for o in self._at(place, 2)
        ]
        return tuple(out)

    def passable_doors(self) -> set[str]:
        """Doors that can ever be passed: open now, or not locked (``locked`` is never deleted)."""
        return {d for d in self.doors if d in self.open_doors or d not in self.locked}

    def distances(self, doors: Iterable[str]) -> Callable[[str, str], int]:
        """Room-to-room door counts through ``doors`` (breadth-first, computed on demand)."""
        adj: dict[str, list[str]] = {}
        for d in doors:
            a, b = self.doors[d]
            adj.setdefault(a, []).append(b)
            adj.setdefault(b, []).append(a)
        cache: dict[str, dict[str, int]] = {}

        def dist(a: str, b: str) -> int:
            if a == b:
                return 0
            if a not in cache:
                seen = {a: 0}
                queue = deque([a])
                while queue:
                    cur = queue.popleft()
                    for nxt in adj.get(cur, ()):
                        if nxt not in seen:
                            seen[nxt] = seen[cur] + 1
                            queue.append(nxt)
                cache[a] = seen
            return cache[a].get(b, _INF)

        return dist

    def tour(
        self,
        variants: Sequence[Sequence[_Item]],
        dist: Callable[[str, str], int],
        solver: bool,
        park: bool = True,
    ) -> tuple[int, tuple[_Item, ...], tuple[_Step, ...]]:
        """The cheapest event sequence over every choice of alternatives (module docstring)."""
        best: tuple[int, tuple[_Item, ...], tuple[_Step, ...]] = (_INF, (), ())
        for items in product(*variants):
            picks = any(i.first and i.kind != "visit" for i in items)
            held_goal = any(i.carried for i in items)
            free = (
                1
                if picks and self.grippers and not self.empty and self.in_hand and not held_goal
                else 0
            )
            cost, path = _tour(items, self.start, len(self.grippers), dist, solver, park)
            if cost + free < best[0]:
                best = (cost + free, tuple(items), path if not free else ())
        return best


def _tour(
    items: Sequence[_Item],
    start: _Pos,
    grippers: int,
    dist: Callable[[str, str], int],
    solver: bool,
    park: bool = True,
) -> tuple[int, tuple[_Step, ...]]:
    """Dijkstra over (position, statuses): the cheapest order of the items' events, and it."""
    status0 = tuple(_CARRY if i.carried else _TODO for i in items)
    if sum(s == _CARRY for s in status0) > grippers:
        return _INF, ()

    def move(pos: _Pos, opt: _Option) -> tuple[int, _Pos]:
        d = dist(pos[1], opt.room)
        if d >= _INF:
            return _INF, pos
        steps = (1 if d else 0) if solver else d
        if opt.place is None:
            return steps, (pos[0] if opt.room == pos[1] else None, opt.room)
        near = opt.place == pos[0] and opt.room == pos[1]
        return steps + (0 if near else 1), (opt.place, opt.room)

    def final(status: tuple[int, ...]) -> bool:
        return all(
            s == _DONE or (s == _CARRY and item.kind == "remove")
            for s, item in zip(status, items, strict=True)
        )

    seen: dict[tuple[_Pos, tuple[int, ...]], int] = {}
    heap: list[tuple[int, int, _Pos, tuple[int, ...]]] = [(0, 0, start, status0)]
    parent: dict[tuple[_Pos, tuple[int, ...]], tuple[tuple[_Pos, tuple[int, ...]], _Step]] = {}
    tie = 0
    while heap:
        cost, _, pos, status = heapq.heappop(heap)
        if seen.get((pos, status), _INF) < cost:
            continue
        if final(status):
            path: list[_Step] = []
            key = (pos, status)
            while key in parent:
                key, step = parent[key]
                path.append(step)
            return cost, tuple(reversed(path))
        carrying = sum(s == _CARRY for s in status)
        nexts: list[tuple[int, _Pos, tuple[int, ...], _Step]] = []
        for k, item in enumerate(items):
            s = status[k]

            def to(new: int, k: int = k, s: tuple[int, ...] = status) -> tuple[int, ...]:
                return s[:k] + (new,) + s[k + 1 :]

            if s == _TODO:
                if item.kind == "visit":
                    for opt in item.first:
                        c, p = move(pos, opt)
                        nexts.append((cost + c + opt.actions, p, to(_DONE), (k, "visit", opt)))
                elif carrying < grippers:
                    for opt in item.first:
                        c, p = move(pos, opt)
                        nexts.append((cost + c + opt.actions, p, to(_CARRY), (k, "first", opt)))
            elif s == _CARRY and item.kind == "remove":
                nexts.append((cost + 1, pos, to(_DONE), (k, "release", None)))  # anywhere
            elif s in (_CARRY, _PARKED) and item.kind == "transport":
                if s == _CARRY and park:
                    nexts.append((cost + 2, pos, to(_PARKED), (k, "park", None)))
                for opt in item.last:
                    c, p = move(pos, opt)
                    nexts.append((cost + c + opt.actions, p, to(_DONE), (k, "last", opt)))
        for c, p, st, step in nexts:
            if c >= _INF:
                continue
            if c < seen.get((p, st), _INF):
                seen[(p, st)] = c
                parent[(p, st)] = ((pos, status), step)
                tie += 1
                heapq.heappush(heap, (c, tie, p, st))
    return _INF, ()
