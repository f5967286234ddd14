"""The planning actions built from basic motions (the paper's section 3.2).

Each skill runs on a :class:`~homebot.skills.rig.Rig` (a simulated body) and
returns an :class:`~homebot.outcome.Outcome`: ``pickup``, ``putdown`` and
``handover`` in :mod:`homebot.skills.manipulate`; the looking of ``findObj``
and ``findPerson`` in :mod:`homebot.skills.perceive`; base/elevator/arm
placement in :mod:`homebot.skills.reach`; timed joint motions in
:mod:`homebot.skills.motion`.
"""

from homebot.skills.manipulate import handover, pickup, putdown
from homebot.skills.motion import Motion, UpperBody
from homebot.skills.reach import ReachFailure, ReachPlan, plan_reach
from homebot.skills.rig import Rig

__all__ = [
    "Motion",
    "ReachFailure",
    "ReachPlan",
    "Rig",
    "UpperBody",
    "handover",
    "pickup",
    "plan_reach",
    "putdown",
]
