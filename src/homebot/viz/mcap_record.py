"""A run as a ROS 2 recording (MCAP): map, scans, odometry, TF, joints, plan, markers, events.

:func:`write_mcap` turns a trace and its world into an MCAP file with the
``ros2`` profile and CDR-encoded ROS 2 messages (``mcap`` +
``mcap-ros2-support``), so the run opens in Foxglove, Lichtblick or with
``ros2 bag``. Every stamp is the simulation clock (seconds since the episode
began), never the wall clock. Topics:

=====================  ==============================  =============================================
topic                  type                            what
=====================  ==============================  =============================================
``/map``               nav_msgs/OccupancyGrid          the world's grid (a real map if it has one)
``/tf_static``         tf2_msgs/TFMessage              ``map``→``odom`` and the URDF's fixed joints
``/tf``                tf2_msgs/TFMessage              ``odom``→``base_link``, every movable joint
``/odom``              nav_msgs/Odometry               the robot's pose and speeds at each sample
``/joint_states``      sensor_msgs/JointState          every movable URDF joint (wheels integrated)
``/scan``              sensor_msgs/LaserScan           recorded scans and those re-cast between them
``/plan``              nav_msgs/Path                   the path of each drive, at its start
``/markers``           visualization_msgs/MarkerArray  rooms, doors, furniture, objects, people
``/robot_description`` std_msgs/String                 the URDF
``/homebot/events``    std_msgs/String                 every trace event as JSON
=====================  ==============================  =============================================

The odometry is the trace's own trajectory (the kinematic body's true pose;
its odometry has no drift), so ``odom`` coincides with ``map``.
"""

from __future__ import annotations

import json
import math
import os
import xml.etree.ElementTree as ET
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from homebot.errors import InputError
from homebot.viz.replay import replay_document
from homebot.viz.ros_msgs import msgdef
from homebot.world.model import World

__all__ = ["write_mcap", "URDF_JOINT_NAMES", "urdf_joints", "TOPICS"]

TOPICS: dict[str, str] = {
    "/map": "nav_msgs/OccupancyGrid",
    "/tf_static": "tf2_msgs/TFMessage",
    "/tf": "tf2_msgs/TFMessage",
    "/odom": "nav_msgs/Odometry",
    "/joint_states": "sensor_msgs/JointState",
    "/scan": "sensor_msgs/LaserScan",
    "/plan": "nav_msgs/Path",
    "/markers": "visualization_msgs/MarkerArray",
    "/robot_description": "std_msgs/String",
    "/homebot/events": "std_msgs/String",
}

URDF_JOINT_NAMES: dict[str, str] = {
    "neck_pan": "neck_pan_joint",
    "neck_tilt": "neck_tilt_joint",
    "elevator": "elevator_joint",
}
"""Trace joint names that are not the URDF's (``gripper`` is the finger opening)."""

Quat = tuple[float, float, float, float]
Vec = tuple[float, float, float]


@dataclass(frozen=True)
class UrdfJoint:
    """One URDF joint: its kind, frames, origin and axis."""

    name: str
    kind: str
    parent: str
    child: str
    xyz: Vec
    rpy: Vec
    axis: Vec


def _floats3(text: str | None, default: Vec) -> Vec:
    if not text:
        return default
    parts = [float(v) for v in text.split()]
    return (parts[0], parts[1], parts[2])


def urdf_joints(urdf: str) -> list[UrdfJoint]:
    """The joints of a URDF text, in file order."""
    root = ET.fromstring(urdf)
    out = []
    for j in root.iter("joint"):
        origin = j.find("origin")
        axis = j.find("axis")
        parent = j.find("parent")
        child = j.find("child")
        if parent is None or child is None:
            continue
        out.append(
            UrdfJoint(
                j.get("name", ""),
                j.get("type", "fixed"),
                parent.get("link", ""),
                child.get("link", ""),
                _floats3(origin.get("xyz") if origin is not None else None, (0.0, 0.0, 0.0)),
                _floats3(origin.get("rpy") if origin is not None else None, (0.0, 0.0, 0.0)),
                _floats3(axis.get("xyz") if axis is not None else None, (1.0, 0.0, 0.0)),
            )
        )
    return out


