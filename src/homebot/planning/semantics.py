"""The meaning of a domain in plain Python: applicable(state) and apply(state).

The solver finds plans; this module is what checks them. It validates a
plan step by step (the first failing step and why), predicts the state
after every step, and lets the executive test the remaining plan against
the current beliefs. States are frozensets of ground fluent atoms.
"""

from __future__ import annotations

from collections.abc import Collection, Iterable, Iterator
from dataclasses import dataclass

from homebot.planning.atoms import Atom, is_variable
from homebot.planning.lang.ast import ActionDecl, Domain, Effect, Literal
from homebot.planning.lang.check import ASSUME

__all__ = ["Model", "StepCheck", "State", "model_for", "unify"]

State = frozenset[Atom]


@dataclass(frozen=True)
class StepCheck:
    """Whether one ground action is applicable, and if not, which preconditions fail."""

    action: str
    failed: tuple[str, ...]

    @property
    def ok(self) -> bool:
        """True when every precondition holds."""
        return not self.failed


class Model:
    """A checked domain together with the static facts of one problem."""

    def __init__(self, domain: Domain, statics: Iterable[Atom]) -> None:
        self.domain = domain
        closed: set[Atom] = set()
        types = set(domain.type_names)
        sups: dict[str, tuple[str, ...]] = {}
        for a in statics:
            closed.add(a)
            if len(a.args) == 1 and a.pred in types:
                if a.pred not in sups:
                    sups[a.pred] = tuple(s for s in domain.supertypes(a.pred) if s != a.pred)
                for sup in sups[a.pred]:
                    closed.add(Atom(sup, a.args))
        for c in domain.constants:
            for sup in domain.supertypes(c.type):
                closed.add(Atom(sup, (c.name,)))
        self.statics = frozenset(closed)
        self._static_index = _by_pred(self.statics)
        # states met lately → their atoms by predicate; keyed by identity (the entry keeps the
        # state alive): comparing equal states of thousands of atoms costs more than indexing
        self._state_index: dict[int, tuple[State, dict[str, Collection[Atom]]]] = {}
        self._fluent = {p.name for p in domain.predicates if p.fluent} | {ASSUME}
        self._patterns: dict[int, tuple[tuple[Literal, ...], tuple[tuple[_Pattern, ...], ...]]] = {}
        self._effect_patterns: dict[
            int, tuple[ActionDecl, tuple[tuple[Effect, _Pattern], ...]]
        ] = {}

    # ---- public API -----------------------------------------------------
    @property
    def fluent_predicates(self) -> frozenset[str]:
        """Names of the predicates a state holds (fluents and ``assume``)."""
        return frozenset(self._fluent)

    def check(self, action: str, args: tuple[str, ...], state: State) -> StepCheck:
        """Test the preconditions of ``action(args)`` in ``state``."""
        return self.step(action, args, state, apply=False)[0]

    def step(
        self, action: str, args: tuple[str, ...], state: State, *, apply: bool = True
    ) -> tuple[StepCheck, State | None]:
        """:meth:`check` and, when the step is applicable, :meth:`apply`, in one pass.

        The preconditions are matched once: the binding :meth:`apply` would
        find first is the one the check found first (same literals, same
        state, same order). The state is ``None`` when the check fails (or
        ``apply`` is false).
        """
        decl = self.domain.action(action)
        label = f"{action}({','.join(args)})"
        if decl is None:
            return StepCheck(label, (f"unknown action {action!r}",)), None
        if len(args) != len(decl.params):
            return StepCheck(label, (f"{action} takes {len(decl.params)} arguments",)), None
        binding = dict(zip(decl.param_names, args, strict=True))
        failed: list[str] = []
        for p in decl.params:
            if Atom(p.type, (binding[p.name],)) not in self.statics:
                failed.append(f"{binding[p.name]} is not a {p.type}")
        if failed:
            return StepCheck(label, tuple(failed)), None
        pre_b = next(self.solutions(decl.pre, binding, state), None)
        if pre_b is None:
            return StepCheck(label, tuple(self._explain(decl.pre, binding, state))), None
        return StepCheck(label, ()), (self._after(decl, pre_b, state) if apply else None)

    def apply(self, action: str, args: tuple[str, ...], state: State) -> State:
        """The state after ``action(args)`` (preconditions are not checked here)."""
        decl = self.domain.action(action)
        if decl is None:
            raise ValueError(f"unknown action {action!r}")
        binding = dict(zip(decl.param_names, args, strict=True))
        pre_b = next(self.solutions(decl.pre, binding, state), binding)
        return self._after(decl, pre_b, state)

    def _after(self, decl: ActionDecl, pre_b: dict[str, str], state: State) -> State:
        """The effects of ``decl`` under the precondition binding ``pre_b``."""
        adds: set[Atom] = set()
        dels: set[Atom] = set()
        for eff, pat in self._effects(decl):
            if not eff.condition:  # one solution, pre_b itself
                (adds if eff.add else dels).add(pat.ground(pre_b))
                continue
            for b in self.solutions(eff.condition, pre_b, state):
                (adds if eff.add else dels).add(pat.ground(b))
        dels &= state
        adds = {a for a in adds if a in dels or a not in state}
        if not adds and not dels:
            return state
        after = frozenset((state - dels) | adds)
        self._derive_index(state, after, adds, dels)
        return after

    def _effects(self, decl: ActionDecl) -> tuple[tuple[Effect, _Pattern], ...]:
        """``decl``'s effects with their atoms compiled (once per action, kept by identity)."""
        hit = self._effect_patterns.get(id(decl))
        if hit is not None and hit[0] is decl:
            return hit[1]
        compiled = tuple((e, _Pattern(e.atom, e.atom.pred in self._fluent)) for e in decl.effects)
        self._effect_patterns[id(decl)] = (decl, compiled)
        return compiled

    def _derive_index(self, before: State, after: State, adds: set[Atom], dels: set[Atom]) -> None:
        """Index ``after`` from ``before``'s index: only the predicates a step changed are rebuilt.

        Replaying a plan in a state of thousands of facts otherwise re-indexes
        the whole state at every step. Index entries are never mutated, so the
        unchanged ones are shared.
        """
        old = self._index_of(before)
        if old is None or self._index_of(after) is not None:
            return
        index = dict(old)
        for pred in {a.pred for a in adds} | {a.pred for a in dels}:
            gone = frozenset(a for a in dels if a.pred == pred)
            new = frozenset(a for a in adds if a.pred == pred)
            kept = (frozenset(old.get(pred, ())) - gone) | new
            if kept:
                index[pred] = kept
            else:
                index.pop(pred, None)
        self._remember(after, index)

    def holds(self, atom: Atom, state: State) -> bool:
        """True when the ground ``atom`` holds (fluent in ``state``, static in the facts)."""
        return atom in state or atom in self.statics

    # ---- matching ---------------------------------------------------------
    def _index_of(self, state: State) -> dict[str, Collection[Atom]] | None:
        hit = self._state_index.get(id(state))
        return hit[1] if hit is not None and hit[0] is state else None

    def _remember(self, state: State, index: dict[str, Collection[Atom]]) -> None:
        if len(self._state_index) > 64:
            self._state_index.clear()
        self._state_index[id(state)] = (state, index)

    def _candidates(self, atom: Atom, state: State) -> Iterable[Atom]:
        if atom.pred in self._fluent:
            index = self._index_of(state)
            if index is None:
                index = dict(_by_pred(state))
                self._remember(state, index)
            return index.get(atom.pred, ())
        return self._static_index.get(atom.pred, ())

    def solutions(
        self, lits: tuple[Literal, ...], binding: dict[str, str], state: State
    ) -> Iterator[dict[str, str]]:
        """Every extension of ``binding`` under which all literals hold.

        Extensions come in a fixed order: positive literals left to right,
        each matched against the facts in the order of the state's index.
        """
        pos, neg = self._compiled(lits)
        npos = len(pos)
        statics = self.statics

        def rec(i: int, b: dict[str, str]) -> Iterator[dict[str, str]]:
            if i == npos:
                for p in neg:
                    a = p.ground(b)
                    if a in state if p.fluent else a in statics:
                        return
                yield b
                return
            p = pos[i]
            if p.bound(b):
                # every variable is bound to a name: a membership test, no matching
                a = p.ground(b)
                if a in state if p.fluent else a in statics:
                    yield from rec(i + 1, b)
                return
            atom = p.atom.substitute(b)
            if atom.is_ground():
                if self._ground_holds(atom, state):
                    yield from rec(i + 1, b)
                return
            cands = self._candidates(atom, state)
            first = atom.args[0] if atom.args else None
            if isinstance(first, str) and not is_variable(first):
                # a cheap filter before unifying: inRoom(robot,R) among a thousand inRoom facts
                cands = [c for c in cands if c.args and c.args[0] == first]
            for cand in cands:
                nb = unify(atom, cand, b)
                if nb is not None:
                    yield from rec(i + 1, nb)

        yield from rec(0, dict(binding))

    def _compiled(self, lits: tuple[Literal, ...]) -> tuple[tuple[_Pattern, ...], ...]:
        """``lits`` split into positive and negative :class:`_Pattern` s, compiled once.

        Keyed by identity (an action's literals are one tuple for the
        domain's life; the entry keeps it alive, so its id stays its).
        """
        hit = self._patterns.get(id(lits))
        if hit is not None and hit[0] is lits:
            return hit[1]
        fluent = self._fluent
        pos = tuple(_Pattern(x.atom, x.atom.pred in fluent) for x in lits if x.positive)
        neg = tuple(_Pattern(x.atom, x.atom.pred in fluent) for x in lits if not x.positive)
        if len(self._patterns) > 256:
            self._patterns.clear()
        self._patterns[id(lits)] = (lits, (pos, neg))
        return pos, neg

    def _ground_holds(self, atom: Atom, state: State) -> bool:
        if atom.pred in self._fluent:
            return atom in state
        return atom in self.statics

    def _explain(
        self, lits: tuple[Literal, ...], binding: dict[str, str], state: State
    ) -> list[str]:
        out: list[str] = []
        for lit in lits:
            if not any(True for _ in self.solutions((lit,), binding, state)):
                out.append(str(Literal(lit.atom.substitute(binding), lit.positive, lit.pos)))
        return out or ["the preconditions cannot hold together"]


