"""Scoring a room segmentation the way the room-segmentation benchmark does.

R. Bormann et al., "Room Segmentation: Survey, Implementation, and Analysis"
(ICRA 2016) publish floor plans (0.05 m a pixel; 0 occupied, 255 free) with
ground truth: the free space with black lines drawn across every doorway,
each connected white region one room. Their measure, as here:

* rooms and segments of 100 pixels or fewer are dropped;
* the overlap matrix counts the pixels each segment shares with each room;
* the *precision* of a segment is its largest overlap with one room over its
  size, the *recall* of a room its largest overlap with one segment over its
  size;
* **micro** is the mean over segments (precision) or rooms (recall); **macro**
  is the summed largest overlaps over the summed sizes.

>>> import numpy as np
>>> gt = np.array([[1, 1, 2, 2]]).repeat(60, axis=0)
>>> score_labels(gt, gt, min_pixels=0).micro_precision
1.0
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scipy import ndimage

from homebot.errors import InputError
from homebot.maps.grid import OccupancyGrid

__all__ = [
    "BENCHMARK_RESOLUTION",
    "Score",
    "score_labels",
    "read_plan",
    "read_ground_truth",
]

#: Metres a pixel of the benchmark's floor plans.
BENCHMARK_RESOLUTION = 0.05

_FREE_ABOVE = 250  # the benchmark's threshold: a pixel brighter than this is free


@dataclass(frozen=True)
class Score:
    """Precision and recall of one segmentation against its ground truth."""

    micro_precision: float
    micro_recall: float
    macro_precision: float
    macro_recall: float
    segments: int
    rooms: int


def _drop_small(labels: np.ndarray, min_pixels: int) -> np.ndarray:
    sizes = np.bincount(labels.ravel())
    keep = sizes > min_pixels
    keep[0] = False
    out: np.ndarray = np.where(keep[labels], labels, 0)
    return out


def _compact(labels: np.ndarray) -> np.ndarray:
    """The labels renumbered 1..n in order (0 stays 0)."""
    present = np.flatnonzero(np.bincount(labels.ravel()))
    present = present[present > 0]
    lut = np.zeros(int(labels.max()) + 1, dtype=np.int64)
    lut[present] = np.arange(1, present.size + 1)
    out: np.ndarray = lut[labels]
    return out


def score_labels(segments: np.ndarray, rooms: np.ndarray, *, min_pixels: int = 100) -> Score:
    """Score a label image of ``segments`` against a label image of true ``rooms``.

    Both are non-negative integer arrays of one shape; 0 is no segment / no room.
    """
    if segments.shape != rooms.shape:
        raise InputError("score_labels", f"shapes differ: {segments.shape} vs {rooms.shape}")
    seg = _drop_small(np.asarray(segments, dtype=np.int64), min_pixels)
    gt = _drop_small(np.asarray(rooms, dtype=np.int64), min_pixels)
    seg, gt = _compact(seg), _compact(gt)
    n_seg, n_gt = int(seg.max()) + 1, int(gt.max()) + 1
    both = (seg > 0) & (gt > 0)
    overlap = np.bincount(seg[both] * n_gt + gt[both], minlength=n_seg * n_gt).reshape(n_seg, n_gt)
    seg_size = np.bincount(seg.ravel(), minlength=n_seg)[1:].astype(float)
    gt_size = np.bincount(gt.ravel(), minlength=n_gt)[1:].astype(float)
    best_of_seg = overlap[1:, 1:].max(axis=1) if n_gt > 1 else np.zeros(n_seg - 1)
    best_of_room = overlap[1:, 1:].max(axis=0) if n_seg > 1 else np.zeros(n_gt - 1)
    present_seg = seg_size > 0
    present_gt = gt_size > 0

    def mean(a: np.ndarray) -> float:
        return float(a.mean()) if a.size else 0.0

    return Score(
        micro_precision=mean(best_of_seg[present_seg] / seg_size[present_seg]),
        micro_recall=mean(best_of_room[present_gt] / gt_size[present_gt]),
        macro_precision=float(best_of_seg.sum() / max(seg_size.sum(), 1.0)),
        macro_recall=float(best_of_room.sum() / max(gt_size.sum(), 1.0)),
        segments=int(present_seg.sum()),
        rooms=int(present_gt.sum()),
    )


def _grey(path: Path) -> np.ndarray:
    from PIL import Image, UnidentifiedImageError

    try:
        with Image.open(path) as im:
            if im.mode in ("LA", "RGBA", "PA"):
                rgba = np.asarray(im.convert("RGBA"), dtype=np.float64)
                grey = rgba[..., :3].mean(axis=2)
                # transparent pixels are background: occupied
                out: np.ndarray = np.where(rgba[..., 3] > 0, grey, 0.0)
                return out
            rgb: np.ndarray = np.asarray(im.convert("RGB"), dtype=np.float64).mean(axis=2)
            return rgb
    except FileNotFoundError:
        raise InputError(str(path), "image not found") from None
    except (UnidentifiedImageError, OSError) as exc:
        raise InputError(str(path), f"cannot decode image: {exc}") from None


def read_plan(path: str | Path, resolution: float = BENCHMARK_RESOLUTION) -> OccupancyGrid:
    """A benchmark floor plan as a grid: pixels brighter than 250 free, the rest occupied.

    Row 0 of the grid is the image's bottom row (origin at the lower-left corner).
    """
    grey = _grey(Path(path))
    return OccupancyGrid(grey[::-1] <= _FREE_ABOVE, resolution, (0.0, 0.0, 0.0))


def read_ground_truth(path: str | Path) -> np.ndarray:
    """The true rooms of a ``*_gt_segmentation.png``: a label image, rows as :func:`read_plan`.

    Each 4-connected region of pixels brighter than 250 is one room.
    """
    grey = _grey(Path(path))[::-1]
    labels, _ = ndimage.label(grey > _FREE_ABOVE)
    out: np.ndarray = labels
    return out
