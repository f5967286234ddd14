"""One evaluation episode of a closed-loop agent, scored like a planner's.

:func:`homebot.eval.episode.run_one` hands episodes whose planner name is
``agent:NAME`` here: the same world, realised truth, faults, backend seed,
budgets and expected goal as a planner's episode, but the agent chooses
every action in :class:`homebot.env.HomebotEnv` (from the same
:class:`~homebot.pipeline.EpisodeInputs` the executive's episode gets). The row has the same
columns; ``plans`` counts the agent's planning calls when it reports them.
"""

from __future__ import annotations

from typing import Any

from homebot.errors import InputError
from homebot.eval.episode import EpisodeSpec, Row, _row
from homebot.eval.expect import check_expects
from homebot.pipeline import EpisodeInputs

__all__ = ["agent_row", "MAX_STEPS"]

MAX_STEPS = 400
"""Actions an agent may take in one evaluation episode."""


def agent_row(spec: EpisodeSpec, inputs: EpisodeInputs) -> Row:
    """Run the agent of ``spec`` on its episode's inputs and score the end against the truth."""
    from homebot.agents import get_agent, run_agent
    from homebot.env import HomebotEnv

    s = spec.scenario
    lim = s.limits
    try:
        env = HomebotEnv(
            command=inputs.command,
            world=inputs.declared,
            backend=inputs.backend,
            domain=inputs.domain,
            beliefs=inputs.beliefs,
            frames=inputs.frames,
            truth=inputs.truth,
            faults=inputs.faults,
            budget=inputs.budget,
            max_steps=MAX_STEPS,
        )
        agent = get_agent(spec.planner)
        info = run_agent(env, agent, inputs.backend_seed)
    except InputError as exc:
        return _row(spec, "rejected", str(exc))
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
    ok, why = check_expects(s.expect, backend.truth, backend.snapshot(), inputs.truth)
    if not ok:
        return _row(spec, "goal_not_met", why, **figures)
    return _row(spec, "success", "", success=True, **figures)
