"""The MuJoCo backend's speed on the paper's demo: real-time factor, physics and render costs.

Runs ``homebot demo --backend mujoco`` (the serving-drink task) in-process on
one core (``sched_setaffinity``), after a warm-up run that loads the language
model and compiles what is compiled, and reports per run:

* the real-time factor: simulated seconds per CPU second of the whole episode
  (parse, plan, physics, laser, rendering, skills) — target **≥ 20×**;
* the physics: steps, CPU per step and per simulated second;
* the laser: ray casts and CPU per scan;
* the camera: frames rendered (only when a skill looks) and CPU per frame.

CPU time is ``time.process_time``; the machine may be shared (say so when you
quote the figures). Usage::

    python benchmarks/mujoco.py [--runs 3]
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import time

# this file is called mujoco.py: its folder must not shadow the mujoco package
_HERE = os.path.dirname(os.path.abspath(__file__))
sys.path[:] = [p for p in sys.path if os.path.abspath(p or ".") != _HERE]

TARGET_RTF = 20.0


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=3, help="measured runs (after one warm-up)")
    args = ap.parse_args(argv)
    if hasattr(os, "sched_setaffinity"):
        os.sched_setaffinity(0, {sorted(os.sched_getaffinity(0))[0]})
    os.environ.setdefault("MUJOCO_GL", "egl")

    from homebot.session import DEMO_COMMAND, Episode, run_episode
    from homebot.world.io import load_world

    world = load_world("kejia_home")
    ep = Episode(world=world, command=DEMO_COMMAND, backend="mujoco")
    run_episode(ep)  # warm-up: language model, numba kernels, EGL
    rows = []
    for _ in range(max(1, args.runs)):
        t0 = time.process_time()
        result, be = run_episode(ep)
        cpu = time.process_time() - t0
        inner = getattr(be, "inner", be)
        plant, cam, laser = inner.plant, inner.camera, inner.body.laser
        rows.append(
            {
                "status": str(result.status),
                "sim": inner.time,
                "cpu": cpu,
                "rtf": inner.time / cpu,
                "steps": plant.steps,
                "step_us": 1e6 * plant.step_seconds / max(1, plant.steps),
                "physics_per_sim_s_ms": 1e3 * plant.step_seconds / inner.time,
                "scans": laser.casts,
                "scan_ms": 1e3 * laser.ray_seconds / max(1, laser.casts),
                "frames": cam.frames,
                "render_ms": 1e3 * cam.render_seconds / max(1, cam.frames),
                "physics_share": plant.step_seconds / cpu,
                "laser_share": laser.ray_seconds / cpu,
                "render_share": cam.render_seconds / cpu,
            }
        )
    for k, r in enumerate(rows):
        print(
            f"run {k}: {r['status']}, sim {r['sim']:.1f} s, cpu {r['cpu']:.2f} s, "
            f"RTF {r['rtf']:.1f}x; physics {r['steps']} steps, {r['step_us']:.1f} us/step "
            f"({r['physics_per_sim_s_ms']:.1f} ms per sim s, "
            f"{100 * r['physics_share']:.0f}% of cpu); "
            f"laser {r['scans']} scans, {r['scan_ms']:.3f} ms/scan "
            f"({100 * r['laser_share']:.0f}%); camera {r['frames']} frames, "
            f"{r['render_ms']:.1f} ms/frame ({100 * r['render_share']:.0f}%)"
        )
    rtf = statistics.median(r["rtf"] for r in rows)
    step = statistics.median(r["step_us"] for r in rows)
    render = statistics.median(r["render_ms"] for r in rows)
    met = "met" if rtf >= TARGET_RTF else "NOT met"
    print(
        f"median: RTF {rtf:.1f}x (target >= {TARGET_RTF:.0f}x: {met}), "
        f"physics {step:.1f} us/step, render {render:.1f} ms/frame "
        "(depth + segmentation; RGB only for pictures)"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
