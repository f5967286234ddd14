"""World → MJCF and Kejia → MJCF: one MuJoCo model of the home with the robot in it.

The home (from a :class:`~homebot.world.model.World`):

* a floor plane; walls as boxes :data:`WALL_HEIGHT` high and
  :data:`WALL_THICKNESS` thick along every room boundary, cut where a door is,
  exactly where the occupancy grid cuts them (:func:`homebot.maps.grid.door_opening`);
* a door as a body on a vertical hinge at one jamb whose leaf spans the
  opening when the door is closed or locked; open, the leaf is swung 180° and
  folds flat into the wall beyond the jamb (the map's open doorway has no
  leaf in it, and neither has this one); a stiff position actuator holds it;
* furniture as boxes from the floor to the location's height (their tops are
  the placement surfaces);
* objects as free bodies: boxes of their size, with a mass by category
  (:data:`MASS_BY_CATEGORY`), standing where the world puts them;
* people as capsules on mocap bodies (moved when they walk), 1.7 m tall.

The robot is the project's URDF (:func:`homebot.robot.urdf.kejia_urdf`), read
by MuJoCo's URDF parser, on a free joint: velocity actuators on the two
wheels, frictionless casters, position actuators on the elevator (0–0.70 m),
pan and tilt, the five arm joints and the two fingers, all with the joint
limits of :mod:`homebot.robot.spec`. The upper body is gravity-compensated
(its controllers hold it as ros_control's would). For every object one
inactive weld to the hand and one to each person: the grasp is the paper's
gripper plugin, a weld made when the fingers close.

Collision classes keep what should not touch apart: the static home never
collides with itself (doors swing through the wall band), the robot's links
never with each other; the arm and a held object touch only other objects.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import shapely

from homebot.maps.grid import door_opening
from homebot.robot.spec import DEFAULT_SPEC, KejiaSpec
from homebot.robot.urdf import kejia_urdf
from homebot.sim.camera import PERSON_HEIGHT
from homebot.sim.mujoco.mj import mujoco_module
from homebot.world.model import Door, DoorState, World

__all__ = [
    "WALL_HEIGHT",
    "WALL_THICKNESS",
    "LEAF_THICKNESS",
    "PERSON_RADIUS",
    "MASS_BY_CATEGORY",
    "TIMESTEP",
    "ARM_JOINTS",
    "Scene",
    "build_scene",
    "object_mass",
    "wall_segments",
    "door_hinge",
]

WALL_HEIGHT = 2.2
"""Height of the walls (m)."""
WALL_THICKNESS = 0.1
"""Thickness of the walls (m), the occupancy grid's wall band."""
LEAF_THICKNESS = 0.04
"""Thickness of a door leaf (m)."""
DOOR_HEIGHT = 2.0
"""Height of a door leaf (m)."""
FOOTPRINT_PADDING = 0.025
"""The chassis collides as the URDF's box less this on every side (half a map cell)."""
PERSON_RADIUS = 0.25
"""Radius of a person's capsule (m), the kinematic body's person circle."""
TIMESTEP = 0.005
"""Physics step (s): 200 Hz, 20 steps per navigation control tick."""
MASS_BY_CATEGORY: Mapping[str, float] = {
    "drink": 0.40,
    "food": 0.25,
    "fruit": 0.15,
    "container": 0.30,
    "object": 0.20,
}
"""Mass (kg) of an object by its category or the nearest ancestor listed here."""

ARM_JOINTS = ("arm_yaw", "arm_shoulder", "arm_elbow", "arm_wrist_pitch", "arm_wrist_roll")
"""The URDF's arm joints, in chain order."""

POSITION_JOINTS = ("elevator_joint", "neck_pan_joint", "neck_tilt_joint", *ARM_JOINTS)
FINGER_JOINTS = ("left_finger_joint", "right_finger_joint")
WHEEL_JOINTS = ("left_wheel_joint", "right_wheel_joint")

# collision classes (contype / conaffinity bits)
_HOME, _ROBOT, _OBJECT, _ARM = 1, 2, 4, 16
GROUP_HOME, GROUP_ROBOT, GROUP_OBJECT, GROUP_PERSON = 0, 1, 2, 3
"""Geom groups: rays and pictures choose what they see by group."""

_ARM_LINKS = (
    "arm_base_link",
    "upper_arm_link",
    "forearm_link",
    "wrist_link",
    "hand_link",
    "left_finger_link",
    "right_finger_link",
)
"""Links that touch objects only (the navigation footprint is the chassis; the tucked
arm reaches beyond it, and the kinematic model does not check it against walls either)."""

