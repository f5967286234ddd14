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
from dataclasses import dataclass, replace

import numpy as np

from homebot.errors import InputError
from homebot.maps.grid import OccupancyGrid, door_opening, rasterise
from homebot.nav.costmap import Costmap
from homebot.nav.dwa import DWA, DWAConfig
from homebot.nav.footprint import Footprint
from homebot.nav.planner import CostToGo, GlobalPlanner, PlannedPath
from homebot.nav.result import NavResult
from homebot.nav.standoff import furniture_standoff, person_standoff
from homebot.outcome import Status
from homebot.robot.spec import DEFAULT_SPEC, KejiaSpec
from homebot.sim.clock import SimClock
from homebot.sim.diffdrive import integrate, limit_command, normalize_angle
from homebot.sim.laser import Laser, LaserScan, mount_pose
from homebot.world.model import Door, DoorState, Pose, Rect, World

__all__ = ["KinematicBody", "NavConfig", "PERSON_RADIUS"]

PERSON_RADIUS = 0.25
"""Radius of the circle a person occupies."""

_ROTATE_FIRST = 0.9
"""Heading error (rad) to the carrot beyond which the robot turns on the spot first."""

_PRECISE_AFTER = 1.5
"""Seconds without progress after which the robot tracks the path slowly and closely."""

_TIGHT = 0.5
"""Clearance (m) below which the robot tracks the path slowly and closely."""


