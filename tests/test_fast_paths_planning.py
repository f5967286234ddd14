"""Fast paths of the demo's language, planning and executive give what the plain paths give.

Issue 4/5 (CPU outside navigation). Each test compares a shortcut with the
slower computation it replaced (kept here as the reference), on real inputs
(the Kejia domain and home, the demo's plans), so a shortcut that changes a
result fails.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterator
from typing import Any

import numpy as np
import pytest

from homebot.executive.loop import Executive
from homebot.knowledge.beliefs import Beliefs, _rename
from homebot.knowledge.policies import make_beliefs
from homebot.language.nlp import EXCLUDED_PIPES, MODEL_NAME, Token, analyse, load_model
from homebot.outcome import Outcome
from homebot.planning.atoms import Atom, is_variable, parse_atom
from homebot.planning.domain import load_domain
from homebot.planning.lang.ast import Literal
from homebot.planning.plan import GroundAction
from homebot.planning.planner import get_planner
from homebot.planning.semantics import Model, State, model_for, unify
from homebot.session import DEMO_COMMAND, Episode, run_episode
from homebot.world.io import load_world

COMMANDS = [
    DEMO_COMMAND,
    "Could you please take the coke from the kitchen table to the living room",
    "Find jamie in the study and give him a beer",
    "put the cup on the desk",
    "Go to the bedroom, find the book and bring it to me",
]


# ---- language ---------------------------------------------------------------------
def test_pipeline_without_entity_recogniser_tags_and_parses_the_same() -> None:
    import spacy

    assert "ner" in EXCLUDED_PIPES
    assert not set(EXCLUDED_PIPES) & set(load_model().pipe_names)
    full = spacy.load(MODEL_NAME)
    assert "ner" in full.pipe_names  # the comparison below is against the whole pipeline
    for text in COMMANDS:
        doc = full(text)
        want = [
            (t.text, t.lemma_.lower(), t.pos_, t.tag_, t.dep_, t.head.i, t.idx)
            for t in doc
            if not t.is_space
        ]
        got = analyse(text)
        assert all(isinstance(t, Token) for t in got)
        assert [(t.text, t.lemma, t.pos, t.tag, t.dep, t.head, t.idx) for t in got] == want


# ---- plan semantics -----------------------------------------------------------------
def _reference_solutions(
    model: Model, lits: tuple[Literal, ...], binding: dict[str, str], state: State
) -> Iterator[dict[str, str]]:
    """The matcher before the compiled patterns: substitute, scan for variables, unify."""
    pos = [lit for lit in lits if lit.positive]
    neg = [lit for lit in lits if not lit.positive]

    def holds(atom: Atom) -> bool:
        return atom in state if atom.pred in model.fluent_predicates else atom in model.statics

    def rec(i: int, b: dict[str, str]) -> Iterator[dict[str, str]]:
        if i == len(pos):
            if all(not holds(lit.atom.substitute(b)) for lit in neg):
                yield b
            return
        atom = pos[i].atom.substitute(b)
        if atom.is_ground():
            if holds(atom):
                yield from rec(i + 1, b)
            return
        first = atom.args[0] if atom.args else None
        for cand in model._candidates(atom, state):  # the index, in its order
            if isinstance(first, str) and not is_variable(first) and cand.args[0] != first:
                continue
            nb = unify(atom, cand, b)
            if nb is not None:
                yield from rec(i + 1, nb)

    yield from rec(0, dict(binding))


@pytest.fixture(scope="module")
def demo_states() -> tuple[Model, list[State]]:
    world = load_world("kejia_home")
    domain = load_domain("kejia")
    beliefs = make_beliefs(world, "map_and_people")
    from homebot.language import parse_command
    from homebot.tasks.goals import make_task

    task, beliefs = make_task(parse_command(DEMO_COMMAND, world), beliefs)
    sub = task.subgoals[0]
    problem = beliefs.problem(sub.goal, sub.goal_not)
    plan = get_planner("asp").plan(domain, problem)
    assert plan
    return model_for(domain, problem.statics), list(plan.states)


def test_compiled_matcher_enumerates_what_the_plain_one_does(
    demo_states: tuple[Model, list[State]],
) -> None:
    model, states = demo_states
    domain = model.domain
    names = sorted({n for s in states for a in s for n in a.names} | {"robot", "gripper"})
    checked = 0
    for state in states:
        for decl in domain.actions:
            lit_sets = [decl.pre, *(e.condition for e in decl.effects)]
            for p in decl.params:
                # every binding of the first parameter, the rest left to the matcher
                for value in names:
                    binding = {p.name: value}
                    for lits in lit_sets:
                        got = list(model.solutions(lits, binding, state))
                        want = list(_reference_solutions(model, lits, binding, state))
                        assert got == want, (decl.name, binding, lits)
                        checked += 1
                break
    assert checked > 1000


def test_a_binding_to_a_variable_name_is_matched_not_tested(
    demo_states: tuple[Model, list[State]],
) -> None:
    # a parameter bound to "X" leaves a variable in the atom: the plain matcher unifies it
    model, states = demo_states
    decl = model.domain.action("moveTo")
    assert decl is not None
    for state in states:
        b = {"L": "Anything", "R": "kitchen"}
        assert list(model.solutions(decl.pre, b, state)) == list(
            _reference_solutions(model, decl.pre, b, state)
        )


def test_demo_runs_twice_alike() -> None:
    # the caches (model, statics, predicted states) keep one seed one trace
    world = load_world("kejia_home")
    ep = Episode(world=world, command=DEMO_COMMAND, backend="symbolic")
    a, _ = run_episode(ep)
    b, _ = run_episode(ep)
    strip = ("planning_time",)
    ja = [{k: v for k, v in e.to_json().items() if k not in strip} for e in a.trace.events]
    jb = [{k: v for k, v in e.to_json().items() if k not in strip} for e in b.trace.events]
    assert str(a.status) == "success"
    assert ja == jb


# ---- beliefs and the executive ----------------------------------------------------
def _fresh_statics(beliefs: Beliefs) -> frozenset[Atom]:
    # a new value of the same fields: nothing cached
    return dataclasses.replace(beliefs).statics


def test_statics_handed_on_by_fluent_updates_equal_recomputed_ones() -> None:
    world = load_world("kejia_home")
    b = make_beliefs(world, "map_and_people")
    first = b.statics
    assert Atom("room", ("kitchen",)) in first and Atom("gripper", ("gripper",)) in first
    moved = b.with_fluents(
        [Atom("inRoom", ("robot", "kitchen"))], [Atom("inRoom", ("robot", "study"))]
    )
    assert moved.statics is first  # handed on, not rebuilt
    assert moved.statics == _fresh_statics(moved)
    b2 = moved.assume("o1", "beer", "kitchen_table")  # a new object: new statics
    assert Atom("object", ("o1",)) in b2.statics and b2.statics == _fresh_statics(b2)
    b3 = b2.bind("o1", "beer1").with_fluents([Atom("open", ("study_corridor1",))])
    assert b3.statics == _fresh_statics(b3)
    assert b3.problem(frozenset()).statics == b3.statics


def test_rename_keeps_atoms_that_mention_no_renamed_name() -> None:
    a = parse_atom("inRoom(robot,kitchen)")
    nested = parse_atom("assume(isPlaced(beer1,kitchen_table))")
    assert _rename(a, {"beer1": "o1"}) is a
    assert _rename(nested, {"beer1": "o1"}) == parse_atom("assume(isPlaced(o1,kitchen_table))")
    assert _rename(nested, {"coke": "o2"}) is nested


def test_executive_takes_the_predicted_state_only_when_apply_gives_it(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    reused: list[int] = []
    original = Executive._succeeded

    def checked(
        self: Executive,
        step: GroundAction,
        out: Outcome,
        beliefs: Beliefs,
        model: Model,
        after: frozenset[Atom] | None = None,
    ) -> Beliefs:
        if after is not None:
            assert after == model.apply(step.name, step.args, beliefs.state), step
            reused.append(1)
        return original(self, step, out, beliefs, model, after)

    monkeypatch.setattr(Executive, "_succeeded", checked)
    world = load_world("kejia_home")
    for backend in ("symbolic", "kinematic"):
        result, _ = run_episode(Episode(world=world, command=DEMO_COMMAND, backend=backend))
        assert str(result.status) == "success"
    assert len(reused) >= 20  # two demos of ~13 steps: nearly every step reused its prediction


def _reference_apply(model: Model, action: str, args: tuple[str, ...], state: State) -> State:
    """Apply as it was: the first precondition binding, every effect through the plain matcher."""
    decl = model.domain.action(action)
    assert decl is not None
    binding = dict(zip(decl.param_names, args, strict=True))
    pre_b = next(_reference_solutions(model, decl.pre, binding, state), binding)
    adds: set[Atom] = set()
    dels: set[Atom] = set()
    for eff in decl.effects:
        for b in _reference_solutions(model, eff.condition, pre_b, state):
            (adds if eff.add else dels).add(eff.atom.substitute(b))
    dels &= state
    adds = {a for a in adds if a in dels or a not in state}
    return frozenset((state - dels) | adds) if adds or dels else state


def test_step_checks_and_applies_as_check_then_apply(
    demo_states: tuple[Model, list[State]],
) -> None:
    import itertools

    model, states = demo_states
    names = sorted({n for s in states for a in s for n in a.names} | {"robot", "gripper"})
    rng = np.random.default_rng(13)
    applicable = 0
    for state in states:
        for decl in model.domain.actions:
            combos = list(itertools.product(names, repeat=len(decl.params)))
            picks = rng.choice(len(combos), size=min(120, len(combos)), replace=False)
            for k in picks:
                args = tuple(combos[int(k)])
                chk, after = model.step(decl.name, args, state)
                assert chk == model.check(decl.name, args, state)
                typed = all(
                    Atom(p.type, (a,)) in model.statics
                    for p, a in zip(decl.params, args, strict=True)
                )
                binding = dict(zip(decl.param_names, args, strict=True))
                holds = typed and any(
                    True for _ in _reference_solutions(model, decl.pre, binding, state)
                )
                assert chk.ok == holds
                if chk.ok:
                    applicable += 1
                    assert after == _reference_apply(model, decl.name, args, state)
                    assert model.apply(decl.name, args, state) == after
                else:
                    assert after is None
    assert applicable >= 3


def test_states_handed_on_equal_states_recomputed() -> None:
    # every beliefs value of the demos (both backends, with a binding and a replan) and
    # random updates on top: the derived state is the one computed from all fluents
    seen: list[Beliefs] = []
    original = Beliefs.with_fluents

    def spy(self: Beliefs, *a: Any, **k: Any) -> Beliefs:
        out = original(self, *a, **k)
        seen.append(out)
        return out

    world = load_world("kejia_home")
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(Beliefs, "with_fluents", spy)
        for backend in ("symbolic", "kinematic"):
            result, _ = run_episode(Episode(world=world, command=DEMO_COMMAND, backend=backend))
            assert str(result.status) == "success"
    derived = [b for b in seen if "state" in b.__dict__]
    assert len(derived) > 20
    rng = np.random.default_rng(19)
    atoms = sorted({a for b in seen for a in b.fluents})
    for b in derived[::3]:
        assert b.state == frozenset(
            _rename(a, {r: h for h, r in b.bindings.items()}) for a in b.fluents
        )
        for _ in range(5):
            add = [atoms[int(i)] for i in rng.integers(len(atoms), size=int(rng.integers(0, 4)))]
            rem = [atoms[int(i)] for i in rng.integers(len(atoms), size=int(rng.integers(0, 4)))]
            rem += list(b.fluents)[:1]
            nb = b.with_fluents(add, rem + add[:1])
            assert nb.state == dataclasses.replace(nb).state  # a fresh value recomputes it


# ---- the ASP planner's glue -----------------------------------------------------------------
def test_answers_read_from_symbols_as_from_text() -> None:
    import clingo

    from homebot.planning.clingo_planner import _atom_of, decode_answer

    texts = [
        "occ(moveTo(cupboard,kitchen),3)",
        "occ(findObj(o_a3_1,cupboard),4)",
        "occ(pickup(o_a3_1,cupboard,gripper),5)",
        "occ(give(o_a3_1,jamie,gripper),12)",
        "occ(open(d1),1)",
        "route(moveIn,kitchen,study,2)",
    ]
    symbols = [clingo.parse_term(t) for t in texts]
    for t, sym in zip(texts, symbols, strict=True):
        assert _atom_of(sym) == parse_atom(t)
    assert decode_answer(symbols[:5]) == decode_answer(texts[:5])
    for odd in ['f("quoted")', "f(-1)", "g", "h((a,b))"]:  # what only the text path reads
        sym = clingo.parse_term(odd)
        try:
            want: object = parse_atom(str(sym))
        except ValueError as exc:
            want = type(exc)
        try:
            got: object = _atom_of(sym)
        except ValueError as exc:
            got = type(exc)
        assert got == want


def test_shared_watchdog_fires_once_and_not_after_cancel() -> None:
    import threading
    import time

    from homebot.cpu_clock import CpuDeadline
    from homebot.cpu_watchdog import TIMER as _TIMER

    def at(seconds: float) -> CpuDeadline:  # the timer takes any clock; a wall clock here
        return CpuDeadline.after(seconds, time.perf_counter)

    fired: list[int] = []
    done = threading.Event()
    late = _TIMER.add(at(3600.0), lambda: fired.append(0))
    _TIMER.add(at(0.01), lambda: (fired.append(1), done.set()))
    gone = _TIMER.add(at(60.0), lambda: fired.append(2))
    _TIMER.remove(gone)
    _TIMER.add(
        CpuDeadline(time.perf_counter, time.perf_counter() - 1.0, 0.0), lambda: fired.append(3)
    )  # already due: at once
    assert done.wait(10.0)
    deadline = time.perf_counter() + 10.0
    while 3 not in fired and time.perf_counter() < deadline:
        time.sleep(0.001)
    _TIMER.remove(late)
    assert sorted(fired) == [1, 3]


def test_fluent_updates_keep_every_other_field() -> None:
    # with_fluents builds the new value field by field: a new field must be added there too
    assert [f.name for f in dataclasses.fields(Beliefs)] == [
        "static",
        "fluents",
        "objects",
        "hypotheses",
        "bindings",
        "searched",
        "t",
    ]
    world = load_world("kejia_home")
    b = make_beliefs(world, "map_and_people").assume("o1", "beer", "kitchen_table", 2.0)
    b = dataclasses.replace(b.bind("o1", "beer1"), searched=frozenset({("desk", "beer")}))
    add, gone = Atom("open", ("study_corridor1",)), next(iter(b.fluents))
    nb = b.with_fluents([add], [gone], t=5.0)
    f = dict(b.fluents)
    f.pop(gone)
    f[add] = nb.fluents[add]
    assert nb == dataclasses.replace(b, fluents=f, t=5.0)