_UPPER = (
    "support_link",
    "neck_pan_link",
    "neck_tilt_link",
    "camera_link",
    "arm_base_link",
    "upper_arm_link",
    "forearm_link",
    "wrist_link",
    "hand_link",
    "gripper_link",
    "left_finger_link",
    "right_finger_link",
)


def object_mass(world: World, category: str) -> float:
    """The mass (kg) of an object of ``category``: its own entry or its nearest ancestor's."""
    for name in (category, *world.categories.ancestors(category)):
        if name in MASS_BY_CATEGORY:
            return MASS_BY_CATEGORY[name]
    return MASS_BY_CATEGORY["object"]


def wall_segments(world: World) -> list[tuple[float, float, float, float]]:
    """The walls as axis-aligned boxes ``(x1, y1, x2, y2)`` in plan view.

    Room boundaries minus every door's opening (open or not: a closed door is
    its leaf, a body of its own). A wall end that meets another wall is
    extended by half the thickness so corners close; an end at a door jamb is
    not, so the opening is the occupancy grid's.
    """
    half = WALL_THICKNESS / 2.0
    lines = shapely.union_all([shapely.box(*r.rect.as_tuple()).boundary for r in world.rooms])
    cuts = [shapely.box(*door_opening(d, WALL_THICKNESS).as_tuple()) for d in world.doors]
    if cuts:
        lines = lines.difference(shapely.union_all(cuts))
    segs: list[tuple[float, float, float, float]] = []
    parts = getattr(lines, "geoms", [lines])
    for part in parts:
        coords = list(part.coords)
        for (ax, ay), (bx, by) in zip(coords, coords[1:], strict=False):
            if math.hypot(bx - ax, by - ay) > 1e-9:
                segs.append((ax, ay, bx, by))
    ends: dict[tuple[float, float], int] = {}
    for ax, ay, bx, by in segs:
        for p in ((round(ax, 6), round(ay, 6)), (round(bx, 6), round(by, 6))):
            ends[p] = ends.get(p, 0) + 1
    boxes = []
    for ax, ay, bx, by in segs:
        ea = half if ends[(round(ax, 6), round(ay, 6))] > 1 else 0.0
        eb = half if ends[(round(bx, 6), round(by, 6))] > 1 else 0.0
        if abs(ay - by) < 1e-9:  # along x
            lo, hi = (ax - ea, bx + eb) if ax <= bx else (bx - eb, ax + ea)
            boxes.append((lo, ay - half, hi, ay + half))
        else:
            lo, hi = (ay - ea, by + eb) if ay <= by else (by - eb, ay + ea)
            boxes.append((ax - half, lo, ax + half, hi))
    return boxes


def door_hinge(door: Door, world: World) -> tuple[float, float, float, float]:
    """Where a door's hinge is and which way its closed leaf runs: ``(x, y, yaw0, length)``.

    The hinge stands at the jamb with the longer stretch of wall beyond it (so
    the opened leaf folds into the wall); ``yaw0`` points from the hinge
    across the opening.
    """
    r = door.rect
    cx, cy = r.center
    along_x = r.width >= r.depth
    length = r.width if along_x else r.depth
    # the leaf stands on the wall line (the rooms' shared boundary), which a door's
    # rectangle need not be centred on
    lines = [
        v
        for room in door.rooms
        for v in (
            (world.room(room).rect.y1, world.room(room).rect.y2)
            if along_x
            else (world.room(room).rect.x1, world.room(room).rect.x2)
        )
        if (r.y1 - 1e-6 <= v <= r.y2 + 1e-6 if along_x else r.x1 - 1e-6 <= v <= r.x2 + 1e-6)
    ]
    if lines:
        if along_x:
            cy = min(lines, key=lambda v: abs(v - cy))
        else:
            cx = min(lines, key=lambda v: abs(v - cx))
    walls = wall_segments(world)

    def wall_beyond(px: float, py: float, dx: float, dy: float) -> float:
        best = 0.0
        for x1, y1, x2, y2 in walls:
            if along_x and y1 - 1e-6 <= cy <= y2 + 1e-6:
                span = (x2 - px) if dx > 0 else (px - x1)
                if (x1 <= px + 1e-6 if dx > 0 else x2 >= px - 1e-6) and span > 0:
                    best = max(best, span)
            if not along_x and x1 - 1e-6 <= cx <= x2 + 1e-6:
                span = (y2 - py) if dy > 0 else (py - y1)
                if (y1 <= py + 1e-6 if dy > 0 else y2 >= py - 1e-6) and span > 0:
                    best = max(best, span)
        return best

    if along_x:
        lo = wall_beyond(r.x1, cy, -1.0, 0.0)
        hi = wall_beyond(r.x2, cy, 1.0, 0.0)
        return (r.x1, cy, 0.0, length) if lo >= hi else (r.x2, cy, math.pi, length)
    lo = wall_beyond(cx, r.y1, 0.0, -1.0)
    hi = wall_beyond(cx, r.y2, 0.0, 1.0)
    return (cx, r.y1, math.pi / 2, length) if lo >= hi else (cx, r.y2, -math.pi / 2, length)


