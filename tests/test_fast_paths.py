"""The demo's fast paths give what the plain paths give (issue 4/5: CPU outside navigation).

Each test compares a shortcut with the slower computation it replaces, on
real inputs (the Kejia domain and home, the demo's plans), so that a
shortcut that changes a result fails here.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Iterator
from typing import Any

import numpy as np
import pytest

from homebot.executive.loop import Executive
from homebot.knowledge.beliefs import Beliefs, _rename
from homebot.knowledge.observations import LocationSearched
from homebot.knowledge.policies import make_beliefs
from homebot.language.nlp import EXCLUDED_PIPES, MODEL_NAME, Token, analyse, load_model
from homebot.outcome import Outcome
from homebot.planning.atoms import Atom, is_variable, parse_atom
from homebot.planning.domain import load_domain
from homebot.planning.lang.ast import Literal
from homebot.planning.plan import GroundAction
from homebot.planning.planner import get_planner
from homebot.planning.semantics import Model, State, model_for, unify
from homebot.robot.arm import ArmJoints
from homebot.robot.arm_batch import arm_reach_many, unreachable_at_any_elevator
from homebot.robot.joints import JointTrajectory
from homebot.robot.spec import DEFAULT_SPEC
from homebot.session import DEMO_COMMAND, Episode, run_episode
from homebot.sim.camera import (
    PERSON_POINTS,
    camera_pose,
    in_view,
    line_of_sight,
    location_visible,
    look_at,
    observe,
    people_seen,
    search_location,
    surface_point,
)
from homebot.sim.kinematic import KinematicBackend
from homebot.sim.sight import (
    boxes_block,
    furniture_boxes,
    object_boxes,
    object_centres,
    wall_geometry,
    walls_block,
    world_walls,
)
from homebot.world.io import load_world
from homebot.world.model import Pose, World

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


# ---- kinematic collision checks ---------------------------------------------------------
def _one_pose_collisions(backend: KinematicBackend, p0: Pose, shifts: np.ndarray) -> np.ndarray:
    """The footprint check one pose at a time, as it was before poses were batched."""
    fp = backend.body.footprint
    c, s = math.cos(p0.yaw), math.sin(p0.yaw)
    pts = fp.points
    if shifts.size > 1 and (np.all(shifts > 0) or np.all(shifts < 0)):
        lead = pts[:, 0].max() if shifts[0] > 0 else pts[:, 0].min()
        pts = pts[np.isclose(pts[:, 0], lead)]
    px = pts[None, :, 0] + shifts[:, None]
    py = np.broadcast_to(pts[None, :, 1], px.shape)
    xs, ys = p0.x + c * px - s * py, p0.y + s * px + c * py
    grid = backend.body.truth_grid
    rows, cols = grid.world_to_cells(xs.ravel(), ys.ravel())
    inside = (rows >= 0) & (cols >= 0) & (rows < grid.rows) & (cols < grid.cols)
    hit = ~inside
    hit[inside] = grid.blocked[rows[inside], cols[inside]]
    bad = hit.reshape(px.shape).any(axis=1)
    hx, hy = fp.half
    for cx, cy, r in backend.body.people_circles():
        lx = c * (cx - p0.x) + s * (cy - p0.y) - shifts
        ly = -s * (cx - p0.x) + c * (cy - p0.y)
        ex = np.maximum(np.abs(lx) - hx, 0.0)
        ey = max(abs(ly) - hy, 0.0)
        bad |= np.hypot(ex, ey) < r
    return np.asarray(bad)


def test_batched_footprint_checks_answer_as_one_pose_at_a_time() -> None:
    world = load_world("kejia_home")
    backend = KinematicBackend(world, seed=0)
    assert backend.body.people_circles().shape[0] > 0  # the people's circles are checked too
    rng = np.random.default_rng(3)
    g = backend.body.truth_grid.bounds
    shift_sets = [
        np.zeros(1),
        np.arange(1, 61) * 0.01,
        -np.arange(1, 31) * 0.01,
        np.linspace(-0.3, 0.3, 13),
    ]
    hits = 0
    for trial in range(400):
        p = Pose(rng.uniform(g.x1 - 0.3, g.x2 + 0.3), rng.uniform(g.y1 - 0.3, g.y2 + 0.3), 0.0)
        p = Pose(p.x, p.y, float(rng.uniform(-4.0, 4.0)))
        shifts = shift_sets[trial % len(shift_sets)]
        want = _one_pose_collisions(backend, p, shifts)
        assert np.array_equal(backend._hits([p], shifts)[0], want)
        first = int(np.flatnonzero(want)[0]) if want.any() else -1
        assert backend._first_collision(p, shifts) == first
        hits += int(want.any())
        sweep = [Pose(p.x, p.y, p.yaw + 1.3 * k / 8) for k in range(1, 9)]
        each = np.array([_one_pose_collisions(backend, q, shifts)[0] for q in sweep])
        assert np.array_equal(backend._hits(sweep, shifts)[:, 0], each)
    assert 50 < hits < 390  # both answers occur


# ---- arm reach planning -------------------------------------------------------------------
def test_rows_no_elevator_reaches_fail_at_every_elevator() -> None:
    rng = np.random.default_rng(5)
    targets = np.column_stack(
        (rng.uniform(-1.5, 1.5, 3000), rng.uniform(-1.5, 1.5, 3000), rng.uniform(0.0, 1.8, 3000))
    )
    never = unreachable_at_any_elevator(targets)
    assert 100 < int(never.sum()) < 2900
    for e in np.linspace(0.0, DEFAULT_SPEC.elevator.travel, 15):
        assert not arm_reach_many(targets[never], elevator=e).ok.any()


def test_reach_plans_equal_those_of_the_whole_grid(monkeypatch: pytest.MonkeyPatch) -> None:
    import homebot.skills.reach as reach

    rng = np.random.default_rng(7)
    cases = []
    for _ in range(60):
        base = Pose(float(rng.uniform(-1, 1)), float(rng.uniform(-1, 1)), float(rng.uniform(-3, 3)))
        ahead = float(rng.uniform(0.2, 1.4))
        side = float(rng.uniform(-0.6, 0.6))
        c, s = math.cos(base.yaw), math.sin(base.yaw)
        target = (
            base.x + c * ahead - s * side,
            base.y + s * ahead + c * side,
            float(rng.uniform(0.3, 1.5)),
        )
        lo = float(rng.uniform(-0.5, 0.0))
        cases.append((base, target, (lo, lo + float(rng.uniform(0.0, 0.8)))))
    start = ArmJoints(0.0, -math.pi / 2, 0.0, math.pi / 2, 0.0)
    fast = [reach.plan_reach(b, t, elevator=0.7, shifts=sh, start=start) for b, t, sh in cases]
    monkeypatch.setattr(
        reach, "unreachable_at_any_elevator", lambda t, spec: np.zeros(len(t), dtype=bool)
    )
    whole = [reach.plan_reach(b, t, elevator=0.7, shifts=sh, start=start) for b, t, sh in cases]
    assert fast == whole
    assert 10 < sum(p.ok for p in fast) < 60  # plans and failures both compared


# ---- camera ------------------------------------------------------------------------------
def _sight_two_tests(
    world: World, origin: tuple[float, float, float], pts: np.ndarray, own: np.ndarray | None
) -> np.ndarray:
    """Line of sight with furniture and objects in two slab tests, as before they were joined."""
    n = pts.shape[0]
    start = np.tile(np.asarray(origin, dtype=np.float64), (n, 1))
    blocked = walls_block(wall_geometry(world.rooms, world.doors), start, pts)
    blocked |= boxes_block(start, pts, furniture_boxes(world))
    idx, boxes = object_boxes(world)
    exclude = None
    if own is not None and idx:
        exclude = np.asarray(own)[:, None] == np.asarray(idx)[None, :]
    blocked |= boxes_block(start, pts, boxes, exclude=exclude)
    return ~blocked


def test_joined_slab_test_sees_what_two_did() -> None:
    world = load_world("kejia_home")
    idx, centres = object_centres(world)
    assert len(idx) > 2
    rng = np.random.default_rng(11)
    lo = centres.min(axis=0) - 2.0
    hi = centres.max(axis=0) + 2.0
    seen = 0
    for _ in range(200):
        origin = tuple(float(v) for v in rng.uniform(lo, hi))
        origin = (origin[0], origin[1], float(rng.uniform(0.5, 1.6)))
        pts = np.vstack([centres, rng.uniform(lo, hi, size=(5, 3))])
        own = np.concatenate([np.asarray(idx), -np.ones(5, dtype=np.intp)])
        got = line_of_sight(world, origin, pts, own_object=own)
        assert np.array_equal(got, _sight_two_tests(world, origin, pts, own))
        seen += int(got.sum())
    assert 0 < seen < 200 * len(pts)


def test_object_arrays_follow_the_world() -> None:
    world = load_world("kejia_home")
    idx, centres = object_centres(world)
    assert not centres.flags.writeable
    name = world.objects[idx[0]].name
    fewer = world.without_object(name)
    idx2, centres2 = object_centres(fewer)
    assert len(idx2) == len(idx) - 1
    assert centres2.shape == (len(idx) - 1, 3)
    again_idx, again = object_centres(dataclasses.replace(world))  # a copy shares the tuples
    assert again_idx == idx and again is centres


def _people_one_by_one(world: World, pose: Pose, rng: np.random.Generator) -> list[str]:
    """people_seen's old loop: a sight test per person."""
    cam = camera_pose(pose, 0.0, 0.2)
    out = []
    for person in world.people:
        px, py = person.pose.x, person.pose.y
        pts = np.asarray([(px, py, h) for h in PERSON_POINTS])
        ok = in_view(cam, pts)
        if not ok.any():
            continue
        if not line_of_sight(world, cam.position, pts[ok], objects=False).any():
            continue
        if rng.random() < 0.3:
            continue
        out.append(person.name)
    return out


