"""Every mistake a person can make on the command line: exit 2 and exactly one line.

One table: each row is a command line with one mistake (a typo in an option,
a bad value, a missing or unwritable file, a wrong suffix) and a word the
one-line message must contain. ``{tmp}`` is a fresh folder, ``{file}`` a
file in it, ``{ro}`` a folder nobody may write. No row may print a
traceback, write a second line or leave an output behind.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from homebot.cli import BACKENDS_HELP, BELIEFS_HELP, PLANNERS_HELP, SUITES_HELP, main

CMD = "Bring a beer from the kitchen for me"
GOAL = "isHeld(beer1,jamie)"

MISTAKES: list[tuple[list[str], str]] = [
    # ---- typos in commands and options -------------------------------------------
    (["wrld", "check", "kejia_home"], "did you mean 'world'"),
    (["world", "chek", "kejia_home"], "did you mean 'check'"),
    (["demo", "--backnd", "kinematic"], "did you mean --backend"),
    (["demo", "--Backend", "kinematic"], "did you mean --backend"),
    (["run", CMD, "--plannr", "asp"], "did you mean --planner"),
    (["run", CMD, "extra words"], "unexpected extra argument"),
    # ---- bad values -------------------------------------------------------------------
    (["demo", "--seed", "abc"], "--seed"),
    (["demo", "--seed", "-1"], "--seed"),
    (["run", CMD, "--seed", "1.5"], "--seed"),
    (["demo", "--backend", "kinematc"], "did you mean 'kinematic'"),
    (["demo", "--planner", "ASP"], "did you mean 'asp'"),
    (["demo", "--domain", "kejja"], "did you mean 'kejia'"),
    (["run", CMD, "--world", "kejia_hom"], "did you mean 'kejia_home'"),
    (["run", CMD, "--beliefs", "omnicient"], "did you mean 'omniscient'"),
    (["run", CMD, "--planner", "no_such_pkg.mod:Planner"], "cannot import 'no_such_pkg.mod'"),
    (["run", CMD, "--planner", "homebot.errors:InputError"], "not a homebot Planner"),
    (["run", CMD, "--planner", "homebot.errors:Nope"], "has no 'Nope'"),
    (["run", CMD, "--backend", "no_such_pkg:Backend"], "cannot import"),
    (["run"], "--goal"),
    (["run", CMD, "--goal", GOAL], "exactly one"),
    (["run", "--goal", "clean("], "goal"),
    (["run", "--goal", "clean(kitchen_table)"], "unknown kejia predicate 'clean'"),
    (["run", "--goal", "isHeld(beer1,jamie)", "--domain", "{file}"], "a_file.txt"),
    (["bench", "smoke", "--agent", "randm"], "did you mean 'random'"),
    (["bench", "smoke", "--agent", "homebot.errors:did_you_mean"], "not an agent"),
    (["schema", "wrold"], "did you mean 'world'"),
    (["schema"], "Missing argument"),
    (["domain", "compile", "kejia", "--routes=3"], "does not take a value"),
    (["parse"], "Missing argument"),
    (["parse", "Bring me a beer", "--world", "nope"], "unknown bundled world"),
    (["plan"], "Missing option '--goal'"),
    (["plan", "--goal", GOAL, "--kind", "o1"], "--kind"),
    (["plan", "--goal", GOAL, "--planner", "fdd"], "did you mean 'fd'"),
    (["plan", "--goal", GOAL, "--beliefs", "map"], "belief policy"),
    (["plan", "--goal", GOAL, "--assume", "isPlaced(o1"], "--assume"),
    (["bench", "smok"], "did you mean 'smoke'"),
    (["bench", "smoke", "--workers", "0"], "--workers"),
    (["bench", "smoke", "--workers", "-3"], "--workers"),
    (["bench", "smoke", "--seeds", "0"], "--seeds"),
    (["bench", "smoke", "--limit", "0"], "--limit"),
    (["bench", "smoke", "--planner", "ASP"], "did you mean 'asp'"),
    (["bench", "smoke", "--backend", "kinematik"], "did you mean 'kinematic'"),
    (["bench", "smoke", "--level", "nope"], "uncertainty level"),
    (["bench", "smoke", "--domain", "kejja"], "did you mean 'kejia'"),
    (["map", "export", "kejia_home", "{tmp}/m.yaml", "--resolution", "0"], "--resolution"),
    (["edit", "--port", "0"], "--port"),
    (["edit", "--port", "70000"], "--port"),
    # ---- missing files ----------------------------------------------------------------
    (["run", CMD, "--world", "{tmp}/missing.yaml"], "missing.yaml"),
    (["demo", "--domain", "{tmp}/missing.hbd"], "missing.hbd"),
    (["world", "check", "{tmp}/missing.yaml"], "missing.yaml"),
    (["domain", "check", "{tmp}/missing.hbd"], "missing.hbd"),
    (["plan", "--goal", GOAL, "--domain", "{tmp}/missing.hbd"], "missing.hbd"),
    (["report", "{tmp}/no_bench"], "does not exist"),
    (["report", "{file}"], "not a folder"),
    (["world", "import-map", "{tmp}/missing.txt", "--out", "{tmp}/w.yaml"], "missing.txt"),
    (["edit", "{tmp}/missing_grid.yaml"], "missing_grid.yaml"),
    # ---- outputs: missing folders, folders named as files, suffixes, unwritable --------
    (["demo", "--timeline", "{tmp}/nodir/t.png"], "does not exist"),
    (["demo", "--render", "{tmp}/nodir/x.png"], "does not exist"),
    (["demo", "--animate", "{tmp}/run.png"], ".gif"),
    (["demo", "--timeline", "{tmp}/t.gif"], ".png"),
    (["demo", "--timeline", "{tmp}/timeline"], "format"),
    (["demo", "--render", "{file}/x.png"], "does not exist"),
    (["demo", "--render", "{ro}/x.png"], "cannot write"),
    (["world", "show", "kejia_home", "--out", "{tmp}/nodir/w.png"], "does not exist"),
    (["world", "show", "kejia_home", "--out", "{tmp}/w.jpg"], ".png"),
    (["map", "export", "kejia_home", "{tmp}/m.pgm"], ".yaml"),
    (["map", "topo", "kejia_home", "--out", "{tmp}/t.gif"], ".png"),
    (["map", "topo", "kejia_home"], "Missing option '--out'"),
    (
        ["world", "export-map", "kejia_home", "--map", "{tmp}/x/m.txt", "--facts", "{tmp}/f.yaml"],
        "does not exist",
    ),  # noqa: E501
    (["domain", "pddl", "kejia", "--out", "{file}"], "is a file"),
    (["bench", "smoke", "--out", "{file}"], "is a file"),
]


def _fill(argv: list[str], tmp: Path, file: Path, ro: Path) -> list[str]:
    return [a.format(tmp=tmp, file=file, ro=ro) for a in argv]


def test_at_least_forty_mistakes() -> None:
    assert len(MISTAKES) >= 40


@pytest.mark.parametrize(("argv", "needle"), MISTAKES, ids=[" ".join(a) for a, _ in MISTAKES])
def test_mistake_is_one_line_exit_2(
    argv: list[str], needle: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    file = tmp_path / "a_file.txt"
    file.write_text("not a folder\n")
    ro = Path("/proc/1")  # a folder not even root may write into
    before = sorted(p.name for p in tmp_path.iterdir())
    code = main(_fill(argv, tmp_path, file, ro))
    captured = capsys.readouterr()
    assert "Traceback" not in captured.out + captured.err
    assert code == 2, captured.err
    assert captured.err.startswith("error: ") and captured.err.count("\n") == 1, captured.err
    assert needle.lower() in captured.err.lower(), captured.err
    after = sorted(p.name for p in tmp_path.iterdir())
    assert after == before, "a mistake must not leave files or folders behind"


def test_help_lists_allowed_values(capsys: pytest.CaptureFixture[str]) -> None:
    """--help names the allowed values, and they are the registries' names."""
    from homebot.eval.suites import suite_names
    from homebot.knowledge.policies import policy_names
    from homebot.planning.planner import planner_names
    from homebot.session import backend_names

    assert BACKENDS_HELP.split(" | ") == backend_names(plugins=False)[::-1]
    assert PLANNERS_HELP.split(" | ") == planner_names(plugins=False)
    assert BELIEFS_HELP.split(" | ") == policy_names()
    assert SUITES_HELP.split(" | ") == suite_names()
    assert main(["run", "--help"]) == 0
    text = " ".join(capsys.readouterr().out.split())
    for values in (BACKENDS_HELP, PLANNERS_HELP, BELIEFS_HELP):
        assert values in text
    assert main(["bench", "--help"]) == 0
    assert SUITES_HELP in " ".join(capsys.readouterr().out.split())


def test_bare_group_prints_its_help(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["world"]) == 0
    assert "check" in capsys.readouterr().out
