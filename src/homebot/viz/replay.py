"""A trace made ready to replay: the document the browser viewer draws.

:func:`replay_document` turns a trace (the JSON ``--json`` prints) and its
world into one JSON-able dict:

* ``scene`` — the static picture (:func:`scene_json`): bounds, rooms, doors,
  furniture, the occupancy grid as a PNG when the world carries one;
* ``poses`` — the robot's ``[t, x, y, yaw]`` samples in time order (from the
  drives' trajectories, else from the recorded truth);
* ``steps`` — every executed action with its start and end time, status,
  reason, and which plan (and which step of it) it was;
* ``plans`` — every plan with the time it was made and why (the replan cause);
* ``timeline`` — actions, belief changes, assumptions, conflicts, replans as
  short texts with their times (the paper's figure 6);
* ``looks`` — what the camera reported at each findObj/findPerson;
* ``scans`` — laser scans: the ones the trace recorded (end of drives) and,
  between them, scans re-cast from the recorded truth at the robot's pose
  (marked ``"recast": true``, without noise);
* ``truth`` — the trace's truth records, as they are (objects, people, doors).

Everything is computed from the trace and the world; the viewer adds nothing.
"""

from __future__ import annotations

import base64
import io
import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from homebot.errors import InputError
from homebot.maps.grid import OccupancyGrid
from homebot.world.model import DoorState, World

__all__ = ["replay_document", "scene_json", "SCAN_EVERY_S"]

SCAN_EVERY_S = 0.5
"""Sim seconds between re-cast scans along a drive."""


def _rect(r: Any) -> list[float]:
    return [round(r.x1, 3), round(r.y1, 3), round(r.x2, 3), round(r.y2, 3)]


def _grid_png(grid: OccupancyGrid) -> str:
    from PIL import Image

    pixels = np.where(grid.occupied, 40, 255).astype(np.uint8)
    if grid.unknown is not None:
        pixels = np.where(grid.unknown, 190, pixels).astype(np.uint8)
    buf = io.BytesIO()
    Image.fromarray(np.ascontiguousarray(np.flipud(pixels))).save(buf, format="PNG")
    return "data:image/png;base64," + base64.b64encode(buf.getvalue()).decode("ascii")


def _room_outline(room: Any) -> list[list[float]]:
    poly = getattr(room, "polygon", None)
    if poly:
        return [[round(float(x), 3), round(float(y), 3)] for x, y in poly]
    r = room.rect
    return [[r.x1, r.y1], [r.x2, r.y1], [r.x2, r.y2], [r.x1, r.y2]]


def world_grid(world: World) -> OccupancyGrid | None:
    """The occupancy grid a world keeps (a real map: ``world.grid_map``), or ``None``."""
    kept = getattr(world, "grid_map", None)
    grid = getattr(kept, "grid", None)
    return grid if isinstance(grid, OccupancyGrid) else None


def scene_json(world: World, grid: OccupancyGrid | None = None) -> dict[str, Any]:
    """The static scene: bounds, rooms, doors, furniture (and the grid as a PNG)."""
    b = world.bounds
    out: dict[str, Any] = {
        "name": world.name,
        "bounds": _rect(b),
        "rooms": [{"name": r.name, "outline": _room_outline(r)} for r in world.rooms],
        "doors": [
            {"name": d.name, "rect": _rect(d.rect), "rooms": list(d.rooms), "state": str(d.state)}
            for d in world.doors
        ],
        "furniture": [
            {
                "name": loc.name,
                "kind": loc.kind,
                "room": loc.room,
                "rect": _rect(loc.rect),
                "height": loc.height,
            }
            for loc in world.locations
        ],
        "objects": {o.name: {"category": o.category, "size": list(o.size)} for o in world.objects},
        "people": [p.name for p in world.people],
        "grid": None,
    }
    grid = grid if grid is not None else world_grid(world)
    if grid is not None:
        gb = grid.bounds
        out["grid"] = {"png": _grid_png(grid), "bounds": _rect(gb)}
    return out


def _events(trace: Mapping[str, Any]) -> list[Mapping[str, Any]]:
    events = trace.get("events")
    if not isinstance(events, list):
        raise InputError("trace", "expected an object with an 'events' list", "pass --json output")
    return [e for e in events if isinstance(e, Mapping)]


def _num(v: Any, where: str) -> float:
    try:
        out = float(v)
    except (TypeError, ValueError):
        raise InputError(where, f"expected a number, got {str(v)[:40]!r}") from None
    if not math.isfinite(out):
        raise InputError(where, "expected a finite number")
    return out


