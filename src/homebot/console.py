"""The ``homebot`` console script: starts the parse helper first, then runs the CLI.

For ``homebot parse``, the spaCy pipeline starts loading in a forked helper
(:mod:`homebot.preload`) before anything else is imported, so that the main
process's own start-up (typer and the command tree, :mod:`homebot.cli`, the
world and the lexicon) runs beside it rather than before it. This module
imports only :mod:`homebot` and :mod:`homebot.preload` before the fork.
"""

from __future__ import annotations

import sys
from typing import Any

__all__ = ["entry"]


def entry() -> None:
    """Console-script entry point: exit with :func:`homebot.cli.main`'s code."""
    if wants_parser(sys.argv[1:]):
        from homebot import preload

        preload.start(_analysis_server)
    from homebot.cli import main

    sys.exit(main())


def wants_parser(args: list[str]) -> bool:
    """Whether the command line will parse a command (``homebot parse TEXT``, not its help)."""
    return args[:1] == ["parse"] and not {"--help", "-h"} & set(args[1:])


def _analysis_server() -> Any:
    """In the helper: the function that analyses a text (imports spaCy's boundary only)."""
    from homebot.language.nlp import analysis_fields

    return analysis_fields
