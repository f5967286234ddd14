"""Parse ``.hbd`` text into a :class:`~homebot.planning.lang.ast.Domain` with lark.

Syntax errors become :class:`~homebot.errors.InputError` values that say
``file:line:column``, what was found and what was expected.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from importlib import resources
from pathlib import Path
from typing import Any

from lark import Lark, Token, Transformer, v_args
from lark.exceptions import UnexpectedCharacters, UnexpectedEOF, UnexpectedInput, UnexpectedToken

from homebot.errors import InputError
from homebot.limits import MAX_INPUT_BYTES, MAX_NESTING, read_input_text
from homebot.planning.atoms import Atom
from homebot.planning.lang.ast import (
    ActionDecl,
    ConstDecl,
    Domain,
    Effect,
    Literal,
    Param,
    Pos,
    PredDecl,
    RouteAnnotation,
    TypeDecl,
)

__all__ = ["parse_domain", "load_domain_text"]

_KEYWORDS = {
    "NAME": "a name",
    "LPAR": "'('",
    "RPAR": "')'",
    "COMMA": "','",
    "COLON": "':'",
    "LESSTHAN": "'<'",
    "NOT": "'not'",
    "END": "'end'",
    "PRE": "'pre'",
    "ADD": "'add'",
    "DEL": "'del'",
    "IF": "'if'",
    "ACTION": "'action'",
    "PREDKIND": "'static' or 'fluent'",
    "$END": "end of file",
}


@lru_cache(maxsize=1)
def _parser() -> Lark:
    grammar = resources.files("homebot.planning.lang").joinpath("grammar.lark").read_text()
    return Lark(grammar, parser="lalr", propagate_positions=True, maybe_placeholders=False)


def load_domain_text(path: str | Path) -> str:
    """Read a domain file; a missing file is an :class:`InputError`."""
    return read_input_text(Path(path), "domain file", missing="no such domain file")


def _check_nesting(text: str, file: str) -> None:
    """Refuse brackets nested deeper than :data:`~homebot.limits.MAX_NESTING`.

    The tree is built and transformed by recursion; an atom nested a few
    hundred deep would end in a ``RecursionError`` instead of a message.
    """
    depth = 0
    line, col = 1, 0
    comment = False
    for ch in text:
        col += 1
        if ch == "\n":
            line, col, comment = line + 1, 0, False
        elif comment:
            continue
        elif ch == "#":
            comment = True
        elif ch == "(":
            depth += 1
            if depth > MAX_NESTING:
                raise InputError(
                    f"{file}:{line}:{col}",
                    f"brackets nested deeper than {MAX_NESTING} levels",
                    "atoms nest at most one level, as in assume(isPlaced(O, L))",
                )
        elif ch == ")":
            depth = max(0, depth - 1)


def parse_domain(text: str, file: str = "<domain>") -> Domain:
    """Parse domain source text (no type checking: see ``check_domain``)."""
    if len(text) > MAX_INPUT_BYTES:
        raise InputError(file, f"more than {MAX_INPUT_BYTES} characters of domain text")
    _check_nesting(text, file)
    try:
        tree = _parser().parse(text)
    except UnexpectedInput as exc:
        raise _syntax_error(exc, text, file) from None
    return _Builder(file, text).transform(tree)  # type: ignore[no-any-return]


def _syntax_error(exc: UnexpectedInput, text: str, file: str) -> InputError:
    line = getattr(exc, "line", 0) or 0
    col = getattr(exc, "column", 0) or 0
    if isinstance(exc, UnexpectedToken):
        found = "end of file" if exc.token.type == "$END" else repr(str(exc.token))
        expected = sorted({_KEYWORDS.get(t, repr(t.lower())) for t in exc.expected})
        problem = f"syntax error: found {found}, expected {', '.join(expected)}"
    elif isinstance(exc, UnexpectedCharacters):
        at = exc.pos_in_stream or 0
        ch = text[at] if at < len(text) else "?"
        problem = f"syntax error: unexpected character {ch!r}"
    elif isinstance(exc, UnexpectedEOF):
        problem = "syntax error: unexpected end of file (is an 'end' missing?)"
        lines = text.splitlines() or [""]
        line, col = len(lines), len(lines[-1]) + 1
    else:  # pragma: no cover - lark has no other kinds today
        problem = "syntax error"
    hint = ""
    if line:
        src = text.splitlines()[line - 1] if line - 1 < len(text.splitlines()) else ""
        hint = f"near: {src.strip()!r}" if src.strip() else ""
    return InputError(f"{file}:{line}:{col}", problem, hint)


@dataclass(frozen=True)
class _Condition:
    literals: tuple[Literal, ...]


class _Builder(Transformer[Token, Any]):
    def __init__(self, file: str, text: str) -> None:
        super().__init__()
        self.file = file
        self.text = text

    def _pos(self, meta: Any) -> Pos:
        return Pos(self.file, getattr(meta, "line", 0), getattr(meta, "column", 0))

    def _tpos(self, tok: Token) -> Pos:
        return Pos(self.file, tok.line or 0, tok.column or 0)

    def start(self, items: list[Any]) -> Domain:
        name = ""
        types: list[TypeDecl] = []
        consts: list[ConstDecl] = []
        preds: list[PredDecl] = []
        assumable: list[str] = []
        actions: list[ActionDecl] = []
        for it in items:
            if isinstance(it, str):
                name = it
            elif isinstance(it, TypeDecl):
                types.append(it)
            elif isinstance(it, list) and it and isinstance(it[0], ConstDecl):
                consts.extend(it)
            elif isinstance(it, PredDecl):
                preds.append(it)
            elif isinstance(it, tuple):
                assumable.extend(it)
            elif isinstance(it, ActionDecl):
                actions.append(it)
        return Domain(
            name=name,
            types=tuple(types),
            constants=tuple(consts),
            predicates=tuple(preds),
            assumable=tuple(assumable),
            actions=tuple(actions),
            source=self.file,
        )

    def domain_decl(self, items: list[Token]) -> str:
        return str(items[0])

    def type_decl(self, items: list[Token]) -> TypeDecl:
        return TypeDecl(str(items[0]), tuple(str(t) for t in items[1:]), self._tpos(items[0]))

    def const_decl(self, items: list[Token]) -> list[ConstDecl]:
        typ = str(items[-1])
        return [ConstDecl(str(t), typ, self._tpos(t)) for t in items[:-1]]

    def pred_decl(self, items: list[Token]) -> PredDecl:
        kind, name, *args = items
        return PredDecl(
            str(name), tuple(str(a) for a in args), str(kind) == "fluent", self._tpos(name)
        )

    def assumable_decl(self, items: list[Token]) -> tuple[str, ...]:
        return tuple(str(t) for t in items)

    def param(self, items: list[Token]) -> Param:
        return Param(str(items[0]), str(items[1]), self._tpos(items[0]))

    def route(self, items: list[Token]) -> RouteAnnotation:
        return RouteAnnotation(str(items[0]), str(items[1]), self._tpos(items[0]))

    @v_args(meta=True)
    def atom(self, meta: Any, items: list[Any]) -> tuple[Atom, Pos]:
        name = items[0]
        args: list[str | Atom] = []
        for sub, _pos in items[1:]:
            args.append(sub if sub.args else sub.pred)
        return Atom(str(name), tuple(args)), self._tpos(name)

    def literal(self, items: list[Any]) -> Literal:
        if len(items) == 2:
            atom, pos = items[1]
            return Literal(atom, False, pos)
        atom, pos = items[0]
        return Literal(atom, True, pos)

    def condition(self, items: list[Literal]) -> _Condition:
        return _Condition(tuple(items))

    def pre_clause(self, items: list[Literal]) -> tuple[str, tuple[Literal, ...]]:
        return ("pre", tuple(items))

    def _effects(self, items: list[Any], add: bool) -> tuple[str, tuple[Effect, ...]]:
        cond: tuple[Literal, ...] = ()
        if items and isinstance(items[-1], _Condition):
            cond = items[-1].literals
            items = items[:-1]
        return ("eff", tuple(Effect(a, add, cond, p) for a, p in items))

    def add_clause(self, items: list[Any]) -> tuple[str, tuple[Effect, ...]]:
        return self._effects(items, True)

    def del_clause(self, items: list[Any]) -> tuple[str, tuple[Effect, ...]]:
        return self._effects(items, False)

    @v_args(meta=True)
    def action(self, meta: Any, items: list[Any]) -> ActionDecl:
        route: RouteAnnotation | None = None
        if items and isinstance(items[0], RouteAnnotation):
            route = items[0]
            items = items[1:]
        name_tok = items[0]
        params = tuple(i for i in items[1:] if isinstance(i, Param))
        pre: list[Literal] = []
        effects: list[Effect] = []
        for it in items[1:]:
            if isinstance(it, tuple) and it and it[0] == "pre":
                pre.extend(it[1])
            elif isinstance(it, tuple) and it and it[0] == "eff":
                effects.extend(it[1])
        return ActionDecl(
            str(name_tok), params, tuple(pre), tuple(effects), self._tpos(name_tok), route
        )
