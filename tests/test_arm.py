"""Arm IK/FK: the paper's equations (1)–(5), the six cases, failures, elevator search."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from homebot.robot.arm import ArmJoints, IKFailureCode, arm_fk, arm_reach
from homebot.robot.arm_batch import FAILURE_CODES, arm_reach_many, reach_with_elevator
from homebot.robot.spec import DEFAULT_SPEC

ARM = DEFAULT_SPEC.arm
TRAVEL = DEFAULT_SPEC.elevator.travel


def _dist(p: tuple[float, float, float], q: tuple[float, float, float]) -> float:
    return math.dist(p, q)


def _within(v: float, lim: tuple[float, float]) -> bool:
    return lim[0] - 1e-9 <= v <= lim[1] + 1e-9


@st.composite
def reachable_targets(draw: st.DrawFn) -> tuple[tuple[float, float, float], float]:
    """A point of the workspace: FK of random joints within limits, CD horizontal."""
    yaw = draw(st.floats(*ARM.yaw_limits))
    shoulder = draw(st.floats(*ARM.shoulder_limits))
    elbow = draw(st.floats(*ARM.elbow_limits))
    wrist = -(shoulder + elbow)  # keeps CD parallel to the ground
    assume(_within(wrist, ARM.wrist_pitch_limits))
    # Keep away from the fully folded arm, where the wrist sits on the shoulder.
    assume(abs(elbow) < math.radians(179.0))
    elevator = draw(st.floats(0.0, TRAVEL))
    d = arm_fk(ArmJoints(yaw, shoulder, elbow, wrist), elevator).d
    return d, elevator


@settings(max_examples=400, deadline=None)
@given(reachable_targets())
def test_ik_inverts_fk_over_the_workspace(sample: tuple[tuple[float, float, float], float]) -> None:
    target, elevator = sample
    sol = arm_reach(*target, elevator=elevator)
    assert sol.ok, sol.reason
    pts = arm_fk(sol.joints, sol.elevator)
    assert _dist(pts.d, target) < 1e-3
    assert abs(pts.c[2] - pts.d[2]) < 1e-9  # CD horizontal
    limits = ARM.limits
    for name, value in sol.joints.as_dict().items():
        assert _within(value, limits[name]), name
    # The paper's α is measured from straight down: α = shoulder + π/2.
    alpha = sol.joints.paper_angles[0]
    assert math.isclose(alpha, sol.joints.shoulder + math.pi / 2.0)


@settings(max_examples=200, deadline=None)
@given(reachable_targets(), st.sampled_from([4, 5]))
def test_both_families_invert_fk(
    sample: tuple[tuple[float, float, float], float], family: int
) -> None:
    target, elevator = sample
    sol = arm_reach(*target, elevator=elevator, family=family)
    if sol.ok:
        assert sol.family == family
        assert _dist(arm_fk(sol.joints, elevator).d, target) < 1e-3
    else:
        assert sol.code is IKFailureCode.JOINT_LIMITS
        assert f"eq. ({family})" in sol.reason


# Chosen targets, straight ahead of the robot, elevator at the top (A at z = 1.18).
SIX_CASES = {
    1: (0.80, 0.0, 1.42),
    2: (0.60, 0.0, 0.92),
    3: (0.74, 0.0, 1.12),
    4: (0.66, 0.0, 1.22),
    5: (0.74, 0.0, 0.86),
    6: (0.58, 0.0, 1.44),
}


@pytest.mark.parametrize("case", sorted(SIX_CASES))
def test_each_case_of_figure_3(case: int) -> None:
    target = SIX_CASES[case]
    sol = arm_reach(*target)
    assert sol.ok, sol.reason
    assert sol.case == case
    assert sol.family == (4 if case % 2 else 5)
    pts = arm_fk(sol.joints, sol.elevator)
    za, zb, zc = pts.a[2], pts.b[2], pts.c[2]
    b_above_a, c_above_a, c_above_b = zb > za, zc > za, zc > zb
    expected = {
        1: (True, True, None),
        2: (False, False, None),
        3: (True, False, None),
        4: (False, True, None),
        5: (False, None, False),
        6: (True, None, True),
    }[case]
    assert b_above_a == expected[0]
    if expected[1] is not None:
        assert c_above_a == expected[1]
    if expected[2] is not None:
        assert c_above_b == expected[2]
    # Family 4 puts B above the line AC (elbow up), family 5 below it.
    ac = np.subtract(pts.c, pts.a)
    ab = np.subtract(pts.b, pts.a)
    horizontal = math.hypot(ac[0], ac[1])
    cross = horizontal * ab[2] - math.hypot(ab[0], ab[1]) * ac[2]
    assert (cross > 0) == (sol.family == 4)


def test_limits_choose_equation_5_when_4_breaks_them() -> None:
    eq4 = arm_reach(0.6, 0.0, 1.0, family=4)
    assert not eq4.ok and "wrist pitch" in eq4.reason
    sol = arm_reach(0.6, 0.0, 1.0)
    assert sol.ok and sol.family == 5


def test_matches_equations_4_and_5_literally() -> None:
    x, y, z = 0.7, 0.1, 1.2
    l1, l2, l3 = ARM.l1, ARM.l2, ARM.l3
    dx, dy, dz = x - ARM.shoulder_xyz[0], y, z - ARM.shoulder_xyz[2]
    d_xy = math.hypot(dx, dy)
    l4 = math.hypot(d_xy - l3, dz)
    theta = math.atan2(dz, d_xy - l3)
    zeta = math.acos((l1**2 + l2**2 - l4**2) / (2 * l1 * l2))
    delta = math.acos((l1**2 + l4**2 - l2**2) / (2 * l1 * l4))
    eta = math.pi - zeta - delta
    s4 = arm_reach(x, y, z, family=4)
    s5 = arm_reach(x, y, z, family=5)
    assert s4.ok and s5.ok
    assert s4.joints.paper_angles == pytest.approx(
        (math.pi / 2 + delta + theta, zeta - math.pi, eta - theta)
    )
    assert s5.joints.paper_angles == pytest.approx(
        (math.pi / 2 - delta + theta, math.pi - zeta, -eta - theta)
    )
    assert s4.joints.yaw == pytest.approx(math.atan2(dy, dx))


def test_beyond_reach_is_a_failure_with_a_reason() -> None:
    far = arm_reach(1.5, 0.0, 1.18)
    assert not far.ok
    assert far.code is IKFailureCode.OUT_OF_REACH
    assert "l1 + l2" in far.reason and "closer" in far.reason
    behind = arm_reach(-0.5, 0.0, 1.18)
    assert not behind.ok and behind.code is IKFailureCode.YAW_LIMIT
    assert "yaw" in behind.reason
    # The paper's reach: more than 0.87 m from the chassis centre, stretched.
    assert arm_reach(0.875, 0.0, 1.18).ok


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_non_finite_targets_fail_without_raising(bad: float) -> None:
    res = arm_reach(0.6, bad, 1.0)
    assert not res.ok
    assert res.code is IKFailureCode.INVALID_TARGET
    assert "finite" in res.reason
    batch = arm_reach_many([[0.6, bad, 1.0]])
    assert not batch.ok[0]
    assert FAILURE_CODES[batch.code[0]] is IKFailureCode.INVALID_TARGET
    assert not reach_with_elevator(0.6, bad, 1.0, 0.7).ok


def test_vectorised_agrees_with_scalar() -> None:
    rng = np.random.default_rng(7)
    pts = np.column_stack(
        [rng.uniform(-0.3, 1.0, 3000), rng.uniform(-0.8, 0.8, 3000), rng.uniform(0.5, 1.7, 3000)]
    )
    elev = rng.uniform(0.0, TRAVEL, 3000)
    batch = arm_reach_many(pts, elevator=elev)
    assert 200 < batch.ok.sum() < 2800  # both outcomes are exercised
    for i in range(len(batch)):
        ref = arm_reach(*pts[i], elevator=float(elev[i]))
        got = batch.result(i)
        assert got.ok == ref.ok
        if ref.ok and got.ok:
            assert got.case == ref.case and got.family == ref.family
            assert got.joints.as_tuple() == pytest.approx(ref.joints.as_tuple(), abs=1e-9)
        elif not ref.ok:
            assert FAILURE_CODES[batch.code[i]] is ref.code


def test_elevator_search_low_table() -> None:
    # A 0.45 m table, a 12 cm object on it, the gripper 0.6 m ahead of the base.
    z = 0.45 + 0.06
    assert not arm_reach(0.6, 0.0, z).ok  # unreachable with the elevator at the top
    sol = reach_with_elevator(0.6, 0.0, z, current_elevator=TRAVEL)
    assert sol.ok, sol.reason
    assert 0.0 <= sol.elevator < TRAVEL
    assert _dist(arm_fk(sol.joints, sol.elevator).d, (0.6, 0.0, z)) < 1e-3
    # Nearest to the current position first: 5 mm higher no longer works.
    if sol.elevator + 0.005 <= TRAVEL:
        assert not arm_reach(0.6, 0.0, z, elevator=sol.elevator + 0.005).ok


def test_elevator_search_keeps_a_working_position() -> None:
    sol = reach_with_elevator(0.7, 0.0, 1.0, current_elevator=0.5)
    assert sol.ok and sol.elevator == 0.5


def test_elevator_search_high_shelf_is_unreachable() -> None:
    # A 1.8 m shelf: the wrist can rise at most l1 + l2 = 0.42 m above A at 1.18 m.
    res = reach_with_elevator(0.6, 0.0, 1.8 + 0.06, current_elevator=0.2)
    assert not res.ok
    assert res.code is IKFailureCode.ELEVATOR
    assert "highest wrist height 1.600" in res.reason
    # A 1.4 m shelf is within reach with the elevator at the top.
    sol = reach_with_elevator(0.6, 0.0, 1.46, current_elevator=0.2)
    assert sol.ok and sol.elevator > 0.2


def test_bad_elevator_value_is_a_failure() -> None:
    res = arm_reach(0.7, 0.0, 1.0, elevator=2.0)
    assert not res.ok and res.code is IKFailureCode.ELEVATOR
