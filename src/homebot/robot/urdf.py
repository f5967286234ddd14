"""The Kejia URDF, generated from a :class:`~homebot.robot.spec.KejiaSpec`.

The bundled ``homebot/data/urdf/kejia.urdf`` is ``kejia_urdf(DEFAULT_SPEC)``
(a test keeps the two equal), so the URDF never drifts from the numbers the
simulator uses. Frames follow ROS: ``base_link`` on the floor midway between
the driving wheels, x forward, z up.

Joints (all limits from the spec):

* ``left_wheel_joint``, ``right_wheel_joint``: continuous, axis y.
* ``elevator_joint``: prismatic, axis z, 0 (bottom) .. ``elevator.travel`` (top);
  it lifts ``support_link``, which carries the neck and the arm.
* ``neck_pan_joint`` (axis z), ``neck_tilt_joint`` (axis y: positive looks down).
* ``arm_yaw`` (axis z), ``arm_shoulder``, ``arm_elbow``, ``arm_wrist_pitch``
  (axis -y: positive raises the link, as :class:`~homebot.robot.spec.ArmSpec`
  measures pitch), ``arm_wrist_roll`` (axis x); all zero = stretched forward.
* ``left_finger_joint``, ``right_finger_joint``: prismatic, 0 .. half the opening.

Sensor frames: ``laser_link``, ``camera_link`` (optical axis along x); the
gripper centre is ``gripper_link`` (the paper's point D).

>>> text = kejia_urdf()
>>> text.startswith('<?xml') and '<robot name="kejia">' in text
True
"""

from __future__ import annotations

from homebot.robot.spec import DEFAULT_SPEC, KejiaSpec

__all__ = ["kejia_urdf", "JOINTS"]

JOINTS = (
    "left_wheel_joint",
    "right_wheel_joint",
    "elevator_joint",
    "neck_pan_joint",
    "neck_tilt_joint",
    "arm_yaw",
    "arm_shoulder",
    "arm_elbow",
    "arm_wrist_pitch",
    "arm_wrist_roll",
    "left_finger_joint",
    "right_finger_joint",
)
"""Every movable joint of the URDF."""


def _f(v: float) -> str:
    return f"{v:.10g}"


def _xyz(x: float, y: float, z: float) -> str:
    return f"{_f(x)} {_f(y)} {_f(z)}"


def _box(sx: float, sy: float, sz: float, xyz: tuple[float, float, float] = (0, 0, 0)) -> str:
    geo = f'<geometry><box size="{_xyz(sx, sy, sz)}"/></geometry>'
    origin = f'<origin xyz="{_xyz(*xyz)}" rpy="0 0 0"/>'
    return f"<visual>{origin}{geo}</visual><collision>{origin}{geo}</collision>"


def _cyl(
    r: float, length: float, rpy: str = "0 0 0", xyz: tuple[float, float, float] = (0, 0, 0)
) -> str:
    geo = f'<geometry><cylinder radius="{_f(r)}" length="{_f(length)}"/></geometry>'
    origin = f'<origin xyz="{_xyz(*xyz)}" rpy="{rpy}"/>'
    return f"<visual>{origin}{geo}</visual><collision>{origin}{geo}</collision>"


def _sphere(r: float) -> str:
    geo = f'<geometry><sphere radius="{_f(r)}"/></geometry>'
    return f"<visual>{geo}</visual><collision>{geo}</collision>"


def _inertial(mass: float) -> str:
    i = _f(mass * 0.01)
    return (
        f'<inertial><mass value="{_f(mass)}"/>'
        f'<inertia ixx="{i}" ixy="0" ixz="0" iyy="{i}" iyz="0" izz="{i}"/></inertial>'
    )


def _link(name: str, body: str = "", mass: float = 0.0) -> str:
    inner = body + (_inertial(mass) if mass > 0 else "")
    return f'  <link name="{name}">{inner}</link>\n'


