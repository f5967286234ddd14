"""Action frames: what a command asks the robot to do, in the paper's form.

A frame has five roles (actor, action, object, source, goal) and one
modifier (number). The paper writes the serving-drink command as::

    action(robot, get, beer, kitchen, jamie)
    number(1, beer)

:class:`Frame` prints exactly that (``str(frame)`` joins the atoms with
``", "``); a role that the command leaves open prints as ``none``.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from enum import StrEnum

__all__ = ["FrameAction", "Frame", "frames_to_json", "NONE"]

NONE = "none"
"""How an open role is written in the paper's form."""


class FrameAction(StrEnum):
    """The four frame actions.

    * ``get``: deliver an object to a person (``goal`` is the person).
    * ``put``: place an object on a location (``goal`` is a location or room).
    * ``find``: find an object or a person (``source`` is where to look).
    * ``go``: go to a room or location (``goal``); to go to a person, the
      person is the ``object`` and the room they are said to be in its
      ``source`` (the paper: source is the object's starting position).
    """

    GET = "get"
    PUT = "put"
    FIND = "find"
    GO = "go"


@dataclass(frozen=True)
class Frame:
    """One action frame.

    Attributes:
        action: what to do.
        object: a category (``beer``) or instance (``beer1``) name; for
            ``find`` and ``go`` it may be a person; ``None`` for a plain ``go``.
        source: the room or location where the object is, or ``None``.
        goal: the person (``get``), location or room (``put``, ``go``), or ``None``.
        number: how many things of ``object`` (1 unless the command counts).
        actor: who does it; always ``"robot"`` today.
        object_is_person: ``True`` when ``object`` names a person (then there
            is no ``number`` modifier).
        person_room: for ``get``, the room the command says the person is in
            ("... to alex *in the bedroom*"); printed as the modifier
            ``person_room(alex, bedroom)`` and read by the task, which looks
            for the person there.

    >>> f = Frame(FrameAction.GET, "beer", "kitchen", "jamie")
    >>> str(f)
    'action(robot, get, beer, kitchen, jamie), number(1, beer)'
    >>> str(Frame(FrameAction.GO, None, None, "study"))
    'action(robot, go, none, none, study)'
    """

    action: FrameAction
    object: str | None
    source: str | None = None
    goal: str | None = None
    number: int = 1
    actor: str = "robot"
    object_is_person: bool = False
    person_room: str | None = None

    @property
    def action_atom(self) -> str:
        """The ``action(...)`` atom in the paper's form."""
        roles = (self.actor, str(self.action), self.object, self.source, self.goal)
        return "action(" + ", ".join(NONE if r is None else r for r in roles) + ")"

    @property
    def modifiers(self) -> tuple[str, ...]:
        """The modifiers: ``number(N, object)`` for a thing, then ``person_room(P, R)``."""
        out: tuple[str, ...] = ()
        if self.object is not None and not self.object_is_person:
            out = (f"number({self.number}, {self.object})",)
        if self.person_room is not None and self.goal is not None:
            out = (*out, f"person_room({self.goal}, {self.person_room})")
        return out

    @property
    def atoms(self) -> tuple[str, ...]:
        """The action atom followed by its modifiers."""
        return (self.action_atom, *self.modifiers)

    def __str__(self) -> str:
        return ", ".join(self.atoms)

    def to_json(self) -> dict[str, str | int | None]:
        """A JSON-able dict: actor, action, object, source, goal, number (and person_room).

        >>> Frame(FrameAction.PUT, "cup", None, "desk", 2).to_json()["number"]
        2
        """
        out: dict[str, str | int | None] = {
            "actor": self.actor,
            "action": str(self.action),
            "object": self.object,
            "source": self.source,
            "goal": self.goal,
            "number": self.number,
        }
        if self.person_room is not None:
            out["person_room"] = self.person_room
        return out


def frames_to_json(frames: Iterable[Frame]) -> list[dict[str, str | int | None]]:
    """The frames as a list of JSON-able dicts (see :meth:`Frame.to_json`)."""
    return [f.to_json() for f in frames]
