"""What a JSON trace says about where the robot went: steps, poses, failures, the last scan.

Pictures of a run (:func:`homebot.viz.render.render_trace`,
:func:`homebot.viz.animate.animate_trace`) are drawn from the trace alone, so a
saved trace can be drawn later. :func:`read_run` reads the ``action_end``
events in order, one :class:`StepPath` per executed plan step:

* the kinematic backend puts the robot's samples ``[t, x, y, yaw]`` in
  ``details["trajectory"]`` (every few control ticks plus the last);
* a backend that only reports where it ended puts ``details["pose"]``
  (``[x, y]`` or ``[x, y, yaw]``); the step is then a straight segment from the
  previous pose;
* a step without poses (a search, a grasp, any step of the symbolic backend)
  stays where the robot was; it is kept so that a failure can be marked.

The last ``details["scan"]`` (ranges from the end of a drive) becomes a
:class:`ScanRecord`. A value of the wrong shape raises
:class:`~homebot.errors.InputError` naming the event and key.

>>> run = read_run({"events": [{"t": 2.0, "kind": "action_end", "action": "moveTo(a,r)",
...     "status": "success", "details": {"trajectory": [[0, 0, 0, 0], [2, 1, 0, 0]]}}]})
>>> [(s.action, len(s.samples), s.failed) for s in run.steps], run.has_poses
([('moveTo(a,r)', 2, False)], True)
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from homebot.errors import InputError
from homebot.world.model import Pose

__all__ = ["Sample", "StepPath", "ScanRecord", "RunPaths", "read_run"]

Sample = tuple[float, float, float, float]
"""One pose sample ``(t, x, y, yaw)``."""


@dataclass(frozen=True)
class StepPath:
    """One executed plan step and the poses it went through.

    Attributes:
        index: 1-based position among the executed steps.
        action: the action string, e.g. ``moveTo(kitchen_table,kitchen)``.
        status: the outcome's status (``success``, ``blocked``, ...).
        reason: why it failed, or "".
        t_end: sim time at its end.
        samples: ``(t, x, y, yaw)`` samples; empty when the step reported no pose.
    """

    index: int
    action: str
    status: str
    reason: str
    t_end: float
    samples: tuple[Sample, ...]

    @property
    def failed(self) -> bool:
        """True unless the step succeeded."""
        return self.status != "success"

    @property
    def label(self) -> str:
        """``"3. moveTo(...)"``: the legend text."""
        return f"{self.index}. {self.action}"


@dataclass(frozen=True)
class ScanRecord:
    """A laser scan as a trace stores it (:meth:`homebot.sim.laser.LaserScan.to_trace`).

    Attributes:
        t: sim time of the scan.
        pose: the laser's pose in the map frame.
        angle_min: bearing of the first range, relative to the laser's heading.
        angle_increment: bearing step between stored ranges.
        ranges: the ranges (m); ``range_max`` or more means no hit.
        range_max: the laser's maximum range.
    """

    t: float
    pose: Pose
    angle_min: float
    angle_increment: float
    ranges: tuple[float, ...]
    range_max: float

    def hits(self) -> np.ndarray:
        """Hit points in the map frame, ``(n, 2)``, for the ranges that hit something."""
        r = np.asarray(self.ranges, dtype=np.float64)
        a = self.angle_min + np.arange(r.shape[0]) * self.angle_increment + self.pose.yaw
        keep = r < self.range_max
        return np.column_stack(
            (self.pose.x + r[keep] * np.cos(a[keep]), self.pose.y + r[keep] * np.sin(a[keep]))
        )


@dataclass(frozen=True)
class RunPaths:
    """Everything the pictures draw from one trace.

    Attributes:
        steps: the executed steps, in order.
        scan: the last scan the trace carries, or ``None``.
        title: the command and outcome, for a figure title.
    """

    steps: tuple[StepPath, ...]
    scan: ScanRecord | None
    title: str

    @property
    def has_poses(self) -> bool:
        """True when any step carries a pose."""
        return any(s.samples for s in self.steps)

    def samples(self) -> np.ndarray:
        """All samples in time order, ``(n, 4)`` (``(0, 4)`` when there are none)."""
        rows = [p for s in self.steps for p in s.samples]
        return np.asarray(rows, dtype=np.float64).reshape(-1, 4)


def _floats(value: Any, where: str, lengths: Sequence[int]) -> tuple[float, ...]:
    if not isinstance(value, (list, tuple)) or len(value) not in lengths:
        raise InputError(where, f"expected a list of {' or '.join(map(str, lengths))} numbers")
    try:
        out = tuple(float(v) for v in value)
    except (TypeError, ValueError):
        raise InputError(where, "expected numbers") from None
    if not all(math.isfinite(v) for v in out):
        raise InputError(where, "expected finite numbers")
    return out


def _scan(value: Any, where: str) -> ScanRecord:
    if not isinstance(value, Mapping):
        raise InputError(where, "expected an object with pose, angle_min, angle_increment, ranges")
    try:
        x, y, yaw = _floats(value["pose"], f"{where}.pose", (3,))
        ranges = value["ranges"]
        if not isinstance(ranges, list):
            raise InputError(f"{where}.ranges", "expected a list of numbers")
        return ScanRecord(
            float(value.get("t", 0.0)),
            Pose(x, y, yaw),
            float(value["angle_min"]),
            float(value["angle_increment"]),
            tuple(float(r) for r in ranges),
            float(value.get("range_max", math.inf)),
        )
    except KeyError as exc:
        raise InputError(where, f"missing key {exc.args[0]!r}") from None
    except (TypeError, ValueError):
        raise InputError(where, "expected numbers") from None


def read_run(trace: Mapping[str, Any]) -> RunPaths:
    """The steps, poses and last scan of a trace (the dict ``--json`` prints).

    Raises:
        InputError: the trace is not an object with an ``events`` list, or a pose,
            trajectory or scan has the wrong shape.
    """
    if not isinstance(trace, Mapping) or not isinstance(trace.get("events"), list):
        raise InputError("trace", "expected an object with an 'events' list", "pass --json output")
    steps: list[StepPath] = []
    scan: ScanRecord | None = None
    last: Sample | None = None
    for i, ev in enumerate(trace["events"]):
        where = f"trace: events[{i}]"
        if not isinstance(ev, Mapping) or ev.get("kind") != "action_end":
            continue
        details = ev.get("details") or {}
        if not isinstance(details, Mapping):
            raise InputError(f"{where}.details", "expected an object")
        t_end = float(ev.get("t", 0.0))
        samples: list[Sample] = []
        if "trajectory" in details:
            traj = details["trajectory"]
            if not isinstance(traj, list):
                raise InputError(f"{where}.details.trajectory", "expected a list of [t, x, y, yaw]")
            for k, p in enumerate(traj):
                t, x, y, yaw = _floats(p, f"{where}.details.trajectory[{k}]", (4,))
                samples.append((t, x, y, yaw))
        elif "pose" in details:
            v = _floats(details["pose"], f"{where}.details.pose", (2, 3))
            yaw = v[2] if len(v) == 3 else (last[3] if last else 0.0)
            if last is not None:
                samples.append(last)
            samples.append((t_end, v[0], v[1], yaw))
        if samples:
            last = samples[-1]
        if "scan" in details and details["scan"] is not None:
            scan = _scan(details["scan"], f"{where}.details.scan")
        steps.append(
            StepPath(
                len(steps) + 1,
                str(ev.get("action", "?")),
                str(ev.get("status", "")),
                str(ev.get("reason", "")),
                t_end,
                tuple(samples),
            )
        )
    outcome = trace.get("outcome")
    status = outcome.get("status", "") if isinstance(outcome, Mapping) else ""
    command = str(trace.get("command", ""))
    title = f"{command} — {status}" if command and status else command or str(status)
    return RunPaths(tuple(steps), scan, title)