def _yaw_quat(yaw: float) -> list[float]:
    return [math.cos(yaw / 2.0), 0.0, 0.0, math.sin(yaw / 2.0)]


@dataclass
class Scene:
    """A compiled model of a home with Kejia in it, and its names.

    Attributes:
        model: the ``mujoco.MjModel``.
        world: the world it was built from.
        spec: the robot.
        objects: object name → body id.
        object_geoms: object name → geom id.
        doors: door name → (hinge joint id, actuator id).
        people: person name → mocap index.
        person_bodies: person name → body id.
        welds: (object, holder) → equality id; holder ``"robot"`` or a person.
        geom_names: geom id → what it is (``wall``, a location, door, object, person).
    """

    model: Any
    world: World
    spec: KejiaSpec
    objects: dict[str, int] = field(default_factory=dict)
    object_geoms: dict[str, int] = field(default_factory=dict)
    doors: dict[str, tuple[int, int]] = field(default_factory=dict)
    people: dict[str, int] = field(default_factory=dict)
    person_bodies: dict[str, int] = field(default_factory=dict)
    welds: dict[tuple[str, str], int] = field(default_factory=dict)
    geom_names: dict[int, str] = field(default_factory=dict)

    def body(self, name: str) -> int:
        """Body id of ``name``."""
        m = mujoco_module()
        return int(m.mj_name2id(self.model, m.mjtObj.mjOBJ_BODY, name))

    def joint_qpos(self, name: str) -> int:
        """Index into ``qpos`` of joint ``name``."""
        m = mujoco_module()
        return int(self.model.jnt_qposadr[m.mj_name2id(self.model, m.mjtObj.mjOBJ_JOINT, name)])

    def joint_dof(self, name: str) -> int:
        """Index into ``qvel`` of joint ``name``."""
        m = mujoco_module()
        return int(self.model.jnt_dofadr[m.mj_name2id(self.model, m.mjtObj.mjOBJ_JOINT, name)])

    def actuator(self, name: str) -> int:
        """Actuator id of ``name``."""
        m = mujoco_module()
        return int(m.mj_name2id(self.model, m.mjtObj.mjOBJ_ACTUATOR, name))


