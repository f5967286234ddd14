"""Tasks: action frames + beliefs → goals and open-world assumptions."""

from homebot.tasks.goals import Hypothesis, SubGoal, Task, hypothesis_name, make_task, next_location

__all__ = ["Hypothesis", "SubGoal", "Task", "hypothesis_name", "make_task", "next_location"]
