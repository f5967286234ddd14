"""The compiled DWA agrees with its NumPy reference: admissibility, clearance and the choice."""

from __future__ import annotations

import math

import numpy as np
import pytest

from homebot.nav.costmap import Costmap
from homebot.nav.dwa import DWA
from homebot.nav.planner import GlobalPlanner
from homebot.robot.spec import DEFAULT_SPEC
from homebot.sim.body import KinematicBody
from homebot.world.io import load_world
from homebot.world.model import Pose


@pytest.fixture(scope="module")
def body() -> KinematicBody:
    return KinematicBody(load_world("kejia_home"), np.random.default_rng(0))


def _states(body: KinematicBody, n: int, seed: int) -> list[tuple[Pose, float, float]]:
    """Random free poses (many close to obstacles) with random speeds."""
    rng = np.random.default_rng(seed)
    cm = body.costmap
    out: list[tuple[Pose, float, float]] = []
    b = body.world.bounds
    while len(out) < n:
        x, y = rng.uniform(b.x1, b.x2), rng.uniform(b.y1, b.y2)
        here = cm.clearance_at(x, y)
        if here < DEFAULT_SPEC.base.inscribed_radius + 0.06 or here > 1.0:
            continue
        pose = Pose(x, y, rng.uniform(-math.pi, math.pi))
        out.append((pose, rng.uniform(-0.1, 0.6), rng.uniform(-1.5, 1.5)))
    return out


def test_admissible_matches_reference_with_and_without_marks(body: KinematicBody) -> None:
    dwa = body.dwa
    dt = 0.1
    checked = rejected = 0
    for with_marks in (False, True):
        cm = Costmap(body.map_grid, DEFAULT_SPEC.base)
        d = DWA(DEFAULT_SPEC.base, cm, dwa.config)
        if with_marks:  # a person-sized blob of marks in the corridor and the living room
            for cx, cy in ((0.8, 1.0), (-3.0, 0.8)):
                rr, cc = cm.grid.world_to_cells(
                    cx + 0.2 * np.cos(np.linspace(0, 6.28, 40)),
                    cy + 0.2 * np.sin(np.linspace(0, 6.28, 40)),
                )
                cm.marks[rr, cc] = True
            r, c = np.nonzero(cm.marks)
            g = cm.grid
            cm._mark_pts = np.column_stack(
                (g.origin[0] + (c + 0.5) * g.resolution, g.origin[1] + (r + 0.5) * g.resolution)
            )
        for pose, v, w in _states(body, 60, seed=1 + int(with_marks)):
            vs, ws = d.window(v, w, dt)
            ok_k, clear_k, here_k = d.admissible(pose, vs, ws, dt)
            ok_r, clear_r, here_r = d.admissible_reference(pose, vs, ws, dt)
            assert here_k == here_r
            np.testing.assert_array_equal(ok_k, ok_r)
            np.testing.assert_allclose(clear_k, clear_r, rtol=0, atol=1e-9)
            checked += ok_k.shape[0]
            rejected += int((~ok_k).sum())
    assert 0 < rejected < checked  # the states exercise both verdicts


def test_command_matches_reference(body: KinematicBody) -> None:
    cm = body.costmap
    planner = GlobalPlanner(cm)
    goal = body.standoff("kitchen_table")
    dt = 0.1
    same = braking = 0
    states = _states(body, 80, seed=7)
    for pose, v, w in states:
        found = planner.navigation_function((pose.x, pose.y), (goal.x, goal.y))
        if found is None:
            continue
        path, ctg = found
        rest = path.points
        carrot = rest[min(10, rest.shape[0] - 1)]
        dist = path.length
        k = body.dwa.command(pose, v, w, ctg, rest, carrot, dist, dt)
        r = body.dwa.command_reference(pose, v, w, ctg, rest, carrot, dist, dt)
        assert k.ok == r.ok
        braking += not r.ok
        assert k.clearance == pytest.approx(r.clearance, abs=1e-9)
        # the same sample (ties aside: then the scores agree)
        same += (k.v, k.w) == pytest.approx((r.v, r.w), abs=1e-12)
    assert same >= 0.95 * len(states)
    assert 0 < braking < len(states)  # both the choice and the braking branch


