"""The one episode path: every way of running an episode ends in :func:`execute`.

``homebot run`` and the Python API (:func:`homebot.session.run_episode`),
a bench row in the local process pool and a Ray task
(:func:`homebot.eval.episode.run_one`), ``homebot run --scenario`` and
``homebot replay`` all hand :func:`execute` one :class:`EpisodeInputs` value.
What a run means is decided here and nowhere else: the beliefs come from the
*declared* world, the backend starts in the *true* one, and the executive's
budget is :func:`episode_budget` of the caller's base budget and the faults
(a robot whose camera misses looks again, whoever started it).

A bench row therefore differs from ``homebot run`` only in how it derives
the inputs from a scenario and a run seed (:mod:`homebot.eval.episode`
realises the uncertainty and splits the seed); given the same inputs both
give the same trace.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field, replace

from homebot.errors import UnknownNameError
from homebot.executive.loop import Budget, Executive, RunResult
from homebot.executive.trace import Trace
from homebot.knowledge.policies import make_beliefs
from homebot.language.frames import Frame
from homebot.planning.domain import load_domain
from homebot.planning.planner import get_planner
from homebot.sim.backend import Backend
from homebot.sim.faults import Faults
from homebot.sim.port import RobotPort
from homebot.sim.recording import TruthRecorder
from homebot.world.model import World

__all__ = ["EpisodeInputs", "episode_budget", "execute", "frames_of", "MAX_SEARCH_ROUNDS"]

#: The most rounds of searching every plausible place for one hypothesis.
MAX_SEARCH_ROUNDS = 5


@dataclass(frozen=True)
class EpisodeInputs:
    """Everything one episode is a function of (with the code).

    Attributes:
        declared: the world the robot's beliefs are made from (``beliefs`` policy).
        truth: the world the backend starts in (the declared one when nothing is uncertain).
        command: the command text (kept in the trace; parsed when ``frames`` is empty).
        frames: the command's action frames, when the caller has them already
            (a scenario's ``goal``, or frames parsed once for many episodes).
        goal: goal atoms (``"clean(kitchen_table)"``) to achieve instead of a
            command (a user's own domain, whose verbs the language does not know).
        backend: the backend's registry name.
        backend_seed: the seed of the backend's generator.
        faults: what goes wrong while the backend runs.
        planner: the planner's registry name.
        domain: a bundled domain name or a ``.hbd`` path.
        beliefs: the belief policy.
        speaker: who gives the command ("me").
        budget: the executive's base budget (see :func:`episode_budget`).
    """

    declared: World
    truth: World
    command: str
    frames: tuple[Frame, ...] = ()
    goal: str | None = None
    backend: str = "symbolic"
    backend_seed: int = 0
    faults: Faults = field(default_factory=Faults)
    planner: str = "asp"
    domain: str = "kejia"
    beliefs: str = "map_and_people"
    speaker: str | None = None
    budget: Budget = field(default_factory=Budget)


def episode_budget(budget: Budget, faults: Faults) -> Budget:
    """The budget the executive runs with: ``budget`` with enough search rounds.

    The robot knows how reliable its camera is (its miss probability ``p``), so
    it searches every plausible place until a miss in all rounds is below 1 %:
    ``ceil(log 0.01 / log p)`` rounds, at most :data:`MAX_SEARCH_ROUNDS`. With a
    perfect detector one round is enough and a search that finds nothing is
    final. A budget that already allows more than one round is kept.

    >>> episode_budget(Budget(), Faults(miss_prob=0.3)).search_rounds
    4
    """
    p = faults.miss_prob
    if p <= 0.0 or budget.search_rounds > 1:
        return budget
    if p >= 1.0:
        return replace(budget, search_rounds=MAX_SEARCH_ROUNDS)
    rounds = min(MAX_SEARCH_ROUNDS, max(1, math.ceil(math.log(0.01) / math.log(p))))
    return replace(budget, search_rounds=rounds)


def frames_of(inputs: EpisodeInputs) -> tuple[Frame, ...]:
    """The inputs' frames: given, or parsed from the command in the declared world."""
    if inputs.frames:
        return inputs.frames
    from homebot.language import parse_command

    return tuple(parse_command(inputs.command, inputs.declared, speaker=inputs.speaker))


def execute(
    inputs: EpisodeInputs,
    trace: Trace | None = None,
    *,
    pace: float | None = None,
    follow: Callable[[Trace, TruthRecorder], None] | None = None,
) -> tuple[RunResult, Backend]:
    """Run one episode: frames (or goal atoms) → task → executive on a new backend.

    Everything the run needs is checked before it starts: the domain, the
    planner, the backend, and that the backend can run every action of the
    domain (:func:`homebot.sim.capability.check_backend_can_run`).

    Args:
        inputs: what to run.
        trace: the trace to fill (pass one to keep what was recorded when the
            episode is interrupted); a new one by default.
        pace: run at most this many times faster than real time (a live viewer;
            it waits, and changes nothing in the run).
        follow: called once with the trace and the truth recorder before the
            first action (a live viewer reads them while the run goes on).

    Returns:
        The executive's result (its trace has ``metrics`` ``backend`` and
        ``backend_seed``, the world's name and, under ``truth``, what truly
        changed after every action: :class:`~homebot.sim.recording.TruthRecorder`)
        and the backend (its truth, for checks and pictures).

    Raises:
        InputError: a command, frame or name the task layer cannot use, an
            unknown backend, planner, domain or belief policy.
    """
    from homebot.session import make_backend
    from homebot.sim.capability import check_backend_can_run
    from homebot.tasks.goals import goal_task, make_task

    domain = load_domain(inputs.domain)
    planner = get_planner(inputs.planner)
    beliefs = make_beliefs(inputs.declared, inputs.beliefs)
    if inputs.goal is not None:
        from homebot.planning.problem import goal_from_text

        frames: tuple[Frame, ...] = ()
        goal = goal_from_text(inputs.goal)
        known = {pr.name for pr in domain.predicates}
        for atom in sorted(goal):
            if atom.pred not in known:
                raise UnknownNameError(
                    f"--goal {atom}", f"{domain.name} predicate", atom.pred, known
                )
        task = goal_task(goal)
    else:
        frames = frames_of(inputs)
        task, beliefs = make_task(frames, beliefs)
    backend = make_backend(inputs.backend, inputs.truth, inputs.backend_seed, inputs.faults)
    check_backend_can_run(backend, domain)
    recorder = TruthRecorder(backend, pace=pace)
    if trace is None:
        trace = Trace()
    trace.command = inputs.command
    trace.frames = [str(f) for f in frames]
    trace.world = inputs.declared.name
    trace.truth = recorder.records
    budget = episode_budget(inputs.budget, inputs.faults)
    # the executive gets actions and observations only: no handle on the truth
    executive = Executive(domain, planner, RobotPort(recorder), budget)
    if follow is not None:
        follow(trace, recorder)
    result = executive.run(task, beliefs, trace)
    from homebot.sim.compile_note import note_done

    note_done()  # after a first kinematic run that compiled: how long it took
    result.trace.metrics["backend"] = inputs.backend
    result.trace.metrics["backend_seed"] = inputs.backend_seed
    return result, backend