def _q_rpy(r: float, p: float, y: float) -> Quat:
    cr, sr = math.cos(r / 2), math.sin(r / 2)
    cp, sp = math.cos(p / 2), math.sin(p / 2)
    cy, sy = math.cos(y / 2), math.sin(y / 2)
    return (
        sr * cp * cy - cr * sp * sy,
        cr * sp * cy + sr * cp * sy,
        cr * cp * sy - sr * sp * cy,
        cr * cp * cy + sr * sp * sy,
    )


def _q_mul(a: Quat, b: Quat) -> Quat:
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return (
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
        aw * bw - ax * bx - ay * by - az * bz,
    )


def _q_axis(axis: Vec, angle: float) -> Quat:
    n = math.sqrt(sum(v * v for v in axis)) or 1.0
    s = math.sin(angle / 2) / n
    return (axis[0] * s, axis[1] * s, axis[2] * s, math.cos(angle / 2))


def _rotate(q: Quat, v: Vec) -> Vec:
    x, y, z, w = q
    # v' = q v q*, expanded
    tx = 2 * (y * v[2] - z * v[1])
    ty = 2 * (z * v[0] - x * v[2])
    tz = 2 * (x * v[1] - y * v[0])
    return (
        v[0] + w * tx + (y * tz - z * ty),
        v[1] + w * ty + (z * tx - x * tz),
        v[2] + w * tz + (x * ty - y * tx),
    )


def joint_transform(j: UrdfJoint, q: float) -> tuple[Vec, Quat]:
    """The parent→child transform of joint ``j`` at position ``q``."""
    rot = _q_rpy(*j.rpy)
    if j.kind in ("revolute", "continuous"):
        return j.xyz, _q_mul(rot, _q_axis(j.axis, q))
    if j.kind == "prismatic":
        d = _rotate(rot, (j.axis[0] * q, j.axis[1] * q, j.axis[2] * q))
        return (j.xyz[0] + d[0], j.xyz[1] + d[1], j.xyz[2] + d[2]), rot
    return j.xyz, rot


def _stamp(t: float) -> dict[str, int]:
    ns = int(round(max(t, 0.0) * 1e9))
    return {"sec": ns // 1_000_000_000, "nanosec": ns % 1_000_000_000}


def _ns(t: float) -> int:
    return int(round(max(t, 0.0) * 1e9))


def _header(t: float, frame: str) -> dict[str, Any]:
    return {"stamp": _stamp(t), "frame_id": frame}


def _pose(x: float, y: float, z: float, q: Quat) -> dict[str, Any]:
    return {
        "position": {"x": x, "y": y, "z": z},
        "orientation": {"x": q[0], "y": q[1], "z": q[2], "w": q[3]},
    }


def _tf(t: float, parent: str, child: str, xyz: Sequence[float], q: Quat) -> dict[str, Any]:
    return {
        "header": _header(t, parent),
        "child_frame_id": child,
        "transform": {
            "translation": {"x": xyz[0], "y": xyz[1], "z": xyz[2]},
            "rotation": {"x": q[0], "y": q[1], "z": q[2], "w": q[3]},
        },
    }


def _yaw_q(yaw: float) -> Quat:
    return (0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2))


_COLOURS = {
    "room": (0.3, 0.35, 0.4, 1.0),
    "open": (0.26, 0.63, 0.28, 0.9),
    "closed": (0.9, 0.22, 0.21, 0.9),
    "locked": (0.5, 0.0, 0.0, 0.9),
    "furniture": (0.84, 0.72, 0.55, 0.9),
    "object": (0.08, 0.4, 0.75, 1.0),
    "held": (0.98, 0.55, 0.0, 1.0),
    "person": (0.56, 0.14, 0.67, 0.9),
}


def _marker(
    t: float,
    ns: str,
    mid: int,
    kind: int,
    xyz: Vec,
    scale: Vec,
    colour: str,
    text: str = "",
    points: Iterable[Vec] = (),
) -> dict[str, Any]:
    r, g, b, a = _COLOURS[colour]
    return {
        "header": _header(t, "map"),
        "ns": ns,
        "id": mid,
        "type": kind,
        "action": 0,
        "pose": _pose(xyz[0], xyz[1], xyz[2], (0.0, 0.0, 0.0, 1.0)),
        "scale": {"x": scale[0], "y": scale[1], "z": scale[2]},
        "color": {"r": r, "g": g, "b": b, "a": a},
        "lifetime": {"sec": 0, "nanosec": 0},
        "frame_locked": False,
        "points": [{"x": p[0], "y": p[1], "z": p[2]} for p in points],
        "colors": [],
        "text": text,
        "mesh_resource": "",
        "mesh_use_embedded_materials": False,
    }