def _steps_and_plans(events: Sequence[Mapping[str, Any]]) -> tuple[list[dict[str, Any]], list[Any]]:
    plans: list[dict[str, Any]] = []
    steps: list[dict[str, Any]] = []
    cursor = 0
    cause = ""
    open_step: dict[str, Any] | None = None
    for i, ev in enumerate(events):
        kind = ev.get("kind")
        t = _num(ev.get("t", 0.0), f"trace: events[{i}].t")
        if kind == "replan":
            cause = str(ev.get("cause", ""))
        elif kind == "plan":
            actions = [str(a) for a in ev.get("actions") or []]
            plans.append({"index": len(plans), "t": t, "actions": actions, "cause": cause})
            cause = ""
            cursor = 0
        elif kind == "action_start":
            action = str(ev.get("action", "?"))
            plan = len(plans) - 1
            index = -1
            if plans:
                acts = plans[-1]["actions"]
                for j in range(cursor, len(acts)):
                    if acts[j] == action:
                        index, cursor = j, j + 1
                        break
            open_step = {
                "i": len(steps),
                "action": action,
                "t0": t,
                "t1": t,
                "plan": plan,
                "step": index,
                "status": "",
                "reason": "",
            }
            steps.append(open_step)
        elif kind == "action_end" and open_step is not None:
            open_step["t1"] = t
            open_step["status"] = str(ev.get("status", ""))
            open_step["reason"] = str(ev.get("reason", ""))
            open_step = None
    return steps, plans


def _timeline(events: Sequence[Mapping[str, Any]]) -> list[dict[str, Any]]:
    out: list[dict[str, Any]] = []
    for ev in events:
        kind = str(ev.get("kind", ""))
        t = float(ev.get("t", 0.0))
        if kind == "action_start":
            text = f"start {ev.get('action', '')}"
        elif kind == "action_end":
            status = ev.get("status", "")
            reason = ev.get("reason", "")
            text = f"{ev.get('action', '')} → {status}" + (f": {reason}" if reason else "")
        elif kind == "belief":
            added = ", ".join(map(str, ev.get("added") or []))
            removed = ", ".join(map(str, ev.get("removed") or []))
            text = "; ".join(
                p for p in (f"+ {added}" if added else "", f"− {removed}" if removed else "") if p
            )
        elif kind == "assumption":
            text = f"{ev.get('change', '')} {ev.get('atom', '')}"
            if ev.get("reason"):
                text += f" ({ev.get('reason')})"
        elif kind == "plan":
            text = f"plan {ev.get('index', '')}: {len(ev.get('actions') or [])} steps"
        elif kind == "replan":
            text = f"replan: {ev.get('cause', '')}"
        elif kind == "task_end":
            text = f"task {ev.get('status', '')}" + (
                f": {ev['reason']}" if ev.get("reason") else ""
            )
        else:
            details = {k: v for k, v in ev.items() if k not in ("t", "kind")}
            text = ", ".join(f"{k}={v}" for k, v in details.items())[:300]
        entry: dict[str, Any] = {"t": t, "kind": kind, "text": text}
        if kind == "assumption":
            entry["change"] = str(ev.get("change", ""))
            entry["atom"] = str(ev.get("atom", ""))
        out.append(entry)
    return out


def _poses(
    events: Sequence[Mapping[str, Any]], truth: Sequence[Mapping[str, Any]], world: World
) -> list[list[float]]:
    p0 = world.robot_pose
    poses: list[list[float]] = [[0.0, p0.x, p0.y, p0.yaw]]
    for i, ev in enumerate(events):
        if ev.get("kind") != "action_end":
            continue
        traj = (ev.get("details") or {}).get("trajectory")
        if isinstance(traj, list):
            for k, p in enumerate(traj):
                if not isinstance(p, list | tuple) or len(p) != 4:
                    raise InputError(
                        f"trace: events[{i}].details.trajectory[{k}]", "expected [t, x, y, yaw]"
                    )
                poses.append([_num(v, f"trace: events[{i}].details.trajectory[{k}]") for v in p])
    if len(poses) > 1:
        return _monotone(poses)
    # no trajectories (a symbolic run): the recorded robot pose after each action
    for rec in truth:
        robot = rec.get("robot")
        if isinstance(robot, Mapping) and isinstance(robot.get("pose"), list):
            pose = robot["pose"]
            x, y = float(pose[0]), float(pose[1])
            yaw = (
                float(pose[2])
                if len(pose) > 2 and pose[2] is not None
                else math.atan2(y - poses[-1][2], x - poses[-1][1])
            )
            poses.append([float(rec.get("t", 0.0)), x, y, yaw])
    return _monotone(poses)


def _monotone(poses: list[list[float]]) -> list[list[float]]:
    out: list[list[float]] = []
    for p in poses:
        if out and p[0] < out[-1][0]:
            p = [out[-1][0], *p[1:]]
        out.append([round(v, 4) for v in p])
    return out


def _truth_at(truth: Sequence[Mapping[str, Any]], t: float) -> dict[str, dict[str, Any]]:
    state: dict[str, dict[str, Any]] = {"objects": {}, "people": {}, "doors": {}}
    for rec in truth:
        if float(rec.get("t", 0.0)) > t:
            break
        for key in state:
            for k, v in (rec.get(key) or {}).items():
                if v is None:
                    state[key].pop(k, None)
                else:
                    state[key][k] = v
    return state


