"""Add a planner of your own: breadth-first search over the domain's semantics.

homebot checks every plan a planner returns (it replays it through the
domain's semantics), so a new planner only has to search. Register it for
this process with ``homebot.register_planner``; to use it from the command
line, name it ``--planner examples.add_planner:BreadthFirst`` or declare it
as an entry point of group ``homebot.planners`` in your package.

    python examples/add_planner.py
"""

from __future__ import annotations

from collections import deque

import homebot
from homebot.planning.applicable import applicable_actions
from homebot.planning.plan import GroundAction, NoPlan, NoPlanReason
from homebot.planning.semantics import model_for


@homebot.register_planner
class BreadthFirst(homebot.Planner):
    """The shortest plan by breadth-first search (fine for small goals)."""

    name = "bfs"

    def _plan(self, domain, problem, limits):  # type: ignore[no-untyped-def]
        model = model_for(domain, problem.statics)

        def done(state: frozenset) -> bool:  # type: ignore[type-arg]
            return all(model.holds(g, state) for g in problem.goal) and not any(
                model.holds(g, state) for g in problem.goal_not
            )

        start = problem.init
        frontier: deque = deque([(start, ())])  # type: ignore[type-arg]
        seen = {start}
        while frontier:
            state, steps = frontier.popleft()
            if done(state):
                return steps
            if limits.max_horizon is not None and len(steps) >= limits.max_horizon:
                continue
            for a in applicable_actions(domain, problem.statics, state):
                nxt = model.apply(a.name, a.args, state)
                if nxt not in seen:
                    seen.add(nxt)
                    frontier.append((nxt, (*steps, GroundAction(a.name, a.args))))
        return NoPlan(NoPlanReason.UNSATISFIABLE, "no plan: search space exhausted", self.name, 0.0)


def main() -> str:
    run = homebot.run(goal="isNear(robot,kitchen_table)", planner="bfs")
    print("plan:", " ".join(run.trace.plans[0]))
    print("outcome:", run.status)
    return run.status


if __name__ == "__main__":
    main()
