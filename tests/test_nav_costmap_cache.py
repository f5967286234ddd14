"""The costmap's cached look-ups give what a fresh computation gives."""

from __future__ import annotations

import numpy as np

from homebot.maps.grid import rasterise
from homebot.nav.costmap import Costmap
from homebot.robot.spec import DEFAULT_SPEC
from homebot.world.io import load_world
from homebot.world.model import Rect


def _fresh_plan_costs(cm: Costmap) -> np.ndarray:
    other = Costmap(cm.grid, DEFAULT_SPEC.base)
    for r, c in zip(*np.nonzero(cm.static & ~np.asarray(cm.grid.blocked)), strict=True):
        x, y = cm.grid.cell_to_world(int(r), int(c))
        other.block(Rect(x - 0.01, y - 0.01, x + 0.01, y + 0.01))
    other.marks[:] = cm.marks
    return other.plan_costs()


def test_plan_costs_follow_marks_and_blocks() -> None:
    grid = rasterise(load_world("kejia_home"), 0.05)
    cm = Costmap(grid, DEFAULT_SPEC.base)
    unmarked = cm.plan_costs().copy()
    r, c = np.unravel_index(int(np.argmax(cm.static_dist)), cm.static_dist.shape)
    cm.marks[r, c] = True  # a mark in the open
    cm.version += 1
    marked = cm.plan_costs()
    assert not np.array_equal(marked, unmarked)
    assert np.array_equal(marked, _fresh_plan_costs(cm))
    cm.clear_marks()
    assert np.array_equal(cm.plan_costs(), unmarked)  # the unmarked costs, reused
    cm.block(Rect(-1.0, -1.0, -0.5, -0.5))
    blocked = cm.plan_costs()
    assert not np.array_equal(blocked, unmarked)  # a block is not served from the cache
    assert np.array_equal(blocked, _fresh_plan_costs(cm))


def test_point_look_ups_match_the_grid_formulas() -> None:
    grid = rasterise(load_world("kejia_home"), 0.05)
    cm = Costmap(grid, DEFAULT_SPEC.base)
    rng = np.random.default_rng(3)
    b = grid.bounds
    xs = rng.uniform(b.x1 - 0.5, b.x2 + 0.5, 300)
    ys = rng.uniform(b.y1 - 0.5, b.y2 + 0.5, 300)
    for x, y in zip(xs, ys, strict=True):
        r, c = grid.world_to_cell(float(x), float(y))
        want = float(cm.static_dist[r, c]) if grid.in_bounds(r, c) else 0.0
        assert cm.clearance_at(float(x), float(y)) == want
        assert cm.plan_cell(float(x), float(y)) == (r // cm.factor, c // cm.factor)
