"""Closed-loop agents: they choose one action at a time in :class:`homebot.env.HomebotEnv`.

An agent is any object with ``reset(seed)`` and ``act(observation, info)``
returning the next action as text (``"moveTo(cupboard,kitchen)"``), or
``None`` to give up. Agents are named like planners: a built-in name
(:data:`AGENTS`), an entry point of group ``homebot.agents``, or
``package.module:Class``; ``homebot bench --agent NAME`` scores them like
any planner (rows under the planner name ``agent:NAME``).

Two reference agents ship:

* ``asp_replan`` plans with the ASP planner from the current beliefs at
  every step and takes the plan's first action (the executive's loop with
  a replan before each step);
* ``random`` takes a random action among those applicable in its beliefs
  (seeded; a baseline for learners).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, Protocol, runtime_checkable

import numpy as np

from homebot.errors import InputError, UnknownNameError
from homebot.hang_guard import check as check_hang_guard

if TYPE_CHECKING:
    from homebot.env import HomebotEnv

__all__ = [
    "Agent",
    "ASPReplanAgent",
    "RandomAgent",
    "AGENTS",
    "AGENT_PREFIX",
    "get_agent",
    "check_agent",
    "agent_names",
    "agent_planner_name",
    "run_agent",
]

AGENT_PREFIX = "agent:"
"""Rows of an agent in a bench carry the planner name ``agent:NAME``."""


@runtime_checkable
class Agent(Protocol):
    """What the environment needs from an agent."""

    name: str

    def reset(self, seed: int | None) -> None:
        """Start a new episode."""
        ...

    def act(self, observation: dict[str, str], info: dict[str, Any]) -> str | None:
        """The next action as text, or ``None`` to give up."""
        ...


class ASPReplanAgent:
    """Replans with a planner (default ``asp``) from the beliefs at every step."""

    name = "asp_replan"

    def __init__(self, planner: str = "asp") -> None:
        from homebot.planning.planner import get_planner

        self.planner = get_planner(planner)
        self.plans = 0
        self.planning_time = 0.0
        self.reason = ""

    def reset(self, seed: int | None) -> None:
        """Nothing to remember between episodes."""
        self.plans = 0
        self.planning_time = 0.0
        self.reason = ""

    def act(self, observation: dict[str, str], info: dict[str, Any]) -> str | None:
        """The first action of a fresh plan for the current sub-goal."""
        from homebot.planning.plan import NoPlan

        problem = info["beliefs"].problem(info["goal"], info["goal_not"])
        result = self.planner.plan(info["domain"], problem)
        self.plans += 1
        self.planning_time += result.planning_time
        if isinstance(result, NoPlan):
            goal = ", ".join(sorted(str(g) for g in info["goal"]))
            self.reason = f"no plan for {goal}: {result.message}"
            return None
        if not result.actions:
            self.reason = "the plan is empty although the goal does not hold"
            return None
        return str(result.actions[0])


class RandomAgent:
    """Picks uniformly among the actions applicable in its beliefs (seeded)."""

    name = "random"

    def __init__(self) -> None:
        self.rng = np.random.default_rng(0)

    def reset(self, seed: int | None) -> None:
        """Re-seed the choice."""
        self.rng = np.random.default_rng(seed)

    def act(self, observation: dict[str, str], info: dict[str, Any]) -> str | None:
        """A random applicable action (``None`` when none applies)."""
        from homebot.planning.applicable import applicable_actions

        b = info["beliefs"]
        acts = applicable_actions(info["domain"], b.statics, b.state)
        if not acts:
            return None
        return str(acts[int(self.rng.integers(len(acts)))])


AGENTS: dict[str, type] = {"asp_replan": ASPReplanAgent, "random": RandomAgent}


def agent_names() -> list[str]:
    """Built-in agents and installed plug-ins."""
    from homebot.plugins import AGENTS_GROUP, entry_point_names

    return sorted(set(AGENTS) | set(entry_point_names(AGENTS_GROUP)))


def get_agent(name: str, where: str = "--agent") -> Agent:
    """A new agent: a built-in name, an entry point of ``homebot.agents`` or ``module:Class``."""
    name = name.removeprefix(AGENT_PREFIX)
    if name in AGENTS:
        agent = AGENTS[name]()
    else:
        from homebot.plugins import AGENTS_GROUP, find_plugin

        found = find_plugin(AGENTS_GROUP, name, where)
        if found is None:
            raise UnknownNameError(where, "agent", name, agent_names())
        agent = found() if isinstance(found, type) else found  # a class, or an agent object
    if not callable(getattr(agent, "act", None)) or not callable(getattr(agent, "reset", None)):
        raise InputError(
            where, f"{name!r} is not an agent", "give it reset(seed) and act(obs, info)"
        )
    if not getattr(agent, "name", ""):
        agent.name = name
    return agent  # type: ignore[no-any-return]


def check_agent(name: str, where: str = "--agent") -> None:
    """Raise an :class:`InputError` unless ``name`` gives an agent."""
    get_agent(name, where)


def agent_planner_name(name: str) -> str:
    """The planner name of an agent's bench rows."""
    return name if name.startswith(AGENT_PREFIX) else AGENT_PREFIX + name


def run_agent(env: HomebotEnv, agent: Agent, seed: int | None = None) -> dict[str, Any]:
    """Run one episode of ``agent`` in ``env``; returns the final ``info`` (with ``status``)."""
    obs, info = env.reset(seed=seed)
    agent.reset(seed)
    while not env.status:
        check_hang_guard()  # the episode's CPU-time guard, at a safe point (between actions)
        action = agent.act(obs, info)
        if action is None:
            env.give_up(getattr(agent, "reason", "") or f"agent {agent.name} has no action")
            break
        obs, _reward, terminated, truncated, info = env.step(action)
        if terminated or truncated:
            break
    # an agent that gave up because its planner ran out of the guard's time gave no verdict
    check_hang_guard()
    info = dict(info)
    info["status"] = env.status
    info["reason"] = env.reason
    return info
