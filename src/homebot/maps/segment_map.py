"""``homebot map segment``: a ROS map in, a proposed semantic map (and a picture) out.

The work of the command, so the CLI stays thin: load the map_server map,
segment it (:func:`homebot.maps.segment.segment_rooms`), write the rooms and
doors in the map-editor text format (polygon rooms where no rectangle fits)
and, on request, a PNG of the rooms in colour with the doors drawn across.
"""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np

from homebot.fileio import atomic_write_bytes
from homebot.maps.editor_format import write_map_text
from homebot.maps.grid import load_map
from homebot.maps.segment import Segmentation, SegmentParams, segment_rooms

__all__ = ["segment_map_file", "segmentation_png"]


def segment_map_file(
    map_yaml: str | Path,
    out_txt: str | Path,
    png: str | Path | None = None,
    params: SegmentParams | None = None,
) -> Segmentation:
    """Segment the map of ``map_yaml``; write ``out_txt`` (and ``png``) atomically."""
    seg = segment_rooms(load_map(map_yaml), params)
    write_map_text(seg.to_semantic_map(), out_txt)
    if png is not None:
        atomic_write_bytes(Path(png), segmentation_png(seg))
    return seg


def segmentation_png(seg: Segmentation, scale: int = 1) -> bytes:
    """The rooms in colour over the grid (walls black, unknown grey), doors in red."""
    from PIL import Image, ImageDraw

    grid = seg.grid
    rng = np.random.default_rng(0)
    colours = rng.integers(90, 240, size=(int(seg.labels.max()) + 1, 3), dtype=np.uint8)
    img = np.full(seg.labels.shape + (3,), 255, dtype=np.uint8)
    if grid.unknown is not None:
        img[grid.unknown] = 160
    img[grid.occupied] = 0
    room = seg.labels > 0
    img[room] = colours[seg.labels[room]]
    pic = Image.fromarray(img[::-1])
    if scale > 1:
        pic = pic.resize((pic.width * scale, pic.height * scale), Image.Resampling.NEAREST)
    draw = ImageDraw.Draw(pic)
    rows = grid.rows
    inv = 1.0 / grid.resolution

    def pixel(x: float, y: float) -> tuple[float, float]:
        r, c = grid.world_to_cells(np.array([x]), np.array([y]))
        return (float(c[0]) * scale, float(rows - 1 - r[0]) * scale)

    for d in seg.doors:
        a, b = d.ends
        draw.line([pixel(*a), pixel(*b)], fill=(220, 0, 0), width=max(1, int(scale * inv * 0.05)))
    buf = io.BytesIO()
    pic.save(buf, format="PNG")
    return buf.getvalue()
