"""The agent API: homebot as a Gymnasium environment, one domain action per step.

For planners that act step by step (reinforcement learners, language-model
planners, a person at the keyboard)::

    from homebot.env import HomebotEnv

    env = HomebotEnv(command="Bring a beer from the kitchen for me", backend="symbolic")
    obs, info = env.reset(seed=0)
    obs["command"], obs["frames"], obs["beliefs"]          # what the robot knows
    obs, reward, terminated, truncated, info = env.step("moveIn(corridor1,study,study_corridor1)")
    obs["outcome"], obs["reason"], terminated                # what the action did

* **Observation** (a :class:`gymnasium.spaces.Dict` of texts): ``command``,
  ``frames``, ``goal`` (the sub-goal now being worked on), ``beliefs`` (the
  believed fluents, sorted, comma-separated), ``action``/``outcome``/``reason``
  of the last step, and ``text``: all of it in sentences, for agents that read.
* **Action**: one ground action as the domain writes it, ``"moveTo(cupboard,kitchen)"``.
  It is checked against the beliefs first (as the executive checks every
  step); an action that does not parse, is not in the domain or whose
  preconditions the robot does not believe is refused without acting
  (``outcome`` ``invalid`` or ``precondition_failed``).
* **Reward**: 1 when the task succeeds, -1 when it fails, else 0.
* **terminated**: the task ended (its outcome in ``info["status"]``);
  **truncated**: ``max_steps`` actions were taken.
* ``info`` carries the values an agent in Python may use: ``beliefs``
  (:class:`~homebot.knowledge.beliefs.Beliefs`), ``domain``, ``goal`` and
  ``goal_not`` (atoms), ``sim_time``, ``status``, ``reason``.

The environment never shows the world's truth: the observation is made
from beliefs only. Registered as ``homebot/Kejia-v0`` for ``gymnasium.make``.
"""

from __future__ import annotations

import string
from collections.abc import Sequence
from typing import Any

import gymnasium as gym
from gymnasium import spaces

from homebot.errors import InputError
from homebot.executive.loop import Budget
from homebot.executive.stepper import Stepper
from homebot.executive.trace import Trace
from homebot.knowledge.policies import make_beliefs
from homebot.language.frames import Frame
from homebot.outcome import Status
from homebot.pipeline import episode_budget
from homebot.planning.domain import load_domain
from homebot.planning.plan import GroundAction
from homebot.session import DEMO_COMMAND, make_backend
from homebot.sim.capability import check_backend_can_run
from homebot.sim.faults import Faults
from homebot.tasks.goals import make_task
from homebot.world.model import World

__all__ = ["HomebotEnv", "TEXT_CHARSET", "observation_text", "ENV_ID"]

ENV_ID = "homebot/Kejia-v0"
TEXT_CHARSET = frozenset(string.printable)
"""Characters observations and actions are made of (printable ASCII and white space)."""
_MAX_TEXT = 200_000
_KEYS = ("command", "frames", "goal", "beliefs", "action", "outcome", "reason", "text")


def _text_space(max_length: int) -> spaces.Text:
    return spaces.Text(max_length=max_length, min_length=0, charset="".join(sorted(TEXT_CHARSET)))


def observation_text(obs: dict[str, str]) -> str:
    """The observation in sentences (what ``obs["text"]`` holds)."""
    parts = [f'The command is "{obs["command"]}".']
    if obs["frames"]:
        parts.append(f"It means {obs['frames']}.")
    if obs["goal"]:
        parts.append(f"The goal now is {obs['goal']}.")
    parts.append(f"The robot believes {obs['beliefs'] or 'nothing'}.")
    if obs["action"]:
        how = "succeeded" if obs["outcome"] == "success" else f"ended {obs['outcome']}"
        why = f" because {obs['reason']}" if obs["reason"] else ""
        parts.append(f"The last action {obs['action']} {how}{why}.")
    return " ".join(parts)


def _printable(text: str) -> str:
    return "".join(c if c in TEXT_CHARSET else "?" for c in text)