def _joint(
    name: str,
    kind: str,
    parent: str,
    child: str,
    xyz: tuple[float, float, float],
    axis: tuple[float, float, float] | None = None,
    limits: tuple[float, float] | None = None,
    effort: float = 50.0,
    velocity: float = 1.0,
) -> str:
    out = f'  <joint name="{name}" type="{kind}">'
    out += f'<parent link="{parent}"/><child link="{child}"/>'
    out += f'<origin xyz="{_xyz(*xyz)}" rpy="0 0 0"/>'
    if axis is not None:
        out += f'<axis xyz="{_xyz(*axis)}"/>'
    if limits is not None:
        lo, hi = limits
        out += (
            f'<limit lower="{_f(lo)}" upper="{_f(hi)}" effort="{_f(effort)}" '
            f'velocity="{_f(velocity)}"/>'
        )
    elif kind == "continuous":
        out += f'<limit effort="{_f(effort)}" velocity="{_f(velocity)}"/>'
    return out + "</joint>\n"


def kejia_urdf(spec: KejiaSpec = DEFAULT_SPEC) -> str:
    """The URDF text of the robot described by ``spec``."""
    b, lz, el, nk, cam, arm, gr = (
        spec.base,
        spec.laser,
        spec.elevator,
        spec.neck,
        spec.camera,
        spec.arm,
        spec.gripper,
    )
    top = el.travel
    # support_link's origin is the elevator carriage; everything on it is placed for
    # the elevator at the top, then expressed relative to the carriage at the top
    carriage_top = el.xyz[2] + top
    parts: list[str] = ['<?xml version="1.0"?>\n<robot name="kejia">\n']
    parts.append(_link("base_link"))
    parts.append(_link("chassis_link", _box(b.length, b.width, b.height - b.wheel_radius), 20.0))
    parts.append(
        _joint(
            "chassis_joint",
            "fixed",
            "base_link",
            "chassis_link",
            (0.0, 0.0, b.wheel_radius + (b.height - b.wheel_radius) / 2.0),
        )
    )
    half = b.wheel_separation / 2.0
    wheel_v = b.max_linear_speed / b.wheel_radius * 1.5
    for side, sign in (("left", 1.0), ("right", -1.0)):
        parts.append(
            _link(f"{side}_wheel_link", _cyl(b.wheel_radius, b.wheel_width, "1.5708 0 0"), 1.0)
        )
        parts.append(
            _joint(
                f"{side}_wheel_joint",
                "continuous",
                "base_link",
                f"{side}_wheel_link",
                (0.0, sign * half, b.wheel_radius),
                (0.0, 1.0, 0.0),
                velocity=wheel_v,
            )
        )
    for name, x in (
        ("front_caster", b.length / 2.0 - b.caster_radius),
        ("rear_caster", -b.length / 2.0 + b.caster_radius),
    ):
        parts.append(_link(f"{name}_link", _sphere(b.caster_radius), 0.2))
        parts.append(
            _joint(f"{name}_joint", "fixed", "base_link", f"{name}_link", (x, 0.0, b.caster_radius))
        )
    parts.append(_link("laser_link", _cyl(0.03, 0.04), 0.2))
    parts.append(_joint("laser_joint", "fixed", "base_link", "laser_link", lz.xyz))
    # the lift
    parts.append(_link("support_link", _box(0.12, 0.3, 0.05), 5.0))
    parts.append(
        _joint(
            "elevator_joint",
            "prismatic",
            "base_link",
            "support_link",
            el.xyz,
            (0.0, 0.0, 1.0),
            (0.0, el.travel),
            effort=200.0,
            velocity=el.speed,
        )
    )
    # the neck and camera
    nx, ny, nz = nk.xyz
    parts.append(_link("neck_pan_link", _cyl(0.03, 0.05), 0.3))
    parts.append(
        _joint(
            "neck_pan_joint",
            "revolute",
            "support_link",
            "neck_pan_link",
            (nx - el.xyz[0], ny - el.xyz[1], nz - carriage_top),
            (0.0, 0.0, 1.0),
            nk.pan_limits,
            velocity=nk.speed,
        )
    )
    parts.append(_link("neck_tilt_link", _box(0.04, 0.12, 0.04), 0.3))
    parts.append(
        _joint(
            "neck_tilt_joint",
            "revolute",
            "neck_pan_link",
            "neck_tilt_link",
            (0.0, 0.0, 0.0),
            (0.0, 1.0, 0.0),
            nk.tilt_limits,
            velocity=nk.speed,
        )
    )
    parts.append(_link("camera_link", _box(0.04, 0.18, 0.04), 0.4))
    parts.append(_joint("camera_joint", "fixed", "neck_tilt_link", "camera_link", cam.offset))
    # the arm: A (shoulder) .. B (elbow) .. C (wrist) .. D (gripper centre)
    ax, ay, az = arm.shoulder_xyz
    parts.append(_link("arm_base_link", _cyl(0.04, 0.06), 0.5))
    parts.append(
        _joint(
            "arm_yaw",
            "revolute",
            "support_link",
            "arm_base_link",
            (ax - el.xyz[0], ay - el.xyz[1], az - carriage_top),
            (0.0, 0.0, 1.0),
            arm.yaw_limits,
            velocity=arm.joint_speed,
        )
    )
    down = (0.0, -1.0, 0.0)  # positive pitch raises the link
    chain = (
        (
            "arm_shoulder",
            "arm_base_link",
            "upper_arm_link",
            (0.0, 0.0, 0.0),
            arm.shoulder_limits,
            arm.l1,
        ),
        (
            "arm_elbow",
            "upper_arm_link",
            "forearm_link",
            (arm.l1, 0.0, 0.0),
            arm.elbow_limits,
            arm.l2,
        ),
        (
            "arm_wrist_pitch",
            "forearm_link",
            "wrist_link",
            (arm.l2, 0.0, 0.0),
            arm.wrist_pitch_limits,
            0.05,
        ),
    )
    for name, parent, child, xyz, lim, length in chain:
        parts.append(_link(child, _box(length, 0.05, 0.05, (length / 2.0, 0.0, 0.0)), 0.5))
        parts.append(
            _joint(name, "revolute", parent, child, xyz, down, lim, velocity=arm.joint_speed)
        )
    parts.append(
        _link(
            "hand_link",
            _box(
                arm.l3 - gr.finger_length, 0.08, 0.04, ((arm.l3 - gr.finger_length) / 2.0, 0.0, 0.0)
            ),
            0.3,
        )
    )
    parts.append(
        _joint(
            "arm_wrist_roll",
            "revolute",
            "wrist_link",
            "hand_link",
            (0.0, 0.0, 0.0),
            (1.0, 0.0, 0.0),
            arm.wrist_roll_limits,
            velocity=arm.joint_speed,
        )
    )
    parts.append(_link("gripper_link"))
    parts.append(_joint("gripper_joint", "fixed", "hand_link", "gripper_link", (arm.l3, 0.0, 0.0)))
    half_open = gr.max_opening / 2.0
    for side, sign in (("left", 1.0), ("right", -1.0)):
        parts.append(
            _link(
                f"{side}_finger_link",
                _box(gr.finger_length, 0.01, 0.03, (gr.finger_length / 2.0, 0.0, 0.0)),
                0.05,
            )
        )
        parts.append(
            _joint(
                f"{side}_finger_joint",
                "prismatic",
                "hand_link",
                f"{side}_finger_link",
                (arm.l3 - gr.finger_length, 0.0, 0.0),
                (0.0, sign, 0.0),
                (0.0, half_open),
                effort=20.0,
                velocity=gr.speed,
            )
        )
    parts.append("</robot>\n")
    return "".join(parts)
