"""pickup, putdown and handover as the paper decomposes them (3.2), from basic motions.

* **pickup(O,L,G)**: a) look for the object and confirm its position with the
  camera; b) adjust the base for observation and grasping (slide along the
  furniture to face the object, then a small translation towards it);
  c) observe the object again and compute the base translation, elevator
  height and arm angles (:func:`~homebot.skills.reach.plan_reach`);
  d) move base and arm, close the gripper on it (it is fixed to the hand),
  lift, retract, tuck, and back off to where the approach started.
* **putdown(O,L,G)**: look at the location and choose a free spot on its top
  (clear of every object seen there); compute translation and arm angles;
  move, lower, open, retract, back off. The object then stands on L at the
  offset where the hand really released it.
* **handover(O,H,G)** (action ``give``): face the person, look at them,
  extend the arm towards them, announce, release after a fixed wait,
  retract.

Every failure is an :class:`~homebot.outcome.Outcome` with a reason: not
seen, too wide for the gripper, not reachable (the IK's reason), no free
spot. Details carry the motion (phases and joint trajectory), the base
translations and where the object was (map frame) when grasped and released.
"""

from __future__ import annotations

import math
from typing import Any

from homebot.body.rig import Rig, camera_of
from homebot.body.sight import clear_line
from homebot.knowledge.observations import (
    ObjectHeld,
    ObjectPlaced,
    Observation,
    PersonSeen,
)
from homebot.outcome import Outcome, Status
from homebot.robot.arm import ArmJoints, IKFailureCode
from homebot.robot.gripper import close_on, grasp_width, open_gripper
from homebot.robot.joints import ELEVATOR, GRIPPER, rest_pose
from homebot.skills.geometry import free_spots, object_point, ray_to_rect
from homebot.skills.motion import Motion
from homebot.skills.perceive import (
    LOOK_TIME,
    aim,
    look_at_location,
    look_for_object,
    sweep_points,
)
from homebot.skills.reach import ReachFailure, ReachPlan, plan_reach
from homebot.skills.stance import reaching_stances
from homebot.world.model import Pose, Rect

__all__ = [
    "pickup",
    "putdown",
    "handover",
    "HANDOVER_WAIT",
    "HANDOVER_REACH",
    "APPROACH_GAP",
    "ALIGN_MIN",
    "SLIDE_SPEED",
]

HANDOVER_WAIT = 3.0
"""Seconds between announcing a handover and opening the gripper."""
HANDOVER_REACH = 0.7
"""Metres a person reaches out to take an object from the robot's hand."""
_HAND_MAX = 0.75  # farthest the hand is held out from the base centre in a hand-over
APPROACH_GAP = 0.04
"""Closest the chassis comes to furniture (m)."""
ALIGN_MIN = 0.08
"""Lateral offsets (m) smaller than this are left to the arm's yaw."""
SLIDE_SPEED = 0.3
"""Base speed (m/s) of a slide along the furniture at the standoff distance."""
_SPOTS_TRIED = 24
_STANCES_TRIED = 3
_SPOTS_ALIGNED = 4
_STANDOFF = 0.44  # metres from the furniture's edge when the robot is not beside it


def _rnd(p: tuple[float, ...]) -> list[float]:
    return [round(v, 4) for v in p]


def _arm(joints: ArmJoints) -> dict[str, float]:
    return joints.as_dict()


def _tuck(motion: Motion, rig: Rig) -> None:
    goal = rest_pose(rig.spec)
    goal.pop(GRIPPER)
    motion.move("tuck", goal)


