"""Room segmentation on the room-segmentation benchmark's plans (Bormann et al., ICRA 2016).

The plans live in ``<repo>/../shared/data/room_segmentation`` (academic licence: never in
this repository); the tests skip with a message when the folder is absent. The full
table is ``python benchmarks/segmentation.py``.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from homebot.maps.grid import OccupancyGrid
from homebot.maps.seg_eval import read_ground_truth, read_plan, score_labels
from homebot.maps.segment import segment_rooms

DATA = Path(__file__).resolve().parents[1].parent / "shared" / "data" / "room_segmentation"


def _need(name: str) -> Path:
    if not (DATA / f"{name}_gt_segmentation.png").exists():
        pytest.skip(f"benchmark maps not found in {DATA} (see benchmarks/segmentation.py)")
    return DATA


def test_score_follows_the_benchmark_definitions() -> None:
    gt = np.zeros((40, 40), dtype=int)
    gt[:, :20], gt[:, 20:] = 1, 2  # two rooms of 800 pixels
    one = np.where(gt > 0, 1, 0)  # one segment over both: precision 0.5, recall 1
    s = score_labels(one, gt)
    assert (s.micro_precision, s.micro_recall, s.segments, s.rooms) == (0.5, 1.0, 1, 2)
    split = gt.copy()
    split[:10, :20] = 3  # 200 of room 1's 800 pixels cut off: precision 1, its recall 600/800
    s = score_labels(split, gt)
    assert s.micro_precision == 1.0 and s.micro_recall == pytest.approx((0.75 + 1.0) / 2)
    assert s.macro_recall == pytest.approx((600 + 800) / 1600)
    tiny = gt.copy()
    tiny[0, 0] = 9  # a segment of 1 pixel (<= 100) is dropped, as the benchmark does
    assert score_labels(tiny, gt).segments == 2


@pytest.mark.parametrize("suffix", ["", "_furnitures"])
def test_freiburg52_rooms_match_the_ground_truth(suffix: str) -> None:
    data = _need("Freiburg52_scan")
    gt = read_ground_truth(data / "Freiburg52_scan_gt_segmentation.png")
    grid = read_plan(data / f"Freiburg52_scan{suffix}.png")
    s = score_labels(segment_rooms(grid).labels, gt)
    assert s.micro_precision >= 0.85 and s.micro_recall >= 0.9, s


def test_a_real_plan_rotated_30_degrees_gives_the_same_rooms() -> None:
    from scipy import ndimage

    data = _need("lab_ipa")
    grid = read_plan(data / "lab_ipa.png")

    def turn(a: np.ndarray) -> np.ndarray:
        out: np.ndarray = ndimage.rotate(np.pad(a, 20).astype(np.uint8), 30, order=0, cval=0)
        return out

    plain = segment_rooms(grid)
    turned = segment_rooms(OccupancyGrid(~(turn(~grid.blocked) > 0), grid.resolution))
    assert len(turned.rooms) == len(plain.rooms) >= 5
    s = score_labels(turned.labels, turn(plain.labels))
    assert s.micro_precision > 0.95 and s.micro_recall > 0.95
