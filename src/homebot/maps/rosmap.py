"""Low-level ROS map_server IO: PGM images, the map YAML, atomic writes.

These helpers know nothing of :class:`~homebot.maps.grid.OccupancyGrid`; they
read and write raw image arrays and metadata so that
:func:`homebot.maps.grid.load_map` / :func:`~homebot.maps.grid.save_map` stay
short. Every problem with a file raises :class:`~homebot.errors.InputError`
naming the file and the field or header part that is wrong.

PGM images are returned top row first, as stored; the caller flips them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from homebot.errors import InputError
from homebot.fileio import atomic_write_bytes
from homebot.limits import (
    MAX_COORD,
    MAX_GRID_CELLS,
    MAX_RESOLUTION,
    MIN_RESOLUTION,
    check_grid_cells,
    read_input_bytes,
    read_input_text,
)

__all__ = ["MapMeta", "read_map_yaml", "read_pgm", "read_image", "pgm_bytes", "write_atomic"]

_MODES = ("trinary", "scale", "raw")


@dataclass(frozen=True)
class MapMeta:
    """The fields of a map_server YAML file.

    Attributes:
        image: the image path, resolved against the YAML's folder.
        resolution: metres per pixel.
        origin: ``(x, y, yaw)`` of the lower-left pixel.
        negate: whether white means occupied.
        occupied_thresh: occupancy probability above which a pixel is occupied.
        free_thresh: occupancy probability below which a pixel is free.
        mode: ``trinary``, ``scale`` or ``raw``.
    """

    image: Path
    resolution: float
    origin: tuple[float, float, float]
    negate: bool = False
    occupied_thresh: float = 0.65
    free_thresh: float = 0.196
    mode: str = "trinary"


def _shown(value: Any) -> str:
    """A short picture of a value for a message (never the repr of a megabyte)."""
    if isinstance(value, list | tuple):
        return f"a list of {len(value)}"
    if isinstance(value, dict):
        return "a mapping"
    text = repr(value) if isinstance(value, str | bool | float) or value is None else str(value)
    return text if len(text) <= 40 else text[:37] + "..."


def _number(where: str, value: Any, limit: float = MAX_COORD) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise InputError(where, f"expected a number, got {_shown(value)}")
    try:
        out = float(value)
    except OverflowError:
        out = math.inf
    if not math.isfinite(out) or abs(out) > limit:
        raise InputError(where, "expected a finite number", f"at most {limit:g} in size")
    return out


def read_map_yaml(path: str | Path) -> MapMeta:
    """Read and check a map_server YAML file.

    Args:
        path: the YAML file.

    Returns:
        The metadata, with ``image`` resolved relative to the YAML's folder.

    Raises:
        InputError: the file is missing, not YAML, not a mapping, or a field is
            missing or has a bad value; the message names ``file: field`` or
            ``file:line``.
    """
    from homebot.world.io import parse_yaml

    p = Path(path)
    text = read_input_text(p, "map file", missing="map file not found")
    data, _lines = parse_yaml(text, str(p))
    if not isinstance(data, dict):
        raise InputError(str(p), "expected a mapping with image, resolution and origin")
    for key in ("image", "resolution", "origin"):
        if key not in data:
            raise InputError(
                f"{p}: {key}", "missing field", "map_server maps need image, resolution, origin"
            )
    image = data["image"]
    if not isinstance(image, str) or not image or "\0" in image:
        raise InputError(f"{p}: image", f"expected a file name, got {_shown(image)}")
    res = _number(f"{p}: resolution", data["resolution"])
    if res <= 0:
        raise InputError(f"{p}: resolution", f"must be positive, got {res:g}")
    if not MIN_RESOLUTION <= res <= MAX_RESOLUTION:
        raise InputError(
            f"{p}: resolution",
            f"{res:g} m per pixel is out of range",
            f"use {MIN_RESOLUTION:g} to {MAX_RESOLUTION:g}",
        )
    origin = data["origin"]
    if not isinstance(origin, list | tuple) or len(origin) not in (2, 3):
        raise InputError(f"{p}: origin", f"expected [x, y, yaw], got {_shown(origin)}")
    ox = [_number(f"{p}: origin[{i}]", v) for i, v in enumerate(origin)]
    if len(ox) == 2:
        ox.append(0.0)
    negate = data.get("negate", 0)
    if isinstance(negate, float) or negate not in (0, 1, True, False):
        raise InputError(f"{p}: negate", f"expected 0 or 1, got {_shown(negate)}")
    occ = _number(f"{p}: occupied_thresh", data.get("occupied_thresh", 0.65))
    free = _number(f"{p}: free_thresh", data.get("free_thresh", 0.196))
    if not 0.0 <= free <= occ <= 1.0:
        raise InputError(
            f"{p}: free_thresh",
            f"need 0 <= free_thresh ({free}) <= occupied_thresh ({occ}) <= 1",
        )
    mode = data.get("mode", "trinary")
    if not isinstance(mode, str) or mode not in _MODES:
        raise InputError(
            f"{p}: mode", f"unknown mode {_shown(mode)}", f"use one of {', '.join(_MODES)}"
        )
    img = Path(image)
    if not img.is_absolute():
        img = p.parent / img
    return MapMeta(img, res, (ox[0], ox[1], ox[2]), bool(negate), occ, free, str(mode))


def _tokens(data: bytes, where: str, count: int) -> tuple[list[int], int]:
    """Read ``count`` whitespace-separated integers of a PGM header (comments skipped).

    Returns the integers and the offset just past the single whitespace after the last one.
    """
    out: list[int] = []
    i, n = 2, len(data)
    while len(out) < count:
        while i < n and data[i : i + 1].isspace():
            i += 1
        if i < n and data[i : i + 1] == b"#":
            while i < n and data[i : i + 1] not in (b"\n", b"\r"):
                i += 1
            continue
        j = i
        while j < n and data[j : j + 1].isdigit():
            j += 1
        if j == i:
            names = ("width", "height", "maxval")
            raise InputError(where, f"bad or truncated header: expected {names[len(out)]}")
        out.append(int(data[i:j]))
        i = j
    if i >= n or not data[i : i + 1].isspace():
        raise InputError(where, "bad header: no whitespace after maxval")
    return out, i + 1


def read_pgm(path: str | Path) -> np.ndarray:
    """Read a PGM image (binary P5 or ASCII P2, 8 or 16 bit) as a 2D array, top row first.

    Values are scaled to 0..255 (``uint8`` semantics, returned as float64) so
    that thresholds do not depend on maxval.

    Raises:
        InputError: missing file, bad magic, malformed or lying header, truncated data.
    """
    p = Path(path)
    where = str(p)
    data = read_input_bytes(
        p, "map image", missing="map image not found", hint="the YAML 'image' field names it"
    )
    magic = data[:2]
    if magic not in (b"P5", b"P2"):
        raise InputError(f"{where}: header", f"bad magic {magic!r}", "expected a P5 or P2 PGM")
    (width, height, maxval), start = _tokens(data, f"{where}: header", 3)
    if width <= 0 or height <= 0:
        raise InputError(f"{where}: header", f"bad size {width} x {height}")
    if not 0 < maxval < 65536:
        raise InputError(f"{where}: header", f"bad maxval {maxval}", "must be 1..65535")
    check_grid_cells(height, width, f"{where}: header")
    count = width * height
    if magic == b"P5":
        dtype = np.dtype(">u2") if maxval > 255 else np.dtype("u1")
        need = count * dtype.itemsize
        body = data[start:]
        if len(body) < need:
            raise InputError(
                f"{where}: data",
                f"truncated: header says {width} x {height} ({need} bytes), file has {len(body)}",
            )
        if len(body) > need:
            raise InputError(
                f"{where}: data",
                f"size mismatch: header says {width} x {height} ({need} bytes), "
                f"file has {len(body)}",
            )
        arr = np.frombuffer(body, dtype=dtype).astype(np.float64)
    else:
        parts = data[start:].split()
        if len(parts) != count:
            raise InputError(
                f"{where}: data",
                f"header says {width} x {height} = {count} values, found {len(parts)}",
            )
        try:
            arr = np.array([int(v) for v in parts], dtype=np.float64)
        except ValueError:
            raise InputError(f"{where}: data", "non-integer pixel value") from None
    if arr.size and arr.max() > maxval:
        raise InputError(f"{where}: data", f"pixel value {int(arr.max())} above maxval {maxval}")
    return (arr * (255.0 / maxval)).reshape(height, width)


def read_image(path: Path) -> np.ndarray:
    """Read a map image: PGM with :func:`read_pgm`, other formats (PNG, BMP) with Pillow.

    Colour images are averaged to grey, as map_server does. Top row first, values 0..255.
    """
    if path.suffix.lower() in (".pgm", ".pnm", ""):
        return read_pgm(path)
    import io
    import warnings

    from PIL import Image, UnidentifiedImageError

    data = read_input_bytes(
        path, "map image", missing="map image not found", hint="the YAML 'image' field names it"
    )
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error", Image.DecompressionBombWarning)
            with Image.open(io.BytesIO(data)) as im:
                width, height = im.size  # from the header: nothing decoded yet
                check_grid_cells(height, width, f"{path}: header")
                arr: np.ndarray = np.asarray(im.convert("RGB"), dtype=np.float64).mean(axis=2)
    except (UnidentifiedImageError, OSError, ValueError, SyntaxError, EOFError) as exc:
        raise InputError(str(path), f"cannot decode image: {exc}") from None
    except (Image.DecompressionBombError, Image.DecompressionBombWarning):
        raise InputError(
            str(path), f"the image has more than {MAX_GRID_CELLS} pixels", "use a smaller map"
        ) from None
    if arr.ndim != 2 or arr.size == 0:
        raise InputError(str(path), "the image has no pixels")
    return arr


def pgm_bytes(pixels: np.ndarray) -> bytes:
    """Encode a 2D ``uint8`` array (top row first) as a binary P5 PGM."""
    img = np.ascontiguousarray(pixels, dtype=np.uint8)
    height, width = img.shape
    return f"P5\n# homebot\n{width} {height}\n255\n".encode("ascii") + img.tobytes()


def write_atomic(path: Path, data: bytes) -> None:
    """Write ``data`` to ``path`` atomically, making its folder if needed."""
    path.parent.mkdir(parents=True, exist_ok=True)
    atomic_write_bytes(path, data)
