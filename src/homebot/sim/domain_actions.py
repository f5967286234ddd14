"""Actions a backend has no handler for, executed by the domain's own semantics.

A user's domain may add actions the simulator was never taught, such as
``wipe(T)`` with the effect ``clean(T)``. The symbolic backend runs them
like this: it writes its truth as planning atoms (the world's objects,
doors and people, the robot's room, what it is near and holds, and every
fluent such actions made true before), checks the action's preconditions
there with :mod:`homebot.planning.semantics`, and on success keeps the
effects. A failed precondition is an honest ``precondition_failed``
outcome that names it.

The world model only knows the simulator's own predicates
(:data:`WORLD_PREDICATES`); an unknown action that would change one of them
(teleport the robot, say) cannot be carried out, so it is refused before
the run starts (:func:`unsupported_actions`).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping

from homebot.knowledge.beliefs import GRIPPER, ROBOT
from homebot.knowledge.policies import omniscient
from homebot.outcome import Outcome, Status
from homebot.planning.atoms import Atom
from homebot.planning.lang.ast import ActionDecl, Domain
from homebot.planning.semantics import model_for
from homebot.world.model import World

__all__ = ["WORLD_PREDICATES", "DomainActions", "unsupported_actions", "effect_predicates"]

WORLD_PREDICATES = frozenset(
    {"inRoom", "isNear", "isPlaced", "isHeld", "inHand", "empty", "open", "locked", "assume"}
)
"""Fluents the simulated world itself models (the bundled ``kejia`` domain's)."""

DURATION = 5.0
"""Simulated seconds an action without its own timing takes."""


def effect_predicates(decl: ActionDecl) -> frozenset[str]:
    """The predicates ``decl`` adds or deletes."""
    return frozenset(e.atom.pred for e in decl.effects)


def unsupported_actions(domain: Domain, handled: Iterable[str]) -> list[tuple[str, str]]:
    """``(action, why)`` for every action of ``domain`` the symbolic backend cannot run."""
    known = set(handled)
    bad = []
    for decl in domain.actions:
        if decl.name in known:
            continue
        touched = sorted(effect_predicates(decl) & WORLD_PREDICATES)
        if touched:
            bad.append((decl.name, f"it changes {', '.join(touched)}, which only skills can do"))
    return bad


class DomainActions:
    """Runs a domain's actions by its semantics against one backend's truth."""

    def __init__(self, domain: Domain) -> None:
        self.domain = domain
        self.extra: frozenset[Atom] = frozenset()
        """Fluents outside the world model that actions made true (e.g. ``clean(table)``)."""

    def handles(self, name: str) -> bool:
        """True when the domain declares the action and it leaves the world model alone."""
        decl = self.domain.action(name)
        return decl is not None and not (effect_predicates(decl) & WORLD_PREDICATES)

    def truth_state(
        self, world: World, room: str, near: str, holders: Mapping[str, str]
    ) -> tuple[frozenset[Atom], frozenset[Atom]]:
        """``(statics, fluents)`` of the truth as planning atoms."""
        b = omniscient(world)
        atoms = {a for a in b.state if not (a.pred == "inRoom" and a.args[0] == ROBOT)}
        atoms.add(Atom("inRoom", (ROBOT, room)))
        if near:
            atoms.add(Atom("isNear", (ROBOT, near)))
        for obj, holder in holders.items():
            atoms.add(Atom("isHeld", (obj, holder)))
            if holder == ROBOT:
                atoms.add(Atom("inHand", (obj, GRIPPER)))
                atoms.discard(Atom("empty", (GRIPPER,)))
        return b.statics, frozenset(atoms) | self.extra

    def execute(
        self,
        name: str,
        args: tuple[str, ...],
        world: World,
        room: str,
        near: str,
        holders: Mapping[str, str],
    ) -> Outcome:
        """Check ``name(args)``'s preconditions in the truth and keep its effects."""
        statics, state = self.truth_state(world, room, near, holders)
        model = model_for(self.domain, statics)
        check, after = model.step(name, args, state)
        if after is None:
            return Outcome(
                Status.PRECONDITION_FAILED, "; ".join(check.failed), duration=DURATION / 2
            )
        self.extra = frozenset(a for a in after if a.pred not in WORLD_PREDICATES)
        return Outcome(Status.SUCCESS, "", duration=DURATION)
