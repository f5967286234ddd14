"""One evaluation episode of a closed-loop agent, scored like a planner's.

:func:`homebot.eval.episode.run_one` hands episodes whose planner name is
``agent:NAME`` here: the same world, realised truth, faults, backend seed,
budgets and expected goal as a planner's episode, but the agent chooses
every action in :class:`homebot.env.HomebotEnv`. The row has the same
columns; ``plans`` counts the agent's planning calls when it reports them.
"""

from __future__ import annotations

from typing import Any

from homebot.eval.episode import EpisodeSpec, Row, _row
from homebot.eval.expect import check_expects
from homebot.executive.loop import Budget
from homebot.language.frames import Frame
from homebot.planning.planner import Limits as PlanLimits
from homebot.sim.faults import Faults
from homebot.world.model import World

__all__ = ["agent_row", "MAX_STEPS"]

MAX_STEPS = 400
"""Actions an agent may take in one evaluation episode."""


def agent_row(
    spec: EpisodeSpec,
    world: World,
    truth: World,
    faults: Faults,
    backend_seed: int,
    frames: list[Frame],
) -> Row:
    """Run the agent of ``spec`` on its scenario and score the end against the truth."""
    from homebot.agents import get_agent, run_agent
    from homebot.env import HomebotEnv

    s = spec.scenario
    lim = s.limits
    budget = Budget(
        max_replans=lim.max_replans,
        max_consecutive_failures=lim.max_consecutive_failures,
        max_sim_time=lim.max_sim_time,
        planning=PlanLimits(timeout=lim.planning_timeout),
    )
    env = HomebotEnv(
        command=s.command or "",
        world=world,
        backend=s.backend,
        domain=s.domain,
        beliefs=s.beliefs,
        frames=frames,
        truth=truth,
        faults=faults,
        budget=budget,
        max_steps=MAX_STEPS,
    )
    agent = get_agent(spec.planner)
    info = run_agent(env, agent, backend_seed)
    backend = env.backend
    events = env.trace.events
    sim_time = round(float(info["sim_time"]), 3)
    figures: dict[str, Any] = {
        "exec_status": info["status"],
        "plan_length": 0,
        "actions": sum(1 for e in events if e.kind == "action_end"),
        "plans": int(getattr(agent, "plans", 0)),
        "replans": 0,
        "planning_time": round(float(getattr(agent, "planning_time", 0.0)), 6),
        "sim_time": sim_time,
        "distance": round(float(getattr(backend, "distance", 0.0)), 3),
    }
    if sim_time > lim.max_sim_time:
        return _row(
            spec, "timeout", f"sim time budget of {lim.max_sim_time:g} s overrun", **figures
        )
    if info["status"] != "success":
        return _row(spec, info["status"], info["reason"], **figures)
    ok, why = check_expects(s.expect, backend.truth, backend.snapshot(), truth)
    if not ok:
        return _row(spec, "goal_not_met", why, **figures)
    return _row(spec, "success", "", success=True, **figures)
