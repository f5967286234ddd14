"""Measure room segmentation on kejia_home rasterised at 0.05 m; prints one JSON object.

Run: ``python benchmarks/segment_kejia.py``. Figures: rooms found vs true, for
every true door the distance to the nearest proposed door centre, and time.
"""

from __future__ import annotations

import json
import math
import time

from homebot.maps.grid import rasterise
from homebot.maps.segment import segment_rooms
from homebot.world.io import load_world


def main() -> None:
    """Segment kejia_home with and without furniture and print the figures."""
    world = load_world("kejia_home")
    out: dict[str, object] = {"world": world.name, "resolution": 0.05}
    for furniture in (True, False):
        grid = rasterise(world, 0.05, include_furniture=furniture)
        start = time.perf_counter()
        seg = segment_rooms(grid)
        seconds = time.perf_counter() - start
        errors = {
            d.name: round(
                min((math.dist(d.rect.center, p.center) for p in seg.doors), default=math.inf), 3
            )
            for d in world.doors
        }
        out["with_furniture" if furniture else "without_furniture"] = {
            "grid": [grid.rows, grid.cols],
            "rooms_true": len(world.rooms),
            "rooms_found": len(seg.rooms),
            "doors_true": len(world.doors),
            "doors_found": len(seg.doors),
            "door_centre_error_m": errors,
            "max_door_centre_error_m": max(errors.values()),
            "all_doors_within_0.3m": all(e <= 0.3 for e in errors.values()),
            "seconds": round(seconds, 3),
        }
    print(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
