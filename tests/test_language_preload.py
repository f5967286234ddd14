"""``homebot parse`` with spaCy loading in a forked helper (:mod:`homebot.preload`, #13 start-up).

The console script forks the helper; the main process never imports spaCy and
prints what an in-process parse prints, including the one-line errors. A helper
that fails or dies is replaced by the in-process pipeline, and a closed helper
is reaped.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys

import pytest

from homebot import preload
from homebot.language.nlp import analyse, analysis_fields

pytestmark = pytest.mark.skipif(not hasattr(os, "fork"), reason="the helper needs os.fork")

COMMAND = "go to the kitchen, take the cup from the kitchen table and bring it to jamie"

PROBE = (
    "import sys\n"
    "from homebot import console\n"
    "sys.argv = ['homebot', 'parse', *sys.argv[1:]]\n"
    "try:\n"
    "    console.entry()\n"
    "except SystemExit as e:\n"
    "    code = e.code\n"
    "sys.stdout.write('SPACY %s EXIT %s\\n' % ('spacy' in sys.modules, code))\n"
)
"""Runs the console script's entry, then says whether this process imported spaCy."""


def _console(*args: str, preload_on: bool) -> subprocess.CompletedProcess[str]:
    env = dict(os.environ, **{preload.ENV: "1" if preload_on else "0"})
    return subprocess.run(
        [sys.executable, "-c", PROBE, *args], capture_output=True, text=True, env=env, timeout=120
    )


@pytest.mark.parametrize(
    "args",
    [
        (COMMAND,),
        ("Bring me a beer from the kitchen table", "--json"),
        ("bring me the unicorn",),  # bad input: exit 2, one line with the column
    ],
    ids=["frames", "json", "bad-input"],
)
def test_console_parse_through_the_helper_prints_what_in_process_prints(
    args: tuple[str, ...],
) -> None:
    helper = _console(*args, preload_on=True)
    alone = _console(*args, preload_on=False)
    assert helper.stderr == alone.stderr
    out_helper, last_helper = helper.stdout.rsplit("SPACY", 1)
    out_alone, last_alone = alone.stdout.rsplit("SPACY", 1)
    assert out_helper == out_alone
    if "unicorn" in args[0]:
        assert out_helper == "" and "column" in helper.stderr and helper.stderr.count("\n") == 1
    else:
        assert out_helper.strip() and helper.stderr == ""
    assert last_helper.split() == ["False", "EXIT", last_alone.split()[2]]  # spaCy stayed out
    assert last_alone.split()[0] == "True"


def _echo_server() -> object:
    def fields(text: str) -> list[tuple[str, str, str, str, str, int, int]]:
        return [(w, w.lower(), "X", "X", "dep", k, k) for k, w in enumerate(text.split())]

    return fields


def _failing_server() -> object:
    raise RuntimeError("no pipeline here")


def test_helper_answers_each_text_and_is_reaped_when_closed() -> None:
    helper = preload.start(_echo_server)  # type: ignore[arg-type]
    assert helper is not None and preload.current() is helper
    assert helper.fields("Take The cup") == [
        ("Take", "take", "X", "X", "dep", 0, 0),
        ("The", "the", "X", "X", "dep", 1, 1),
        ("cup", "cup", "X", "X", "dep", 2, 2),
    ]
    assert helper.fields("") == []
    helper.close()
    assert preload.current() is None and not helper.alive
    with pytest.raises(ChildProcessError):
        os.waitpid(helper.pid, os.WNOHANG)  # reaped: no such child any more
    helper.close()  # again: nothing to do


@pytest.mark.parametrize("how", ["server fails", "helper killed"])
def test_analyse_falls_back_to_the_in_process_pipeline(how: str) -> None:
    server = _failing_server if how == "server fails" else _echo_server
    helper = preload.start(server)  # type: ignore[arg-type]
    assert helper is not None
    if how == "helper killed":
        os.kill(helper.pid, 9)
    try:
        tokens = analyse(COMMAND)  # asks the helper first, which is gone
    finally:
        helper.close()
    assert preload.current() is None
    assert [(t.text, t.lemma, t.pos, t.tag, t.dep, t.head, t.idx) for t in tokens] == list(
        analysis_fields(COMMAND)
    )


def _fresh_modules(code: str) -> set[str]:
    probe = code + "\nimport sys, json\nprint('MODULES ' + json.dumps(sorted(sys.modules)))\n"
    r = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, check=True)
    return set(json.loads(r.stdout.split("MODULES ", 1)[1]))


def test_what_the_fork_and_the_helper_import_first_is_small() -> None:
    # before the fork: the console entry and the preload module, not typer or the CLI
    before_fork = _fresh_modules("import homebot.console, homebot.preload")
    assert not {m for m in before_fork if m.split(".")[0] in ("typer", "click", "spacy")}
    assert "homebot.cli" not in before_fork
    # in the helper: spaCy's boundary without the parser, the lexicon or the world model
    helper = _fresh_modules("import homebot.language.nlp")
    assert "homebot.language.nlp" in helper
    assert not {m for m in helper if m.startswith(("homebot.language.", "homebot.world"))} - {
        "homebot.language.nlp"
    }
