"""The robot's body in 2D: pose, drive, laser, navigation, on a fixed-step sim clock.

A :class:`KinematicBody` holds two grids: the **truth** (the world as it is,
closed doors drawn shut; the laser and collision checks use it) and the
robot's **map** (the world with every door open, as a map editor makes it;
the costmap and planners use it). People are circles that the laser sees and
the footprint can hit; they are not in either grid.

``go_to`` runs move_base's loop on the sim clock: Dijkstra once per goal (and
on re-plan), then DWA at the control rate, the laser read at that rate (the
scan is only ray-cast when something the map does not explain could be in
range: a person, a door whose truth differs from the map, or a mark to clear
— otherwise the scan would add nothing and is skipped), accelerations
limited, footprint checked every tick (a collision stops the robot and is
reported), recovery by re-planning and a bounded blocked time.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import replace

import numpy as np

from homebot.body.clock import SimClock
from homebot.body.result import NavResult
from homebot.body.sight import clear_line
from homebot.errors import InputError
from homebot.maps.grid import OccupancyGrid, door_opening, rasterise
from homebot.nav.config import NavConfig
from homebot.nav.costmap import Costmap
from homebot.nav.drive import DriveLoop
from homebot.nav.dwa import DWA
from homebot.nav.footprint import Footprint
from homebot.nav.marks_kernel import beam_select_kernel
from homebot.nav.planner import GlobalPlanner
from homebot.nav.raycast import leaf_cover
from homebot.nav.standoff import door_passage, door_points, furniture_standoff, person_standoff
from homebot.outcome import Status
from homebot.robot.spec import DEFAULT_SPEC, KejiaSpec
from homebot.sim.laser import Laser, LaserScan, mount_pose
from homebot.world.model import Door, DoorState, Pose, World

__all__ = ["KinematicBody", "NavConfig", "PERSON_RADIUS", "door_passage"]

PERSON_RADIUS = 0.25
"""Radius of the circle a person occupies."""

_NO_BEAMS = np.zeros(0, dtype=np.intp)


class KinematicBody:
    """The simulated robot base in a world: grids, pose, clock, rng, people.

    Args:
        world: the world's truth (door states, people); its ``robot_pose`` is the start.
        rng: the seeded generator for sensor noise.
        spec: the robot.
        resolution: grid resolution (m).
        map_grid: the robot's map; default: ``world`` rasterised with every door open.
        clock: the sim clock; default: a new one stepping at ``config.control_rate``.
        config: navigation behaviour.
    """

    def __init__(
        self,
        world: World,
        rng: np.random.Generator,
        *,
        spec: KejiaSpec = DEFAULT_SPEC,
        resolution: float = 0.05,
        map_grid: OccupancyGrid | None = None,
        clock: SimClock | None = None,
        config: NavConfig | None = None,
    ) -> None:
        self.spec = spec
        self.config = config or NavConfig()
        self.rng = rng
        self.resolution = resolution
        self.clock = clock or SimClock(1.0 / self.config.control_rate)
        self.world = world
        self.truth_grid = rasterise(world, resolution)
        if map_grid is None:
            opened = replace(
                world, doors=tuple(replace(d, state=DoorState.OPEN) for d in world.doors)
            )
            map_grid = rasterise(opened, resolution)
        self.map_grid = map_grid
        self.costmap = Costmap(map_grid, spec.base)
        self.planner = GlobalPlanner(self.costmap)
        self.dwa = DWA(spec.base, self.costmap, self.config.dwa)
        self.laser = Laser(spec.laser, self.truth_grid)
        self.footprint = Footprint(spec.base, resolution / 2.0)
        self.pose = world.robot_pose
        self.v = 0.0
        self.w = 0.0
        self.odometer = 0.0
        self.people: dict[str, tuple[float, float, float]] = {
            p.name: (p.pose.x, p.pose.y, PERSON_RADIUS) for p in world.people
        }
        self._circles_of: dict[str, tuple[float, float, float]] | None = None
        self._circles = np.zeros((0, 3))
        self._leaves_of: tuple[Door, ...] | None = None
        self._leaves = (np.zeros((0, 2)), np.zeros((0, 4)), np.zeros(0, dtype=bool), np.zeros(0))
        self.last_scan: LaserScan | None = None
        self.doors_seen: dict[str, DoorState] = {}
        self._events: list[tuple[float, int, Callable[[KinematicBody], None]]] = []
        self._event_seq = 0
        self._diff_pts = np.zeros((0, 2))
        self._cover = np.zeros(spec.laser.beams, dtype=np.bool_)
        self._picked = np.zeros(spec.laser.beams, dtype=np.intp)
        self.kernel_buffers: object | None = None
        """The compiled control loop's arrays (a ``drive_compiled.KernelBuffers``)."""
        self._update_diff()

    # ---- the world changing ---------------------------------------------------
    @property
    def t(self) -> float:
        """Simulated time."""
        return self.clock.t

    def set_door(self, name: str, state: DoorState) -> None:
        """Open or close a door in the truth (the robot's map does not change)."""
        self.world = self.world.with_door_state(name, state)
        self.truth_grid = rasterise(self.world, self.resolution)
        self.laser.set_grid(self.truth_grid)
        self._update_diff()

    def set_person(self, name: str, x: float, y: float, radius: float = PERSON_RADIUS) -> None:
        """Put a person (new or known) at ``(x, y)``."""
        self.people[name] = (x, y, radius)

    def remove_person(self, name: str) -> None:
        """Take a person out of the scene."""
        self.people.pop(name, None)

    def schedule(self, t: float, action: Callable[[KinematicBody], None]) -> None:
        """Run ``action(body)`` once when the sim clock reaches ``t`` (during a motion)."""
        self._events.append((t, self._event_seq, action))
        self._event_seq += 1
        self._events.sort(key=lambda e: (e[0], e[1]))

    def run_due_events(self) -> None:
        """Run the scheduled actions whose time has come (after a timed, non-driving step)."""
        self._run_events()

    def _run_events(self) -> None:
        while self._events and self._events[0][0] <= self.clock.t + 1e-9:
            _, _, action = self._events.pop(0)
            action(self)

    def _update_diff(self) -> None:
        diff = self.truth_grid.blocked != self.map_grid.blocked
        r, c = np.nonzero(diff)
        g = self.map_grid
        self._diff_pts = np.column_stack(
            (g.origin[0] + (c + 0.5) * g.resolution, g.origin[1] + (r + 0.5) * g.resolution)
        )

    def people_circles(self) -> np.ndarray:
        """The people as circles ``(n, 3)`` of ``(x, y, radius)``, sorted by name (read-only).

        Rebuilt only when :attr:`people` changed (it is read several times a tick).
        """
        if self.people != self._circles_of:
            self._circles_of = dict(self.people)
            rows = [self.people[k] for k in sorted(self.people)]
            circles = np.array(rows, dtype=np.float64).reshape(-1, 3)
            circles.flags.writeable = False
            self._circles = circles
        return self._circles

    # ---- sensing ------------------------------------------------------------------
    def scan(self) -> LaserScan:
        """Cast a laser scan now (from the truth grid and the people)."""
        s = self.laser.scan(self.pose, self.clock.t, self.rng, self.people_circles())
        self.last_scan = s
        return s

    def _beams_that_matter(self, lp: Pose) -> np.ndarray:
        """Indices of the beams that could add or clear a mark from laser pose ``lp``.

        Every other beam ends on the static map within range or beyond
        ``obstacle_range``, so it can neither add nor clear a mark: casting it would
        change nothing the navigation reads. Those that matter point at a person, at a
        cell where the truth differs from the map (a closed door), or at a mark
        (compiled: :func:`homebot.nav.marks_kernel.beam_select_kernel`).
        """
        circles = self.people_circles()
        marks = self.costmap.mark_points
        if not (circles.shape[0] or self._diff_pts.shape[0] or marks.shape[0]):
            return _NO_BEAMS
        sp = self.spec.laser
        k = beam_select_kernel(
            lp.x,
            lp.y,
            lp.yaw,
            circles,
            self._diff_pts,
            marks,
            self.resolution,
            self.costmap.obstacle_range + 0.5,
            sp.angle_min,
            sp.angle_increment,
            self._cover,
            self._picked,
        )
        if k == 0:
            return _NO_BEAMS
        return self._picked[:k].copy()

    def _sense(self) -> list[str]:
        """Read the laser for navigation; return the doors newly seen closed.

        Only the beams that could matter (:meth:`_beams_that_matter`) are cast, up to
        ``obstacle_range``; noise is drawn for them from the body's generator.
        """
        sp = self.spec.laser
        lp = mount_pose(self.pose, sp)
        beams = self._beams_that_matter(lp)
        if beams.shape[0] == 0:
            return []
        sub = self.laser.cast_from(
            lp.x,
            lp.y,
            lp.yaw,
            self.people_circles(),
            beams=beams,
            max_range=self.costmap.obstacle_range + 0.5,
        )
        if sp.noise_sigma > 0:
            hit = sub < sp.range_max
            noisy = sub + self.rng.standard_normal(sub.shape[0]) * sp.noise_sigma
            # np.minimum/np.maximum: np.clip's wrapper costs more than the work here
            clipped = np.minimum(np.maximum(noisy, sp.range_min), sp.range_max)
            sub = np.where(hit, clipped, sp.range_max)
        full = np.full(sp.beams, np.nan)
        full[beams] = sub
        self.costmap.update_beams(lp.x, lp.y, lp.yaw, full, sp)
        if self.costmap.unexplained.shape[0] == 0:
            return []
        return self._check_doors(self.costmap.unexplained, lp)

    def _door_leaves(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Per door: centre ``(n, 2)``, padded leaf ``(n, 4)``, runs-along-x, width.

        Door geometry never changes (only states do), so this is computed once per
        tuple of doors.
        """
        doors = self.world.doors
        if self._leaves_of is not doors:
            thick = max(0.1, self.resolution)
            pad = 2.0 * self.resolution  # hits lie on the leaf's face, give or take noise
            rows = []
            for door in doors:
                o = door_opening(door, thick, margin=0.0)
                rows.append((o.x1 - pad, o.y1 - pad, o.x2 + pad, o.y2 + pad))
            self._leaves = (
                np.array([d.rect.center for d in doors], dtype=np.float64).reshape(-1, 2),
                np.array(rows, dtype=np.float64).reshape(-1, 4),
                np.array([d.rect.width >= d.rect.depth for d in doors], dtype=bool),
                np.array([max(d.rect.width, d.rect.depth) for d in doors], dtype=np.float64),
            )
            self._leaves_of = doors
        return self._leaves

    def _check_doors(self, hits: np.ndarray, lp: Pose) -> list[str]:
        """Doors whose opening the unexplained ``hits`` cover (seen closed); blocks them.

        A door counts when at least 3 hits lie on its (padded) leaf and they spread
        over ``door_cover`` of its width; doors out of range or already seen closed
        are skipped. All doors are tested at once.
        """
        centres, leaves, along_x, widths = self._door_leaves()
        if centres.shape[0] == 0:
            return []
        near = np.hypot(centres[:, 0] - lp.x, centres[:, 1] - lp.y) <= (
            self.costmap.obstacle_range + 0.6
        )
        if not near.any():
            return []
        usable = near & np.array(
            [self.doors_seen.get(d.name) is not DoorState.CLOSED for d in self.world.doors]
        )
        if not usable.any():
            return []
        spread = np.empty(centres.shape[0])
        leaf_cover(np.ascontiguousarray(hits, dtype=np.float64), leaves, along_x, usable, spread)
        return self.close_doors(np.flatnonzero(spread >= self.config.door_cover * widths))

    def close_doors(self, indices: np.ndarray) -> list[str]:
        """Record the doors at ``indices`` of ``world.doors`` as seen closed; their names.

        Each is remembered in :attr:`doors_seen` and its leaf blocked in the costmap
        (both the Python and the compiled control loop land here).
        """
        closed: list[str] = []
        thick = max(0.1, self.resolution)
        for k in indices:
            door = self.world.doors[int(k)]
            self.doors_seen[door.name] = DoorState.CLOSED
            self.costmap.block(door_opening(door, thick, margin=0.0))
            closed.append(door.name)
        return closed

    def door_opened(self, name: str) -> None:
        """The robot opened door ``name``: its leaf leaves the costmap, it is seen open."""
        door = self.world.door(name)
        if self.doors_seen.get(name) is DoorState.CLOSED:
            self.costmap.unblock(door_opening(door, max(0.1, self.resolution), margin=0.0))
        self.doors_seen[name] = DoorState.OPEN

    # ---- navigation -------------------------------------------------------------
    def standoff(self, name: str) -> Pose:
        """Where to stand for location or person ``name`` (raises for an unknown name).

        Raises:
            UnknownNameError: ``name`` is neither a location nor a person.
            InputError: no free standoff exists around it.
        """
        if name in self.people:
            x, y, r = self.people[name]
            try:
                yaw = self.world.person(name).pose.yaw
            except InputError:
                yaw = math.atan2(self.pose.y - y, self.pose.x - x)
            room = self.world.room_at(x, y)
            pose = person_standoff(
                self.costmap,
                Pose(x, y, yaw),
                radius=r,
                room=self.world.room(room).rect if room else None,
                clear=lambda sx, sy: clear_line(self.world, (sx, sy), (x, y)),
            )
        else:
            pose = furniture_standoff(self.costmap, self.world.location(name))
        if pose is None:
            raise InputError(f"standoff {name!r}", "no free place to stand next to it")
        return pose

    def go_to(
        self,
        goal: Pose,
        *,
        tolerance: float | None = None,
        yaw_tolerance: float | None = None,
        timeout: float | None = None,
        local: float | None = None,
    ) -> NavResult:
        """Drive to ``goal`` with Dijkstra + DWA; never raises for an ordinary failure.

        Args:
            goal: the target pose.
            tolerance: position tolerance (m); default from the config.
            yaw_tolerance: heading tolerance (rad); default from the config.
            timeout: simulated seconds allowed; default ``60 + 4 × path length / v_max``.
            local: plan only within this many metres of the start–goal box (the whole
                map when no path lies inside; see ``GlobalPlanner.navigation_function``);
                default ``config.plan_window``.

        Returns:
            A :class:`NavResult`; ``status`` is success, unreachable, blocked, timeout
            or execution_failed (collision).
        """
        return DriveLoop(self, goal, tolerance, yaw_tolerance, timeout, local).run()

    def move_in(
        self, door: str, from_room: str, to_room: str, *, timeout: float | None = None
    ) -> NavResult:
        """Pass ``door`` from ``from_room`` to ``to_room`` in the paper's two parts.

        First go to a point ``door_pass`` in front of the door's centre on the
        ``from_room`` side, facing it; then drive straight through to ``door_pass``
        beyond. A door seen closed ends it as blocked with the door's name.

        Raises:
            UnknownNameError: unknown door or room.
            InputError: the door does not join the two rooms.
        """
        d = self.world.door(door)
        self.world.room(from_room)
        self.world.room(to_room)
        if set(d.rooms) != {from_room, to_room}:
            raise InputError(
                f"moveIn({to_room},{from_room},{door})",
                f"door {door!r} joins {d.rooms[0]} and {d.rooms[1]}, not {from_room} and {to_room}",
            )
        before, beyond = self._door_points(d, from_room)
        first = self.go_to(before, timeout=timeout)
        if not first.ok:
            return first
        if self.doors_seen.get(door) is DoorState.CLOSED:
            return replace(first, status=Status.BLOCKED, reason=f"door {door} is closed", door=door)
        second = self.go_to(beyond, timeout=timeout, yaw_tolerance=math.pi)
        merged = NavResult(
            second.status,
            second.reason,
            first.trajectory + second.trajectory[1:],
            first.distance + second.distance,
            first.duration + second.duration,
            second.door,
            first.doors + second.doors,
            first.replans + second.replans,
        )
        if merged.ok and self.world.room_at(self.pose.x, self.pose.y) != to_room:
            return replace(
                merged, status=Status.EXECUTION_FAILED, reason=f"not in {to_room} after {door}"
            )
        if merged.ok:  # driving through it is an observation that it is open
            self.doors_seen[door] = DoorState.OPEN
            merged = replace(merged, doors=merged.doors + ((self.t, door, DoorState.OPEN),))
        return merged

    def _door_points(self, door: Door, from_room: str) -> tuple[Pose, Pose]:
        """The two ``move_in`` poses (:func:`homebot.nav.standoff.door_points`): ``door_pass``
        before and beyond the door, moved where furniture or a person stands there."""
        from_rect = self.world.room(from_room).rect
        to_rect = self.world.room(door.other(from_room)).rect
        return door_points(
            self.costmap,
            door,
            from_rect,
            to_rect,
            self.config.door_pass,
            self.people_circles(),
        )

    def snapshot(self) -> dict[str, object]:
        """A JSON-able picture: time, pose, speeds, people, doors seen."""
        return {
            "t": round(self.t, 4),
            "pose": [round(self.pose.x, 4), round(self.pose.y, 4), round(self.pose.yaw, 4)],
            "v": round(self.v, 4),
            "w": round(self.w, 4),
            "odometer": round(self.odometer, 4),
            "people": {k: [round(v, 4) for v in p] for k, p in sorted(self.people.items())},
            "doors_seen": {k: str(v) for k, v in sorted(self.doors_seen.items())},
        }
