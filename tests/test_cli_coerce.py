"""The CLI's pydantic-free coercion gives what typer's own gives (homebot.cli_coerce).

For every parameter of the real CLI, and a table of raw values of its kind,
the plain coercion and typer's pydantic adapter must return the same value
or fail with the same message. A fresh ``world check`` must then not import
pydantic at all.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest
import typer.main
from typer._click.core import Context
from typer._click.exceptions import BadParameter
from typer._coercion import build_runtime_param

from homebot.cli import _command, app
from homebot.cli_coerce import _runtime_param_class, install, plain_kind

RAW: dict[str, list[Any]] = {
    "str": ["kejia_home", "", "ünï cödé", "  spaced  ", "--looks-like-an-option", 3, None],
    "bool": [True, False, None, "yes"],
    "int": [
        *("3", "0", "-1", "abc", "1.5", "1_0", "3.000", " 7 ", "", "1e3", "+4", "0x10"),
        *("65535", "65536", "99999999999999999999", 5, 2.0, 2.5, True, None),
    ],
    "float": [
        *("0.5", "1e-3", "abc", "inf", "nan", "-1", "2", "0.0001", "", " 0.25 ", "1_0.5"),
        *(1, 0.001, None),
    ],
    "path": [
        "a.png",
        "",
        " spaced.png ",
        "/tmp",
        "no/such/dir/x.yaml",
        ".",
        Path("x.yaml"),
        3,
        None,
    ],
    "str_list": [("a", "b"), (), ["x"], "solo", ("a", 1), None],
}


def _plain_params() -> list[tuple[str, Any, Any]]:
    """(where, command, parameter) for every parameter of the CLI the plain coercion takes."""
    found = []
    stack: list[tuple[str, Any]] = [("homebot", typer.main.get_command(app))]
    while stack:
        where, cmd = stack.pop()
        stack.extend((f"{where} {n}", c) for n, c in getattr(cmd, "commands", {}).items())
        help_option = cmd.get_help_option(Context(cmd, info_name=cmd.name))
        for p in (*cmd.params, help_option):
            if plain_kind(p.type_descriptor) is not None:
                found.append((f"{where} {p.name}", cmd, p))
    return found


def _outcome(runtime: Any, value: Any, param: Any, ctx: Any) -> tuple[str, Any]:
    try:
        got = runtime.coerce(value, param=param, ctx=ctx)
    except BadParameter as exc:
        return "error", exc.format_message()
    return "value", (type(got), got)


PARAMS = _plain_params()


def test_every_cli_parameter_is_plain() -> None:
    # a new parameter of another kind still works (typer's coercion) but costs start-up
    kinds = {plain_kind(p.type_descriptor) for _, _, p in PARAMS}
    assert kinds <= set(RAW)
    command = typer.main.get_command(app)
    assert install(command) == len(PARAMS) > 100


@pytest.mark.parametrize("where,cmd,param", PARAMS, ids=[w for w, _, _ in PARAMS])
def test_plain_coercion_equals_typers(where: str, cmd: Any, param: Any) -> None:
    descriptor = param.type_descriptor
    ctx = Context(cmd, info_name=cmd.name)
    own = build_runtime_param(descriptor)  # typer's, through pydantic
    found = _runtime_param_class()
    assert found is not None
    plain = found[0](
        parameter_info=descriptor.parameter_info,
        annotation=descriptor.annotation,
        kind=plain_kind(descriptor),
    )
    for value in RAW[plain_kind(descriptor) or ""]:
        assert _outcome(plain, value, param, ctx) == _outcome(own, value, param, ctx), (
            where,
            value,
        )


def test_errors_read_as_before_through_main(capsys: pytest.CaptureFixture[str]) -> None:
    from homebot.cli import main

    assert main(["bench", "smoke", "--workers", "0"]) == 2
    assert capsys.readouterr().err == (
        "error: homebot bench: Invalid value for '--workers': "
        "Input should be greater than or equal to 1\n"
    )
    assert main(["demo", "--seed", "abc"]) == 2
    assert "Input should be a valid integer" in capsys.readouterr().err


def test_main_installs_it() -> None:
    cmd = _command()
    seed = next(p for p in cmd.commands["demo"].params if p.name == "seed")
    assert type(seed._runtime_param).__name__ == "PlainRuntimeParam"


def test_non_language_commands_do_not_import_pydantic() -> None:
    for argv in (["world", "check", "kejia_home"], ["schema", "world"]):
        code = (
            "import sys; from homebot.cli import main\n"
            f"assert main({argv!r}) == 0\n"
            "print('PYDANTIC', [m for m in sys.modules if m.split('.')[0] == 'pydantic'])\n"
        )
        r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
        assert "PYDANTIC []" in r.stdout, (argv, r.stdout[-300:])
