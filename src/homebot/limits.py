"""The limits every loader holds input to, in one place.

Input is whatever a person (or a fuzzer) hands homebot: world and facts
YAML, map YAML and images, map-editor text, ``.hbd`` domains, commands. A
loader that accepts a file promises that the rest of homebot can run on it,
so the figures it accepts are bounded here, where they are checked *before*
the costly step (reading, expanding aliases, decoding, allocating a grid):

* files are at most :data:`MAX_INPUT_BYTES` (checked with ``stat`` first);
* a YAML document builds at most :data:`MAX_YAML_VALUES` values (aliases
  count each time they are used, so a "billion laughs" stops at once) and
  nests at most :data:`MAX_YAML_DEPTH` deep;
* coordinates lie within :data:`MAX_COORD` metres of the origin and a world
  spans at most :data:`MAX_EXTENT` metres a side, so its occupancy grid at
  :data:`MIN_RESOLUTION` … fits in :data:`MAX_GRID_CELLS` cells;
* images have at most :data:`MAX_GRID_CELLS` pixels (read from the header,
  before decoding);
* parsers nest at most :data:`MAX_NESTING` brackets;
* error messages are at most :data:`MAX_MESSAGE` characters on one line.
"""

from __future__ import annotations

import os
from pathlib import Path

from homebot.errors import MAX_MESSAGE, InputError

__all__ = [
    "MAX_INPUT_BYTES",
    "MAX_YAML_VALUES",
    "MAX_YAML_DEPTH",
    "MAX_COORD",
    "MAX_EXTENT",
    "MAX_SIZE",
    "MIN_RESOLUTION",
    "MAX_RESOLUTION",
    "MAX_GRID_CELLS",
    "MAX_NESTING",
    "MAX_MESSAGE",
    "read_input_bytes",
    "read_input_text",
    "check_grid_cells",
]

MAX_INPUT_BYTES = 16 * 1024 * 1024
"""Largest input file read (16 MiB; the bundled world is 6 KB, a 100-room home ~200 KB)."""

MAX_YAML_VALUES = 200_000
"""Most values (scalars, lists, mappings) one YAML document may build, aliases expanded."""

MAX_YAML_DEPTH = 64
"""Deepest nesting of lists and mappings in a YAML document."""

MAX_COORD = 10_000.0
"""Largest absolute coordinate (m) in a world or map origin."""

MAX_EXTENT = 300.0
"""Largest side (m) of a world's rooms' bounding box: 6000 cells at 5 cm (100 rooms span ~60 m)."""

MAX_SIZE = 100.0
"""Largest size (m) of one thing: an object's extent, a surface's height."""

MIN_RESOLUTION = 0.001
"""Finest map resolution accepted (m per cell)."""

MAX_RESOLUTION = 10.0
"""Coarsest map resolution accepted (m per cell)."""

MAX_GRID_CELLS = 64_000_000
"""Most cells of an occupancy grid (or pixels of a map image): 64 MB as booleans."""

MAX_NESTING = 32
"""Deepest bracket nesting a parser accepts (``.hbd`` atoms)."""


def read_input_bytes(
    path: str | os.PathLike[str],
    what: str = "file",
    *,
    missing: str = "",
    hint: str = "check the path",
) -> bytes:
    """Read an input file of at most :data:`MAX_INPUT_BYTES` (its size checked first).

    Args:
        path: the file.
        what: what it is, for messages ("world file").
        missing: the message when it does not exist (default "no such WHAT").
        hint: the hint then.

    Raises:
        InputError: missing, unreadable (a folder, a name too long) or too large.
    """
    p = Path(path)
    try:
        size = os.stat(p).st_size
        if size > MAX_INPUT_BYTES:
            raise InputError(
                str(p),
                f"the {what} is {size} bytes, more than the {MAX_INPUT_BYTES} homebot reads",
                "is it the right file?",
            )
        with open(p, "rb") as fh:
            data = fh.read(MAX_INPUT_BYTES + 1)
    except FileNotFoundError:
        raise InputError(str(p), missing or f"no such {what}", hint) from None
    except IsADirectoryError:
        raise InputError(str(p), f"is a folder, not a {what}") from None
    except (OSError, ValueError) as exc:  # a name too long, with a NUL byte, no permission
        reason = getattr(exc, "strerror", None) or str(exc)
        raise InputError(str(p), f"cannot read the {what} ({reason})") from None
    if len(data) > MAX_INPUT_BYTES:  # grew since the stat (or a device file)
        raise InputError(str(p), f"the {what} is larger than {MAX_INPUT_BYTES} bytes")
    return data


def read_input_text(
    path: str | os.PathLike[str],
    what: str = "file",
    *,
    missing: str = "",
    hint: str = "check the path",
) -> str:
    """:func:`read_input_bytes` decoded as UTF-8 (an :class:`InputError` if it is not)."""
    data = read_input_bytes(path, what, missing=missing, hint=hint)
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise InputError(str(path), f"the {what} is not UTF-8 text ({exc.reason})") from None


def check_grid_cells(rows: float, cols: float, where: str, hint: str = "") -> None:
    """Refuse a grid (or image) of more than :data:`MAX_GRID_CELLS` cells before allocating it."""
    if not rows * cols <= MAX_GRID_CELLS:  # also catches nan
        raise InputError(
            where,
            f"a grid of {rows:.4g} x {cols:.4g} cells is more than the {MAX_GRID_CELLS} "
            "homebot holds",
            hint or "use a coarser resolution or a smaller map",
        )
