"""The planning actions built from basic motions (the paper's section 3.2).

Each skill runs on a :class:`~homebot.body.rig.Rig` (a simulated body) and
returns an :class:`~homebot.outcome.Outcome`: ``pickup``, ``putdown`` and
``handover`` (action ``give``) in :mod:`homebot.skills.manipulate`; the
looking of ``findObj`` and ``findPerson`` in :mod:`homebot.skills.perceive`;
base/elevator/arm placement in :mod:`homebot.skills.reach`; timed joint
motions in :mod:`homebot.skills.motion`.

:data:`SKILLS` maps the action names of the domain to the manipulation skills
(the backend checks the action's preconditions, then calls the skill).

>>> sorted(SKILLS)
['give', 'pickup', 'putdown']
"""

from collections.abc import Callable, Mapping
from types import MappingProxyType

from homebot.body.rig import Rig
from homebot.outcome import Outcome
from homebot.skills.manipulate import handover, pickup, putdown
from homebot.skills.motion import Motion, UpperBody
from homebot.skills.reach import ReachFailure, ReachPlan, plan_reach

__all__ = [
    "SKILLS",
    "Motion",
    "ReachFailure",
    "ReachPlan",
    "Rig",
    "Skill",
    "UpperBody",
    "handover",
    "pickup",
    "plan_reach",
    "putdown",
]

Skill = Callable[[Rig, str, str, str], Outcome]
"""``skill(rig, object, location_or_person, gripper) -> Outcome``."""

SKILLS: Mapping[str, Skill] = MappingProxyType(
    {"pickup": pickup, "putdown": putdown, "give": handover}
)
"""Action name → manipulation skill."""