class _Session:
    """One skill run: the motion, base moves and the approach to undo at the end."""

    def __init__(self, rig: Rig) -> None:
        self.rig = rig
        self.motion = Motion(rig.upper, t0=rig.time, spec=rig.spec)
        self.forward = 0.0
        self.base: list[dict[str, Any]] = []
        self.obs: list[Observation] = []
        self.details: dict[str, Any] = {}

    def sync(self) -> None:
        """Bring the rig's clock and upper body up to the motion."""
        if self.motion.t > self.rig.time:
            self.rig.advance_to(self.motion.t, self.motion.trajectory)
        self.rig.upper = self.motion.body

    def catch_up(self) -> None:
        """Bring the motion's clock up to the rig's (after a base motion)."""
        if self.rig.time > self.motion.t:
            self.motion.t = self.rig.time

    def translate(self, phase: str, distance: float) -> str:
        """A straight base move, recorded; returns why it stopped short ("" if it did not)."""
        if abs(distance) < 1e-3:
            return ""
        self.sync()
        t0, p0 = self.rig.time, self.rig.pose
        why = self.rig.translate(distance)
        moved = (self.rig.pose.x - p0.x) * math.cos(p0.yaw) + (self.rig.pose.y - p0.y) * math.sin(
            p0.yaw
        )
        self.forward += moved
        self.motion.base(phase, self.rig.time - t0, distance=round(moved, 4))
        self.catch_up()
        self.base.append({"phase": phase, "distance": round(moved, 4)})
        return why

    def align(self, target: tuple[float, float, float], rect: Rect) -> bool:
        """Step b: go to a free stance beside ``rect`` from which the arm reaches ``target``.

        The stances (:func:`~homebot.skills.stance.reaching_stances`) lie on every
        side of the furniture at the distance the robot stands at now (its
        standoff), slid along each side; the first that is free and in reach
        wins, reached by a slide along the same side or else by navigation.
        False when no stance reaches (or none could be driven to).
        """
        p = self.rig.pose
        dist = ray_to_rect(p, rect)
        d = dist if dist is not None and 0.3 < dist < 1.0 else _STANDOFF
        tried = 0
        for st in reaching_stances(
            rect,
            target,
            d,
            self.rig.free_to_stand,
            elevator=self.motion.body.elevator,
            spec=self.rig.spec,
        ):
            goal = st.pose
            here = math.hypot(goal.x - p.x, goal.y - p.y) < ALIGN_MIN and _same_yaw(goal, p)
            if here:
                return True
            if tried >= _STANCES_TRIED:
                return False
            tried += 1
            step = {
                "to": _rnd((goal.x, goal.y, goal.yaw)),
                "side": st.side,
                "depth": round(st.depth, 3),
            }
            if _same_yaw(goal, p) and self.slide(goal):
                self.base.append({"phase": "slide", **step})
                return True
            self.sync()
            t0 = self.rig.time
            r = self.rig.go_to(goal)
            self.motion.base("align", self.rig.time - t0, ok=r.ok)
            self.catch_up()
            self.base.append({"phase": "align", **step})
            if r.ok:
                return True
            p = self.rig.pose
        return False

    def slide(self, goal: Pose) -> bool:
        """Along the same side: turn a quarter, drive, turn back (no path planning needed,
        the standoff distance leaves room to turn). False, undone, if anything is in the way."""
        p = self.rig.pose
        left = (-math.sin(p.yaw), math.cos(p.yaw))
        lateral = (goal.x - p.x) * left[0] + (goal.y - p.y) * left[1]
        quarter = math.copysign(math.pi / 2, lateral)
        self.sync()
        t0 = self.rig.time
        ok = not self.rig.turn(quarter)
        if ok:
            stopped = self.rig.translate(abs(lateral), SLIDE_SPEED)
            ok = not stopped
            if stopped:  # go back to where the slide started
                q = self.rig.pose
                self.rig.translate(-math.hypot(q.x - p.x, q.y - p.y), SLIDE_SPEED)
            self.rig.turn(-quarter)
        self.motion.base("slide", self.rig.time - t0, lateral=round(lateral, 4), ok=ok)
        self.catch_up()
        return ok

    def approach(self) -> None:
        """Step b: drive forward until the chassis is :data:`APPROACH_GAP` from the furniture."""
        room = self.rig.forward_room(APPROACH_GAP)
        self.translate("approach", max(0.0, room - 0.02))

    def finish(self, status: Status, reason: str = "") -> Outcome:
        """Back off by the whole approach, sync the clock, and make the outcome."""
        if abs(self.forward) > 1e-3:
            self.translate("back_off", -self.forward)
        self.sync()
        self.details["motion"] = self.motion.record()
        if self.base:
            self.details["base"] = self.base
        return Outcome(status, reason, tuple(self.obs), self.motion.duration, self.details)


def _same_yaw(a: Pose, b: Pose) -> bool:
    return abs(math.atan2(math.sin(a.yaw - b.yaw), math.cos(a.yaw - b.yaw))) < 0.2


