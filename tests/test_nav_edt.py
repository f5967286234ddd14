"""The compiled distance transform equals SciPy's, bit for bit."""

from __future__ import annotations

import numpy as np
import pytest
from scipy import ndimage

from homebot.maps.grid import rasterise
from homebot.nav.edt import distance_transform
from homebot.world.io import load_world


def test_random_masks_match_scipy_exactly() -> None:
    rng = np.random.default_rng(7)
    for _ in range(200):
        rows, cols = (int(v) for v in rng.integers(1, 70, 2))
        mask = rng.random((rows, cols)) < rng.uniform(0.3, 0.999)
        if mask.all():
            mask[rows // 2, cols // 2] = False
        got = distance_transform(mask)
        assert got.dtype == np.float64
        assert np.array_equal(got, ndimage.distance_transform_edt(mask))


def test_map_of_kejia_home_matches_scipy_exactly() -> None:
    grid = rasterise(load_world("kejia_home"), 0.05)
    for mask in (~np.asarray(grid.blocked), ~np.pad(grid.occupied, 1, constant_values=True)):
        assert np.array_equal(distance_transform(mask), ndimage.distance_transform_edt(mask))


@pytest.mark.parametrize("shape", [(1, 1), (1, 9), (9, 1), (4, 6)])
def test_edge_cases(shape: tuple[int, int]) -> None:
    # no zero cell at all falls back to SciPy; a single zero cell, thin strips
    full = np.ones(shape, dtype=bool)
    assert np.array_equal(distance_transform(full), ndimage.distance_transform_edt(full))
    one = full.copy()
    one[-1, 0] = False
    assert np.array_equal(distance_transform(one), ndimage.distance_transform_edt(one))
    assert distance_transform(one)[-1, 0] == 0.0
    if shape == (4, 6):
        assert distance_transform(one)[0, 5] == pytest.approx(np.hypot(3, 5))


def test_remembered_transforms_are_equal_and_private_copies() -> None:
    rng = np.random.default_rng(5)
    mask = rng.random((40, 60)) > 0.1
    first = distance_transform(mask)
    again = distance_transform(mask.copy())
    np.testing.assert_array_equal(first, again)
    again[:] = -1.0  # the caller's copy: the remembered one is untouched
    np.testing.assert_array_equal(distance_transform(mask), first)
    other = mask.copy()
    other[20, 30] = False
    assert distance_transform(other)[20, 30] == 0.0
