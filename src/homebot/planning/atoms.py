"""Ground and non-ground atoms shared by the planner, the beliefs and the executive.

An :class:`Atom` is ``pred(arg, ...)``; an argument is a name (``str``) or a
nested atom (``assume(isPlaced(o_a3_1,kitchen_table))``). Variables are
names that start with an upper-case letter. The string form is the paper's,
without spaces: ``isPlaced(o_a3_1,kitchen_table)``.
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["Atom", "Term", "parse_atom", "is_variable"]

Term = str  # a name; nested atoms appear as Atom values


@dataclass(frozen=True, order=True)
class Atom:
    """A predicate applied to arguments."""

    pred: str
    args: tuple[str | Atom, ...] = ()

    def __str__(self) -> str:
        if not self.args:
            return self.pred
        return f"{self.pred}({','.join(str(a) for a in self.args)})"

    def __repr__(self) -> str:
        return f"Atom({str(self)!r})"

    @property
    def names(self) -> tuple[str, ...]:
        """Every name in the atom, nested atoms flattened."""
        out: list[str] = []
        for a in self.args:
            if isinstance(a, Atom):
                out.extend(a.names)
            else:
                out.append(a)
        return tuple(out)

    def substitute(self, binding: dict[str, str]) -> Atom:
        """Replace variables by the names ``binding`` gives them."""
        return Atom(
            self.pred,
            tuple(
                a.substitute(binding) if isinstance(a, Atom) else binding.get(a, a)
                for a in self.args
            ),
        )

    def is_ground(self) -> bool:
        """True when no argument is a variable."""
        return not any(is_variable(n) for n in self.names)


def is_variable(name: str) -> bool:
    """Variables start with an upper-case letter (or ``_``)."""
    return bool(name) and (name[0].isupper() or name[0] == "_")


def parse_atom(text: str) -> Atom:
    """Parse ``pred(a,b(c))`` into an :class:`Atom`; raises ``ValueError`` when malformed.

    >>> str(parse_atom("assume( isPlaced(o1, kitchen_table) )"))
    'assume(isPlaced(o1,kitchen_table))'
    """
    atom, rest = _parse(text.strip(), 0)
    if rest != len(text.strip()):
        raise ValueError(f"unexpected text after the atom at column {rest + 1}: {text!r}")
    return atom


def _parse(s: str, i: int) -> tuple[Atom, int]:
    j = i
    while j < len(s) and (s[j].isalnum() or s[j] == "_"):
        j += 1
    name = s[i:j]
    if not name:
        raise ValueError(f"expected a name at column {i + 1}: {s!r}")
    j = _skip(s, j)
    if j >= len(s) or s[j] != "(":
        return Atom(name), j
    j = _skip(s, j + 1)
    args: list[str | Atom] = []
    if j < len(s) and s[j] == ")":
        return Atom(name), j + 1
    while True:
        sub, j = _parse(s, j)
        args.append(sub if sub.args else sub.pred)
        j = _skip(s, j)
        if j < len(s) and s[j] == ",":
            j = _skip(s, j + 1)
            continue
        if j < len(s) and s[j] == ")":
            return Atom(name, tuple(args)), j + 1
        raise ValueError(f"expected ',' or ')' at column {j + 1}: {s!r}")


def _skip(s: str, j: int) -> int:
    while j < len(s) and s[j].isspace():
        j += 1
    return j