class HomebotEnv(gym.Env[dict[str, str], str]):
    """One command (or goal) in one world, acted out one domain action per step.

    Args:
        command: the command in English (default: the paper's demo command).
        world: a bundled world name, a YAML path or a :class:`World` (the robot's map).
        backend: ``symbolic``, ``kinematic``, a plug-in or ``package.module:Class``.
        domain: a bundled domain name or a ``.hbd`` path.
        beliefs: the belief policy.
        goal: goal atoms instead of a command (``"clean(kitchen_table)"``).
        frames: frames instead of a command (a scenario's ``goal``).
        truth: the world as it really is, when it differs from the map (evaluation).
        faults: seeded faults of the backend.
        budget: the executive's limits (consecutive failures, sim time), with search
            rounds fitted to the camera's miss rate as every episode has them
            (:func:`homebot.pipeline.episode_budget`).
        max_steps: actions before the episode is truncated.
        render_mode: ``None`` or ``"ansi"`` (``render()`` returns the text observation).
    """

    metadata = {"render_modes": ["ansi"], "render_fps": 1}  # noqa: RUF012 - Gymnasium's

    def __init__(
        self,
        command: str | None = DEMO_COMMAND,
        world: str | World = "kejia_home",
        backend: str = "symbolic",
        domain: str = "kejia",
        beliefs: str = "map_and_people",
        goal: str | None = None,
        frames: Sequence[Frame] | None = None,
        truth: World | None = None,
        faults: Faults | None = None,
        budget: Budget | None = None,
        max_steps: int = 200,
        render_mode: str | None = None,
    ) -> None:
        from homebot.api import load_world

        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise InputError("render_mode", f"unknown render mode {render_mode!r}", "use 'ansi'")
        if max_steps < 1:
            raise InputError("max_steps", f"{max_steps} steps", "use 1 or more")
        self.world = load_world(world)
        self.truth = truth if truth is not None else self.world
        self.backend_name = backend
        self.domain = load_domain(domain)
        self.policy = beliefs
        self.command = command if goal is None and frames is None else (command or "")
        self.goal_text = goal
        self.faults = faults or Faults()
        # as the executive's episodes: search as often as the camera's misses need
        self.budget = episode_budget(budget or Budget(), self.faults)
        self.max_steps = max_steps
        self.render_mode = render_mode
        self._frames: list[Frame] | None = list(frames) if frames is not None else None
        self.action_space = _text_space(256)
        self.observation_space = spaces.Dict(  # type: ignore[assignment]  # Dict of texts
            {k: _text_space(_MAX_TEXT) for k in _KEYS}
        )
        make_beliefs(self.world, beliefs)  # a bad policy name is refused here, not at reset
        self._stepper: Stepper | None = None
        self._obs: dict[str, str] | None = None

    # ---- Gymnasium API ---------------------------------------------------------------
    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[dict[str, str], dict[str, Any]]:
        """Start the task again; ``seed`` seeds the backend (default: from the env's generator).

        ``options`` may hold ``command`` to give a new command.
        """
        super().reset(seed=seed)
        if options and "command" in options:
            self.command = str(options["command"])
            self._frames = None
            self.goal_text = None
        backend_seed = seed if seed is not None else int(self.np_random.integers(0, 2**31 - 1))
        beliefs = make_beliefs(self.world, self.policy)
        if self.goal_text is not None:
            from homebot.planning.problem import goal_from_text
            from homebot.tasks.goals import goal_task

            frames: list[Frame] = []
            task = goal_task(goal_from_text(self.goal_text))
        else:
            frames = self._frames if self._frames is not None else self._parse()
            task, beliefs = make_task(frames, beliefs)
        backend = make_backend(self.backend_name, self.truth, backend_seed, self.faults)
        check_backend_can_run(backend, self.domain)
        self._stepper = Stepper(self.domain, backend, self.budget)
        self._stepper.start(
            task,
            beliefs,
            Trace(
                command=self.command or "",
                frames=[str(f) for f in frames],
                world=self.world.name,
            ),
        )
        self._frames_text = "; ".join(str(f) for f in frames)
        self._steps = 0
        self._obs = self._observe("", "", "")
        return self._obs, self._info()

    def step(self, action: str) -> tuple[dict[str, str], float, bool, bool, dict[str, Any]]:
        """Run one domain action; returns (observation, reward, terminated, truncated, info)."""
        st = self._stepper
        if st is None:
            raise RuntimeError("call reset() before step()")
        if st.done:
            raise RuntimeError("the episode has ended; call reset()")
        self._steps += 1
        text = str(action).strip()
        try:
            ground = GroundAction.parse(text)
        except ValueError:
            ground = None
        if ground is None or self.domain.action(ground.name) is None:
            outcome, reason = "invalid", f"{_printable(text)[:80]!r} is not an action of the domain"
        else:
            result = st.act(ground)
            outcome, reason = str(result.outcome.status), result.outcome.reason
            text = str(ground)
        truncated = False
        if not st.done and self._steps >= self.max_steps:
            st.give_up(Status.TIMEOUT, f"no success within {self.max_steps} steps")
            truncated = True
        terminated = st.done and not truncated
        reward = 0.0
        if st.done:
            reward = 1.0 if st.status is Status.SUCCESS else -1.0
        self._obs = self._observe(_printable(text)[:256], outcome, reason)
        return self._obs, reward, terminated, truncated, self._info()

    def render(self) -> str | None:
        """The observation in sentences (``render_mode="ansi"``)."""
        if self.render_mode != "ansi" or self._obs is None:
            return None
        return self._obs["text"]

    # ---- helpers ------------------------------------------------------------------------
    def give_up(self, reason: str) -> None:
        """End the episode as ``unreachable`` (the agent has no action to offer)."""
        if self._stepper is None:
            raise RuntimeError("call reset() first")
        self._stepper.give_up(Status.UNREACHABLE, reason)

    @property
    def backend(self) -> Any:
        """The backend of the running episode (its truth is for scoring, never for agents)."""
        if self._stepper is None:
            raise RuntimeError("call reset() first")
        return self._stepper.backend

    @property
    def reason(self) -> str:
        """Why the task ended (``""`` while it runs or on success)."""
        return "" if self._stepper is None else self._stepper.reason

    @property
    def trace(self) -> Trace:
        """The episode's trace so far (the same record ``homebot run --json`` prints)."""
        if self._stepper is None:
            raise RuntimeError("call reset() first")
        return self._stepper.trace

    @property
    def status(self) -> str:
        """The task's status (``""`` while it runs)."""
        st = self._stepper
        return "" if st is None or st.status is None else str(st.status)

    def _parse(self) -> list[Frame]:
        from homebot.language import parse_command

        return list(parse_command(self.command or "", self.world))

    def _observe(self, action: str, outcome: str, reason: str) -> dict[str, str]:
        st = self._stepper
        assert st is not None
        sub = st.subgoal
        obs = {
            "command": _printable(self.command or ""),
            "frames": _printable(self._frames_text),
            "goal": sub.describe() if sub is not None else "",
            "beliefs": ", ".join(sorted(str(a) for a in st.beliefs.state)),
            "action": action,
            "outcome": outcome,
            "reason": _printable(reason),
        }
        obs["text"] = observation_text(obs)
        return {k: v[:_MAX_TEXT] for k, v in obs.items()}

    def _info(self) -> dict[str, Any]:
        st = self._stepper
        assert st is not None
        sub = st.subgoal
        return {
            "beliefs": st.beliefs,
            "domain": self.domain,
            "goal": sub.goal if sub is not None else frozenset(),
            "goal_not": sub.goal_not if sub is not None else frozenset(),
            "sim_time": round(st.backend.time, 3),
            "status": self.status,
            "reason": st.reason,
            "steps": self._steps,
        }


def _register() -> None:
    if ENV_ID not in gym.registry:
        gym.register(id=ENV_ID, entry_point="homebot.env:HomebotEnv")


_register()
