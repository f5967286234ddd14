"""The PDDL export: parsed by unified-planning and Fast Downward, encoding choices, errors."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
from unified_planning.io import PDDLReader

from homebot.errors import InputError
from homebot.knowledge.policies import make_beliefs
from homebot.planning.atoms import Atom, parse_atom
from homebot.planning.lang.ast import Domain
from homebot.planning.lang.check import checked
from homebot.planning.lang.parser import parse_domain
from homebot.planning.pddl import (
    Encoding,
    PlanDecoder,
    domain_to_pddl,
    problem_to_pddl,
    write_pddl,
)
from homebot.planning.plan import GroundAction, validate_plan
from homebot.planning.problem import Problem
from homebot.planning.semantics import Model
from homebot.planning.up_planner import fast_downward_script
from homebot.world.model import World

A = parse_atom


@pytest.fixture(scope="module")
def table3_problem(kejia_home: World) -> Problem:
    """The beliefs of the paper's Table 3: a beer assumed on the kitchen table."""
    beliefs = make_beliefs(kejia_home).assume("o_a3_1", "beer", "kitchen_table")
    return beliefs.problem([A("isHeld(o_a3_1,jamie)")])


def _up_read(domain_text: str, problem_text: str):  # type: ignore[no-untyped-def]
    return PDDLReader().parse_problem_string(domain_text, problem_text)


def _fd_translate(folder: Path) -> subprocess.CompletedProcess[str]:
    """Run only Fast Downward's translator (its PDDL parser and grounder) on the files."""
    return subprocess.run(
        [
            sys.executable,
            str(fast_downward_script()),
            "--translate",
            str(folder / "domain.pddl"),
            str(folder / "problem.pddl"),
        ],
        cwd=folder,
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )


def test_domain_and_table3_problem_parse_in_unified_planning(
    kejia_domain: Domain, table3_problem: Problem
) -> None:
    up = _up_read(domain_to_pddl(kejia_domain), problem_to_pddl(kejia_domain, table3_problem))
    # unified-planning's reader lower-cases every name (PDDL ignores case)
    assert {a.name for a in up.actions} == {a.name.lower() for a in kejia_domain.actions}
    fluents = {f.name for f in up.fluents}
    assert {"assume_isplaced", "assume_isnear", "is_place", "open_p", "inroom"} <= fluents
    assumed = up.fluent("assume_isplaced")(up.object("o_a3_1"), up.object("kitchen_table"))
    assert up.initial_values[assumed].is_true()
    # jamie is a human, hence an agent in the PDDL tree and a place through is_place
    jamie = up.object("jamie")
    assert jamie.type.name == "human_t" and jamie.type.father.name == "agent_t"
    assert up.initial_values[up.fluent("is_place")(jamie)].is_true()
    assert [str(g) for g in up.goals] == ["isheld(o_a3_1, jamie)"]


def test_fast_downward_translates_the_exported_files(
    tmp_path: Path, kejia_domain: Domain, table3_problem: Problem
) -> None:
    write_pddl(kejia_domain, table3_problem, tmp_path)
    done = _fd_translate(tmp_path)
    assert done.returncode == 0, done.stdout[-2000:]
    sas = (tmp_path / "output.sas").read_text()
    assert "movein corridor1 study study_corridor1" in sas
    assert "findobj o_a3_1 kitchen_table" in sas


def test_types_with_several_parents_become_tests(kejia_domain: Domain) -> None:
    enc = Encoding.of(kejia_domain)
    assert enc.parent["human"] == "agent"  # the first parent stays in the tree
    assert enc.tested == frozenset({"place"})  # human left place's subtree
    assert enc.param_type("place") == "thing_t"
    assert enc.param_type("human") == "human_t"
    text = domain_to_pddl(kejia_domain)
    move_to = text[text.index("(:action moveTo") :].split("(:action", 2)[1]
    assert ":parameters (?l - thing_t ?r - room_t)" in move_to
    assert "(is_place ?l)" in move_to
    # human(H) in give is implied by the parameter's type and vanishes
    give = text[text.index("(:action give") :].split("(:action", 2)[1]
    assert "human" not in give.split(":parameters")[1].split(":effect")[0].replace("human_t", "")


def test_actions_translate_quantifiers_and_negation(kejia_domain: Domain) -> None:
    text = domain_to_pddl(kejia_domain)
    assert (
        "(:requirements :strips :typing :negative-preconditions "
        ":existential-preconditions :conditional-effects)" in text
    )
    opening = text[text.index("(:action open") :]
    assert "(exists (?r1 - room_t ?r2 - room_t)" in opening
    assert "(not (open_p ?d))" in opening and "(not (locked ?d))" in opening
    pickup = text[text.index("(:action pickup") :].split("(:action", 2)[1]
    assert "(forall (?r - room_t) (when (inRoom robot ?r) (not (inRoom ?o ?r))))" in pickup
    find = text[text.index("(:action findObj") :].split("(:action", 2)[1]
    assert "(assume_isPlaced ?o ?l)" in find and "(not (assume_isPlaced ?o ?l))" in find
    assert "(:constants\n    robot - agent_t\n    true - bool_t\n    false - bool_t)" in text


TINY = """
domain tiny
type spot
type bot
constant r : bot
fluent at(bot, spot)
fluent visited(spot)
static link(spot, spot)
action go(B: spot)
    pre link(A, B), at(r, A)
    add at(r, B), visited(B)
    del at(r, A)
end
"""


def _tiny() -> Domain:
    return checked(parse_domain(TINY, "tiny.hbd"))


