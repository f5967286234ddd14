"""Laser: compiled grid traversal against an exact grid traversal, people, noise, laziness."""

from __future__ import annotations

import math

import numpy as np
import pytest

from homebot.maps.grid import OccupancyGrid, rasterise
from homebot.robot.spec import LaserSpec
from homebot.sim.laser import Laser, mount_pose
from homebot.world.io import load_world
from homebot.world.model import Pose

SPEC = LaserSpec()


def exact_ranges(grid: OccupancyGrid, x: float, y: float, angles: np.ndarray) -> np.ndarray:
    """Amanatides–Woo traversal, one beam at a time: the distance to the first occupied cell."""
    res = grid.resolution
    ox, oy, _ = grid.origin
    out = []
    for a in angles:
        dx, dy = math.cos(a), math.sin(a)
        gx, gy = (x - ox) / res, (y - oy) / res
        c, r = math.floor(gx), math.floor(gy)
        sx, sy = (1 if dx > 0 else -1), (1 if dy > 0 else -1)
        tdx = abs(1 / dx) if dx else math.inf
        tdy = abs(1 / dy) if dy else math.inf
        tmx = ((c + (sx > 0)) - gx) / dx if dx else math.inf
        tmy = ((r + (sy > 0)) - gy) / dy if dy else math.inf
        t = 0.0
        while True:
            if not grid.in_bounds(r, c):
                t = math.inf
                break
            if grid.occupied[r, c]:
                break
            if tmx < tmy:
                t, tmx, c = tmx, tmx + tdx, c + sx
            else:
                t, tmy, r = tmy, tmy + tdy, r + sy
        out.append(min(t * res, SPEC.range_max))
    return np.clip(np.array(out), SPEC.range_min, SPEC.range_max)


@pytest.fixture(scope="module")
def home_grid() -> OccupancyGrid:
    return rasterise(load_world("kejia_home"))


POSES = [Pose(2.5, 3.6, 0.0), Pose(0.75, 0.0, 1.57), Pose(-3.0, 1.0, 0.3), Pose(-7.0, 2.0, -1.0)]


@pytest.mark.parametrize("pose", POSES)
def test_ranges_match_exact_traversal(home_grid: OccupancyGrid, pose: Pose) -> None:
    laser = Laser(SPEC, home_grid)
    lp = mount_pose(pose, SPEC)
    got = laser.cast_from(lp.x, lp.y, lp.yaw)
    want = exact_ranges(home_grid, lp.x, lp.y, laser.angles + lp.yaw)
    err = np.abs(got - want)
    # exact traversal: every beam ends on the face of the cell the reference finds
    assert err.max() < 1e-9, np.sort(err)[-5:]
    assert got.shape == (683,)


def test_beams_hit_walls_at_known_distances() -> None:
    occ = np.zeros((40, 40), bool)
    occ[:, 30:] = True  # a wall: x >= 1.5 m
    g = OccupancyGrid(occ, 0.05)
    laser = Laser(SPEC, g)
    r = laser.cast_from(0.5, 1.0, 0.0)
    mid = SPEC.beams // 2
    assert r[mid] == pytest.approx(1.0, abs=1e-9)  # straight ahead
    # 30° off: 1.0 / cos(30°) (the beam meets the wall inside the map)
    k = int(round(math.radians(30) / SPEC.angle_increment))
    assert r[mid + k] == pytest.approx(1.0 / math.cos(laser.angles[mid + k]), abs=1e-6)
    # beams leaving the map (80° up: y > 2 m before x reaches 1.5 m) see nothing
    k80 = int(round(math.radians(80) / SPEC.angle_increment))
    assert r[mid + k80] == SPEC.range_max


