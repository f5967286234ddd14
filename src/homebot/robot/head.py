"""Where the head's camera is and how to point it: the neck's forward kinematics.

Robot geometry only (the spec's neck and camera mount, the elevator): the
geometric camera (:mod:`homebot.sim.camera`), the skills' looks
(:mod:`homebot.skills.perceive`) and the 3D camera all aim with it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from homebot.robot.spec import DEFAULT_SPEC, KejiaSpec
from homebot.world.model import Pose

__all__ = ["CameraPose", "camera_pose", "look_at"]

Vec3 = tuple[float, float, float]


@dataclass(frozen=True)
class CameraPose:
    """The camera's optical centre and axes in the map frame (unit vectors)."""

    position: Vec3
    forward: Vec3
    left: Vec3
    up: Vec3


def _neck_height(spec: KejiaSpec, elevator: float | None) -> float:
    return spec.neck_height(spec.elevator.travel if elevator is None else elevator)


def camera_pose(
    base_pose: Pose,
    pan: float,
    tilt: float,
    *,
    elevator: float | None = None,
    camera_height: float | None = None,
    spec: KejiaSpec = DEFAULT_SPEC,
) -> CameraPose:
    """Where the camera is and where it looks.

    Args:
        base_pose: the robot's base in the map frame.
        pan: neck pan (rad, counter-clockwise from the base heading).
        tilt: neck tilt (rad, positive looks down).
        elevator: elevator position (0 = bottom), ``None`` for the top.
        camera_height: if given, the optical centre's height, overriding the spec.
        spec: the robot.
    """
    nx, ny, _ = spec.neck.xyz
    nz = _neck_height(spec, elevator)
    psi = base_pose.yaw + pan
    cb, sb = math.cos(base_pose.yaw), math.sin(base_pose.yaw)
    cp, sp = math.cos(psi), math.sin(psi)
    ct, st = math.cos(tilt), math.sin(tilt)
    ox, oy, oz = spec.camera.offset
    fx, fz = ox * ct + oz * st, -ox * st + oz * ct  # offset in the pan frame
    x = base_pose.x + cb * nx - sb * ny + cp * fx - sp * oy
    y = base_pose.y + sb * nx + cb * ny + sp * fx + cp * oy
    z = nz + fz if camera_height is None else float(camera_height)
    return CameraPose(
        position=(x, y, z),
        forward=(ct * cp, ct * sp, -st),
        left=(-sp, cp, 0.0),
        up=(st * cp, st * sp, ct),
    )


def look_at(
    base_pose: Pose,
    target_xyz: Vec3,
    camera_height: float | None = None,
    *,
    elevator: float | None = None,
    spec: KejiaSpec = DEFAULT_SPEC,
) -> tuple[float, float]:
    """Pan and tilt that point the optical axis at ``target_xyz``, clamped to the neck's limits.

    The pan turns about the vertical axis of the neck; the camera sits off the
    tilt axis (``CameraSpec.offset``, in the vertical plane of the pan), so the
    tilt is refined from the camera's own position a few times.
    """
    tx, ty, tz = (float(v) for v in target_xyz)
    plo, phi = spec.neck.pan_limits
    tlo, thi = spec.neck.tilt_limits
    nx, ny, _ = spec.neck.xyz
    cb, sb = math.cos(base_pose.yaw), math.sin(base_pose.yaw)
    ax, ay = base_pose.x + cb * nx - sb * ny, base_pose.y + sb * nx + cb * ny
    heading = math.atan2(ty - ay, tx - ax) - base_pose.yaw
    pan = min(max(math.atan2(math.sin(heading), math.cos(heading)), plo), phi)
    tilt = 0.0
    for _ in range(5):
        cam = camera_pose(
            base_pose, pan, tilt, elevator=elevator, camera_height=camera_height, spec=spec
        )
        cx, cy, cz = cam.position
        # Horizontal distance along the pan direction from the camera to the target.
        along = (tx - cx) * math.cos(base_pose.yaw + pan) + (ty - cy) * math.sin(
            base_pose.yaw + pan
        )
        tilt = min(max(math.atan2(cz - tz, along), tlo), thi)
    return pan, tilt
