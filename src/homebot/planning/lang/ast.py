"""The abstract syntax of homebot's readable action language (``.hbd`` files).

Every node carries the :class:`Pos` where it was written, so that the type
checker and the translator can point at the file, line and column.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from homebot.planning.atoms import Atom

__all__ = [
    "Pos",
    "TypeDecl",
    "ConstDecl",
    "PredDecl",
    "Literal",
    "Effect",
    "Param",
    "RouteAnnotation",
    "ActionDecl",
    "Domain",
]


@dataclass(frozen=True)
class Pos:
    """A place in a source file (1-based line and column)."""

    file: str
    line: int
    column: int

    def __str__(self) -> str:
        return f"{self.file}:{self.line}:{self.column}"


@dataclass(frozen=True)
class TypeDecl:
    """``type human < agent, place``."""

    name: str
    parents: tuple[str, ...]
    pos: Pos


@dataclass(frozen=True)
class ConstDecl:
    """``constant robot : agent``."""

    name: str
    type: str
    pos: Pos


@dataclass(frozen=True)
class PredDecl:
    """``fluent isPlaced(object, location)`` or ``static door(door, room, room)``."""

    name: str
    arg_types: tuple[str, ...]
    fluent: bool
    pos: Pos


@dataclass(frozen=True)
class Literal:
    """An atom, maybe negated (``not isNear(robot, L)``)."""

    atom: Atom
    positive: bool
    pos: Pos

    def __str__(self) -> str:
        return str(self.atom) if self.positive else f"not {self.atom}"


@dataclass(frozen=True)
class Effect:
    """``add``/``del`` of one atom, under a (possibly empty) condition."""

    atom: Atom
    add: bool
    condition: tuple[Literal, ...]
    pos: Pos


@dataclass(frozen=True)
class Param:
    """A typed action parameter ``O: object``."""

    name: str
    type: str
    pos: Pos


@dataclass(frozen=True)
class RouteAnnotation:
    """``@route(from: R1, to: R2)``: the action moves along edges from R1 to R2.

    A planner may replace a chain of such steps by one route step computed
    outside the solver, and expand it back into the individual steps.
    """

    source: str
    target: str
    pos: Pos


@dataclass(frozen=True)
class ActionDecl:
    """One action with typed parameters, preconditions and effects."""

    name: str
    params: tuple[Param, ...]
    pre: tuple[Literal, ...]
    effects: tuple[Effect, ...]
    pos: Pos
    route: RouteAnnotation | None = None

    @property
    def param_names(self) -> tuple[str, ...]:
        """The parameter names, in order."""
        return tuple(p.name for p in self.params)


@dataclass(frozen=True)
class Domain:
    """A parsed (and, after :func:`~homebot.planning.lang.check.check_domain`, checked) domain."""

    name: str
    types: tuple[TypeDecl, ...]
    constants: tuple[ConstDecl, ...]
    predicates: tuple[PredDecl, ...]
    assumable: tuple[str, ...]
    actions: tuple[ActionDecl, ...]
    source: str = ""
    var_types: dict[tuple[str, str], str] = field(default_factory=dict, compare=False)

    def predicate(self, name: str) -> PredDecl | None:
        """The declaration of predicate ``name``, or ``None``."""
        for p in self.predicates:
            if p.name == name:
                return p
        return None

    def action(self, name: str) -> ActionDecl | None:
        """The action called ``name``, or ``None``."""
        for a in self.actions:
            if a.name == name:
                return a
        return None

    @property
    def type_names(self) -> tuple[str, ...]:
        """Every declared type."""
        return tuple(t.name for t in self.types)

    def supertypes(self, name: str) -> tuple[str, ...]:
        """``name`` and every type above it."""
        out: list[str] = []
        todo = [name]
        parents = {t.name: t.parents for t in self.types}
        while todo:
            cur = todo.pop()
            if cur in out:
                continue
            out.append(cur)
            todo.extend(parents.get(cur, ()))
        return tuple(out)

    def is_subtype(self, sub: str, sup: str) -> bool:
        """True when ``sub`` is ``sup`` or below it."""
        return sup in self.supertypes(sub)