def _home(spec: Any, world: World, mj: Any) -> None:
    wb = spec.worldbody
    floor = wb.add_geom(name="floor", type=mj.mjtGeom.mjGEOM_PLANE, size=[0, 0, 0.05])
    floor.rgba = [0.82, 0.80, 0.76, 1.0]
    _static(floor)
    for k, (x1, y1, x2, y2) in enumerate(wall_segments(world)):
        g = wb.add_geom(
            name=f"wall_{k}",
            type=mj.mjtGeom.mjGEOM_BOX,
            size=[(x2 - x1) / 2, (y2 - y1) / 2, WALL_HEIGHT / 2],
            pos=[(x1 + x2) / 2, (y1 + y2) / 2, WALL_HEIGHT / 2],
            rgba=[0.93, 0.92, 0.88, 1.0],
        )
        _static(g)
    for loc in world.locations:
        r = loc.rect
        g = wb.add_geom(
            name=f"loc:{loc.name}",
            type=mj.mjtGeom.mjGEOM_BOX,
            size=[r.width / 2, r.depth / 2, loc.height / 2],
            pos=[*r.center, loc.height / 2],
            rgba=[0.55, 0.40, 0.28, 1.0],
        )
        _static(g)
    for door in world.doors:
        hx, hy, yaw0, length = door_hinge(door, world)
        b = wb.add_body(name=f"door:{door.name}", pos=[hx, hy, 0.0], quat=_yaw_quat(yaw0))
        hinge = b.add_joint(
            name=f"door:{door.name}",
            type=mj.mjtJoint.mjJNT_HINGE,
            axis=[0, 0, 1],
            range=[-math.pi, math.pi],
        )
        _set(hinge, "damping", 50.0)
        _set(hinge, "armature", 1.0)
        g = b.add_geom(
            name=f"door:{door.name}",
            type=mj.mjtGeom.mjGEOM_BOX,
            size=[length / 2, LEAF_THICKNESS / 2, DOOR_HEIGHT / 2],
            pos=[length / 2, 0.0, DOOR_HEIGHT / 2 + 0.01],
            rgba=[0.45, 0.30, 0.18, 1.0],
            mass=15.0,
        )
        _static(g)
        a = spec.add_actuator(name=f"door:{door.name}", target=f"door:{door.name}")
        a.trntype = mj.mjtTrn.mjTRN_JOINT
        a.set_to_position(kp=20000.0, kv=500.0)
    for person in world.people:
        b = wb.add_body(
            name=f"person:{person.name}",
            mocap=True,
            pos=[person.pose.x, person.pose.y, 0.0],
            quat=_yaw_quat(person.pose.yaw),
        )
        g = b.add_geom(
            name=f"person:{person.name}",
            type=mj.mjtGeom.mjGEOM_CAPSULE,
            size=[PERSON_RADIUS, 0, 0],
            fromto=[0, 0, PERSON_RADIUS, 0, 0, PERSON_HEIGHT - PERSON_RADIUS],
            rgba=[0.30, 0.45, 0.75, 1.0],
            group=GROUP_PERSON,
        )
        g.contype, g.conaffinity = _HOME, _ROBOT | _OBJECT
        b.add_site(name=f"hand:{person.name}", pos=[0.35, 0.0, 1.0], size=[0.05, 0, 0])
    for o in world.objects:
        loc = world.location(o.location)
        cx, cy = loc.rect.center
        b = wb.add_body(
            name=f"obj:{o.name}",
            pos=[cx + o.offset[0], cy + o.offset[1], loc.height + o.size[2] / 2 + 0.002],
        )
        b.add_freejoint(name=f"obj:{o.name}")
        g = b.add_geom(
            name=f"obj:{o.name}",
            type=mj.mjtGeom.mjGEOM_BOX,
            size=[o.size[0] / 2, o.size[1] / 2, o.size[2] / 2],
            mass=object_mass(world, o.category),
            rgba=[0.85, 0.55, 0.10, 1.0],
            group=GROUP_OBJECT,
            condim=4,
            friction=[1.0, 0.02, 0.002],
        )
        g.contype, g.conaffinity = _OBJECT, _HOME | _ROBOT | _OBJECT | _ARM
        for holder in ("robot", *(p.name for p in world.people)):
            e = spec.add_equality(
                name=f"grasp:{o.name}:{holder}",
                type=mj.mjtEq.mjEQ_WELD,
                objtype=mj.mjtObj.mjOBJ_BODY,
                name1="hand_link" if holder == "robot" else f"person:{holder}",
                name2=f"obj:{o.name}",
                active=False,
            )
            e.solref = [0.01, 1.0]
    light = wb.add_light(name="sun", pos=[0, 0, 6], dir=[0.2, 0.1, -1.0])
    light.diffuse = [0.7, 0.7, 0.7]
    wb.add_camera(name="rgbd", pos=[0, 0, 1.5], fovy=math.degrees(DEFAULT_SPEC.camera.vfov))
    wb.add_camera(name="overview", pos=[0, 0, 12], fovy=60.0)


def _set(obj: Any, attr: str, value: float) -> None:
    """Set a scalar joint property (newer MuJoCo keeps some as short vectors)."""
    try:
        setattr(obj, attr, value)
    except TypeError:
        cur = list(getattr(obj, attr))
        setattr(obj, attr, [value, *([0.0] * (len(cur) - 1))])


def _static(g: Any) -> None:
    g.contype, g.conaffinity = _HOME, _ROBOT | _OBJECT
    g.group = GROUP_HOME