def _reach_fail(fail: ReachFailure, what: str) -> tuple[Status, str]:
    if fail.code is IKFailureCode.INVALID_TARGET:
        return Status.EXECUTION_FAILED, f"cannot {what}: {fail.reason}"
    return Status.UNREACHABLE, f"{what} is not reachable: {fail.reason}"


def _plan(s: _Session, target: tuple[float, float, float]) -> ReachPlan | ReachFailure:
    room = s.rig.forward_room(APPROACH_GAP)
    return plan_reach(
        s.rig.pose,
        target,
        elevator=s.motion.body.elevator,
        shifts=(-0.3, max(0.0, room)),
        start=s.motion.body.arm,
        spec=s.rig.spec,
    )


def _shift(
    s: _Session, plan: ReachPlan, target: tuple[float, float, float]
) -> ReachPlan | ReachFailure:
    """Translate the base by the plan's shift; if it stops short, re-plan from where it is."""
    if not s.translate("shift", plan.shift):
        return plan
    again = plan_reach(
        s.rig.pose,
        target,
        elevator=s.motion.body.elevator,
        start=s.motion.body.arm,
        spec=s.rig.spec,
    )
    if again.ok:
        return again
    return ReachFailure(again.code, f"the base stopped short of the grasping pose: {again.reason}")


def pickup(rig: Rig, obj: str, location: str, gripper: str = "gripper") -> Outcome:
    """Grasp ``obj`` from ``location`` (the caller checked the preconditions).

    Returns:
        Success with :class:`ObjectHeld`; ``not_found`` when the camera does not
        confirm the object; ``execution_failed`` when it cannot be grasped (too
        wide, not graspable, an invalid target); ``unreachable`` with the IK's reason.
    """
    s = _Session(rig)
    world = rig.world_now()
    o = world.object(obj)
    truth = object_point(world, o)
    seen = look_for_object(
        rig, s.motion, obj, sweep_points(world.location(location), rig.pose), looks=6
    )
    if seen is None:
        # the map says how high the top is: beyond the arm's heights it is unreachable
        top = world.location(location)
        high = plan_reach(
            rig.pose,
            (*top.rect.center, top.height + 0.05),
            elevator=s.motion.body.elevator,
            shifts=(-0.5, 0.5),
            spec=rig.spec,
        )
        if not high.ok and high.code is IKFailureCode.ELEVATOR:
            return s.finish(*_reach_fail(high, f"{obj} on {location}"))
        return s.finish(Status.NOT_FOUND, f"{obj} not seen on {location} (looked 6 times)")
    s.obs.append(seen)
    point = seen.pose or truth
    if not world.categories.graspable(o.category):
        return s.finish(
            Status.EXECUTION_FAILED, f"grasp failed: {obj} ({o.category}) is not graspable"
        )
    width = grasp_width(o.size)
    if width > rig.spec.gripper.max_opening + 1e-9:
        return s.finish(
            Status.EXECUTION_FAILED,
            f"grasp failed: {obj} is {width:.3f} m wide; the gripper opens to "
            f"{rig.spec.gripper.max_opening:.3f} m",
        )
    # b) adjust the base for observation and grasping
    if not _plan(s, point).ok and not s.align(point, world.location(location).rect):
        # from no free place beside the furniture does the arm reach it
        return s.finish(
            Status.UNREACHABLE,
            f"{obj} on {location} is not reachable: no free base pose beside {location} "
            f"reaches ({point[0]:.2f}, {point[1]:.2f}, {point[2]:.2f})",
        )
    s.approach()
    # c) observe the object from here and compute translation, elevator and arm angles
    again = look_for_object(rig, s.motion, obj, [point], looks=1)
    if again is not None:
        s.obs.append(again)
        point = again.pose or point
    plan = _plan(s, point)
    if not plan.ok:
        return s.finish(*_reach_fail(plan, f"{obj} on {location}"))
    # d) move base and arm, grasp, lift, retract
    plan = _shift(s, plan, point)
    if not plan.ok:
        return s.finish(*_reach_fail(plan, f"{obj} on {location}"))
    m = s.motion
    m.move("reach_pre", {ELEVATOR: plan.elevator, **_arm(plan.pre)})
    if m.body.gripper.opening < width:
        m.grip("open", open_gripper(m.body.gripper, spec=rig.spec, t0=m.t))
    m.move("reach", _arm(plan.at))
    grasp = close_on(m.body.gripper, obj, width, spec=rig.spec, t0=m.t)
    if not grasp.ok:
        _tuck(m, rig)
        return s.finish(Status.EXECUTION_FAILED, f"grasp failed: {grasp.reason}")
    m.grip("grasp", grasp)
    s.sync()
    grasped_at = m.body.hand(rig.pose, rig.spec)
    rig.attach(obj)
    m.move("lift", _arm(plan.lifted))
    m.move("retract", _arm(plan.pre_lifted))
    _tuck(m, rig)
    out = s.finish(Status.SUCCESS)
    out.details["object"] = {
        "name": obj,
        "was": _rnd(truth),
        "grasped_at": _rnd(grasped_at),
        "carried_at": _rnd(rig.upper.hand(rig.pose, rig.spec)),
    }
    return Outcome(
        out.status,
        out.reason,
        (*out.observations, ObjectHeld(rig.time, obj, "robot", gripper)),
        out.duration,
        out.details,
    )