def test_marks_update_matches_reference(body: KinematicBody) -> None:
    """Marking and clearing from noisy partial scans, people walking: both layers agree."""
    spec = DEFAULT_SPEC.laser
    fast = Costmap(body.map_grid, DEFAULT_SPEC.base)
    ref = Costmap(body.map_grid, DEFAULT_SPEC.base)
    rng = np.random.default_rng(5)
    changes = 0
    for step in range(40):
        px, py = 0.8, 0.2 + 0.05 * step  # a person walking up the corridor
        pose = Pose(0.75 + rng.normal(0, 0.05), -1.0 + rng.normal(0, 0.05), 1.57)
        ranges = body.laser.cast_from(pose.x, pose.y, pose.yaw, np.array([[px, py, 0.25]]))
        ranges = ranges + rng.normal(0, 0.01, ranges.shape[0])
        ranges[rng.random(ranges.shape[0]) < 0.3] = np.nan  # beams not cast
        a = fast.update_beams(pose.x, pose.y, pose.yaw, ranges, spec)
        b = ref.update_beams_reference(pose.x, pose.y, pose.yaw, ranges, spec)
        assert (a > 0) == (b > 0)
        changes += a > 0
        np.testing.assert_array_equal(fast.marks, ref.marks)
        np.testing.assert_array_equal(fast.mark_points, ref.mark_points)
        np.testing.assert_array_equal(fast.unexplained, ref.unexplained)
        assert fast.version == ref.version
    assert changes > 5 and fast.marks.any()


def test_local_plan_cost_matches_the_planning_grid(body: KinematicBody) -> None:
    cm = Costmap(body.map_grid, DEFAULT_SPEC.base)
    rr, cc = cm.grid.world_to_cells(np.array([0.8, 0.85, -3.0]), np.array([1.0, 1.0, 0.8]))
    cm.marks[rr, cc] = True
    g = cm.grid
    r, c = np.nonzero(cm.marks)
    cm._mark_pts = np.column_stack(
        (g.origin[0] + (c + 0.5) * g.resolution, g.origin[1] + (r + 0.5) * g.resolution)
    )
    cm.version += 1
    costs = cm.plan_costs()
    rng = np.random.default_rng(0)
    b = body.world.bounds
    for x, y in zip(rng.uniform(b.x1, b.x2, 2000), rng.uniform(b.y1, b.y2, 2000), strict=True):
        r0, c0 = cm.plan_cell(x, y)
        want = float(costs[r0, c0])
        assert cm.plan_cost_at(x, y) == pytest.approx(want if math.isfinite(want) else 1.0)


def test_dijkstra_matches_skimage_mcp(body: KinematicBody) -> None:
    from skimage.graph import MCP_Geometric

    from homebot.nav.dijkstra import OFFSETS, dijkstra

    costs = body.costmap.plan_costs().copy()
    costs[40:44, 100:180] = np.inf  # a wall across, so some cells are reached the long way
    free = np.argwhere(np.isfinite(costs))
    rng = np.random.default_rng(3)
    for i in rng.integers(0, free.shape[0], 4):
        src = (int(free[i, 0]), int(free[i, 1]))
        mcp = MCP_Geometric(costs, fully_connected=True)
        want_cum, want_trace = mcp.find_costs([src])
        np.testing.assert_array_equal(np.asarray(mcp.offsets), OFFSETS)
        cum, trace = dijkstra(costs, src)
        np.testing.assert_allclose(cum, want_cum, rtol=1e-12, atol=0)
        reached = np.isfinite(cum)
        assert reached.sum() > 1000
        # the same predecessor wherever the shortest path is unique (ties may differ)
        assert (trace[reached] == np.asarray(want_trace)[reached]).mean() > 0.99
        assert (trace[~np.isfinite(costs)] == -2).all() and trace[src] == -1