def _robot(spec: Any, world: World, kejia: KejiaSpec, mj: Any) -> None:
    base = spec.body("base_link")
    p = world.robot_pose
    base.pos = [p.x, p.y, 0.0]
    base.quat = _yaw_quat(p.yaw)
    base.add_freejoint(name="base_free")
    upper = set(_UPPER)
    for body in spec.bodies:
        if body.name in {"world"} or body.name.startswith(("door:", "person:", "obj:")):
            continue
        if body.name in upper:
            body.gravcomp = 1.0
        for g in body.geoms:
            g.group = GROUP_ROBOT
            g.contype, g.conaffinity = _ROBOT, _HOME | _OBJECT
            if body.name in _ARM_LINKS:
                g.contype, g.conaffinity = _ARM, _OBJECT
            g.rgba = [0.25, 0.25, 0.28, 1.0]
            if body.name == "chassis_link":
                # move_base's footprint padding: the planners keep the full footprint
                # clear on a grid whose cells may cut furniture by half a cell
                g.size = [g.size[0] - FOOTPRINT_PADDING, g.size[1] - FOOTPRINT_PADDING, g.size[2]]
            if body.name.endswith("caster_link"):
                g.condim = 1  # a ball caster: rolls every way, no friction
                g.priority = 1
            if body.name.endswith("wheel_link"):
                g.friction = [1.2, 0.01, 0.001]
                g.rgba = [0.08, 0.08, 0.08, 1.0]
            if body.name.endswith("finger_link"):
                g.friction = [1.5, 0.05, 0.005]
    base.add_site(name="laser", pos=list(kejia.laser.xyz), size=[0.02, 0, 0])
    spec.body("gripper_link").add_site(name="gripper", size=[0.015, 0, 0])
    for name in WHEEL_JOINTS:
        j = spec.joint(name)
        _set(j, "damping", 0.05)
        a = spec.add_actuator(name=name, target=name)
        a.trntype = mj.mjtTrn.mjTRN_JOINT
        a.set_to_velocity(kv=40.0)
        a.forcelimited = True
        a.forcerange = [-60.0, 60.0]
    gains = {"elevator_joint": (20000.0, 2000.0)}
    for name in (*POSITION_JOINTS, *FINGER_JOINTS):
        j = spec.joint(name)
        _set(j, "armature", 0.05)
        _set(j, "damping", 5.0)
        kp, kv = gains.get(name, (800.0, 40.0))
        if name in FINGER_JOINTS:
            kp, kv = 400.0, 10.0
        a = spec.add_actuator(name=name, target=name)
        a.trntype = mj.mjtTrn.mjTRN_JOINT
        a.set_to_position(kp=kp, kv=kv)
        a.ctrllimited = True
        a.ctrlrange = list(j.range)


def build_scene(world: World, spec: KejiaSpec = DEFAULT_SPEC) -> Scene:
    """Compile the home of ``world`` with Kejia (``spec``) standing at its start pose."""
    mj = mujoco_module()
    urdf = kejia_urdf(spec).replace(
        '<robot name="kejia">',
        '<robot name="kejia"><mujoco><compiler discardvisual="true" fusestatic="false"'
        ' balanceinertia="true" strippath="false"/></mujoco>',
        1,
    )
    ms = mj.MjSpec.from_string(urdf)
    ms.modelname = f"homebot_{world.name}"
    ms.option.timestep = TIMESTEP
    ms.option.integrator = mj.mjtIntegrator.mjINT_IMPLICITFAST
    ms.option.noslip_iterations = 0
    ms.compiler.autolimits = True
    ms.visual.global_.offwidth = max(spec.camera.width, 1280)
    ms.visual.global_.offheight = max(spec.camera.height, 960)
    ms.visual.quality.shadowsize = 0
    _home(ms, world, mj)
    _robot(ms, world, spec, mj)
    model = ms.compile()
    scene = Scene(model, world, spec)
    for o in world.objects:
        scene.objects[o.name] = scene.body(f"obj:{o.name}")
        scene.object_geoms[o.name] = int(
            mj.mj_name2id(model, mj.mjtObj.mjOBJ_GEOM, f"obj:{o.name}")
        )
        for holder in ("robot", *(p.name for p in world.people)):
            scene.welds[(o.name, holder)] = int(
                mj.mj_name2id(model, mj.mjtObj.mjOBJ_EQUALITY, f"grasp:{o.name}:{holder}")
            )
    for d in world.doors:
        jid = int(mj.mj_name2id(model, mj.mjtObj.mjOBJ_JOINT, f"door:{d.name}"))
        scene.doors[d.name] = (jid, scene.actuator(f"door:{d.name}"))
    for p in world.people:
        bid = scene.body(f"person:{p.name}")
        scene.person_bodies[p.name] = bid
        scene.people[p.name] = int(model.body_mocapid[bid])
    for gid in range(model.ngeom):
        scene.geom_names[gid] = mj.mj_id2name(model, mj.mjtObj.mjOBJ_GEOM, gid) or ""
    return scene


def door_angle(state: DoorState) -> float:
    """The hinge angle of a door leaf in ``state``: 0 shut, π folded into the wall."""
    return 0.0 if state is not DoorState.OPEN else math.pi
