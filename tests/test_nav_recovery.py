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


def dogleg(way_round: bool = True, gap: float = 0.76) -> World:
    """Two walls with openings ``gap`` wide, 0.8 m apart along x, ``gap`` apart in y.

    Between the walls lies a chamber ``gap`` high: the planner's circle gets
    through, the DWA cannot turn the 0.5 m square in it (its outline would come
    within 1.5 cells of the walls). With ``way_round`` the walls end 2 m short of
    the hall's east side, a way round about 20 m long; without, they close it.
    """
    end = 10.0 if way_round else 12.0
    y2 = 2.2 + gap
    walls = (
        Location("w1a", "wall", "hall", Rect(0.0, 2.0, 1.0, 2.2), 1.0, False),
        Location("w1b", "wall", "hall", Rect(1.0 + gap, 2.0, end, 2.2), 1.0, False),
        Location("w2a", "wall", "hall", Rect(0.0, y2, 1.8, y2 + 0.2), 1.0, False),
        Location("w2b", "wall", "hall", Rect(1.8 + gap, y2, end, y2 + 0.2), 1.0, False),
    )
    return World(
        "dogleg", (Room("hall", Rect(0.0, 0.0, 12.0, 5.0)),), (), walls, (), (), "hall",
        Pose(1.0 + gap / 2.0, 0.8, 1.5708), CATS,
    )  # fmt: skip


DOGLEG_GOAL = Pose(2.18, 4.2, 1.5708)


@pytest.mark.parametrize("compiled", [False, True], ids=["python", "compiled"])
def test_a_stall_in_a_bend_too_tight_to_turn_in_is_driven_round(compiled: bool) -> None:
    b = KinematicBody(dogleg(), np.random.default_rng(7), config=NavConfig(compiled=compiled))
    first = b.planner.plan((b.pose.x, b.pose.y), (DOGLEG_GOAL.x, DOGLEG_GOAL.y))
    assert first is not None and first.length < 5.0  # the plan goes through the dog-leg
    r = b.go_to(DOGLEG_GOAL)
    assert r.status is Status.SUCCESS, r.reason
    traj = np.array(r.trajectory)
    assert traj[:, 1].max() > 10.0  # round the walls' east end
    assert r.distance > 18.0
    assert b.costmap.penalties == ()  # the stall discs ended with the drive


@pytest.mark.parametrize("compiled", [False, True], ids=["python", "compiled"])
def test_without_recoveries_the_same_drive_gives_up_at_the_first_stall(compiled: bool) -> None:
    cfg = NavConfig(compiled=compiled, recoveries=0)
    b = KinematicBody(dogleg(), np.random.default_rng(7), config=cfg)
    r = b.go_to(DOGLEG_GOAL)
    assert (r.status, r.reason) == (Status.BLOCKED, "blocked: no safe way forward")
    assert np.array(r.trajectory)[:, 2].max() < 3.0  # it never left the dog-leg's first opening


@pytest.mark.parametrize("compiled", [False, True], ids=["python", "compiled"])
def test_a_stall_with_no_way_round_still_ends_blocked_with_its_reason(compiled: bool) -> None:
    b = KinematicBody(
        dogleg(way_round=False), np.random.default_rng(7), config=NavConfig(compiled=compiled)
    )
    r = b.go_to(DOGLEG_GOAL)
    assert r.status is Status.BLOCKED
    assert r.reason == "blocked: no safe way forward (re-planned around the stall 3 times)"
    # bounded: one blocked time before each recovery and one after the last
    assert r.duration <= 20.0 + 4 * (b.config.blocked_time + 3.0)
    assert b.costmap.penalties == ()


def test_a_stall_disc_raises_the_plan_cost_there_only_and_never_makes_it_lethal() -> None:
    b = KinematicBody(dogleg(), np.random.default_rng(0))
    cm = b.costmap
    before, v0 = cm.plan_costs().copy(), cm.version
    cm.penalise(1.4, 2.6, 0.5, 40.0)
    assert cm.version > v0
    after = cm.plan_costs()
    assert np.array_equal(np.isinf(after), np.isinf(before))  # passable stays passable
    grew = np.argwhere(after > before)
    centres = cm.plan_cell_centre(grew[:, 0], grew[:, 1])
    assert len(grew) and np.hypot(centres[:, 0] - 1.4, centres[:, 1] - 2.6).max() < 0.5
    np.testing.assert_allclose(after[after > before] - before[after > before], 40.0)
    # the planner now goes round the walls instead of through the dog-leg
    path = b.planner.plan((b.pose.x, b.pose.y), (DOGLEG_GOAL.x, DOGLEG_GOAL.y))
    assert path is not None and path.points[:, 0].max() > 10.0
    cm.clear_penalties()
    assert cm.penalties == ()
    np.testing.assert_array_equal(cm.plan_costs(), before)