def putdown(rig: Rig, obj: str, location: str, gripper: str = "gripper") -> Outcome:
    """Place the held ``obj`` on a free spot of ``location`` (a placement surface).

    Returns:
        Success with :class:`ObjectPlaced`; ``execution_failed`` when no spot is
        free (or the target is invalid); ``unreachable`` when no free spot is in reach.
    """
    s = _Session(rig)
    world = rig.world_now()
    loc = world.location(location)
    held = rig.held_object(obj)
    # observe the location and confirm where to place
    look = look_at_location(rig, s.motion, location, looked_for="")
    s.obs.extend(look.objects)
    if look.searched is not None:
        s.obs.append(look.searched)
    sizes = {o.name: o.size for o in world.objects}
    others = [
        (sn.pose[0], sn.pose[1], sizes.get(sn.obj, (0.1, 0.1, 0.1)))
        for sn in look.objects
        if sn.pose is not None
    ]
    spots = free_spots(loc, held.size, others)
    if not spots:
        return s.finish(Status.EXECUTION_FAILED, f"no free spot on {location} for {obj}")
    p0 = rig.pose
    spots.sort(key=lambda q: (math.hypot(q[0] - p0.x, q[1] - p0.y), q))
    z = loc.height + held.size[2] / 2.0 + 0.005
    r = loc.rect
    shallow = sorted(
        spots, key=lambda q: (min(q[0] - r.x1, r.x2 - q[0], q[1] - r.y1, r.y2 - q[1]), q)
    )
    if not _plan(s, (*spots[0], z)).ok and not any(
        s.align((x, y, z), r) for x, y in [spots[0], *shallow[:_SPOTS_ALIGNED]]
    ):
        return s.finish(
            Status.UNREACHABLE,
            f"no free spot on {location} is reachable from a free base pose beside it",
        )
    s.approach()
    p1 = rig.pose
    spots.sort(key=lambda q: (math.hypot(q[0] - p1.x, q[1] - p1.y), q))
    plan: ReachPlan | ReachFailure | None = None
    first_fail: ReachFailure | None = None
    target = (0.0, 0.0, z)
    for x, y in spots[:_SPOTS_TRIED]:
        target = (x, y, z)
        plan = _plan(s, target)
        if plan.ok:
            break
        first_fail = first_fail or plan
    if plan is None or not plan.ok:
        assert first_fail is not None
        status, why = _reach_fail(first_fail, f"every free spot on {location}")
        return s.finish(status, why)
    plan = _shift(s, plan, target)
    if not plan.ok:
        return s.finish(*_reach_fail(plan, f"the spot on {location}"))
    m = s.motion
    m.move("reach_pre", {ELEVATOR: plan.elevator, **_arm(plan.pre_lifted)})
    m.move("over", _arm(plan.lifted))
    m.move("lower", _arm(plan.at))
    s.sync()
    hx, hy, _ = m.body.hand(rig.pose, rig.spec)
    m.grip("release", open_gripper(m.body.gripper, spec=rig.spec, t0=m.t))
    cx, cy = loc.rect.center
    offset = (hx - cx, hy - cy)
    rig.place(obj, location, offset)
    m.move("retract", _arm(plan.pre))
    _tuck(m, rig)
    out = s.finish(Status.SUCCESS)
    out.details["object"] = {
        "name": obj,
        "placed_at": _rnd((hx, hy, loc.height + held.size[2] / 2.0)),
        "offset": _rnd(offset),
    }
    return Outcome(
        out.status,
        out.reason,
        (*out.observations, ObjectPlaced(rig.time, obj, location)),
        out.duration,
        out.details,
    )


