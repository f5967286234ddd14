"""The PDDL export is valid under every belief policy: every object has a declared type.

Checked with unified-planning's PDDL reader and Fast Downward's translator
(issue 12: ``beer1 - object`` with the default beliefs made the reader fail).
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from homebot.knowledge.policies import make_beliefs, policy_names
from homebot.planning.domain import load_domain
from homebot.planning.pddl import domain_to_pddl, problem_to_pddl, write_pddl
from homebot.planning.problem import goal_from_text
from homebot.planning.up_planner import _quiet_environment, fast_downward_script
from homebot.world.io import load_world


@pytest.mark.parametrize("policy", policy_names())
def test_every_policy_exports_pddl_both_readers_take(policy: str, tmp_path: Path) -> None:
    from unified_planning.io import PDDLReader

    domain = load_domain("kejia")
    beliefs = make_beliefs(load_world("kejia_home"), policy)
    problem = beliefs.problem(goal_from_text("isHeld(beer1,jamie)"))
    text = problem_to_pddl(domain, problem)
    objects = text.split("(:objects", 1)[1].split(")", 1)[0]
    assert "beer1 - object_t" in objects  # typed by the goal when the beliefs do not know it
    assert " - object\n" not in objects + "\n"
    with _quiet_environment() as env:
        up = PDDLReader(environment=env).parse_problem_string(domain_to_pddl(domain), text)
    assert up.object("beer1").type.name == "object_t"
    dom, prob = write_pddl(domain, problem, tmp_path)
    done = subprocess.run(
        [sys.executable, str(fast_downward_script()), "--translate", str(dom), str(prob)],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=300,
    )
    # 0: translated; 10: the translator proved the goal unreachable (the robot knows
    # no beer1 under the map-only policies); anything else is a rejected input
    assert done.returncode in (0, 10), done.stdout[-2000:] + done.stderr[-2000:]
    assert (tmp_path / "output.sas").exists() or done.returncode == 10