@dataclass(frozen=True)
class NavConfig:
    """Navigation behaviour.

    Attributes:
        control_rate: controller ticks per second (the sim step).
        tolerance: default position tolerance of a goal (m).
        yaw_tolerance: default heading tolerance (rad).
        blocked_time: seconds without an admissible command (after re-plans) before
            giving up as blocked.
        replan_after: seconds without an admissible command before re-planning.
        door_cover: fraction of a door's width the laser must see covered to call it closed.
        door_pass: distance (m) before/behind a door's centre for ``move_in``.
        dwa: local planner tuning.
    """

    control_rate: float = 10.0
    tolerance: float = 0.1
    yaw_tolerance: float = 0.1
    blocked_time: float = 8.0
    replan_after: float = 1.0
    door_cover: float = 0.6
    door_pass: float = 0.7
    dwa: DWAConfig = DWAConfig()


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
        self.last_scan: LaserScan | None = None
        self.doors_seen: dict[str, DoorState] = {}
        self._events: list[tuple[float, int, Callable[[KinematicBody], None]]] = []
        self._event_seq = 0
        self._diff_pts = np.zeros((0, 2))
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
        """The people as circles ``(n, 3)`` of ``(x, y, radius)``."""
        if not self.people:
            return np.zeros((0, 3))
        return np.array([self.people[k] for k in sorted(self.people)], dtype=np.float64)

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
        cell where the truth differs from the map (a closed door), or at a mark.
        """
        sp = self.spec.laser
        n = sp.beams
        reach = self.costmap.obstacle_range + 0.5
        los: list[np.ndarray] = []
        his: list[np.ndarray] = []
        circles = self.people_circles()
        for pts, radius in (
            (circles[:, :2], circles[:, 2]),
            (self._diff_pts, None),
            (self.costmap.mark_points, None),
        ):
            if pts.shape[0] == 0:
                continue
            dx, dy = pts[:, 0] - lp.x, pts[:, 1] - lp.y
            d = np.hypot(dx, dy)
            r = np.full(d.shape, self.resolution) if radius is None else radius
            near = d < reach + r
            if not near.any():
                continue
            d, r = d[near], r[near]
            half = np.where(d > r, np.arcsin(np.minimum(r / np.maximum(d, 1e-9), 1.0)), math.pi)
            bearing = (np.arctan2(dy[near], dx[near]) - lp.yaw + math.pi) % (2 * math.pi) - math.pi
            lo = np.floor((bearing - half - sp.angle_min) / sp.angle_increment) - 1
            hi = np.ceil((bearing + half - sp.angle_min) / sp.angle_increment) + 1
            lo = np.clip(lo, 0, n).astype(np.intp)
            hi = np.clip(hi, -1, n - 1).astype(np.intp)
            ok = lo <= hi
            los.append(lo[ok])
            his.append(hi[ok])
        if not los:
            return np.zeros(0, dtype=np.intp)
        lo_all, hi_all = np.concatenate(los), np.concatenate(his)
        if lo_all.shape[0] == 0:
            return np.zeros(0, dtype=np.intp)
        cover = np.bincount(lo_all, minlength=n + 1) - np.bincount(hi_all + 1, minlength=n + 1)
        return np.flatnonzero(np.cumsum(cover[:n]) > 0)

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
            sub = np.where(hit, np.clip(noisy, sp.range_min, sp.range_max), sp.range_max)
        full = np.full(sp.beams, np.nan)
        full[beams] = sub
        self.costmap.update_beams(lp.x, lp.y, lp.yaw, full, sp)
        if self.costmap.unexplained.shape[0] == 0:
            return []
        return self._check_doors(self.costmap.unexplained, lp)

    def _check_doors(self, hits: np.ndarray, lp: Pose) -> list[str]:
        """Doors whose opening the unexplained ``hits`` cover (seen closed); blocks them."""
        closed: list[str] = []
        thick = max(0.1, self.resolution)
        for door in self.world.doors:
            if self.doors_seen.get(door.name) is DoorState.CLOSED:
                continue
            cx, cy = door.rect.center
            if math.hypot(cx - lp.x, cy - lp.y) > self.costmap.obstacle_range + 0.6:
                continue
            o = door_opening(door, thick, margin=0.0)
            pad = 2.0 * self.resolution  # hits lie on the leaf's face, give or take noise
            leaf = Rect(o.x1 - pad, o.y1 - pad, o.x2 + pad, o.y2 + pad)
            inside = (
                (hits[:, 0] >= leaf.x1)
                & (hits[:, 0] <= leaf.x2)
                & (hits[:, 1] >= leaf.y1)
                & (hits[:, 1] <= leaf.y2)
            )
            if inside.sum() < 3:
                continue
            along = hits[inside, 0] if door.rect.width >= door.rect.depth else hits[inside, 1]
            width = max(door.rect.width, door.rect.depth)
            if float(along.max() - along.min()) >= self.config.door_cover * width:
                self.doors_seen[door.name] = DoorState.CLOSED
                self.costmap.block(door_opening(door, thick, margin=0.0))
                closed.append(door.name)
        return closed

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
            pose = person_standoff(self.costmap, Pose(x, y, yaw), radius=r)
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
    ) -> NavResult:
        """Drive to ``goal`` with Dijkstra + DWA; never raises for an ordinary failure.

        Args:
            goal: the target pose.
            tolerance: position tolerance (m); default from the config.
            yaw_tolerance: heading tolerance (rad); default from the config.
            timeout: simulated seconds allowed; default ``60 + 4 × path length / v_max``.

        Returns:
            A :class:`NavResult`; ``status`` is success, unreachable, blocked, timeout
            or execution_failed (collision).
        """
        return _Drive(self, goal, tolerance, yaw_tolerance, timeout).run()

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
        """The two ``move_in`` poses: ``door_pass`` before and beyond the door, closer
        in where furniture stands too near the door for the full distance."""
        rect = self.world.room(from_room).rect
        picks: list[Pose] = []
        for side in (0, 1):
            dist = self.config.door_pass
            while True:
                pose = door_passage(door, rect, dist)[side]
                if not self.costmap.is_lethal(pose.x, pose.y) or dist <= 0.3:
                    break
                dist -= 0.05
            picks.append(pose)
        return picks[0], picks[1]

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


def door_passage(door: Door, from_rect: Rect, distance: float) -> tuple[Pose, Pose]:
    """The poses ``distance`` before and beyond a door's centre, facing through it."""
    cx, cy = door.rect.center
    if door.rect.width >= door.rect.depth:  # wall along x: pass along y
        ny = 1.0 if from_rect.center[1] < cy else -1.0
        nx = 0.0
    else:
        nx = 1.0 if from_rect.center[0] < cx else -1.0
        ny = 0.0
    yaw = math.atan2(ny, nx)
    return (
        Pose(cx - nx * distance, cy - ny * distance, yaw),
        Pose(cx + nx * distance, cy + ny * distance, yaw),
    )


