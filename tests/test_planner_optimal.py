"""asp's plans are shortest: against Fast Downward's optimal plans and asp's plain encoding.

Small generated homes (4–6 rooms) with doors drawn open, closed and locked
and six kinds of goal (:func:`homebot.eval.planning_cases.small_case`).
The default run checks 36 problems against Fast Downward (A* with h^max,
optimal for unit costs) and 12 against the plain encoding; the slow run
checks 420 against both. Three beers put into a room (``into_room``, the
task layer's goal for "bring three drinks to the living room"): 2 problems
against Fast Downward by default, 60 more in the slow run.
"""

from __future__ import annotations

import pytest

from homebot.eval.fd_reference import fd_optimal
from homebot.eval.planning_cases import SMALL_KINDS, small_case
from homebot.planning.clingo_planner import ClingoPlanner
from homebot.planning.lang.ast import Domain
from homebot.planning.plan import NoPlan, NoPlanReason, Plan
from homebot.planning.planner import Limits

#: Generous wall time (the machine is shared); a horizon cap well above these homes'
#: longest plans (about 25 steps), for problems asp cannot prove unsolvable.
_LIMITS = Limits(timeout=120.0, max_horizon=40)


def _check_fd(domain: Domain, index: int, kinds: tuple[str, ...] = SMALL_KINDS) -> None:
    case = small_case(index, kinds)
    asp = ClingoPlanner().plan(domain, case.problem, _LIMITS)
    fd = fd_optimal(domain, case.problem, 60.0)
    if fd.status == "unsolvable":
        # asp proves it when the delete relaxation does; else it runs out of budget
        assert isinstance(asp, NoPlan), (index, case.note)
        assert asp.reason in (
            NoPlanReason.UNSATISFIABLE,
            NoPlanReason.HORIZON,
            NoPlanReason.SEARCH_LIMIT,
        ), index
        return
    assert fd.length is not None, (index, fd.status)
    assert isinstance(asp, Plan), (index, case.note, asp)
    assert len(asp.steps) == fd.length, (index, case.kind, case.note)


def _check_plain(domain: Domain, index: int) -> None:
    case = small_case(index)
    asp = ClingoPlanner().plan(domain, case.problem, _LIMITS)
    plain = ClingoPlanner(compress_routes=False).plan(domain, case.problem, _LIMITS)
    if isinstance(plain, NoPlan):
        assert isinstance(asp, NoPlan), (index, case.note)
        return
    assert isinstance(asp, Plan), (index, case.note, asp)
    assert len(asp.steps) == len(plain.steps), (index, case.kind, case.note)


@pytest.mark.parametrize("index", range(36))
def test_as_short_as_fast_downward(kejia_domain: Domain, index: int) -> None:
    _check_fd(kejia_domain, index)


@pytest.mark.parametrize("index", range(0, 36, 3))
def test_as_short_as_the_plain_encoding(kejia_domain: Domain, index: int) -> None:
    _check_plain(kejia_domain, index)


@pytest.mark.slow
@pytest.mark.parametrize("index", range(36, 456))
def test_as_short_as_fast_downward_many(kejia_domain: Domain, index: int) -> None:
    _check_fd(kejia_domain, index)


@pytest.mark.slow
@pytest.mark.parametrize("index", range(36, 456))
def test_as_short_as_the_plain_encoding_many(kejia_domain: Domain, index: int) -> None:
    _check_plain(kejia_domain, index)


@pytest.mark.parametrize("index", [3, 4])
def test_objects_put_into_a_room_as_short_as_fast_downward(
    kejia_domain: Domain, index: int
) -> None:
    # three beers put into a room (inRoom, none left in hand): the bounds and room pruning
    _check_fd(kejia_domain, index, ("into_room",))


#: ``into_room`` problems whose bound stays below the optimum (three closed doors on
#: small homes): asp cannot prove a plan shortest within its budget (it may find one
#: first) and must say so, not return a plan. Every other one is checked strictly.
_UNPROVED_INTO_ROOM = frozenset({44, 53})


@pytest.mark.slow
@pytest.mark.parametrize("index", range(5, 65))
def test_objects_put_into_a_room_as_short_as_fast_downward_many(
    kejia_domain: Domain, index: int
) -> None:
    if index not in _UNPROVED_INTO_ROOM:
        _check_fd(kejia_domain, index, ("into_room",))
        return
    case = small_case(index, ("into_room",))
    asp = ClingoPlanner().plan(kejia_domain, case.problem, Limits(max_conflicts=20_000))
    fd = fd_optimal(kejia_domain, case.problem, 60.0)
    assert fd.length is not None
    if isinstance(asp, Plan):  # proved after all (a tighter bound): then it is shortest
        assert len(asp.steps) == fd.length
        return
    assert asp.reason is NoPlanReason.SEARCH_LIMIT, asp  # its budget ran out: it says so


def test_a_closed_door_is_opened_when_that_is_shorter(kejia_domain: Domain) -> None:
    # route steps may now go through doors to open: 15 rooms, the detour is longer
    from homebot.eval.planning_cases import make_case

    case = make_case(15, "detour")
    asp = ClingoPlanner().plan(kejia_domain, case.problem, Limits(timeout=30))
    fd = fd_optimal(kejia_domain, case.problem, 60.0)
    assert isinstance(asp, Plan) and len(asp.steps) == fd.length