def test_a_free_precondition_variable_used_by_an_effect_becomes_a_parameter() -> None:
    text = domain_to_pddl(_tiny())
    assert ":parameters (?b - spot_t ?a - spot_t)" in text
    assert ":existential-preconditions" not in text and ":negative-preconditions" not in text
    problem = Problem(
        frozenset(A(s) for s in ("spot(s1)", "spot(s2)", "link(s1,s2)")),
        frozenset([A("at(r,s1)")]),
        frozenset([A("visited(s2)")]),
    )
    decoded = PlanDecoder(_tiny(), problem).lines("(GO S2 S1)\n; cost = 1 (unit cost)\n")
    assert [str(s) for s in decoded] == ["go(s2)"]  # the hoisted argument is dropped


def test_problem_text(kejia_domain: Domain, table3_problem: Problem) -> None:
    text = problem_to_pddl(kejia_domain, table3_problem, "table3")
    assert text.startswith("(define (problem table3)\n  (:domain kejia)")
    assert "    o_a3_1 - object_t\n" in text and "    jamie - human_t\n" in text
    assert "robot -" not in text  # a constant, declared by the domain
    assert "(assume_isPlaced o_a3_1 kitchen_table)" in text
    assert "(isPlacement kitchen_table true)" in text
    assert "(:goal (and (isHeld o_a3_1 jamie)))" in text
    assert "(door study_corridor1)" not in text  # type atoms become object types


def test_negative_goals_and_bad_goals(kejia_domain: Domain, table3_problem: Problem) -> None:
    p = Problem(
        table3_problem.statics,
        table3_problem.init,
        frozenset([A("inRoom(robot,kitchen)")]),
        frozenset([A("open(study_corridor1)")]),
    )
    assert "(:goal (and (inRoom robot kitchen) (not (open_p study_corridor1))))" in (
        problem_to_pddl(kejia_domain, p)
    )
    bad = Problem(table3_problem.statics, table3_problem.init, frozenset([A("human(jamie)")]))
    with pytest.raises(InputError, match="goal human\\(jamie\\)"):
        problem_to_pddl(kejia_domain, bad)


def test_names_pddl_cannot_tell_apart_are_refused(
    kejia_domain: Domain, table3_problem: Problem
) -> None:
    p = Problem(
        table3_problem.statics | {A("object(Beer1)"), A("object(beer1)")},
        table3_problem.init,
        table3_problem.goal,
    )
    with pytest.raises(InputError, match="differ only in case"):
        problem_to_pddl(kejia_domain, p)
    two = Problem(
        table3_problem.statics | {A("room(jamie)")}, table3_problem.init, table3_problem.goal
    )
    with pytest.raises(InputError, match="several unrelated types"):
        problem_to_pddl(kejia_domain, two)


def test_unknown_facts_are_left_out(kejia_domain: Domain, table3_problem: Problem) -> None:
    p = table3_problem.with_init(table3_problem.init | {Atom("smells", ("kitchen",))})
    assert "smells" not in problem_to_pddl(kejia_domain, p)


def test_write_pddl_writes_both_files_atomically(
    tmp_path: Path, kejia_domain: Domain, table3_problem: Problem
) -> None:
    dom, prob = write_pddl(kejia_domain, table3_problem, tmp_path / "out")
    assert dom.read_text() == domain_to_pddl(kejia_domain)
    assert prob is not None and prob.read_text() == problem_to_pddl(kejia_domain, table3_problem)
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == ["domain.pddl", "problem.pddl"]
    only, none = write_pddl(kejia_domain, None, tmp_path / "dom")
    assert none is None and only.exists()


def test_plan_decoder_restores_homebot_spelling(
    kejia_domain: Domain, table3_problem: Problem
) -> None:
    dec = PlanDecoder(kejia_domain, table3_problem)
    steps = dec.lines("(movein corridor1 study study_corridor1)\n(findobj o_a3_1 kitchen_table)\n")
    assert [str(s) for s in steps] == [
        "moveIn(corridor1,study,study_corridor1)",
        "findObj(o_a3_1,kitchen_table)",
    ]
    with pytest.raises(ValueError, match="unknown action"):
        dec.step("fly", ["study"])


def _up_valid(up_problem, steps: list[str]) -> bool:  # type: ignore[no-untyped-def]
    from unified_planning.plans import ActionInstance, SequentialPlan
    from unified_planning.shortcuts import PlanValidator, get_environment

    get_environment().credits_stream = None
    plan = SequentialPlan(
        [
            ActionInstance(
                up_problem.action(g.name.lower()), [up_problem.object(a) for a in g.args]
            )
            for g in map(GroundAction.parse, steps)
        ]
    )
    with PlanValidator(name="sequential_plan_validator") as validator:
        return bool(validator.validate(up_problem, plan).status.name == "VALID")


def test_pddl_semantics_agree_with_homebot_semantics(
    kejia_domain: Domain, table3_problem: Problem
) -> None:
    """The paper's plan is valid in unified-planning's reading of the export; broken ones aren't."""
    from tests.test_paper_plans import TABLE3

    up = _up_read(domain_to_pddl(kejia_domain), problem_to_pddl(kejia_domain, table3_problem))
    assert _up_valid(up, TABLE3)
    model = Model(kejia_domain, table3_problem.statics)
    broken = [
        TABLE3[:4] + TABLE3[5:],  # pickup without findObj: the beer is only assumed
        TABLE3[:3] + TABLE3[4:],  # findObj without moveTo
        TABLE3[:-1],  # the goal is not reached
        TABLE3[:3] + ["moveTo(kitchen_table,kitchen)"] + TABLE3[3:],  # already near it
    ]
    for steps in broken:
        ours = validate_plan(
            model,
            table3_problem.init,
            tuple(map(GroundAction.parse, steps)),
            table3_problem.goal,
        )
        assert not ours.ok and not _up_valid(up, steps), steps