class _Pattern:
    """A literal's atom prepared for matching: its variables and whether it is a fluent.

    :meth:`bound` says whether a binding makes it ground (every variable bound
    to a name, not to another variable), :meth:`ground` substitutes; together
    they replace substituting and then scanning the atom for variables, which
    was most of the cost of checking a plan.
    """

    __slots__ = ("atom", "fluent", "vars", "flat")

    def __init__(self, atom: Atom, fluent: bool) -> None:
        self.atom = atom
        self.fluent = fluent
        self.vars = tuple(sorted({n for n in atom.names if is_variable(n)}))
        self.flat = all(isinstance(a, str) for a in atom.args)

    def bound(self, b: dict[str, str]) -> bool:
        """True when ``b`` binds every variable to a name."""
        for v in self.vars:
            x = b.get(v)
            if x is None or is_variable(x):
                return False
        return True

    def ground(self, b: dict[str, str]) -> Atom:
        """The atom under ``b`` (as :meth:`Atom.substitute`; itself when it has no variables)."""
        if not self.vars:
            return self.atom
        if self.flat:
            a = self.atom
            return Atom(a.pred, tuple([b.get(x, x) for x in a.args]))  # type: ignore[arg-type]
        return self.atom.substitute(b)


_MODELS: dict[tuple[int, frozenset[Atom]], Model] = {}
_MODELS_SIZE = 8
# (id(domain), id(statics)) → (domain, statics, model): the same statics object asked
# for again (beliefs hand theirs on) is found without comparing its atoms
_RECENT: dict[tuple[int, int], tuple[Domain, frozenset[Atom], Model]] = {}


