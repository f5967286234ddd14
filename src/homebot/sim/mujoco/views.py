"""Pictures of a MuJoCo run: a 3D view and a video, rendered offscreen.

* :func:`save_views` (``--render out.png`` with ``--backend mujoco``): on the
  left the scene from behind and above the robot, on the right what the
  robot's camera saw at its last look (RGB, rendered again from that pose);
* :func:`save_video` (``--video out.mp4``): the states the plant kept during
  the run (every quarter of a sim second), each rendered from behind the
  robot, at ten frames a second (2.5× real time), encoded with ffmpeg
  (``imageio-ffmpeg``).

Both write atomically (:mod:`homebot.fileio`).
"""

from __future__ import annotations

import io
import math
import os
import tempfile
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from homebot.errors import InputError
from homebot.fileio import atomic_write_bytes
from homebot.world.model import Pose

if TYPE_CHECKING:
    from homebot.sim.mujoco.backend3d import MujocoBackend

__all__ = ["save_views", "save_video", "third_person"]

VIDEO_FPS = 10
"""Frames a second of the video (the states are kept every 0.25 s: 2.5× real time)."""


def _chase(mj: Any, pose: Pose) -> Any:
    cam = mj.MjvCamera()
    cam.type = mj.mjtCamera.mjCAMERA_FREE
    cam.lookat[:] = [pose.x, pose.y, 0.7]
    cam.distance = 4.0
    cam.azimuth = math.degrees(pose.yaw) + 180.0 - 35.0
    cam.elevation = -48.0
    return cam


def third_person(backend: MujocoBackend, renderer: Any) -> np.ndarray:
    """The scene now from behind and above the robot, as an RGB array."""
    p = backend.plant
    renderer.update_scene(
        p.data, camera=_chase(p.mj, p.base_pose()), scene_option=backend.camera.options()
    )
    out: np.ndarray = renderer.render()
    return out.copy()


def save_views(backend: MujocoBackend, path: str | os.PathLike[str]) -> None:
    """Save the 3D view of the run's end and the robot camera's last look as one PNG."""
    from PIL import Image

    p = backend.plant
    c = backend.spec.camera
    r = p.mj.Renderer(p.model, c.height, c.width)
    try:
        left = third_person(backend, r)
        cam = backend.camera
        last = cam.last
        if last is not None:
            cam.place(last.cam)
            r.update_scene(p.data, camera=int(cam._cam), scene_option=cam.options())
            right = r.render().copy()
        else:
            right = np.zeros_like(left)
    finally:
        r.close()
    img = Image.fromarray(np.concatenate([left, right], axis=1))
    buf = io.BytesIO()
    img.save(buf, format="PNG")
    atomic_write_bytes(path, buf.getvalue())


def save_video(backend: MujocoBackend, path: str | os.PathLike[str]) -> None:
    """Render the kept states of the run into a video (the format from the suffix, e.g. .mp4)."""
    try:
        import imageio.v2 as imageio
    except ImportError as exc:  # pragma: no cover - imageio comes with scikit-image
        raise InputError("--video", f"imageio is not available ({exc})") from None
    p = backend.plant
    states = list(p.recorded)
    if not states:
        raise InputError("--video", "the run kept no states (record_every was 0)")
    now = (
        float(p.data.time),
        p.data.qpos.copy(),
        p.data.mocap_pos.copy(),
        p.data.mocap_quat.copy(),
    )
    target = Path(path)
    r = p.mj.Renderer(p.model, 360, 480)
    fd, tmp = tempfile.mkstemp(suffix=target.suffix or ".mp4", dir=target.parent or ".")
    os.close(fd)
    try:
        writer = imageio.get_writer(tmp, fps=VIDEO_FPS, macro_block_size=8)
        try:
            for state in states:
                p.restore(state)
                writer.append_data(third_person(backend, r))
        finally:
            writer.close()
        atomic_write_bytes(target, Path(tmp).read_bytes())
    except (OSError, ValueError, RuntimeError) as exc:
        raise InputError("--video", f"cannot write {target}: {exc}") from None
    finally:
        r.close()
        p.restore(now)
        Path(tmp).unlink(missing_ok=True)
