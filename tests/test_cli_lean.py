"""A command line naming one command builds only that command, and behaves as the whole group.

Start-up (#13, #19): typer builds a click command for every registered
command (reading each signature, evaluating its annotations) before it runs
one. :func:`homebot.cli._command` builds only the command the first argument
names; these tests check that it does, and that help, usage errors and output
are what the whole group gives.
"""

from __future__ import annotations

import contextlib
import io

import pytest

from homebot import cli

NAMES = [cli._command_name(c) for c in cli.app.registered_commands]
GROUPS = [str(g.name) for g in cli.app.registered_groups]

CASES = (
    [[n, "--help"] for n in NAMES + GROUPS]
    + [[g] for g in GROUPS]
    + [
        ["parse"],
        ["parse", "bring me the cup from the kitchen table", "--bogus"],
        ["parse", "bring me the cup", "--world", "no_such_world"],
        ["parse", "bring me the cup from the kitchen table", "--json"],
        ["world", "check"],
        ["world", "no-such-subcommand"],
        ["world", "check", "no_such_world"],
        ["schema", "world"],
        ["plan", "--goal"],
        ["run", "--level", "x"],
    ]
)


def _run(argv: list[str]) -> tuple[object, str, str]:
    o, e = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(o), contextlib.redirect_stderr(e):
        rc = cli.main(list(argv))
    return rc, o.getvalue(), e.getvalue()


def test_a_named_command_builds_alone() -> None:
    assert "parse" in NAMES and "world" in GROUPS
    assert set(cli._command(["parse", "bring me the cup"]).commands) == {"parse"}
    assert set(cli._command(["world", "check", "kejia_home"]).commands) == {"world"}
    # no command named, an option, or a misspelling: the whole group (help lists all, typos
    # get suggestions)
    for argv in ([], ["--help"], ["pasre", "x"]):
        assert set(cli._command(argv).commands) == set(NAMES + GROUPS), argv


@pytest.mark.parametrize("argv", CASES, ids=" ".join)
def test_lean_and_whole_group_answer_alike(
    argv: list[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    lean = _run(argv)
    monkeypatch.setattr(cli, "_lean_app", lambda name: None)
    whole = _run(argv)
    assert lean == whole
