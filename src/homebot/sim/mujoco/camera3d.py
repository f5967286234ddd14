"""The RGB-D camera rendered offscreen, and detection from what it rendered.

When a skill looks, :class:`Camera3D` puts the scene's ``rgbd`` camera where
the robot's camera is (the neck's pan and tilt on the elevator, the pose
:func:`homebot.sim.camera.camera_pose` computes from the URDF's numbers) and
renders one 640 × 480 frame: RGB, depth and segmentation (which geom each
pixel shows). Detection reads only that frame:

* an object is **seen** when at least :data:`MIN_PIXELS` pixels show it within
  the camera's depth range (0.01–5 m); its measured position is the centroid
  of those pixels back-projected through the depth, pushed back by half its
  measured width (the camera sees its front); so an object behind a box, a
  wall or a taller object is not seen, and one half hidden is seen if enough
  of it shows;
* a person is seen the same way (:data:`MIN_PERSON_PIXELS` of their capsule);
* a location's top counts as **searched** when the pixel at the centre of its
  top shows the top itself or an object standing on it.

On top come the declared miss and false-detection rates, drawn from the
episode's generator in world order (as the geometric camera draws them).
The methods have the signatures of :mod:`homebot.sim.camera`'s functions, so
the skills call either through the rig's ``camera``.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from typing import Any

import numpy as np

from homebot.knowledge.observations import LocationSearched, ObjectSeen, PersonSeen
from homebot.robot.spec import DEFAULT_SPEC, KejiaSpec
from homebot.sim.camera import CameraPose, camera_pose, look_at, surface_point
from homebot.sim.mujoco.plant import Plant
from homebot.world.model import Location, Pose, World

__all__ = ["Camera3D", "Frame", "MIN_PIXELS", "MIN_PERSON_PIXELS"]

MIN_PIXELS = 40
"""Visible pixels an object needs in a 640 × 480 frame to be detected."""
MIN_PERSON_PIXELS = 200
"""Visible pixels a person needs to be detected."""


@dataclass(frozen=True)
class Frame:
    """One rendered camera frame.

    Attributes:
        cam: where the camera was.
        depth: metres along the optical axis, ``(H, W)``.
        geom: the geom id each pixel shows (-1: nothing), ``(H, W)``.
        rgb: the colour image ``(H, W, 3)`` (``None`` when not rendered).
    """

    cam: CameraPose
    depth: np.ndarray
    geom: np.ndarray
    rgb: np.ndarray | None


def _distance_to_rect(loc: Location, x: float, y: float) -> float:
    r = loc.rect
    return math.hypot(max(r.x1 - x, 0.0, x - r.x2), max(r.y1 - y, 0.0, y - r.y2))


class Camera3D:
    """The robot's RGB-D camera in a running :class:`Plant`.

    Args:
        plant: the physics scene.
        spec: the robot (camera resolution, field of view, depth range).
        rgb: also render the colour image of every look (costs a third render).
    """

    def __init__(self, plant: Plant, spec: KejiaSpec = DEFAULT_SPEC, *, rgb: bool = True) -> None:
        self.plant = plant
        self.spec = spec
        self.rgb = rgb
        self._renderer: Any = None
        self._options: Any = None
        mj = plant.mj
        self._cam = int(mj.mj_name2id(plant.model, mj.mjtObj.mjOBJ_CAMERA, "rgbd"))
        self.frames = 0
        """Frames rendered."""
        self.render_seconds = 0.0
        """Process time spent rendering (for the benchmark)."""
        self.last: Frame | None = None
        """The last frame (for pictures)."""
        scene = plant.scene
        self._geom_object = {g: name for name, g in scene.object_geoms.items()}
        self._geom_of_location = {
            loc.name: int(mj.mj_name2id(plant.model, mj.mjtObj.mjOBJ_GEOM, f"loc:{loc.name}"))
            for loc in scene.world.locations
        }
        self._person_geom = {
            p.name: int(mj.mj_name2id(plant.model, mj.mjtObj.mjOBJ_GEOM, f"person:{p.name}"))
            for p in scene.world.people
        }

    # ---- rendering ---------------------------------------------------------------
    def renderer(self) -> Any:
        """The offscreen renderer (made at the first look)."""
        if self._renderer is None:
            c = self.spec.camera
            self._renderer = self.plant.mj.Renderer(self.plant.model, c.height, c.width)
        return self._renderer

    def options(self) -> Any:
        """What the camera shows: every geom group (home, robot, objects, people), no sites."""
        if self._options is None:
            opt = self.plant.mj.MjvOption()
            opt.geomgroup[:] = 1
            opt.sitegroup[:] = 0
            self._options = opt
        return self._options

    def place(self, cam: CameraPose) -> None:
        """Put the scene's ``rgbd`` camera at ``cam`` (MuJoCo cameras look along -z)."""
        mj, m, d = self.plant.mj, self.plant.model, self.plant.data
        fwd, left, up = np.asarray(cam.forward), np.asarray(cam.left), np.asarray(cam.up)
        rot = np.column_stack((-left, up, -fwd))
        q = np.zeros(4)
        mj.mju_mat2Quat(q, rot.ravel())
        m.cam_pos[self._cam] = cam.position
        m.cam_quat[self._cam] = q
        m.cam_fovy[self._cam] = math.degrees(self.spec.camera.vfov)
        mj.mj_kinematics(m, d)
        mj.mj_camlight(m, d)
        # a camera of the world body is static to MuJoCo: its pose is written where the
        # renderer reads it
        d.cam_xpos[self._cam] = cam.position
        d.cam_xmat[self._cam] = rot.ravel()

    def frame(self, cam: CameraPose) -> Frame:
        """Render one frame (depth and segmentation; RGB when asked) from ``cam``."""
        t0 = time.process_time()
        self.place(cam)
        r = self.renderer()
        d = self.plant.data
        r.update_scene(d, camera=self._cam, scene_option=self.options())
        r.enable_depth_rendering()
        depth = np.array(r.render(), dtype=np.float64)
        r.disable_depth_rendering()
        r.enable_segmentation_rendering()
        seg = r.render()
        r.disable_segmentation_rendering()
        geom = np.where(seg[:, :, 1] == int(self.plant.mj.mjtObj.mjOBJ_GEOM), seg[:, :, 0], -1)
        rgb = np.array(r.render()) if self.rgb else None
        self.frames += 1
        self.render_seconds += time.process_time() - t0
        out = Frame(cam, depth, geom, rgb)
        self.last = out
        return out

    def _points(self, f: Frame, mask: np.ndarray) -> np.ndarray:
        """The map-frame points of the masked pixels, ``(n, 3)``."""
        c = self.spec.camera
        v, u = np.nonzero(mask)
        z = f.depth[v, u]
        fpx = (c.height / 2.0) / math.tan(c.vfov / 2.0)
        xr = (u + 0.5 - c.width / 2.0) / fpx * z
        yd = (v + 0.5 - c.height / 2.0) / fpx * z
        fwd, left, up = (np.asarray(a) for a in (f.cam.forward, f.cam.left, f.cam.up))
        pos = np.asarray(f.cam.position)
        pts: np.ndarray = pos + z[:, None] * fwd - xr[:, None] * left - yd[:, None] * up
        return pts

    def _visible(self, f: Frame) -> tuple[dict[int, int], np.ndarray]:
        far = self.spec.camera.far
        near = self.spec.camera.near
        ok = (f.depth <= far) & (f.depth >= near) & (f.geom >= 0)
        ids, counts = np.unique(f.geom[ok], return_counts=True)
        return {int(i): int(n) for i, n in zip(ids, counts, strict=True)}, ok

    def _measure(self, f: Frame, g: int, ok: np.ndarray) -> tuple[float, float, float]:
        pts = self._points(f, ok & (f.geom == g))
        centre = pts.mean(axis=0)
        left = np.asarray(f.cam.left)
        lateral = pts @ left
        half = 0.5 * float(lateral.max() - lateral.min())
        d = centre[:2] - np.asarray(f.cam.position[:2])
        n = math.hypot(float(d[0]), float(d[1])) or 1.0
        x = float(centre[0] + half * d[0] / n)
        y = float(centre[1] + half * d[1] / n)
        return (round(x, 4), round(y, 4), round(float(centre[2]), 4))

    # ---- the camera functions the skills call ---------------------------------------
    def observe(
        self,
        world: World,
        base_pose: Pose,
        pan: float,
        tilt: float,
        *,
        rng: np.random.Generator,
        camera_height: float | None = None,
        elevator: float | None = None,
        miss_prob: float = 0.0,
        false_prob: float = 0.0,
        t: float = 0.0,
        spec: KejiaSpec = DEFAULT_SPEC,
    ) -> list[ObjectSeen]:
        """The objects detected in a frame rendered from the neck at ``(pan, tilt)``."""
        cam = camera_pose(
            base_pose, pan, tilt, elevator=elevator, camera_height=camera_height, spec=spec
        )
        return self._detect(world, self.frame(cam), rng, miss_prob, false_prob, t)

    def _detect(
        self,
        world: World,
        f: Frame,
        rng: np.random.Generator,
        miss: float,
        false: float,
        t: float,
    ) -> list[ObjectSeen]:
        counts, ok = self._visible(f)
        out: list[ObjectSeen] = []
        seen: set[str] = set()
        for o in world.objects:
            g = self.plant.scene.object_geoms.get(o.name)
            if g is None or counts.get(g, 0) < MIN_PIXELS:
                continue
            seen.add(o.name)
            if miss > 0.0 and rng.random() < miss:
                continue
            out.append(ObjectSeen(t, o.name, o.category, o.location, self._measure(f, g, ok)))
        if false > 0.0:
            for loc in world.locations:
                if (
                    not loc.placement
                    or counts.get(self._geom_of_location[loc.name], 0) < MIN_PIXELS
                ):
                    continue
                if rng.random() >= false:
                    continue
                others = [o for o in world.objects if o.location != loc.name and o.name not in seen]
                if others:
                    o = others[int(rng.integers(len(others)))]
                    out.append(ObjectSeen(t, o.name, o.category, loc.name, surface_point(loc, 0.0)))
        return out

    def search_location(
        self,
        world: World,
        location: str,
        base_pose: Pose,
        pan: float | None = None,
        tilt: float | None = None,
        *,
        rng: np.random.Generator,
        looked_for: str = "",
        camera_height: float | None = None,
        elevator: float | None = None,
        miss_prob: float = 0.0,
        false_prob: float = 0.0,
        t: float = 0.0,
        spec: KejiaSpec = DEFAULT_SPEC,
    ) -> tuple[list[ObjectSeen], LocationSearched | None]:
        """Look at ``location``: what is detected on it, and whether its top was in sight."""
        loc = world.location(location)
        if pan is None or tilt is None:
            aim = look_at(
                base_pose, surface_point(loc), camera_height, elevator=elevator, spec=spec
            )
            pan = aim[0] if pan is None else pan
            tilt = aim[1] if tilt is None else tilt
        cam = camera_pose(
            base_pose, pan, tilt, elevator=elevator, camera_height=camera_height, spec=spec
        )
        f = self.frame(cam)
        seen = self._detect(world, f, rng, miss_prob, false_prob, t)
        here = [s for s in seen if s.location == location]
        if not self._top_in_sight(world, loc, f):
            return here, None
        return here, LocationSearched(t, location, tuple(s.obj for s in here), looked_for)

    def _top_in_sight(self, world: World, loc: Location, f: Frame) -> bool:
        c = self.spec.camera
        p = np.asarray(surface_point(loc)) - np.asarray(f.cam.position)
        z = float(p @ np.asarray(f.cam.forward))
        if not (c.near <= z <= c.far):
            return False
        fpx = (c.height / 2.0) / math.tan(c.vfov / 2.0)
        u = int(math.floor(c.width / 2.0 - float(p @ np.asarray(f.cam.left)) / z * fpx))
        v = int(math.floor(c.height / 2.0 - float(p @ np.asarray(f.cam.up)) / z * fpx))
        if not (0 <= u < c.width and 0 <= v < c.height):
            return False
        g = int(f.geom[v, u])
        on_it = {self.plant.scene.object_geoms[o.name] for o in world.objects_on(loc.name)}
        return g == self._geom_of_location[loc.name] or g in on_it

    def people_seen(
        self,
        world: World,
        base_pose: Pose,
        pan: float,
        tilt: float,
        *,
        rng: np.random.Generator,
        camera_height: float | None = None,
        elevator: float | None = None,
        miss_prob: float = 0.0,
        near_radius: float = 1.5,
        t: float = 0.0,
        spec: KejiaSpec = DEFAULT_SPEC,
    ) -> list[PersonSeen]:
        """The people detected in a frame rendered from the neck at ``(pan, tilt)``."""
        cam = camera_pose(
            base_pose, pan, tilt, elevator=elevator, camera_height=camera_height, spec=spec
        )
        f = self.frame(cam)
        counts, ok = self._visible(f)
        out: list[PersonSeen] = []
        for person in world.people:
            g = self._person_geom.get(person.name)
            if g is None or counts.get(g, 0) < MIN_PERSON_PIXELS:
                continue
            if miss_prob > 0.0 and rng.random() < miss_prob:
                continue
            # where the person stands, from the pixels (the axis behind the seen surface)
            mx, my, _ = self._measure(f, g, ok)
            px, py = round(mx, 3), round(my, 3)
            room = world.room_at(px, py) or person.room
            near = [(_distance_to_rect(loc, px, py), loc.name) for loc in world.locations_in(room)]
            near = [(dd, n) for dd, n in near if dd <= near_radius]
            out.append(PersonSeen(t, person.name, room, min(near)[1] if near else "", (px, py)))
        return out
