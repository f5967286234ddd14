"""Drive the demo step by step through the agent API (a notebook-style walk).

Each step sends one domain action and reads back what the robot now
believes and how the action ended. Here each action is the first of a
fresh ASP plan from the current beliefs (the ``asp_replan`` reference
agent); a learner or a language model would choose them instead
(``obs["text"]`` is the observation in sentences).

    python examples/agent_demo.py
"""

from __future__ import annotations

import homebot
from homebot.env import HomebotEnv

# %% make the environment: the paper's demo on the symbolic backend
env = HomebotEnv(command=homebot.DEMO_COMMAND, world="kejia_home", backend="symbolic")


def main() -> str:
    # %% reset: the command, its frames and the robot's beliefs
    obs, info = env.reset(seed=0)
    print("command:", obs["command"])
    print("frames: ", obs["frames"])
    print("goal:   ", obs["goal"])

    # %% step by step: plan from what the robot believes now, send the first action
    from homebot.planning.planner import get_planner

    planner = get_planner("asp")  # any agent could choose the steps instead
    terminated = truncated = False
    while not (terminated or truncated):
        plan = planner.plan(info["domain"], info["beliefs"].problem(info["goal"]))
        if not plan:  # no plan from these beliefs: give up as the executive would
            env.give_up(f"no plan for {obs['goal']}")
            break
        action = plan.actions[0]
        obs, reward, terminated, truncated, info = env.step(action)
        print(f"{action:<52} {obs['outcome']:<10} t={info['sim_time']:6.1f} s  reward {reward}")

    # %% the end: the task's status and the last observation as text
    print("status:", env.status, env.reason)
    print(obs["text"][-200:])
    return env.status


if __name__ == "__main__":
    main()