def test_off_map_and_inside_wall() -> None:
    occ = np.zeros((20, 20), bool)
    occ[5, 5] = True
    g = OccupancyGrid(occ, 0.1)
    laser = Laser(SPEC, g)
    assert (laser.cast_from(0.55, 0.55, 0.0) == SPEC.range_min).all()
    assert (laser.cast_from(-5.0, -5.0, 0.0) == SPEC.range_min).all()
    # an empty map: every beam reads range_max
    free = Laser(SPEC, OccupancyGrid(np.zeros((20, 20), bool), 0.1))
    assert (free.cast_from(1.0, 1.0, 0.0) == SPEC.range_max).all()


def test_people_are_circles(home_grid: OccupancyGrid) -> None:
    laser = Laser(SPEC, home_grid)
    lp = Pose(3.0, 1.5, 0.0)
    person = np.array([[4.3, 1.5, 0.25]])
    r = laser.cast_from(lp.x, lp.y, lp.yaw, person)
    mid = SPEC.beams // 2
    assert r[mid] == pytest.approx(4.3 - 0.25 - 3.0, abs=1e-9)
    without = laser.cast_from(lp.x, lp.y, lp.yaw)
    assert without[mid] > 2.0
    # only the beams towards the person change
    changed = np.nonzero(np.abs(r - without) > 1e-9)[0]
    half_angle = math.asin(0.25 / 1.3)
    assert np.all(np.abs(laser.angles[changed]) <= half_angle + SPEC.angle_increment)


def test_noise_is_lazy_seeded_and_bounded(home_grid: OccupancyGrid) -> None:
    laser = Laser(SPEC, home_grid)
    rng = np.random.default_rng(7)
    before = rng.bit_generator.state["state"]["state"]
    scan = laser.scan(Pose(2.5, 3.6, 0.0), 1.5, rng)
    assert rng.bit_generator.state["state"]["state"] == before  # nothing drawn yet
    noisy = scan.ranges
    assert rng.bit_generator.state["state"]["state"] != before
    assert scan.ranges is noisy  # drawn once
    hit = scan.true_ranges < SPEC.range_max
    diff = (noisy - scan.true_ranges)[hit]
    assert 0.005 < float(np.std(diff)) < 0.02
    assert (noisy >= SPEC.range_min).all() and (noisy <= SPEC.range_max).all()
    again = laser.scan(Pose(2.5, 3.6, 0.0), 1.5, np.random.default_rng(7)).ranges
    assert np.array_equal(again, noisy)
    assert scan.t == 1.5 and scan.pose == mount_pose(Pose(2.5, 3.6, 0.0), SPEC)
    assert scan.hits().shape[1] == 2
    assert len(scan.to_dict()["ranges"]) == 683  # type: ignore[arg-type]


def test_set_grid_sees_a_closed_door() -> None:
    from homebot.world.model import DoorState

    w = load_world("kejia_home")
    laser = Laser(SPEC, rasterise(w))
    door = w.door("study_corridor1")
    cx, cy = door.rect.center
    lp = Pose(cx + 1.0, cy, math.pi)  # in the study, looking west through the door
    open_r = laser.cast_from(lp.x, lp.y, lp.yaw)[SPEC.beams // 2]
    laser.set_grid(rasterise(w.with_door_state("study_corridor1", DoorState.CLOSED)))
    closed_r = laser.cast_from(lp.x, lp.y, lp.yaw)[SPEC.beams // 2]
    leaf_face = door.rect.x2  # the leaf fills the door rect (thicker than the wall here)
    assert open_r > 1.5 and closed_r == pytest.approx(lp.x - leaf_face, abs=0.05)


def test_trace_scan_is_the_full_scans_trace_record(home_grid: OccupancyGrid) -> None:
    laser = Laser(LaserSpec(), home_grid)
    people = np.array([[0.5, 0.3, 0.25], [-3.0, 1.0, 0.25]])
    for pose in (Pose(0.0, 0.0, 0.3), Pose(-2.5, 0.5, 2.0), Pose(3.0, 2.0, -1.0)):
        for every in (1, 3, 7):
            full = laser.scan(pose, 12.3, None, people).to_trace(every)
            assert laser.trace_scan(pose, 12.3, people, every) == full
