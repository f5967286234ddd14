"""Run one command end to end and print its plan and outcome.

python examples/run_command.py "Bring me two cokes"
"""

from __future__ import annotations

import sys

import homebot


def main(command: str = "Bring a beer from the kitchen for me") -> str:
    run = homebot.run(command, world="kejia_home", backend="symbolic", planner="asp", seed=0)
    print(f"command: {command}")
    for i, plan in enumerate(run.trace.plans):
        print(f"plan {i}: " + " ".join(plan))
    m = run.trace.metrics
    print(f"outcome: {run.status} {run.reason}".rstrip())
    print(f"sim time {m['sim_time']:.1f} s, {m['actions']} actions, {m['replans']} replans")
    return run.status


if __name__ == "__main__":
    main(*sys.argv[1:2])
