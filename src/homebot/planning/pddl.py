"""PDDL export of a homebot domain and of one planning problem.

``domain_to_pddl`` and ``problem_to_pddl`` write PDDL 1.2/ADL text that Fast
Downward's translator and unified-planning's ``PDDLReader`` accept (both are
tested); :class:`PlanDecoder` turns the plan a classical planner prints back
into homebot's :class:`~homebot.planning.plan.GroundAction` values.

How the readable language maps to PDDL:

* **Types with several parents.** ``type human < agent, place`` has two
  parents; PDDL's ``:types`` allows one. Each type keeps its *first* parent
  in the PDDL tree (``human - agent``). A type whose members the tree no
  longer holds together (``place``: its subtype ``human`` now sits under
  ``agent``) is *tested*: parameters of that type get the lowest tree type
  that covers every subtype (``thing``) and a static precondition
  ``(is_place ?l)``, and the problem lists ``is_place`` for every member.
  (``either`` types would do too, but unified-planning's reader does not
  take them; static unary predicates are plain STRIPS that every parser
  and grounder handles.)
* **Type tests** in preconditions (``human(H)``) vanish when the parameter's
  type already implies them and become ``is_T`` tests otherwise.
* **Assumptions**: ``assume(isPlaced(O, L))`` is the ordinary predicate
  ``(assume_isPlaced ?o ?l)``, so a classical planner plans with open-world
  hypotheses exactly like the ASP planner.
* **Free precondition variables** (``R1``, ``R2`` of ``open(D)``) become
  ``exists``; if an effect uses one, it becomes an extra trailing PDDL
  parameter instead (PDDL cannot say "the binding the precondition found"),
  which :class:`PlanDecoder` drops again.
* **Conditional effects** (``del inRoom(O, R) if inRoom(robot, R)``) become
  ``forall`` over the condition's new variables with a ``when``.
* **Names**: types are written ``T_t`` and a predicate named like an action
  or a constant ``p_p`` (``open_p``): PDDL keeps types, predicates and
  objects apart, but unified-planning's reader refuses one name for two
  things, and type and predicate names never come back in a plan. PDDL is
  case-insensitive (Fast Downward prints ``movein``), so names that differ
  only in case are refused, and the decoder maps the planner's names back
  to homebot's spelling.

Requirements are declared as the domain needs them (``:negative-preconditions``
only when some literal is negated, and so on); ``:strips`` and ``:typing``
always.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path

from homebot.errors import InputError
from homebot.fileio import atomic_write_text
from homebot.planning.atoms import Atom, is_variable
from homebot.planning.lang.ast import ActionDecl, Domain, Effect, Literal
from homebot.planning.lang.check import ASSUME
from homebot.planning.plan import GroundAction
from homebot.planning.problem import Problem

__all__ = [
    "domain_to_pddl",
    "problem_to_pddl",
    "write_pddl",
    "PlanDecoder",
    "Encoding",
    "ROOT",
]

#: PDDL's root type.
ROOT = "object"
#: Appended to every type name: PDDL types never come back in a plan, and a
#: name used for a type and a predicate or object (``door``, ``gripper``) is
#: legal PDDL that unified-planning's reader still refuses.
TYPE_SUFFIX = "_t"
#: Appended to a predicate named like an action or constant (``open``), for the same reason.
PRED_SUFFIX = "_p"
#: Words a PDDL name must not be.
_RESERVED = frozenset(
    {"object", "either", "and", "or", "not", "forall", "exists", "when", "imply", "number"}
)


# ---- types ------------------------------------------------------------------
@dataclass(frozen=True)
class Encoding:
    """How the domain's names and type DAG become PDDL: a type tree, ``is_T`` tests, names.

    Attributes:
        parent: every homebot type → its PDDL tree parent (a homebot type, or ``""``
            for PDDL's root).
        pddl: every homebot type → its PDDL name.
        tested: the types that get a static ``is_T`` predicate.
        cover: every homebot type → the homebot type whose PDDL type its
            parameters are declared with: itself, unless the tree split its
            members, then their lowest common tree ancestor (``""``: PDDL's root).
        preds: every declared predicate → its PDDL name.
    """

    parent: Mapping[str, str]
    pddl: Mapping[str, str]
    tested: frozenset[str]
    cover: Mapping[str, str]
    preds: Mapping[str, str]

    @classmethod
    def of(cls, domain: Domain) -> Encoding:
        """The encoding of ``domain``'s types."""
        parent = {t.name: (t.parents[0] if t.parents else "") for t in domain.types}
        pddl = {t.name: f"{t.name}{TYPE_SUFFIX}" for t in domain.types}
        _unique_ci(pddl.values(), f"{domain.source}: types", "type")

        def chain(t: str) -> list[str]:
            out = []
            while t:
                out.append(t)
                t = parent.get(t, "")
            return out

        cover: dict[str, str] = {}
        split: set[str] = set()
        for t in domain.types:
            subs = [s.name for s in domain.types if domain.is_subtype(s.name, t.name)]
            if all(t.name in chain(s) for s in subs):
                cover[t.name] = t.name
                continue
            split.add(t.name)
            common = chain(subs[0])
            for s in subs[1:]:
                common = [c for c in common if c in chain(s)]
            cover[t.name] = common[0] if common else ""
        tested = set(split)
        for a in domain.actions:
            ptypes = {p.name: p.type for p in a.params}
            lits = list(a.pre) + [c for e in a.effects for c in e.condition]
            for lit in lits:
                if _is_type_atom(domain, lit.atom) and not (
                    lit.positive and _implied(domain, lit.atom, ptypes)
                ):
                    tested.add(lit.atom.pred)
        taken = {a.name.lower() for a in domain.actions} | {
            c.name.lower() for c in domain.constants
        }
        preds = {
            p.name: f"{p.name}{PRED_SUFFIX}" if p.name.lower() in taken else p.name
            for p in domain.predicates
        }
        return cls(parent, pddl, frozenset(tested), cover, preds)

    def param_type(self, t: str) -> str:
        """The PDDL type of a parameter or variable of homebot type ``t``."""
        c = self.cover.get(t, "")
        return self.pddl[c] if c else ROOT

    def test_pred(self, t: str) -> str:
        """The name of the static predicate that tests membership of ``t``."""
        return f"is_{t}"


def _is_type_atom(domain: Domain, atom: Atom) -> bool:
    return len(atom.args) == 1 and atom.pred in domain.type_names


def _implied(domain: Domain, atom: Atom, var_types: dict[str, str]) -> bool:
    (arg,) = atom.args
    if isinstance(arg, Atom):
        return False
    typ = var_types.get(arg) or next((c.type for c in domain.constants if c.name == arg), "")
    return bool(typ) and domain.is_subtype(typ, atom.pred)


def _unique_ci(names: Iterable[str], where: str, kind: str) -> None:
    seen: dict[str, str] = {}
    for n in names:
        low = n.lower()
        if low in seen and seen[low] != n:
            raise InputError(
                where,
                f"{kind} names {seen[low]!r} and {n!r} differ only in case",
                "PDDL is case-insensitive: rename one of them",
            )
        seen[low] = n


# ---- domain -----------------------------------------------------------------
def domain_to_pddl(domain: Domain) -> str:
    """The PDDL domain text of a checked ``domain`` (see the module docstring)."""
    enc = Encoding.of(domain)
    out = _Writer(domain, enc)
    return out.domain()


class _Writer:
    def __init__(self, domain: Domain, enc: Encoding) -> None:
        self.d = domain
        self.enc = enc
        self.needs: set[str] = {":strips", ":typing"}
        self.pred_names = self._predicate_names()

    def _predicate_names(self) -> list[str]:
        names = [self.enc.preds[p.name] for p in self.d.predicates]
        names += [f"{ASSUME}_{n}" for n in self.d.assumable]
        names += [self.enc.test_pred(t) for t in sorted(self.enc.tested)]
        seen: set[str] = set()
        for n in names:
            if n in seen:
                raise InputError(
                    f"{self.d.source}: predicates",
                    f"the PDDL predicate {n!r} is needed twice (a declared predicate clashes "
                    "with an assume_/is_ predicate of the export)",
                    "rename the declared predicate",
                )
            seen.add(n)
        _unique_ci(names, f"{self.d.source}: predicates", "predicate")
        _unique_ci([a.name for a in self.d.actions], f"{self.d.source}: actions", "action")
        return names

    def domain(self) -> str:
        enc = self.enc
        types = []
        for t in self.d.types:
            par = self.enc.parent[t.name]
            types.append(f"    {enc.pddl[t.name]} - {enc.pddl[par] if par else ROOT}")
        consts = [f"    {c.name} - {enc.pddl[c.type]}" for c in self.d.constants]
        preds = []
        for p in self.d.predicates:
            preds.append(f"    ({enc.preds[p.name]}{_sig(p.arg_types, enc)})")
        for n in self.d.assumable:
            decl = self.d.predicate(n)
            if decl is None:  # the checker refuses this; an unchecked domain may not
                raise InputError(
                    f"{self.d.source}: assumable {n}", "is not a declared predicate", "declare it"
                )
            preds.append(f"    ({ASSUME}_{n}{_sig(decl.arg_types, enc)})")
        for tested in sorted(enc.tested):
            preds.append(f"    ({enc.test_pred(tested)} ?x - {enc.param_type(tested)})")
        actions = [self.action(a) for a in self.d.actions]
        reqs = " ".join(
            r
            for r in (
                ":strips",
                ":typing",
                ":negative-preconditions",
                ":existential-preconditions",
                ":conditional-effects",
            )
            if r in self.needs
        )
        parts = [
            f"; generated by homebot from {self.d.source or self.d.name}",
            f"(define (domain {self.d.name})",
            f"  (:requirements {reqs})",
            "  (:types\n" + "\n".join(types) + ")" if types else "",
            "  (:constants\n" + "\n".join(consts) + ")" if consts else "",
            "  (:predicates\n" + "\n".join(preds) + ")",
            *actions,
            ")",
        ]
        return "\n".join(p for p in parts if p) + "\n"

    # ---- actions ------------------------------------------------------------
    def action(self, a: ActionDecl) -> str:
        vt = {p.name: p.type for p in a.params}
        names = _VarNames(a.param_names)
        pre_vars = _vars(lit.atom for lit in a.pre)
        free = [v for v in pre_vars if v not in vt]
        eff_vars = set(_vars(e.atom for e in a.effects))
        eff_vars |= set(_vars(c.atom for e in a.effects for c in e.condition))
        hoisted = [v for v in free if v in eff_vars]
        exists = [v for v in free if v not in eff_vars]
        params = [f"{names[p.name]} - {self.enc.param_type(p.type)}" for p in a.params]
        params += [f"{names[v]} - {self._var_type(a, v)}" for v in hoisted]
        conds: list[str] = []
        for p in a.params:
            if p.type in self.enc.tested and self.enc.cover[p.type] != p.type:
                conds.append(f"({self.enc.test_pred(p.type)} {names[p.name]})")
        conds += [c for lit in a.pre if (c := self.literal(lit, names, vt))]
        pre = _and(conds)
        if exists:
            self.needs.add(":existential-preconditions")
            qv = " ".join(f"{names[v]} - {self._var_type(a, v)}" for v in exists)
            pre = f"(exists ({qv}) {pre})"
        bound = set(vt) | set(hoisted) | set(exists)
        effs = [self.effect(a, e, names, vt, bound) for e in a.effects]
        lines = [
            f"  (:action {a.name}",
            f"    :parameters ({' '.join(params)})",
        ]
        if conds or exists:
            lines.append(f"    :precondition {pre}")
        lines.append(f"    :effect {_and(effs)})")
        return "\n".join(lines)

    def effect(
        self, a: ActionDecl, e: Effect, names: _VarNames, vt: dict[str, str], bound: set[str]
    ) -> str:
        atom = self.atom(e.atom, names)
        eff = atom if e.add else f"(not {atom})"
        if not e.condition:
            return eff
        self.needs.add(":conditional-effects")
        cond = _and([c for lit in e.condition if (c := self.literal(lit, names, vt))])
        new = [v for v in _vars(c.atom for c in e.condition) if v not in bound]
        when = f"(when {cond} {eff})"
        if not new:
            return when
        qv = " ".join(f"{names[v]} - {self._var_type(a, v)}" for v in new)
        return f"(forall ({qv}) {when})"

    def _var_type(self, a: ActionDecl, var: str) -> str:
        t = self.d.var_types.get((a.name, var))
        return self.enc.param_type(t) if t else ROOT

    def literal(self, lit: Literal, names: _VarNames, vt: dict[str, str]) -> str:
        """PDDL text of ``lit``, or ``""`` when typing already makes it true."""
        if not lit.positive:
            self.needs.add(":negative-preconditions")
        if _is_type_atom(self.d, lit.atom) and lit.positive and _implied(self.d, lit.atom, vt):
            return ""
        text = self.atom(lit.atom, names)
        return text if lit.positive else f"(not {text})"

    def atom(self, atom: Atom, names: _VarNames) -> str:
        return atom_to_pddl(self.d, self.enc, atom, names.get)


def _sig(arg_types: tuple[str, ...], enc: Encoding) -> str:
    return "".join(f" ?a{i} - {enc.param_type(t)}" for i, t in enumerate(arg_types, 1))


def _and(parts: list[str]) -> str:
    if len(parts) == 1:
        return parts[0]
    return "(and " + " ".join(parts) + ")"


def _vars(atoms: Iterable[Atom]) -> list[str]:
    out: list[str] = []
    for atom in atoms:
        for n in atom.names:
            if is_variable(n) and n not in out:
                out.append(n)
    return out


class _VarNames:
    """homebot variable → PDDL variable (lower case, made unique: PDDL ignores case)."""

    def __init__(self, first: Iterable[str]) -> None:
        self._map: dict[str, str] = {}
        self._used: set[str] = set()
        for v in first:
            self[v]  # noqa: B018 - reserve the parameters' names first

    def __getitem__(self, var: str) -> str:
        if var not in self._map:
            base = "?" + (var.lower().lstrip("_") or "v")
            name, i = base, 2
            while name in self._used:
                name, i = f"{base}_{i}", i + 1
            self._used.add(name)
            self._map[var] = name
        return self._map[var]

    def get(self, name: str) -> str:
        return self[name] if is_variable(name) else name


def atom_to_pddl(
    domain: Domain, enc: Encoding, atom: Atom, term: Callable[[str], str] | None = None
) -> str:
    """``atom`` as a PDDL atom (``assume(p(..))`` → ``(assume_p ..)``, ``T(x)`` → ``(is_T x)``).

    ``term`` maps each name (variables included) to its PDDL spelling; by
    default names are kept.
    """
    fn: Callable[[str], str] = term if term is not None else str
    if atom.pred == ASSUME and len(atom.args) == 1 and isinstance(atom.args[0], Atom):
        inner = atom.args[0]
        return _app(f"{ASSUME}_{inner.pred}", [fn(str(a)) for a in inner.args])
    if _is_type_atom(domain, atom):
        return _app(enc.test_pred(atom.pred), [fn(str(atom.args[0]))])
    return _app(enc.preds.get(atom.pred, atom.pred), [fn(str(a)) for a in atom.args])


def _app(pred: str, args: list[str]) -> str:
    return f"({pred}{''.join(' ' + a for a in args)})"


# ---- problem ----------------------------------------------------------------
def problem_to_pddl(domain: Domain, problem: Problem, name: str = "homebot_problem") -> str:
    """The PDDL problem text for ``problem`` over ``domain_to_pddl(domain)``.

    Objects get the most specific type their type atoms give; facts on
    predicates the domain does not declare are left out (no action can read
    them). Raises :class:`InputError` for a goal the export cannot say (a
    type or an unknown predicate) or for names PDDL cannot tell apart.
    """
    enc = Encoding.of(domain)
    types = set(domain.type_names)
    consts = {c.name: c.type for c in domain.constants}
    typed: dict[str, list[str]] = {}
    facts: list[Atom] = []
    for a in sorted(problem.statics):
        if len(a.args) == 1 and a.pred in types and isinstance(a.args[0], str):
            typed.setdefault(a.args[0], []).append(a.pred)
        else:
            facts.append(a)
    names = set(problem.names()) | {n for g in problem.goal | problem.goal_not for n in g.names}
    for n in names:
        if n.lower() in _RESERVED:
            raise InputError(f"problem: name {n!r}", "is a PDDL keyword", "rename it")
    _unique_ci(sorted(names | set(consts)), "problem: names", "object")
    used = _types_by_use(
        domain, list(problem.statics | problem.init | problem.goal | problem.goal_not)
    )
    objects: dict[str, str] = {}
    for n in sorted(names - set(consts)):
        # a name the beliefs give no type (an object only the goal names) is
        # typed by the predicates it appears in: every object is declared with
        # a type of the domain (PDDL readers refuse an undeclared one)
        objects[n] = _most_specific(domain, n, typed.get(n, [])) or _lowest(domain, used.get(n, []))
    member = dict(objects) | consts
    init: list[str] = []
    for t in sorted(enc.tested):
        for n, typ in sorted(member.items()):
            if typ and domain.is_subtype(typ, t):
                init.append(f"({enc.test_pred(t)} {n})")
    known = {p.name for p in domain.predicates}
    for a in facts + sorted(problem.init):
        if _declared(domain, a, known):
            init.append(atom_to_pddl(domain, enc, a))
    goal: list[str] = []
    for g, positive in [(g, True) for g in sorted(problem.goal)] + [
        (g, False) for g in sorted(problem.goal_not)
    ]:
        if _is_type_atom(domain, g) or not _declared(domain, g, known):
            raise InputError(
                f"goal {g}",
                "a PDDL goal must be a fluent or static predicate of the domain",
                "types cannot be goals",
            )
        text = atom_to_pddl(domain, enc, g)
        goal.append(text if positive else f"(not {text})")
    obj_lines = [
        f"    {n} - {enc.pddl[t]}" if t else f"    {n}" for n, t in sorted(objects.items())
    ]
    return (
        f"(define (problem {name})\n"
        f"  (:domain {domain.name})\n"
        "  (:objects\n" + "\n".join(obj_lines) + ")\n"
        "  (:init\n" + "\n".join(f"    {f}" for f in init) + ")\n"
        f"  (:goal (and {' '.join(goal)}))\n"
        ")\n"
    )


def _types_by_use(domain: Domain, atoms: list[Atom]) -> dict[str, list[str]]:
    """Every name → the declared argument types of the places it fills in ``atoms``."""
    out: dict[str, list[str]] = {}
    for a in atoms:
        if a.pred == ASSUME and len(a.args) == 1 and isinstance(a.args[0], Atom):
            a = a.args[0]
        decl = domain.predicate(a.pred)
        if decl is None or len(decl.arg_types) != len(a.args):
            continue
        for arg, typ in zip(a.args, decl.arg_types, strict=True):
            if isinstance(arg, str) and typ in domain.type_names:
                out.setdefault(arg, []).append(typ)
    return out


def _lowest(domain: Domain, types: list[str]) -> str:
    """The most specific of ``types`` that every other one contains (``""``: none such)."""
    for t in sorted(set(types)):
        if all(domain.is_subtype(t, o) for o in types):
            return t
    return ""


def _most_specific(domain: Domain, name: str, types: list[str]) -> str:
    low = [t for t in types if not any(o != t and domain.is_subtype(o, t) for o in types)]
    if len(set(low)) > 1:
        raise InputError(
            f"problem: object {name!r}",
            f"has several unrelated types {sorted(set(low))}; a PDDL object has one type",
            "declare a common subtype in the domain",
        )
    return low[0] if low else ""


def _declared(domain: Domain, a: Atom, known: set[str]) -> bool:
    if a.pred == ASSUME:
        return (
            len(a.args) == 1 and isinstance(a.args[0], Atom) and a.args[0].pred in domain.assumable
        )
    return a.pred in known and all(isinstance(x, str) for x in a.args)


# ---- files and plans ----------------------------------------------------------
def write_pddl(
    domain: Domain, problem: Problem | None, directory: str | Path, name: str = "homebot_problem"
) -> tuple[Path, Path | None]:
    """Write ``domain.pddl`` (and ``problem.pddl`` when ``problem`` is given) atomically."""
    folder = Path(directory)
    folder.mkdir(parents=True, exist_ok=True)
    dom = folder / "domain.pddl"
    atomic_write_text(dom, domain_to_pddl(domain))
    if problem is None:
        return dom, None
    prob = folder / "problem.pddl"
    atomic_write_text(prob, problem_to_pddl(domain, problem, name))
    return dom, prob


class PlanDecoder:
    """Planner output (any case, hoisted parameters included) → homebot's steps."""

    def __init__(self, domain: Domain, problem: Problem) -> None:
        self._actions = {a.name.lower(): a for a in domain.actions}
        names = set(problem.names()) | {c.name for c in domain.constants}
        self._names = {n.lower(): n for n in names}

    def step(self, action: str, args: Iterable[str]) -> GroundAction:
        """One step, e.g. ``step("movein", ["corridor1", "study", "study_corridor1"])``."""
        decl = self._actions.get(action.lower())
        if decl is None:
            raise ValueError(f"the planner returned an unknown action {action!r}")
        real = [self._names.get(a.lower(), a) for a in args][: len(decl.params)]
        return GroundAction(decl.name, tuple(real))

    def lines(self, text: str) -> tuple[GroundAction, ...]:
        """Parse a plan file: one ``(name arg ...)`` a line, ``;`` comments ignored.

        >>> from homebot.planning.domain import load_domain
        >>> p = Problem(frozenset(), frozenset(), frozenset())
        >>> [str(s) for s in PlanDecoder(load_domain("kejia"), p).lines("(open d1)\\n; cost")]
        ['open(d1)']
        """
        out = []
        for raw in text.splitlines():
            line = raw.split(";", 1)[0].strip()
            if not line:
                continue
            words = line.strip("()").split()
            out.append(self.step(words[0], words[1:]))
        return tuple(out)