def handover(rig: Rig, obj: str, person: str, gripper: str = "gripper") -> Outcome:
    """Hand the held ``obj`` to ``person``: face, extend, announce, wait, release, retract."""
    s = _Session(rig)
    world = rig.world_now()
    who = world.person(person)
    held = rig.held_object(obj)
    p = rig.pose
    here = world.room_at(p.x, p.y)
    if here != who.room:
        return s.finish(
            Status.UNREACHABLE,
            f"cannot hand over to {person}: {person} is in {who.room}, the robot in {here}",
        )
    dist = math.hypot(who.pose.x - p.x, who.pose.y - p.y)
    if dist > HANDOVER_REACH + _HAND_MAX:
        return s.finish(
            Status.UNREACHABLE,
            f"cannot hand over to {person}: {dist:.2f} m away, beyond the arm's "
            f"{_HAND_MAX:.2f} m and the person's {HANDOVER_REACH:.2f} m",
        )
    if not clear_line(world, (p.x, p.y), (who.pose.x, who.pose.y)):
        return s.finish(
            Status.UNREACHABLE,
            f"cannot hand over to {person}: no clear line from the robot at "
            f"({p.x:.2f}, {p.y:.2f}) to {person} at ({who.pose.x:.2f}, {who.pose.y:.2f})",
        )
    bearing = math.atan2(who.pose.y - p.y, who.pose.x - p.x) - p.yaw
    bearing = math.atan2(math.sin(bearing), math.cos(bearing))
    if abs(bearing) > 0.15:
        s.sync()
        t0 = rig.time
        why = rig.turn(bearing)
        s.motion.base(
            "face", rig.time - t0, angle=round(bearing, 4), **({"stopped": why} if why else {})
        )
        s.catch_up()
    p = rig.pose
    pan, tilt = aim(rig, s.motion, (who.pose.x, who.pose.y, 1.5))
    s.motion.wait("observe", LOOK_TIME)
    seen = camera_of(rig).people_seen(
        rig.world_now(),
        p,
        pan,
        tilt,
        rng=rig.rng,
        elevator=s.motion.body.elevator,
        miss_prob=rig.miss_prob,
        t=s.motion.t,
        spec=rig.spec,
    )
    s.obs.extend(x for x in seen if isinstance(x, PersonSeen))
    dist = math.hypot(who.pose.x - p.x, who.pose.y - p.y)
    reach = max(0.45, min(_HAND_MAX, dist - 0.35))
    ux, uy = (who.pose.x - p.x) / (dist or 1.0), (who.pose.y - p.y) / (dist or 1.0)
    target = (p.x + reach * ux, p.y + reach * uy, 1.0)
    plan = plan_reach(
        p, target, elevator=s.motion.body.elevator, start=s.motion.body.arm, spec=rig.spec
    )
    if not plan.ok:
        return s.finish(*_reach_fail(plan, f"handing over to {person}"))
    m = s.motion
    m.move("extend", {ELEVATOR: plan.elevator, **_arm(plan.at)})
    said = f"{person}, please take the {held.category}."
    m.wait("announce", HANDOVER_WAIT, said=said)
    s.sync()
    released_at = m.body.hand(rig.pose, rig.spec)
    m.grip("release", open_gripper(m.body.gripper, spec=rig.spec, t0=m.t))
    rig.hand_to(obj, person)
    _tuck(m, rig)
    out = s.finish(Status.SUCCESS)
    out.details["said"] = said
    out.details["object"] = {"name": obj, "released_at": _rnd(released_at), "to": person}
    return Outcome(
        out.status,
        out.reason,
        (*out.observations, ObjectHeld(rig.time, obj, person, gripper)),
        out.duration,
        out.details,
    )