def test_people_seen_in_one_sight_test_as_one_by_one() -> None:
    world = load_world("kejia_home")
    rng_pose = np.random.default_rng(2)
    seen = 0
    for k in range(150):
        # near someone, roughly facing them: seen, hidden by walls or furniture, or missed
        target = world.people[k % len(world.people)].pose
        d, a0 = rng_pose.uniform(0.8, 4.0), rng_pose.uniform(-math.pi, math.pi)
        x, y = target.x + d * math.cos(a0), target.y + d * math.sin(a0)
        yaw = math.atan2(target.y - y, target.x - x) + float(rng_pose.uniform(-0.6, 0.6))
        pose = Pose(float(x), float(y), yaw)
        a, b = np.random.default_rng(k), np.random.default_rng(k)
        got = people_seen(world, pose, 0.0, 0.2, rng=a, miss_prob=0.3)
        want = _people_one_by_one(world, pose, b)
        assert [p.person for p in got] == want
        assert a.random() == b.random()  # the same draws were made
        seen += len(got)
    assert 20 < seen < 150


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


def _then_reference(a: JointTrajectory, b: JointTrajectory) -> JointTrajectory:
    """JointTrajectory.then as it was: a dict per row."""
    names = a.joints + tuple(n for n in b.joints if n not in a.joints)
    end, first = a.end, b.start
    shift = a.end_time - b.start_time
    rows = [
        tuple(dict(zip(a.joints, r, strict=True)).get(n, first.get(n, 0.0)) for n in names)
        for r in a.positions
    ]
    times = list(a.times)
    for t, r in zip(b.times, b.positions, strict=True):
        row = dict(zip(b.joints, r, strict=True))
        rows.append(tuple(row.get(n, end.get(n, 0.0)) for n in names))
        times.append(t + shift)
    return JointTrajectory(names, tuple(times), tuple(rows))


