"""Fast paths of the kinematic backend, camera and manipulation give what the plain paths give.

Issue 4/5 (CPU outside navigation). Each test compares a shortcut (batched
footprint and sight tests, pruned reach grids, cached per-world arrays) with
the computation it replaced, kept here as the reference, on random and real
inputs.
"""

from __future__ import annotations

import dataclasses
import math
from typing import Any

import numpy as np
import pytest

from homebot.body.sight import (
    boxes_block,
    furniture_boxes,
    object_boxes,
    object_centres,
    wall_geometry,
    walls_block,
    world_walls,
)
from homebot.knowledge.observations import LocationSearched
from homebot.robot.arm import ArmJoints
from homebot.robot.arm_batch import arm_reach_many, unreachable_at_any_elevator
from homebot.robot.joints import JointTrajectory
from homebot.robot.spec import DEFAULT_SPEC
from homebot.session import DEMO_COMMAND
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
from homebot.world.io import load_world
from homebot.world.model import Pose, World

COMMANDS = [
    DEMO_COMMAND,
    "Could you please take the coke from the kitchen table to the living room",
    "Find jamie in the study and give him a beer",
    "put the cup on the desk",
    "Go to the bedroom, find the book and bring it to me",
]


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
