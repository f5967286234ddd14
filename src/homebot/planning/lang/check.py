"""Type checking of parsed domains: names, arities, types, what may change.

``check_domain`` returns every problem it finds (for ``homebot domain
check``); ``checked`` raises the first one and returns the domain with the
type of every variable of every action filled in.
"""

from __future__ import annotations

from dataclasses import replace

from homebot.errors import InputError, did_you_mean
from homebot.planning.atoms import Atom, is_variable
from homebot.planning.lang.ast import ActionDecl, Domain, Literal, Pos

__all__ = ["check_domain", "checked", "ASSUME"]

ASSUME = "assume"


def checked(domain: Domain) -> Domain:
    """Check ``domain``; raise the first problem, else return it with variable types."""
    problems, var_types = _check(domain)
    if problems:
        first = problems[0]
        if len(problems) > 1:
            raise InputError(
                first.where, first.problem + f" (and {len(problems) - 1} more)", first.hint
            )
        raise first
    return replace(domain, var_types=var_types)


def check_domain(domain: Domain) -> list[InputError]:
    """Every problem of ``domain``, in source order."""
    return _check(domain)[0]


def _check(domain: Domain) -> tuple[list[InputError], dict[tuple[str, str], str]]:
    c = _Checker(domain)
    c.run()
    c.problems.sort(key=lambda e: _sort_key(e.where))
    return c.problems, c.var_types


def _sort_key(where: str) -> tuple[int, int]:
    parts = where.rsplit(":", 2)
    try:
        return int(parts[-2]), int(parts[-1])
    except (ValueError, IndexError):
        return (0, 0)


