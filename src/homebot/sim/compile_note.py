"""One line on stderr before numba compiles the kinematic backend's kernels for the first time.

The kinematic body's hot loops (ray casting, Dijkstra, the distance
transform, the DWA and the drive loop) are numba functions cached on disk
(``cache=True``). On a machine that has never run them, the first episode
compiles them all, which takes about a minute: without a word that looks
like a hang. :func:`note_if_cold` says what is compiled, once per process,
when the cache holds no kernels of some module.
"""

from __future__ import annotations

import sys
import time
from importlib import resources

__all__ = ["KERNEL_MODULES", "cold_modules", "note_if_cold", "note_done"]

KERNEL_MODULES = (
    "nav/raycast",
    "nav/dijkstra",
    "nav/edt",
    "nav/dwa_kernel",
    "nav/marks_kernel",
    "nav/drive_kernel",
)
"""The modules with compiled kernels, as paths under the package."""

_said = False
_started: float | None = None


def cold_modules() -> list[str]:
    """The kernel modules with no numba cache index beside them (``__pycache__/*.nbi``)."""
    root = resources.files("homebot")
    cold = []
    for mod in KERNEL_MODULES:
        folder, name = mod.split("/")
        cache = root / folder / "__pycache__"
        try:
            found = any(
                p.name.startswith(f"{name}.") and p.name.endswith(".nbi") for p in cache.iterdir()
            )
        except (FileNotFoundError, NotADirectoryError, OSError):
            found = False
        if not found:
            cold.append(mod.replace("/", "."))
    return cold


def note_if_cold() -> bool:
    """Print the note when kernels must be compiled (once per process); True if printed."""
    global _said, _started
    if _said:
        return False
    _said = True
    cold = cold_modules()
    if not cold:
        return False
    _started = time.perf_counter()
    sys.stderr.write(
        "homebot: first kinematic run here: numba compiles the body's kernels "
        f"({', '.join(cold)}); this takes about a minute once, then they are cached\n"
    )
    sys.stderr.flush()
    return True


def note_done() -> None:
    """After the first kinematic run that compiled: say how long compiling and running took."""
    global _started
    if _started is None:
        return
    took = time.perf_counter() - _started
    _started = None
    sys.stderr.write(f"homebot: kernels compiled and cached; the first run took {took:.0f} s\n")
