"""Room segmentation on the room-segmentation benchmark's floor plans (Bormann et al. 2016).

Run: ``python benchmarks/segmentation.py [DATA_DIR] [--maps a,b] [--out labels_dir]``
(default DATA_DIR: ``<repo>/../shared/data/room_segmentation``). For every map
with a ``*_gt_segmentation.png`` it segments the plain plan and the furnished
one (``*_furnitures.png``) with :func:`homebot.maps.segment.segment_rooms` and
prints micro and macro precision and recall (:mod:`homebot.maps.seg_eval`),
rooms found against true rooms and the CPU time of the segmentation; then the
means. Targets (issue #16): mean micro recall and precision >= 0.90 plain,
>= 0.85 furnished, every map <= 2 s. Times are CPU seconds
(``time.process_time``) on whatever machine runs it.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

from homebot.maps.seg_eval import read_ground_truth, read_plan, score_labels
from homebot.maps.segment import segment_rooms

TARGETS = {"plain": (0.90, 0.90), "furnished": (0.85, 0.85)}
MAX_SECONDS = 2.0


def _default_dir() -> Path:
    return Path(__file__).resolve().parents[1].parent / "shared" / "data" / "room_segmentation"


def main(argv: list[str] | None = None) -> int:
    """Segment every benchmark map and print the table; 0 when every target is met."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("data", nargs="?", type=Path, default=_default_dir())
    ap.add_argument("--maps", default="", help="comma-separated map names (default: all)")
    ap.add_argument("--out", type=Path, default=None, help="write label PNGs here")
    args = ap.parse_args(argv)
    names = sorted(p.name[: -len("_gt_segmentation.png")]
                   for p in args.data.glob("*_gt_segmentation.png"))  # fmt: skip
    if args.maps:
        names = [n for n in names if n in args.maps.split(",")]
    if not names:
        print(f"no *_gt_segmentation.png maps in {args.data}", file=sys.stderr)
        return 2
    head = f"{'map':18} {'variant':9} {'miP':>6} {'miR':>6} {'maP':>6} {'maR':>6}"
    print(head + f" {'segs':>5} {'rooms':>5} {'cpu_s':>6}")
    rows: dict[str, list[tuple[float, float, float, float, float]]] = {k: [] for k in TARGETS}
    _warm_up()
    for name in names:
        gt = read_ground_truth(args.data / f"{name}_gt_segmentation.png")
        for variant, suffix in (("plain", ""), ("furnished", "_furnitures")):
            grid = read_plan(args.data / f"{name}{suffix}.png")
            start = time.process_time()
            seg = segment_rooms(grid)
            cpu = time.process_time() - start
            s = score_labels(seg.labels, gt)
            rows[variant].append(
                (s.micro_precision, s.micro_recall, s.macro_precision, s.macro_recall, cpu)
            )
            print(
                f"{name:18} {variant:9} {s.micro_precision:6.3f} {s.micro_recall:6.3f} "
                f"{s.macro_precision:6.3f} {s.macro_recall:6.3f} {s.segments:5d} {s.rooms:5d} "
                f"{cpu:6.2f}",
                flush=True,
            )
            if args.out is not None:
                _save_labels(args.out / f"{name}{suffix}_segments.png", seg.labels)
    ok = True
    for variant, vals in rows.items():
        m = np.mean(np.array(vals), axis=0)
        worst = max(v[4] for v in vals)
        p_t, r_t = TARGETS[variant]
        met = m[0] >= p_t and m[1] >= r_t and worst <= MAX_SECONDS
        ok &= bool(met)
        print(
            f"{'MEAN':18} {variant:9} {m[0]:6.3f} {m[1]:6.3f} {m[2]:6.3f} {m[3]:6.3f} "
            f"{'':11} {m[4]:6.2f}  (max {worst:.2f} s; target P>={p_t} R>={r_t} "
            f"<= {MAX_SECONDS} s: {'met' if met else 'NOT met'})"
        )
    return 0 if ok else 1


def _warm_up() -> None:
    """Import the image libraries before the clock runs (their import is no segmentation)."""
    from homebot.maps.grid import OccupancyGrid

    box = np.ones((40, 40), dtype=bool)
    box[5:35, 5:35] = False
    segment_rooms(OccupancyGrid(box, 0.05))


def _save_labels(path: Path, labels: np.ndarray) -> None:
    from PIL import Image

    rng = np.random.default_rng(0)
    colours = rng.integers(60, 255, size=(int(labels.max()) + 1, 3), dtype=np.uint8)
    colours[0] = 0
    path.parent.mkdir(parents=True, exist_ok=True)
    Image.fromarray(colours[labels[::-1]]).save(path)


if __name__ == "__main__":
    raise SystemExit(main())