def test_dijkstra_heap_fallback_for_widely_spread_costs() -> None:
    """Costs spread too far for buckets: the binary heap gives MCP's answer too."""
    from skimage.graph import MCP_Geometric

    from homebot.nav.dijkstra import dijkstra

    rng = np.random.default_rng(0)
    costs = rng.uniform(1e-7, 5.0, (40, 60))
    costs[rng.random(costs.shape) < 0.2] = np.inf
    costs[5, 5] = 1.0
    want_cum, _ = MCP_Geometric(costs, fully_connected=True).find_costs([(5, 5)])
    cum, trace = dijkstra(costs, (5, 5))
    np.testing.assert_allclose(cum, want_cum, rtol=1e-12, atol=0)
    assert trace[5, 5] == -1 and np.isfinite(cum).sum() > 1000


def _cover_reference(body: KinematicBody, lp: Pose) -> np.ndarray:
    """The beams within reach of people, changed cells and marks, in NumPy (as it was)."""
    sp = DEFAULT_SPEC.laser
    n, reach = sp.beams, body.costmap.obstacle_range + 0.5
    circles = body.people_circles()
    cover = np.zeros(n + 1)
    for pts, radius in (
        (circles[:, :2], circles[:, 2]),
        (body._diff_pts, None),
        (body.costmap.mark_points, None),
    ):
        if pts.shape[0] == 0:
            continue
        dx, dy = pts[:, 0] - lp.x, pts[:, 1] - lp.y
        d = np.hypot(dx, dy)
        r = np.full(d.shape, body.resolution) if radius is None else radius
        near = d < reach + r
        d, r = d[near], r[near]
        half = np.where(d > r, np.arcsin(np.minimum(r / np.maximum(d, 1e-9), 1.0)), math.pi)
        bearing = (np.arctan2(dy[near], dx[near]) - lp.yaw + math.pi) % (2 * math.pi) - math.pi
        lo = np.clip(np.floor((bearing - half - sp.angle_min) / sp.angle_increment) - 1, 0, n)
        hi = np.clip(np.ceil((bearing + half - sp.angle_min) / sp.angle_increment) + 1, -1, n - 1)
        for a, b in zip(lo.astype(int), hi.astype(int), strict=True):
            cover[a : b + 1] = 1
    return np.flatnonzero(cover[:n])


def test_beams_that_matter_match_reference() -> None:
    from homebot.sim.laser import mount_pose
    from homebot.world.model import DoorState

    b = KinematicBody(load_world("kejia_home"), np.random.default_rng(0))
    b.set_door("study_corridor1", DoorState.CLOSED)
    b.set_person("visitor", 0.8, 1.0)
    rng = np.random.default_rng(3)
    bounds = b.world.bounds
    some = 0
    for _ in range(300):
        p = Pose(rng.uniform(bounds.x1, bounds.x2), rng.uniform(bounds.y1, bounds.y2), 0.0)
        lp = mount_pose(Pose(p.x, p.y, rng.uniform(-3, 3)), DEFAULT_SPEC.laser)
        got = b._beams_that_matter(lp)
        np.testing.assert_array_equal(got, _cover_reference(b, lp))
        some += got.shape[0] > 0
    assert 30 < some < 300


def test_walk_back_follows_the_predecessors_to_the_goal(body: KinematicBody) -> None:
    from homebot.nav.dijkstra import OFFSETS, dijkstra, walk_back

    costs = body.costmap.plan_costs()
    start = body.world.robot_pose
    goal = body.costmap.plan_cell(start.x, start.y)
    cum, trace = dijkstra(costs, goal)
    rng = np.random.default_rng(3)
    reachable = np.argwhere(np.isfinite(cum))
    for r, c in reachable[rng.choice(reachable.shape[0], 20, replace=False)]:
        cells = walk_back(trace, (int(r), int(c)), goal)
        assert tuple(cells[0]) == (r, c) and tuple(cells[-1]) == goal
        # each step is the reverse of the offset that reached the cell, and costs fall
        for (r0, c0), (r1, c1) in zip(cells[:-1], cells[1:], strict=True):
            k = int(trace[r0, c0])
            assert (r1, c1) == (r0 - OFFSETS[k, 0], c0 - OFFSETS[k, 1])
            assert cum[r1, c1] < cum[r0, c0]
    # an unreached start: just itself
    blocked = np.argwhere(~np.isfinite(cum))[0]
    assert walk_back(trace, (int(blocked[0]), int(blocked[1])), goal).shape == (1, 2)