def _scans(
    events: Sequence[Mapping[str, Any]],
    truth: Sequence[Mapping[str, Any]],
    poses: Sequence[Sequence[float]],
    world: World,
) -> list[dict[str, Any]]:
    scans: list[dict[str, Any]] = []
    for ev in events:
        if ev.get("kind") == "action_end":
            scan = (ev.get("details") or {}).get("scan")
            if isinstance(scan, Mapping) and isinstance(scan.get("ranges"), list):
                scans.append({**scan, "recast": False})
    if len(poses) < 2:
        return scans
    from homebot.maps.grid import rasterise
    from homebot.robot.spec import DEFAULT_SPEC
    from homebot.sim.body import PERSON_RADIUS
    from homebot.sim.laser import Laser
    from homebot.world.model import Pose

    lasers: dict[tuple[tuple[str, str], ...], Laser] = {}
    recorded = sorted(float(s.get("t", 0.0)) for s in scans)
    last_t = -math.inf
    last_xy: tuple[float, float, float] | None = None
    for t, x, y, yaw in poses:
        if t - last_t < SCAN_EVERY_S and last_xy == (x, y, yaw):
            continue
        if t - last_t < SCAN_EVERY_S:
            continue
        if any(abs(t - r) < 1e-6 for r in recorded):
            continue
        state = _truth_at(truth, t)
        doors = tuple(sorted((k, str(v)) for k, v in state["doors"].items()))
        laser = lasers.get(doors)
        if laser is None:
            w = world
            for name, st in doors:
                try:
                    if str(w.door(name).state) != st:
                        w = w.with_door_state(name, DoorState(st))
                except Exception:  # noqa: BLE001 - a door the world does not know: ignore
                    continue
            laser = Laser(DEFAULT_SPEC.laser, rasterise(w, 0.05))
            lasers[doors] = laser
        people = np.array(
            [
                [float(p[0]), float(p[1]), PERSON_RADIUS]
                for p in state["people"].values()
                if p[0] is not None
            ],
            dtype=np.float64,
        ).reshape(-1, 3)
        scans.append({**laser.trace_scan(Pose(x, y, yaw), t, people, every=3), "recast": True})
        last_t, last_xy = t, (x, y, yaw)
    scans.sort(key=lambda s: float(s.get("t", 0.0)))
    return scans


def _looks(
    events: Sequence[Mapping[str, Any]], truth: Sequence[Mapping[str, Any]]
) -> list[dict[str, Any]]:
    seen_at = {
        (round(float(r.get("t", 0.0)), 3), str(r.get("action", ""))): r.get("seen") or []
        for r in truth
    }
    looks = []
    for ev in events:
        if ev.get("kind") != "action_end":
            continue
        action = str(ev.get("action", ""))
        if not action.startswith(("findObj", "findPerson")):
            continue
        t = round(float(ev.get("t", 0.0)), 3)
        looks.append(
            {
                "t": t,
                "action": action,
                "status": str(ev.get("status", "")),
                "reason": str(ev.get("reason", "")),
                "seen": list(seen_at.get((t, action), [])),
                "bound": (ev.get("details") or {}).get("bound", ""),
            }
        )
    return looks


def replay_document(
    trace: Mapping[str, Any], world: World, *, scans: bool = True
) -> dict[str, Any]:
    """The viewer's document for one trace in ``world`` (see the module doc).

    Raises:
        InputError: the trace is not a trace (no ``events`` list, a malformed pose).
    """
    if not isinstance(trace, Mapping):
        raise InputError("trace", "expected a JSON object", "pass a trace written by --json")
    events = _events(trace)
    truth = [r for r in trace.get("truth") or [] if isinstance(r, Mapping)]
    steps, plans = _steps_and_plans(events)
    poses = _poses(events, truth, world)
    end = max([p[0] for p in poses] + [float(e.get("t", 0.0)) for e in events] + [0.0])
    raw = trace.get("outcome")
    outcome: Mapping[str, Any] = raw if isinstance(raw, Mapping) else {}
    return {
        "command": str(trace.get("command", "")),
        "frames": list(trace.get("frames") or []),
        "goals": list(trace.get("goals") or []),
        "world": str(trace.get("world", world.name)),
        "outcome": {
            "status": str(outcome.get("status", "")),
            "reason": str(outcome.get("reason", "")),
        },
        "metrics": dict(trace.get("metrics") or {}),
        "duration": round(end, 3),
        "scene": scene_json(world),
        "poses": poses,
        "steps": steps,
        "plans": plans,
        "timeline": _timeline(events),
        "looks": _looks(events, truth),
        "scans": _scans(events, truth, poses, world) if scans else [],
        "truth": truth,
        "has_truth": bool(truth),
    }
