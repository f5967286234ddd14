"""The 3D backend: the same home and Kejia in MuJoCo physics, with rendered sensors.

The paper's simulation is a Gazebo world with physics; this package is its
counterpart on MuJoCo (``pip install 'homebot[mujoco]'``, rendered on the CPU
through EGL or OSMesa). It is built from parts, each a small module:

* :mod:`.scene` — the world and the robot as one MuJoCo model: walls with
  height, hinged doors, furniture boxes, objects as free bodies, people as
  capsules, and Kejia from the project's URDF with its actuators;
* :mod:`.plant` — the compiled model stepped in time: wheel velocity commands,
  joint position targets, doors, people, grasp welds, wheel odometry;
* :mod:`.laser3d` — the planar laser by MuJoCo ray casting;
* :mod:`.camera3d` — the RGB-D camera rendered offscreen, detection from the
  rendered segmentation and depth;
* :mod:`.body3d` — the navigation body whose control loop drives the wheels;
* :mod:`.backend3d` — :class:`~homebot.sim.mujoco.backend3d.MujocoBackend`,
  the backend the executive and the skills drive;
* :mod:`.views` — the 3D pictures and videos of a run.

MuJoCo is imported lazily (:func:`homebot.sim.mujoco.mj.mujoco_module`), so
homebot works without it and says how to install it when it is asked for.
"""

import os as _os

# MuJoCo reads its OpenGL platform when first imported: without a display, Mesa's EGL
_os.environ.setdefault("MUJOCO_GL", "egl")
