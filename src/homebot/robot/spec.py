"""The Kejia robot's dimensions and limits, as one frozen value.

Every other module (URDF, laser, drive, navigation, arm IK, camera) reads its
numbers from a :class:`KejiaSpec` instead of hard-coding them, so a variant
robot is one ``dataclasses.replace`` away. Lengths are metres, angles radians,
times seconds; frames follow ROS (x forward, y left, z up) with the base frame
``base_link`` on the floor midway between the driving wheels.

The defaults follow the seed paper (Kejia in Gazebo: 9 cm wheels, 240° laser at
30 Hz, 640 × 480 RGBD at 20 Hz, 5-DOF arm with a two-finger gripper, ~1.6 m tall)
and pick realistic values where the paper is silent. The paper gives the wheel
axis distance as 20 cm; we use a 0.40 m track, which fits the 0.5 m chassis.

>>> spec = KejiaSpec()
>>> spec.base.wheel_radius, spec.laser.beams
(0.09, 683)
>>> round(spec.arm.reach, 3)
0.89
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

__all__ = [
    "BaseSpec",
    "LaserSpec",
    "CameraSpec",
    "NeckSpec",
    "ElevatorSpec",
    "ArmSpec",
    "GripperSpec",
    "KejiaSpec",
    "DEFAULT_SPEC",
]


@dataclass(frozen=True)
class BaseSpec:
    """The differential-drive chassis.

    Attributes:
        length: chassis extent along x (the navigation footprint).
        width: chassis extent along y.
        height: chassis top above the floor.
        wheel_radius: driving wheel radius.
        wheel_separation: distance between the two driving wheels (track).
        wheel_width: driving wheel width.
        caster_radius: radius of the two passive casters (front and back).
        max_linear_speed: top forward speed (m/s); reverse is limited to half of it.
        max_angular_speed: top yaw rate (rad/s).
        max_linear_accel: linear acceleration limit (m/s²).
        max_angular_accel: angular acceleration limit (rad/s²).
    """

    length: float = 0.5
    width: float = 0.5
    height: float = 0.3
    wheel_radius: float = 0.09
    wheel_separation: float = 0.40
    wheel_width: float = 0.04
    caster_radius: float = 0.04
    max_linear_speed: float = 0.6
    max_angular_speed: float = 1.5
    max_linear_accel: float = 0.8
    max_angular_accel: float = 2.5

    @property
    def circumscribed_radius(self) -> float:
        """Radius of the smallest circle around the footprint (centre = base frame origin)."""
        return math.hypot(self.length / 2.0, self.width / 2.0)

    @property
    def inscribed_radius(self) -> float:
        """Radius of the largest circle inside the footprint."""
        return min(self.length, self.width) / 2.0

    @property
    def footprint(self) -> tuple[tuple[float, float], ...]:
        """Footprint polygon corners in the base frame, counter-clockwise."""
        hx, hy = self.length / 2.0, self.width / 2.0
        return ((hx, hy), (-hx, hy), (-hx, -hy), (hx, -hy))


@dataclass(frozen=True)
class LaserSpec:
    """The planar laser scanner on the chassis.

    Attributes:
        xyz: mount position in the base frame.
        beams: number of beams.
        angle_min: angle of the first beam (rad, counter-clockwise from x).
        angle_max: angle of the last beam.
        range_min: readings closer than this are reported as ``range_min``.
        range_max: readings with no hit are reported as ``range_max``.
        noise_sigma: standard deviation of the Gaussian range noise.
        rate: scans per second.
    """

    xyz: tuple[float, float, float] = (0.23, 0.0, 0.31)
    beams: int = 683
    angle_min: float = -math.radians(120.0)
    angle_max: float = math.radians(120.0)
    range_min: float = 0.10
    range_max: float = 30.0
    noise_sigma: float = 0.01
    rate: float = 30.0

    @property
    def angle_increment(self) -> float:
        """Angle between neighbouring beams."""
        return (self.angle_max - self.angle_min) / (self.beams - 1)


@dataclass(frozen=True)
class CameraSpec:
    """The RGBD camera on the pan/tilt neck.

    Attributes:
        width: image width in pixels.
        height: image height in pixels.
        rate: frames per second.
        hfov: horizontal field of view (rad).
        near: nearest depth (m).
        far: farthest depth (m).
        offset: camera optical centre relative to the tilt joint, in the tilt frame.
    """

    width: int = 640
    height: int = 480
    rate: float = 20.0
    hfov: float = math.radians(57.0)
    near: float = 0.01
    far: float = 5.0
    offset: tuple[float, float, float] = (0.05, 0.0, 0.05)

    @property
    def vfov(self) -> float:
        """Vertical field of view from the aspect ratio (pinhole model)."""
        return 2.0 * math.atan(math.tan(self.hfov / 2.0) * self.height / self.width)

    @property
    def focal_px(self) -> float:
        """Focal length in pixels."""
        return (self.width / 2.0) / math.tan(self.hfov / 2.0)


@dataclass(frozen=True)
class NeckSpec:
    """The pan/tilt unit carrying the camera at the top of the support.

    Attributes:
        xyz: pan joint position in the base frame with the elevator at the top.
        pan_limits: (lower, upper) pan angle.
        tilt_limits: (lower, upper) tilt angle (positive looks down, as in ROS pitch).
        speed: joint speed of pan and tilt (rad/s).
    """

    xyz: tuple[float, float, float] = (0.05, 0.0, 1.45)
    pan_limits: tuple[float, float] = (-1.7, 1.7)
    tilt_limits: tuple[float, float] = (-1.7, 1.7)
    speed: float = 1.0


@dataclass(frozen=True)
class ElevatorSpec:
    """The prismatic lift that raises the support (neck and arm) together.

    Attributes:
        travel: stroke from bottom (0) to top (``travel``).
        speed: travel speed (m/s).
        xyz: elevator joint origin in the base frame (the carriage at position 0).
    """

    travel: float = 0.70
    speed: float = 0.30
    xyz: tuple[float, float, float] = (0.0, 0.0, 0.30)


@dataclass(frozen=True)
class ArmSpec:
    """The 5-DOF arm: yaw, shoulder pitch, elbow pitch, wrist pitch, wrist roll.

    Joint A is the shoulder pitch, B the elbow, C the wrist pitch, D the gripper
    centre (the paper's figure 3). Pitch angles are measured from the horizontal,
    positive upwards; all zero means the arm stretched straight forward.

    Attributes:
        shoulder_xyz: shoulder pitch joint (A) in the base frame, elevator at the top.
        l1: A to B.
        l2: B to C.
        l3: C to D (wrist to gripper centre).
        yaw_limits: (lower, upper) of the base yaw joint.
        shoulder_limits: shoulder pitch range.
        elbow_limits: elbow pitch range.
        wrist_pitch_limits: wrist pitch range.
        wrist_roll_limits: wrist roll range.
        joint_speed: joint speed limit (rad/s).
    """

    shoulder_xyz: tuple[float, float, float] = (0.215, 0.0, 1.18)
    l1: float = 0.21
    l2: float = 0.21
    l3: float = 0.255
    yaw_limits: tuple[float, float] = (-math.radians(120.0), math.radians(120.0))
    # The paper gives the shoulder range as -30°..150° of its α = ∠HAB, measured from
    # straight down (H below A); from the horizontal that is -120°..60° (docs/arm_ik.md).
    shoulder_limits: tuple[float, float] = (-math.radians(120.0), math.radians(60.0))
    elbow_limits: tuple[float, float] = (-math.radians(150.0), math.radians(150.0))
    wrist_pitch_limits: tuple[float, float] = (-math.radians(150.0), math.radians(90.0))
    wrist_roll_limits: tuple[float, float] = (-math.pi, math.pi)
    joint_speed: float = 1.0

    @property
    def reach(self) -> float:
        """Horizontal reach from the base frame origin when fully stretched forward."""
        return self.shoulder_xyz[0] + self.l1 + self.l2 + self.l3

    @property
    def limits(self) -> dict[str, tuple[float, float]]:
        """Joint name → (lower, upper), in chain order."""
        return {
            "arm_yaw": self.yaw_limits,
            "arm_shoulder": self.shoulder_limits,
            "arm_elbow": self.elbow_limits,
            "arm_wrist_pitch": self.wrist_pitch_limits,
            "arm_wrist_roll": self.wrist_roll_limits,
        }


@dataclass(frozen=True)
class GripperSpec:
    """The two-finger parallel gripper.

    Attributes:
        finger_length: length of each finger.
        max_opening: distance between the fingers fully open.
        speed: finger speed (m/s, each finger).
    """

    finger_length: float = 0.10
    max_opening: float = 0.16
    speed: float = 0.05


@dataclass(frozen=True)
class KejiaSpec:
    """The whole robot: chassis, sensors, lift, neck, arm, gripper.

    Attributes:
        height: overall height (top of the camera) with the elevator at the top.
        base: the chassis.
        laser: the laser scanner.
        camera: the RGBD camera.
        neck: the pan/tilt unit.
        elevator: the lift.
        arm: the 5-DOF arm.
        gripper: the gripper.
    """

    height: float = 1.6
    base: BaseSpec = field(default_factory=BaseSpec)
    laser: LaserSpec = field(default_factory=LaserSpec)
    camera: CameraSpec = field(default_factory=CameraSpec)
    neck: NeckSpec = field(default_factory=NeckSpec)
    elevator: ElevatorSpec = field(default_factory=ElevatorSpec)
    arm: ArmSpec = field(default_factory=ArmSpec)
    gripper: GripperSpec = field(default_factory=GripperSpec)

    def shoulder_height(self, elevator: float) -> float:
        """Height of the shoulder pitch joint for elevator position ``elevator`` (0 = bottom)."""
        return self.arm.shoulder_xyz[2] - (self.elevator.travel - elevator)

    def neck_height(self, elevator: float) -> float:
        """Height of the pan joint for elevator position ``elevator`` (0 = bottom)."""
        return self.neck.xyz[2] - (self.elevator.travel - elevator)


DEFAULT_SPEC = KejiaSpec()
"""The default Kejia."""