def model_for(domain: Domain, statics: frozenset[Atom]) -> Model:
    """A shared :class:`Model` of ``domain`` and ``statics`` (built once per pair, a few kept).

    A model is a value in all that it answers (its state index is a cache of
    values), so planning and validation can share one; replanning with the
    same statics skips closing the type hierarchy and indexing the facts.
    The domain is matched by identity (hashing a whole domain costs more
    than the lookup saves); the model keeps it alive, so the id stays its.
    """
    hit = _RECENT.get((id(domain), id(statics)))
    if hit is not None and hit[0] is domain and hit[1] is statics:
        return hit[2]
    key = (id(domain), statics)
    model = _MODELS.get(key)
    if model is None or model.domain is not domain:
        if len(_MODELS) >= _MODELS_SIZE:
            _MODELS.pop(next(iter(_MODELS)))
        model = _MODELS[key] = Model(domain, statics)
    if len(_RECENT) >= 4 * _MODELS_SIZE:
        _RECENT.pop(next(iter(_RECENT)))
    _RECENT[(id(domain), id(statics))] = (domain, statics, model)
    return model


def _by_pred(atoms: Iterable[Atom]) -> dict[str, list[Atom]]:
    out: dict[str, list[Atom]] = {}
    for a in atoms:
        out.setdefault(a.pred, []).append(a)
    return out


def unify(pattern: Atom, ground: Atom, b: dict[str, str]) -> dict[str, str] | None:
    """``b`` extended so that ``pattern`` becomes ``ground``, or ``None`` when they differ.

    >>> from homebot.planning.atoms import parse_atom
    >>> unify(parse_atom("inRoom(X,R)"), parse_atom("inRoom(robot,kitchen)"), {})
    {'X': 'robot', 'R': 'kitchen'}
    """
    if pattern.pred != ground.pred or len(pattern.args) != len(ground.args):
        return None
    out = b
    for p, g in zip(pattern.args, ground.args, strict=True):
        if isinstance(p, Atom):
            if not isinstance(g, Atom):
                return None
            sub = unify(p, g, out)
            if sub is None:
                return None
            out = sub
        elif isinstance(g, Atom):
            return None
        elif is_variable(p):
            if p in out:
                if out[p] != g:
                    return None
            else:
                out = {**out, p: g}
        elif p != g:
            return None
    return out


_unify = unify  # the old private name