class _Drive:
    """One ``go_to``: the control loop and its bookkeeping."""

    def __init__(
        self,
        body: KinematicBody,
        goal: Pose,
        tolerance: float | None,
        yaw_tolerance: float | None,
        timeout: float | None,
    ) -> None:
        cfg = body.config
        self.b = body
        self.goal = goal
        self.tol = cfg.tolerance if tolerance is None else tolerance
        self.yaw_tol = cfg.yaw_tolerance if yaw_tolerance is None else yaw_tolerance
        self.timeout = timeout
        self.t0 = body.t
        self.odo0 = body.odometer
        self.traj: list[tuple[float, float, float, float]] = [self._sample()]
        self.doors: list[tuple[float, str, DoorState]] = []
        self.replans = 0
        self.path: PlannedPath | None = None
        self.ctg: CostToGo | None = None
        self.idx = 0

    def _sample(self) -> tuple[float, float, float, float]:
        p = self.b.pose
        return (self.b.t, p.x, p.y, p.yaw)

    def _end(self, status: Status, reason: str = "", door: str = "") -> NavResult:
        b = self.b
        b.v = b.w = 0.0  # at rest at the end (a success ends slow enough to stop in a tick)
        return NavResult(
            status,
            reason,
            tuple(self.traj),
            b.odometer - self.odo0,
            b.t - self.t0,
            door,
            tuple(self.doors),
            self.replans,
        )

    def _plan(self) -> PlannedPath | None:
        b = self.b
        found = b.planner.navigation_function((b.pose.x, b.pose.y), (self.goal.x, self.goal.y))
        self.idx = 0
        if found is None:
            self.path = self.ctg = None
            return None
        self.path, self.ctg = found
        return self.path

    def _blocked_reason(self) -> tuple[str, str]:
        closed = [name for _, name, st in self.doors if st is DoorState.CLOSED]
        if not closed:
            closed = [n for n, st in self.b.doors_seen.items() if st is DoorState.CLOSED]
        if not closed:
            # the way is shut by laser marks: a door whose opening they fill is closed
            # (seen only in part, from afar, but enough to block the way)
            marks = self.b.costmap.mark_points
            for door in self.b.world.doors:
                o = door_opening(door, max(0.1, self.b.resolution), margin=0.0)
                pad = 2.0 * self.b.resolution
                inside = (
                    (marks[:, 0] >= o.x1 - pad)
                    & (marks[:, 0] <= o.x2 + pad)
                    & (marks[:, 1] >= o.y1 - pad)
                    & (marks[:, 1] <= o.y2 + pad)
                )
                if int(inside.sum()) >= 3:
                    self.b.doors_seen[door.name] = DoorState.CLOSED
                    self.doors.append((self.b.t, door.name, DoorState.CLOSED))
                    closed.append(door.name)
        if closed:
            return (f"no path: door {closed[-1]} is closed", closed[-1])
        return ("no path around the obstacles the laser sees", "")

    def run(self) -> NavResult:
        b = self.b
        goal = self.goal
        cm = b.costmap
        if not b.map_grid.is_free(goal.x, goal.y) or cm.is_lethal(goal.x, goal.y):
            return self._end(
                Status.UNREACHABLE,
                f"goal ({goal.x:.2f}, {goal.y:.2f}) is inside an obstacle or too close to one",
            )
        for name in b._sense():
            self.doors.append((b.t, name, DoorState.CLOSED))
        if self._plan() is None:
            if self.doors:
                reason, door = self._blocked_reason()
                return self._end(Status.BLOCKED, reason, door)
            return self._end(Status.UNREACHABLE, "no path")
        assert self.path is not None
        timeout = self.timeout
        if timeout is None:
            timeout = 60.0 + 4.0 * self.path.length / b.spec.base.max_linear_speed
        dt = b.clock.dt
        stuck = 0.0
        last_replan = b.t
        best, t_best = math.inf, b.t
        precise = False
        version = cm.version
        while True:
            b._run_events()
            if b.t - self.t0 > timeout:
                return self._end(Status.TIMEOUT, f"not there after {timeout:.0f} s")
            new_closed = b._sense()
            for name in new_closed:
                self.doors.append((b.t, name, DoorState.CLOSED))
            if cm.version != version:
                version = cm.version
                if new_closed or self._path_lethal():
                    self.replans += 1
                    last_replan = b.t
                    if self._plan() is None:
                        reason, door = self._blocked_reason()
                        return self._end(Status.BLOCKED, reason, door)
            d_goal = math.hypot(goal.x - b.pose.x, goal.y - b.pose.y)
            if d_goal <= self.tol:
                err = normalize_angle(goal.yaw - b.pose.yaw)
                if abs(err) <= self.yaw_tol and abs(b.w) < 0.2 and abs(b.v) < 0.05:
                    return self._end(Status.SUCCESS)
                v_cmd, w_cmd = (
                    0.0,
                    _turn_rate(
                        err, b.w, b.spec.base.max_angular_accel, b.spec.base.max_angular_speed
                    ),
                )
            else:
                # in tight places look less far ahead, so the robot does not cut corners
                here = cm.clearance_at(b.pose.x, b.pose.y)
                room = here - b.spec.base.inscribed_radius
                lookahead = min(b.dwa.config.lookahead, max(0.3, 3.0 * room))
                rest, carrot, remaining = self._carrot(lookahead)
                if remaining < best - 0.05:
                    best, t_best = remaining, b.t
                heading = math.atan2(carrot[1] - b.pose.y, carrot[0] - b.pose.x)
                err = normalize_angle(heading - b.pose.yaw)
                assert self.ctg is not None
                cmd = b.dwa.command(b.pose, b.v, b.w, self.ctg, rest, carrot, remaining, dt)
                turn_first = _ROTATE_FIRST if room > 0.3 else _ROTATE_FIRST / 2.0
                # the circumscribed circle is clear: turning on the spot cannot touch
                spin_ok = here >= cm.inflation
                if b.t - t_best > _PRECISE_AFTER or here < _TIGHT:
                    precise = True
                elif here > _TIGHT + 0.15:
                    precise = False
                tracked = False
                if precise:
                    # tight spot the DWA's arcs do not get through: follow the centred
                    # path closely and slowly, turning on it, each command still checked
                    v_t, w_t, tracked = self._track(rest, dt)
                    if tracked:
                        v_cmd, w_cmd = v_t, w_t
                        cmd = replace(cmd, ok=True)
                if tracked:
                    pass
                elif spin_ok and abs(err) > turn_first and abs(b.v) < 0.1:
                    # facing well away from the path: turn on the spot first
                    base = b.spec.base
                    v_cmd = 0.0
                    w_cmd = _turn_rate(err, b.w, base.max_angular_accel, base.max_angular_speed)
                else:
                    v_cmd, w_cmd = cmd.v, cmd.w
                stalled = b.t - t_best
                if cmd.ok and stalled < b.config.replan_after * 3:
                    stuck = 0.0
                else:
                    stuck += dt
                    if stuck >= b.config.blocked_time or stalled >= 2 * b.config.blocked_time:
                        reason, door = self._blocked_reason()
                        if not door:
                            reason = "blocked: no safe way forward"
                        return self._end(Status.BLOCKED, reason, door)
                    if b.t - last_replan >= b.config.replan_after * (1 if not cmd.ok else 3):
                        self.replans += 1
                        last_replan = b.t
                        if self._plan() is None:
                            reason, door = self._blocked_reason()
                            return self._end(Status.BLOCKED, reason, door)
            v, w = limit_command(v_cmd, w_cmd, b.v, b.w, dt, b.spec.base)
            nxt = integrate(b.pose, v, w, dt)
            hit = self._collision(nxt)
            if hit:
                b.v = b.w = 0.0
                return self._end(Status.EXECUTION_FAILED, f"collision with {hit}")
            b.odometer += math.hypot(nxt.x - b.pose.x, nxt.y - b.pose.y)
            b.pose, b.v, b.w = nxt, v, w
            b.clock.tick()
            self.traj.append(self._sample())

    def _track(self, rest: np.ndarray, dt: float) -> tuple[float, float, bool]:
        """A slow path-tracking command (turn on the spot, then drive) and whether it is safe."""
        b = self.b
        base = b.spec.base
        steps = np.hypot(np.diff(rest[:, 0]), np.diff(rest[:, 1]))
        cum = np.concatenate(([0.0], np.cumsum(steps)))
        tgt = rest[min(int(np.searchsorted(cum, 0.2)), rest.shape[0] - 1)]
        err = normalize_angle(math.atan2(tgt[1] - b.pose.y, tgt[0] - b.pose.x) - b.pose.yaw)
        if abs(err) > 0.25:
            v_cmd = 0.0
            w_cmd = _turn_rate(err, b.w, base.max_angular_accel, base.max_angular_speed)
        else:
            v_cmd, w_cmd = 0.15, 2.0 * err
        v, w = limit_command(v_cmd, w_cmd, b.v, b.w, dt, base)
        ok, _, _ = b.dwa.admissible(b.pose, np.array([v]), np.array([w]), dt)
        if bool(ok[0]):
            return v, w, True
        ts = max(abs(b.v) / base.max_linear_accel, abs(b.w) / base.max_angular_accel, 1e-9)
        f = max(0.0, 1.0 - dt / ts)
        return b.v * f, b.w * f, False

    def _collision(self, pose: Pose) -> str:
        b = self.b
        # far from every truth obstacle (centre clearance beyond the circumscribed radius
        # plus a cell's diagonal) no footprint point can touch one: skip the full check
        safe = b.spec.base.circumscribed_radius + 1.5 * b.resolution
        if b.laser.clearance(pose.x, pose.y) <= safe and b.footprint.hits_grid(b.truth_grid, pose):
            return f"an obstacle at ({pose.x:.2f}, {pose.y:.2f})"
        for name in sorted(b.people):
            x, y, r = b.people[name]
            if b.footprint.distance_to_circle(pose, x, y) < r:
                return name
        return ""

    def _path_lethal(self) -> bool:
        if self.path is None:
            return False
        pts = self.path.points[self.idx :]
        marks = self.b.costmap.mark_points
        if marks.shape[0] == 0 or pts.shape[0] == 0:
            return False
        near = marks[np.hypot(marks[:, 0] - self.b.pose.x, marks[:, 1] - self.b.pose.y) < 4.0]
        if near.shape[0] == 0:
            return False
        d = np.hypot(pts[:, None, 0] - near[None, :, 0], pts[:, None, 1] - near[None, :, 1])
        return bool((d.min(axis=1) < self.b.costmap.inflation).any())

    def _carrot(self, lookahead: float) -> tuple[np.ndarray, np.ndarray, float]:
        assert self.path is not None
        pts = self.path.points
        b = self.b
        lo, hi = self.idx, min(pts.shape[0], self.idx + 30)
        seg = pts[lo:hi]
        d = np.hypot(seg[:, 0] - b.pose.x, seg[:, 1] - b.pose.y)
        self.idx = lo + int(np.argmin(d))
        rest = pts[self.idx :]
        steps = np.hypot(np.diff(rest[:, 0]), np.diff(rest[:, 1]))
        cum = np.concatenate(([0.0], np.cumsum(steps)))
        remaining = float(cum[-1]) + float(d.min())
        k = int(np.searchsorted(cum, lookahead))
        carrot = rest[min(k, rest.shape[0] - 1)]
        return rest, carrot, remaining


def _turn_rate(err: float, w: float, accel: float, w_max: float) -> float:
    """A yaw rate that turns by ``err`` and can still stop in time (rotate in place)."""
    target = math.copysign(min(w_max, math.sqrt(2.0 * accel * abs(err) * 0.8), 2.0 * abs(err)), err)
    return target