_CUBE, _SPHERE, _CYLINDER, _LINE_STRIP, _TEXT = 1, 2, 3, 4, 9


def _scene_markers(
    t: float, world: World, state: Mapping[str, Any], pose: Sequence[float] | None
) -> dict[str, Any]:
    markers = []
    for i, room in enumerate(world.rooms):
        r = room.rect
        pts = [
            (r.x1, r.y1, 0.0),
            (r.x2, r.y1, 0.0),
            (r.x2, r.y2, 0.0),
            (r.x1, r.y2, 0.0),
            (r.x1, r.y1, 0.0),
        ]
        markers.append(
            _marker(
                t, "rooms", i, _LINE_STRIP, (0.0, 0.0, 0.0), (0.03, 0.0, 0.0), "room", points=pts
            )
        )
        cx, cy = r.center
        markers.append(
            _marker(t, "room_names", i, _TEXT, (cx, cy, 0.1), (0.0, 0.0, 0.3), "room", room.name)
        )
    for i, loc in enumerate(world.locations):
        r = loc.rect
        cx, cy = r.center
        h = max(loc.height, 0.02)
        markers.append(
            _marker(
                t,
                "furniture",
                i,
                _CUBE,
                (cx, cy, h / 2),
                (r.width, r.depth, h),
                "furniture",
                loc.name,
            )
        )
    doors = state.get("doors", {})
    for i, d in enumerate(world.doors):
        r = d.rect
        cx, cy = r.center
        st = str(doors.get(d.name, d.state))
        markers.append(
            _marker(
                t,
                "doors",
                i,
                _CUBE,
                (cx, cy, 1.0),
                (max(r.width, 0.05), max(r.depth, 0.05), 2.0),
                st if st in _COLOURS else "closed",
                d.name,
            )
        )
    people = state.get("people", {})
    for i, (name, p) in enumerate(sorted(people.items())):
        if p[0] is None:
            continue
        markers.append(
            _marker(t, "people", i, _CYLINDER, (p[0], p[1], 0.85), (0.5, 0.5, 1.7), "person", name)
        )
    for i, (name, o) in enumerate(sorted(state.get("objects", {}).items())):
        where = str(o[0])
        x, y, z = o[1], o[2], o[3]
        if where == "held:robot" and pose is not None:
            x, y, z = pose[0] + 0.3 * math.cos(pose[2]), pose[1] + 0.3 * math.sin(pose[2]), 1.0
        elif where.startswith("held:"):
            p = people.get(where[5:])
            if p is not None and p[0] is not None:
                x, y, z = p[0] + 0.2, p[1], 1.0
        if x is None or y is None:
            continue
        markers.append(
            _marker(
                t,
                "objects",
                i,
                _SPHERE,
                (x, y, z if z is not None else 0.8),
                (0.08, 0.08, 0.12),
                "held" if where.startswith("held:") else "object",
                name,
            )
        )
    return {"markers": markers}


def _grid_msg(world: World) -> dict[str, Any]:
    from homebot.maps.grid import rasterise
    from homebot.viz.replay import world_grid

    grid = world_grid(world) or rasterise(world, 0.05)
    data = np.where(grid.occupied, 100, 0).astype(np.int8)
    if grid.unknown is not None:
        data = np.where(grid.unknown, -1, data).astype(np.int8)
    yaw = grid.origin[2] if len(grid.origin) > 2 else 0.0
    return {
        "header": _header(0.0, "map"),
        "info": {
            "map_load_time": _stamp(0.0),
            "resolution": grid.resolution,
            "width": grid.cols,
            "height": grid.rows,
            "origin": _pose(grid.origin[0], grid.origin[1], 0.0, _yaw_q(yaw)),
        },
        "data": data.reshape(-1).tolist(),
    }


