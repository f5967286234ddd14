"""The drive gets out of places the local controller alone stalls in, both loops alike.

* A laser mark inside the inflation (a person's outline seen through noise)
  used to leave the DWA with no admissible command at all: every stop pose was
  nearer than the inflation to that mark, including the ones moving away. The
  robot stood still until "blocked: no safe way forward" (the one disagreement
  of ``benchmarks/agreement.py`` in session 4, ``g003_1_deliver_medium``).
* A bend too tight for the square robot to turn in, which the planner (a circle
  on the grid) finds passable: the controller stalls at the bend, and the drive
  re-plans around where it stalled (:mod:`homebot.nav.recovery`) and takes the
  wider way round.
"""

from __future__ import annotations

import numpy as np
import pytest

from homebot.outcome import Status
from homebot.sim.body import KinematicBody, NavConfig
from homebot.world.model import Category, CategoryTree, Location, Person, Pose, Rect, Room, World

CATS = CategoryTree((Category("object", None),))

# alex's outline as the laser marked it in g003_1_deliver_medium (home_5r_15o_s189395131,
# the kitchen shifted 5 m west), with the one cell noise put inside the inflation first
ALEX = (2.21, 2.01)
MARKS = [(2.125, 1.725)] + [
    (x - 5.0, y)
    for x, y in [
        (7.075, 1.775), (7.125, 1.775), (7.175, 1.775), (7.225, 1.775), (6.975, 1.825),
        (7.025, 1.825), (7.075, 1.825), (6.975, 1.875), (7.025, 1.875), (6.925, 1.925),
        (6.975, 1.925), (7.025, 1.925), (6.925, 1.975), (6.975, 1.975), (6.925, 2.025),
        (6.975, 2.025), (6.925, 2.075), (6.975, 2.075), (6.975, 2.125), (7.025, 2.125),
        (7.025, 2.175), (7.075, 2.175), (7.075, 2.225), (7.125, 2.225),
    ]
]  # fmt: skip


def _kitchen() -> World:
    table = Location("kitchen_table", "table", "kitchen", Rect(1.42, 0.05, 2.67, 0.83), 0.75)
    return World(
        "kitchen", (Room("kitchen", Rect(0.0, 0.0, 3.8, 3.7)),), (), (table,), (),
        (Person("alex", "kitchen", Pose(*ALEX, -1.256)),), "kitchen",
        Pose(1.972, 1.389, -0.0475), CATS,
    )  # fmt: skip


def _with_marks(b: KinematicBody, marks: list[tuple[float, float]]) -> None:
    cm = b.costmap
    for x, y in marks:
        r, c = cm.grid.world_to_cell(x, y)
        cm.marks[r, c] = True
    cm.adopt_marks(np.array(marks))


@pytest.mark.parametrize("compiled", [False, True], ids=["python", "compiled"])
def test_a_mark_seen_inside_the_inflation_does_not_freeze_the_robot(compiled: bool) -> None:
    b = KinematicBody(_kitchen(), np.random.default_rng(7), config=NavConfig(compiled=compiled))
    _with_marks(b, MARKS)
    near = np.hypot(*(np.array(MARKS) - (b.pose.x, b.pose.y)).T).min()
    assert near < b.costmap.inflation  # the robot stands inside a mark's inflation
    r = b.go_to(Pose(3.102, 1.208, 2.409))
    assert r.status is Status.SUCCESS, r.reason
    traj = np.array(r.trajectory)
    # it never got nearer to alex than it was; the footprint never touched anyone
    d = np.hypot(traj[:, 1] - ALEX[0], traj[:, 2] - ALEX[1])
    assert d.min() >= d[0] - 1e-9
