"""How the robot navigates: the control loop's rate, tolerances, recovery and tuning.

A value of :mod:`homebot.nav` (the control loop in :mod:`homebot.nav.drive`
reads it from the body it drives); :mod:`homebot.sim.body` re-exports it.
"""

from __future__ import annotations

from dataclasses import dataclass

from homebot.nav.dwa import DWAConfig
from homebot.nav.recovery import RECOVERIES

__all__ = ["NavConfig"]


@dataclass(frozen=True)
class NavConfig:
    """Navigation behaviour.

    Attributes:
        control_rate: controller ticks per second (the sim step).
        tolerance: default position tolerance of a goal (m).
        yaw_tolerance: default heading tolerance (rad).
        blocked_time: seconds without an admissible command (after re-plans) before
            re-planning around the stall, or giving up as blocked.
        recoveries: re-plans around a stall per drive before it ends blocked
            (:mod:`homebot.nav.recovery`); 0 gives up at the first stall.
        replan_after: seconds without an admissible command before re-planning.
        door_cover: fraction of a door's width the laser must see covered to call it closed.
        door_pass: distance (m) before/behind a door's centre for ``move_in``.
        plan_window: a drive's global plan covers the box spanned by start and goal
            plus this margin (m), and the whole map only when no way lies inside
            (``GlobalPlanner.navigation_function(local=...)``); ``None``: always the
            whole map. Every action drives within a room or through one door, so the
            best path lies in that box: Dijkstra then searches a fraction of the map.
        dwa: local planner tuning.
        compiled: run the control loop compiled (:mod:`homebot.nav.drive_kernel`)
            where it applies; false forces the Python reference loop (same behaviour).
    """

    control_rate: float = 10.0
    tolerance: float = 0.1
    yaw_tolerance: float = 0.1
    blocked_time: float = 8.0
    recoveries: int = RECOVERIES
    replan_after: float = 1.0
    door_cover: float = 0.6
    door_pass: float = 0.7
    plan_window: float | None = 2.0
    dwa: DWAConfig = DWAConfig()
    compiled: bool = True