def _joint_tracks(events: Sequence[Mapping[str, Any]]) -> list[tuple[float, dict[str, float]]]:
    """``(t, {urdf joint: position})`` at every joint sample of every motion, in time order."""
    out: list[tuple[float, dict[str, float]]] = []
    for ev in events:
        if ev.get("kind") != "action_end":
            continue
        motion = (ev.get("details") or {}).get("motion")
        traj = motion.get("trajectory") if isinstance(motion, Mapping) else None
        if not isinstance(traj, Mapping):
            continue
        names = [str(n) for n in traj.get("joints") or []]
        for t, q in zip(traj.get("t") or [], traj.get("q") or [], strict=False):
            pos: dict[str, float] = {}
            for n, v in zip(names, q, strict=False):
                if n == "gripper":
                    pos["left_finger_joint"] = pos["right_finger_joint"] = float(v) / 2.0
                else:
                    pos[URDF_JOINT_NAMES.get(n, n)] = float(v)
            out.append((float(t), pos))
    out.sort(key=lambda s: s[0])
    return out


def write_mcap(trace: Mapping[str, Any], world: World, path: str | os.PathLike[str]) -> Path:
    """Write the run as an MCAP file (atomically: a temporary file, then renamed).

    Raises:
        InputError: the trace is not a trace, or the file cannot be written.
    """
    from mcap_ros2.writer import Writer

    from homebot.robot.spec import DEFAULT_SPEC
    from homebot.robot.urdf import kejia_urdf

    doc = replay_document(trace, world)
    events = [e for e in trace.get("events") or [] if isinstance(e, Mapping)]
    urdf = kejia_urdf(DEFAULT_SPEC)
    joints = urdf_joints(urdf)
    movable = [j for j in joints if j.kind != "fixed"]
    out = Path(path)
    tmp = out.with_name(f".{out.name}.tmp")
    try:
        fh = open(tmp, "wb")  # noqa: SIM115 - closed below, renamed after finish
    except OSError as exc:
        raise InputError(str(out), f"cannot write the recording ({exc.strerror})") from None
    msgs: list[tuple[float, int, str, dict[str, Any]]] = []
    seq = 0

    def put(t: float, topic: str, msg: dict[str, Any]) -> None:
        nonlocal seq
        msgs.append((t, seq, topic, msg))
        seq += 1

    # static things at t = 0
    put(0.0, "/robot_description", {"data": urdf})
    put(0.0, "/map", _grid_msg(world))
    static = [_tf(0.0, "map", "odom", (0.0, 0.0, 0.0), (0.0, 0.0, 0.0, 1.0))]
    static += [
        _tf(0.0, j.parent, j.child, *joint_transform(j, 0.0)) for j in joints if j.kind == "fixed"
    ]
    put(0.0, "/tf_static", {"transforms": static})
    # robot poses: /odom and odom→base_link, with wheel angles integrated
    poses = doc["poses"]
    base = DEFAULT_SPEC.base
    half = getattr(base, "wheel_separation", 0.4) / 2.0
    radius = getattr(base, "wheel_radius", 0.09)
    wheels = [0.0, 0.0]
    prev: Sequence[float] | None = None
    joint_pos = {j.name: 0.0 for j in movable}
    base_samples: list[tuple[float, dict[str, float]]] = []
    for p in poses:
        t, x, y, yaw = p
        v = w = 0.0
        if prev is not None and t > prev[0]:
            dt = t - prev[0]
            ds = math.hypot(x - prev[1], y - prev[2])
            heading = math.atan2(y - prev[2], x - prev[1]) if ds > 1e-9 else yaw
            ds *= 1.0 if math.cos(heading - prev[3]) >= 0 else -1.0
            dyaw = math.atan2(math.sin(yaw - prev[3]), math.cos(yaw - prev[3]))
            v, w = ds / dt, dyaw / dt
            wheels[0] += (ds - dyaw * half) / radius
            wheels[1] += (ds + dyaw * half) / radius
        put(
            t,
            "/odom",
            {
                "header": _header(t, "odom"),
                "child_frame_id": "base_link",
                "pose": {"pose": _pose(x, y, 0.0, _yaw_q(yaw)), "covariance": [0.0] * 36},
                "twist": {
                    "twist": {
                        "linear": {"x": v, "y": 0.0, "z": 0.0},
                        "angular": {"x": 0.0, "y": 0.0, "z": w},
                    },
                    "covariance": [0.0] * 36,
                },
            },
        )
        put(t, "/tf", {"transforms": [_tf(t, "odom", "base_link", (x, y, 0.0), _yaw_q(yaw))]})
        base_samples.append((t, {"left_wheel_joint": wheels[0], "right_wheel_joint": wheels[1]}))
        prev = p
    # joint states: base samples and motion samples merged in time order
    samples = sorted(base_samples + _joint_tracks(events), key=lambda s: s[0])
    if not samples or samples[0][0] > 0.0:
        samples.insert(0, (0.0, {}))
    for t, pos in samples:
        joint_pos.update({k: v for k, v in pos.items() if k in joint_pos})
        names = [j.name for j in movable]
        put(
            t,
            "/joint_states",
            {
                "header": _header(t, ""),
                "name": names,
                "position": [joint_pos[n] for n in names],
                "velocity": [],
                "effort": [],
            },
        )
        put(
            t,
            "/tf",
            {
                "transforms": [
                    _tf(t, j.parent, j.child, *joint_transform(j, joint_pos[j.name]))
                    for j in movable
                ]
            },
        )
    # scans
    spec = DEFAULT_SPEC.laser
    for s in doc["scans"]:
        ranges = [float(r) for r in s["ranges"]]
        put(
            float(s["t"]),
            "/scan",
            {
                "header": _header(float(s["t"]), "laser_link"),
                "angle_min": float(s["angle_min"]),
                "angle_max": float(s["angle_min"])
                + float(s["angle_increment"]) * max(len(ranges) - 1, 0),
                "angle_increment": float(s["angle_increment"]),
                "time_increment": 0.0,
                "scan_time": 1.0 / 30.0,
                "range_min": float(spec.range_min),
                "range_max": float(s.get("range_max", spec.range_max)),
                "ranges": ranges,
                "intensities": [],
            },
        )
    # the path of every drive, at its start
    for ev in events:
        if ev.get("kind") != "action_end":
            continue
        traj = (ev.get("details") or {}).get("trajectory")
        if isinstance(traj, list) and traj:
            t0 = float(traj[0][0])
            put(
                t0,
                "/plan",
                {
                    "header": _header(t0, "map"),
                    "poses": [
                        {
                            "header": _header(float(p[0]), "map"),
                            "pose": _pose(float(p[1]), float(p[2]), 0.0, _yaw_q(float(p[3]))),
                        }
                        for p in traj
                    ],
                },
            )
    # markers: the scene at t = 0 and after every recorded change of the truth
    state: dict[str, dict[str, Any]] = {"objects": {}, "people": {}, "doors": {}}
    for rec in doc["truth"]:
        changed = False
        for key in state:
            for k, v in (rec.get(key) or {}).items():
                changed = True
                if v is None:
                    state[key].pop(k, None)
                else:
                    state[key][k] = v
        t = float(rec.get("t", 0.0))
        if changed or t == 0.0:
            pose = _pose_at(poses, t)
            put(t, "/markers", _scene_markers(t, world, state, pose))
    if not doc["truth"]:
        put(0.0, "/markers", _scene_markers(0.0, world, state, _pose_at(poses, 0.0)))
    # every trace event as JSON
    for ev in events:
        put(
            float(ev.get("t", 0.0)),
            "/homebot/events",
            {"data": json.dumps(dict(ev), sort_keys=True)},
        )
    msgs.sort(key=lambda m: (m[0], m[1]))
    try:
        writer = Writer(fh)
        schemas = {
            topic: writer.register_msgdef(kind, msgdef(kind)) for topic, kind in TOPICS.items()
        }
        for i, (t, _, topic, msg) in enumerate(msgs):
            writer.write_message(
                topic, schemas[topic], msg, log_time=_ns(t), publish_time=_ns(t), sequence=i
            )
        writer.finish()  # type: ignore[no-untyped-call]
        fh.flush()
        os.fsync(fh.fileno())
        fh.close()
        os.replace(tmp, out)
    except BaseException:
        fh.close()
        tmp.unlink(missing_ok=True)
        raise
    return out


def _pose_at(poses: Sequence[Sequence[float]], t: float) -> Sequence[float] | None:
    best = None
    for p in poses:
        if p[0] <= t + 1e-9:
            best = p
        else:
            break
    return [best[1], best[2], best[3]] if best is not None else None