class _Checker:
    def __init__(self, domain: Domain) -> None:
        self.d = domain
        self.problems: list[InputError] = []
        self.var_types: dict[tuple[str, str], str] = {}
        self.types = {t.name for t in domain.types}
        self.consts = {c.name: c.type for c in domain.constants}

    def err(self, pos: Pos, problem: str, hint: str = "") -> None:
        self.problems.append(InputError(str(pos), problem, hint))

    def run(self) -> None:
        if not self.d.name:
            self.problems.append(
                InputError(f"{self.d.source}:1:1", "the domain has no 'domain NAME' line")
            )
        self._declarations()
        for a in self.d.actions:
            self._action(a)

    # ---- declarations ---------------------------------------------------
    def _declarations(self) -> None:
        seen: dict[str, Pos] = {}
        for t in self.d.types:
            if t.name in seen:
                self.err(t.pos, f"type {t.name!r} is declared twice (first at {seen[t.name]})")
            seen[t.name] = t.pos
            for parent in t.parents:
                if parent not in self.types:
                    self.err(
                        t.pos, f"unknown parent type {parent!r}", did_you_mean(parent, self.types)
                    )
        self._type_cycles()
        for c in self.d.constants:
            if c.type not in self.types:
                self.err(c.pos, f"unknown type {c.type!r}", did_you_mean(c.type, self.types))
        names: dict[str, Pos] = {}
        for p in self.d.predicates:
            if p.name in names or p.name == ASSUME:
                self.err(p.pos, f"predicate {p.name!r} is declared twice")
            elif p.name in self.types and len(p.arg_types) == 1:
                self.err(p.pos, f"predicate {p.name!r}/1 clashes with the type test {p.name}(X)")
            names[p.name] = p.pos
            for arg_type in p.arg_types:
                if arg_type not in self.types:
                    self.err(
                        p.pos, f"unknown type {arg_type!r}", did_you_mean(arg_type, self.types)
                    )
        for name in self.d.assumable:
            decl = self.d.predicate(name)
            if decl is None or not decl.fluent:
                self.problems.append(
                    InputError(
                        f"{self.d.source}:0:0",
                        f"assumable {name!r} is not a declared fluent",
                        did_you_mean(name, [p.name for p in self.d.predicates if p.fluent]),
                    )
                )
        acts: dict[str, Pos] = {}
        for a in self.d.actions:
            if a.name in acts:
                self.err(a.pos, f"action {a.name!r} is declared twice (first at {acts[a.name]})")
            acts[a.name] = a.pos

    def _type_cycles(self) -> None:
        """A type may not be its own ancestor (``type a < b``, ``type b < a``)."""
        parents = {t.name: t.parents for t in self.d.types}
        for t in self.d.types:
            path = self._path_up(t.parents, t.name, parents)
            if path is not None:
                loop = " < ".join([t.name, *path])
                self.err(t.pos, f"type cycle {loop}", "a type cannot be below itself")

    @staticmethod
    def _path_up(
        start: tuple[str, ...], goal: str, parents: dict[str, tuple[str, ...]]
    ) -> list[str] | None:
        """The chain of parents from ``start`` up to ``goal``, or ``None`` (breadth first)."""
        came: dict[str, str | None] = {s: None for s in start}
        todo = list(start)
        while todo:
            cur = todo.pop(0)
            if cur == goal:
                chain = [cur]
                while (prev := came[chain[-1]]) is not None:
                    chain.append(prev)
                return chain[::-1]
            for nxt in parents.get(cur, ()):
                if nxt not in came:
                    came[nxt] = cur
                    todo.append(nxt)
        return None

    # ---- actions ------------------------------------------------------------
    def _action(self, a: ActionDecl) -> None:
        env: dict[str, str] = {}
        for p in a.params:
            if p.name in env:
                self.err(p.pos, f"parameter {p.name!r} of {a.name} appears twice")
            if not is_variable(p.name):
                self.err(p.pos, f"parameter {p.name!r} must start with an upper-case letter")
            if p.type not in self.types:
                self.err(p.pos, f"unknown type {p.type!r}", did_you_mean(p.type, self.types))
            env[p.name] = p.type
        for lit in a.pre:
            self._literal(a, lit, env, bind=True)
        for e in a.effects:
            local = dict(env)
            for lit in e.condition:
                self._literal(a, lit, local, bind=True)
            self._atom(a, e.atom, e.pos, local, bind=False, effect=True)
        for name, typ in env.items():
            self.var_types[(a.name, name)] = typ
        for e in a.effects:
            for lit in e.condition:
                for n in lit.atom.names:
                    if is_variable(n) and (a.name, n) not in self.var_types:
                        t = self._infer(lit.atom, n)
                        if t:
                            self.var_types[(a.name, n)] = t
        if a.route is not None:
            self._route(a)

    def _infer(self, atom: Atom, var: str) -> str | None:
        decl = self.d.predicate(atom.pred)
        if decl is None:
            return None
        for arg, typ in zip(atom.args, decl.arg_types, strict=False):
            if arg == var:
                return typ
        return None

    def _literal(self, a: ActionDecl, lit: Literal, env: dict[str, str], *, bind: bool) -> None:
        self._atom(a, lit.atom, lit.pos, env, bind=bind and lit.positive, effect=False)

    def _atom(
        self,
        a: ActionDecl,
        atom: Atom,
        pos: Pos,
        env: dict[str, str],
        *,
        bind: bool,
        effect: bool,
    ) -> None:
        if atom.pred == ASSUME:
            if len(atom.args) != 1 or not isinstance(atom.args[0], Atom):
                self.err(pos, "assume(...) takes one fluent atom, e.g. assume(isPlaced(O, L))")
                return
            inner = atom.args[0]
            if inner.pred not in self.d.assumable:
                self.err(
                    pos,
                    f"{inner.pred!r} is not assumable",
                    f"declare it with 'assumable {inner.pred}'",
                )
                return
            self._atom(a, inner, pos, env, bind=bind, effect=False)
            return
        if atom.pred in self.types and len(atom.args) == 1:
            if effect:
                self.err(pos, f"the type {atom.pred!r} cannot be changed by an action")
            self._arg(a, atom.args[0], atom.pred, pos, env, bind, atom.pred)
            return
        decl = self.d.predicate(atom.pred)
        if decl is None:
            known = [p.name for p in self.d.predicates] + list(self.types) + [ASSUME]
            self.err(pos, f"unknown predicate {atom.pred!r}", did_you_mean(atom.pred, known))
            return
        if effect and not decl.fluent:
            self.err(
                pos,
                f"{atom.pred!r} is static: an action cannot change it",
                "declare it 'fluent' if it changes",
            )
        if len(atom.args) != len(decl.arg_types):
            self.err(
                pos,
                f"{atom.pred} takes {len(decl.arg_types)} argument(s), got {len(atom.args)}",
                f"declared as {atom.pred}({', '.join(decl.arg_types)})",
            )
            return
        for arg, typ in zip(atom.args, decl.arg_types, strict=True):
            self._arg(a, arg, typ, pos, env, bind, atom.pred)

    def _arg(
        self,
        a: ActionDecl,
        arg: str | Atom,
        typ: str,
        pos: Pos,
        env: dict[str, str],
        bind: bool,
        pred: str,
    ) -> None:
        if isinstance(arg, Atom):
            self.err(pos, f"nested atom {arg} is only allowed inside assume(...)")
            return
        if is_variable(arg):
            if arg not in env:
                if not bind:
                    self.err(
                        pos,
                        f"variable {arg!r} in {a.name} is not bound",
                        "add it to the parameters or to a positive condition",
                    )
                    return
                env[arg] = typ
                return
            have = env[arg]
            if not (self.d.is_subtype(have, typ) or self.d.is_subtype(typ, have)):
                self.err(pos, f"{arg} has type {have!r} but {pred} expects {typ!r} here")
            return
        if arg not in self.consts:
            self.err(
                pos,
                f"unknown constant {arg!r}",
                did_you_mean(arg, self.consts)
                or "declare it with 'constant NAME : TYPE' or use a variable (upper case)",
            )
            return
        if not self.d.is_subtype(self.consts[arg], typ):
            self.err(pos, f"constant {arg!r} has type {self.consts[arg]!r}, {pred} expects {typ!r}")

    def _route(self, a: ActionDecl) -> None:
        r = a.route
        assert r is not None
        names = a.param_names
        for v in (r.source, r.target):
            if v not in names:
                self.err(r.pos, f"@route names {v!r}, which is not a parameter of {a.name}")
                return
        at = [
            lit
            for lit in a.pre
            if lit.positive
            and r.source in lit.atom.names
            and (decl := self.d.predicate(lit.atom.pred)) is not None
            and decl.fluent
        ]
        if len(at) != 1:
            self.err(
                r.pos,
                f"@route needs exactly one fluent precondition on {r.source} "
                f"(the position, e.g. inRoom(robot, {r.source}))",
            )
            return
        others = set(names) - {r.source, r.target}
        for e in a.effects:
            if others & set(e.atom.names):
                self.err(
                    e.pos,
                    f"@route: the effects of {a.name} may only use {r.source} and "
                    f"{r.target}, not {sorted(others & set(e.atom.names))}",
                )