def test_joined_trajectories_equal_the_row_by_row_join() -> None:
    rng = np.random.default_rng(17)
    pool = ("yaw", "shoulder", "elbow", "wrist_pitch", "elevator", "gripper")

    def traj(t0: float, dup: bool) -> JointTrajectory:
        k = int(rng.integers(1, 5))
        names = tuple(str(n) for n in rng.choice(pool, size=k, replace=False))
        if dup:
            names = names + names[:1]
        m = int(rng.integers(1, 4))
        steps = np.concatenate([[0.0], rng.uniform(0.0, 1.0, m - 1)])
        times = tuple(float(t) for t in t0 + np.cumsum(steps))  # starts at t0: no rounding
        rows = tuple(tuple(float(v) for v in rng.uniform(-1, 1, len(names))) for _ in range(m))
        return JointTrajectory(names, times, rows)

    for k in range(300):
        a, b = traj(0.0, k % 7 == 0), traj(0.0, k % 5 == 0)
        assert a.then(b) == _then_reference(a, b)


def test_world_now_follows_people_and_truth() -> None:
    world = load_world("kejia_home")
    backend = KinematicBackend(world, seed=0)
    first = backend.world_now()
    assert backend.world_now() is first  # nothing moved
    name = world.people[0].name
    backend.body.set_person(name, 1.0, 1.0)
    moved = backend.world_now()
    assert moved is not first and moved.person(name).pose.x == 1.0
    assert moved.person(name).room == (world.room_at(1.0, 1.0) or world.person(name).room)
    backend.attach(world.objects[0].name)  # the truth changes
    assert world.objects[0].name not in {o.name for o in backend.world_now().objects}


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

    from homebot.planning.clingo_planner import _TIMER

    fired: list[int] = []
    done = threading.Event()
    now = time.perf_counter()
    late = _TIMER.add(now + 3600.0, lambda: fired.append(0))
    _TIMER.add(now + 0.01, lambda: (fired.append(1), done.set()))
    gone = _TIMER.add(now + 60.0, lambda: fired.append(2))
    _TIMER.remove(gone)
    _TIMER.add(now - 1.0, lambda: fired.append(3))  # already due: at once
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


