"""A backend wrapper that records what truly changed, for the viewer and recordings.

The executive never sees the truth; the pictures, the browser viewer and the
ROS 2 recordings must. :class:`TruthRecorder` sits between the session and
the backend the executive drives: it forwards every call, and after every
action it writes down, as plain JSON, what is *truly* different from before
(objects moved, picked up, handed over; people who walked; doors that closed)
and what the camera reported. The records go into the trace under ``truth``
(:attr:`homebot.executive.trace.Trace.truth`), so a saved trace can be
replayed later without the simulator.

A record is ``{"t": ..., "action": ..., "seen": [...], "objects": {...},
"people": {...}, "doors": {...}, "robot": {...}}`` with only the keys that changed; the
first record (``t`` = 0, no action) holds the whole state. An object is
``[where, x, y, z]`` with ``where`` a location, ``"held:robot"`` or
``"held:<person>"`` (coordinates ``null`` when the backend has no geometry
for a held object); a person is ``[x, y, yaw, room]``; a door its state;
the robot ``{"pose": [x, y, yaw], "room": ...}`` (``[x, y]`` on a backend
without headings).

Recording reads the truth only after an action has ended and draws nothing
from the episode's random generator, so a run is the same with and without
it. ``pace`` slows the run down to ``pace`` times real time (for a live
viewer); it sleeps between actions and never changes an outcome (wall time
is only waited for, never read into the simulation).
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from typing import Any

from homebot.outcome import Outcome
from homebot.planning.plan import GroundAction
from homebot.sim.backend import ActionContext, Backend
from homebot.world.model import World

__all__ = ["TruthRecorder", "truth_state"]

State = dict[str, dict[str, Any]]


def _round(v: float | None) -> float | None:
    if v is None or not math.isfinite(v):
        return None
    return round(float(v), 3)


def truth_state(world: World, snapshot: dict[str, Any], backend: Any = None) -> State:
    """The viewer's picture of the truth: objects, people and doors (see the module doc).

    Args:
        world: the backend's :attr:`~homebot.sim.backend.Backend.truth`.
        snapshot: the backend's :meth:`~homebot.sim.backend.Backend.snapshot`
            (for who holds what and where people stand now).
        backend: the backend itself; when it has ``object_pose`` (the kinematic
            body) held objects get their true position.
    """
    objects: dict[str, Any] = {}
    for o in world.objects:
        try:
            loc = world.location(o.location)
        except Exception:  # noqa: BLE001 - an object off any known location: no point
            objects[o.name] = [o.location, None, None, None]
            continue
        cx, cy = loc.rect.center
        objects[o.name] = [
            o.location,
            _round(cx + o.offset[0]),
            _round(cy + o.offset[1]),
            _round(loc.height + o.size[2] / 2.0),
        ]
    holders = snapshot.get("holders") or {}
    for name in sorted(snapshot.get("held", {}) or {}):
        holders.setdefault(name, "robot")
    pose_of = getattr(backend, "object_pose", None)
    for name, holder in sorted(holders.items()):
        xyz: tuple[float, ...] | None = pose_of(name) if callable(pose_of) else None
        pt = [_round(v) for v in xyz] if xyz is not None else [None, None, None]
        objects[name] = [f"held:{holder}", *pt]
    live = snapshot.get("people") or {}
    people: dict[str, Any] = {}
    for p in world.people:
        x, y, yaw = live.get(p.name, (p.pose.x, p.pose.y, p.pose.yaw))
        room = world.room_at(x, y) or p.room
        people[p.name] = [_round(x), _round(y), _round(yaw), room]
    doors = {d.name: str(d.state) for d in world.doors}
    pose = snapshot.get("pose") or [world.robot_pose.x, world.robot_pose.y, world.robot_pose.yaw]
    robot = {"pose": [_round(v) for v in pose], "room": snapshot.get("room", "")}
    return {"objects": objects, "people": people, "doors": doors, "robot": robot}


def _changed(before: State, after: State) -> State:
    out: State = {}
    for key in ("objects", "people", "doors", "robot"):
        diff = {k: v for k, v in after[key].items() if before[key].get(k) != v}
        gone = [k for k in before[key] if k not in after[key]]
        for k in gone:
            diff[k] = None
        if diff:
            out[key] = diff
    return out


def _seen(outcome: Outcome) -> list[str]:
    names: list[str] = []
    for ob in outcome.observations:
        kind = type(ob).__name__
        if kind == "ObjectSeen":
            names.append(str(ob.obj))
        elif kind == "PersonSeen":
            names.append(str(ob.person))
    return sorted(set(names))


class TruthRecorder:
    """Forwards to ``inner`` and records the truth after every action.

    Args:
        inner: the backend that really runs the episode.
        pace: run at most this many times faster than real time (``None``: as fast
            as possible).
        on_step: called after every action with the new record (for a live viewer).
    """

    def __init__(
        self,
        inner: Backend,
        *,
        pace: float | None = None,
        on_step: Callable[[dict[str, Any]], None] | None = None,
    ) -> None:
        self._inner = inner
        self.name = inner.name
        self._pace = pace
        self._on_step = on_step
        self._wall0 = time.perf_counter()
        self._state = truth_state(inner.truth, inner.snapshot(), inner)
        self.records: list[dict[str, Any]] = [{"t": 0.0, **self._state}]

    @property
    def inner(self) -> Backend:
        """The wrapped backend."""
        return self._inner

    @property
    def time(self) -> float:
        """The wrapped backend's sim time."""
        return self._inner.time

    @property
    def truth(self) -> World:
        """The wrapped backend's truth."""
        return self._inner.truth

    def snapshot(self) -> dict[str, Any]:
        """The wrapped backend's snapshot."""
        return self._inner.snapshot()

    def __getattr__(self, name: str) -> Any:
        # anything else (distance, body, ...) is the wrapped backend's
        return getattr(self._inner, name)

    def execute(self, action: GroundAction, context: ActionContext) -> Outcome:
        """Run the action on the wrapped backend, then record what changed.

        With ``pace``, first wait until real time has caught up with the sim time
        the last action ended at, so that a live viewer plays that action (already
        in the trace) while the run waits.
        """
        if self._pace:
            self.wait()
        out = self._inner.execute(action, context)
        state = truth_state(self._inner.truth, self._inner.snapshot(), self._inner)
        rec: dict[str, Any] = {"t": round(self._inner.time, 3), "action": str(action)}
        seen = _seen(out)
        if seen:
            rec["seen"] = seen
        rec.update(_changed(self._state, state))
        self._state = state
        self.records.append(rec)
        if self._on_step is not None:
            self._on_step(rec)
        return out

    def wait(self) -> None:
        """Sleep until real time × pace reaches the sim time (no-op without ``pace``)."""
        if not self._pace:
            return
        ahead = self._inner.time / self._pace - (time.perf_counter() - self._wall0)
        if ahead > 0:
            time.sleep(ahead)