def _boxes_block_reference(
    start: np.ndarray, end: np.ndarray, boxes: np.ndarray, tol: float = 1e-6
) -> np.ndarray:
    """The slab test with the parallel case always handled (as before the shortcut)."""
    lo = boxes[:, [0, 1, 4]] + tol
    hi = boxes[:, [2, 3, 5]] - tol
    d = end - start
    with np.errstate(divide="ignore", invalid="ignore"):
        inv = 1.0 / d
        t_lo = (lo[None, :, :] - start[:, None, :]) * inv[:, None, :]
        t_hi = (hi[None, :, :] - start[:, None, :]) * inv[:, None, :]
    t_near = np.minimum(t_lo, t_hi)
    t_far = np.maximum(t_lo, t_hi)
    parallel = d[:, None, :] == 0.0
    inside = (start[:, None, :] > lo[None, :, :]) & (start[:, None, :] < hi[None, :, :])
    t_near = np.where(parallel, np.where(inside, -np.inf, np.inf), t_near)
    t_far = np.where(parallel, np.where(inside, np.inf, -np.inf), t_far)
    enter = np.maximum(t_near.max(axis=2), 0.0)
    leave = np.minimum(t_far.min(axis=2), 1.0)
    return np.asarray((enter < leave).any(axis=1))


def test_slab_test_shortcut_answers_as_the_full_test() -> None:
    world = load_world("kejia_home")
    boxes = np.concatenate([furniture_boxes(world), object_boxes(world)[1]])
    rng = np.random.default_rng(23)
    lo, hi = boxes[:, [0, 1, 4]].min(axis=0) - 1.0, boxes[:, [2, 3, 5]].max(axis=0) + 1.0
    blocked = 0
    for k in range(300):
        start = rng.uniform(lo, hi, size=(4, 3))
        end = rng.uniform(lo, hi, size=(4, 3))
        if k % 3 == 0:  # some segments parallel to a slab
            end[:, (k // 3) % 3] = start[:, (k // 3) % 3]
        got = boxes_block(start, end, boxes)
        assert np.array_equal(got, _boxes_block_reference(start, end, boxes))
        blocked += int(got.sum())
    assert 0 < blocked < 1200
    assert world_walls(world) is wall_geometry(world.rooms, world.doors)
    assert furniture_boxes(dataclasses.replace(world)) is furniture_boxes(world)


def test_search_with_the_top_in_the_objects_sight_test_as_two_tests() -> None:
    world = load_world("kejia_home")
    rng_pose = np.random.default_rng(29)
    found = searched = 0
    for k in range(120):
        loc = world.locations[k % len(world.locations)]
        cx, cy = loc.rect.center
        d, a0 = rng_pose.uniform(0.5, 3.0), rng_pose.uniform(-math.pi, math.pi)
        x, y = cx + d * math.cos(a0), cy + d * math.sin(a0)
        pose = Pose(float(x), float(y), math.atan2(cy - y, cx - x) + float(rng_pose.normal(0, 0.4)))
        a, b = np.random.default_rng(k), np.random.default_rng(k)
        kw: dict[str, Any] = {"miss_prob": 0.2, "false_prob": 0.1, "t": 1.0}
        got = search_location(world, loc.name, pose, rng=a, **kw)
        pan, tilt = look_at(pose, surface_point(loc))
        seen = observe(world, pose, pan, tilt, rng=b, **kw)
        here = [s for s in seen if s.location == loc.name]
        cam = camera_pose(pose, pan, tilt)
        visible = location_visible(world, loc.name, cam)
        want = (
            here,
            LocationSearched(1.0, loc.name, tuple(s.obj for s in here), "") if visible else None,
        )
        assert got == want
        assert a.random() == b.random()
        found += len(here)
        searched += int(visible)
    assert found > 5 and 10 < searched < 120
