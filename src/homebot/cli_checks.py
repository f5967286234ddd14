"""The CLI's one error path: usage errors as one line, and checks of the files a run names.

Every mistake a person can make on the command line ends the same way:
exit 2 and one line on stderr naming the option or file, with a suggestion
where one fits. Click (typer ships its own copy as ``typer._click``) raises
its usage errors as its own exception classes; :func:`usage_error_line`
turns any of them into that line. Output paths are checked *before* a run
starts (:func:`output_file`, :func:`output_dir`), so a typo in a folder name
costs nothing, and no folder is made that the user did not name.
"""

from __future__ import annotations

import os
import re
from collections.abc import Iterable
from pathlib import Path

from homebot.errors import InputError, did_you_mean

__all__ = [
    "click_exception_types",
    "usage_error_line",
    "output_file",
    "output_dir",
    "input_path",
    "PICTURE_SUFFIXES",
    "ANIMATION_SUFFIXES",
]

PICTURE_SUFFIXES = (".png", ".svg", ".pdf")
"""Formats matplotlib writes for still figures (chosen by the file's suffix)."""
ANIMATION_SUFFIXES = (".gif",)
"""The animation format (``--animate``)."""


def click_exception_types() -> tuple[type[BaseException], ...]:
    """Every ``ClickException`` class in this process: typer's own copy and click's.

    typer ≥ 0.24 vendors click as ``typer._click``; its exceptions do not derive
    from :class:`click.ClickException`, so both bases are caught.
    """
    import typer

    found: list[type[BaseException]] = [
        c for c in typer.BadParameter.__mro__ if c.__name__ == "ClickException"
    ]
    try:
        import click

        found.append(click.ClickException)
    except ImportError:  # pragma: no cover - click is only optional once typer vendors it
        pass
    return tuple(dict.fromkeys(found))


def _one_line(text: str) -> str:
    return " ".join(text.split())


def usage_error_line(exc: BaseException) -> str:
    """The one line for a click usage error: ``command: message (suggestion)``."""
    fmt = getattr(exc, "format_message", None)
    message = str(fmt()) if callable(fmt) else str(exc)
    message = _one_line(message)
    # click's own hint, e.g. "No such option: --backnd Did you mean --backend?"
    message = re.sub(r"\s*Did you mean (.+?)\?$", r" (did you mean \1?)", message)
    message = re.sub(r"\s*\(Possible options: (.+)\)$", r" (did you mean \1?)", message)
    ctx = getattr(exc, "ctx", None)
    where = getattr(ctx, "command_path", "") if ctx is not None else ""
    if "No such option" in message and "did you mean" not in message and ctx is not None:
        opt = message.split(":", 1)[1].strip().split()[0] if ":" in message else ""
        names = [n for p in ctx.command.params for n in (*p.opts, *p.secondary_opts)]
        hint = did_you_mean(opt, names)
        if hint:
            message += f" ({hint})"
    if "No such command" in message and "did you mean" not in message and ctx is not None:
        word = re.findall(r"'([^']+)'", message)
        cmds = getattr(ctx.command, "commands", {})
        hint = did_you_mean(word[0], cmds) if word else ""
        if hint:
            message += f" ({hint})"
    return f"{where}: {message}" if where else message


def _suffix_ok(option: str, path: Path, suffixes: Iterable[str]) -> None:
    allowed = tuple(suffixes)
    if path.suffix.lower() not in allowed:
        got = repr(path.suffix) if path.suffix else "no suffix"
        raise InputError(
            f"{option} {path}",
            f"cannot tell the format from {got}",
            "use " + ", ".join(allowed),
        )


def output_file(option: str, path: Path | None, suffixes: Iterable[str] = ()) -> Path | None:
    """Check that ``path`` can be written before anything runs (``None`` passes).

    The folder must exist (it is not created: the user named a file, not a
    folder), ``path`` must not be a folder, and with ``suffixes`` its suffix
    (case-insensitive) chooses the format.
    """
    if path is None:
        return None
    if suffixes:
        _suffix_ok(option, path, suffixes)
    if path.is_dir():
        raise InputError(f"{option} {path}", "is a folder", "name a file in it")
    parent = path.parent if str(path.parent) else Path(".")
    if not parent.is_dir():
        raise InputError(
            f"{option} {path}", f"folder {str(parent)!r} does not exist", "create it first"
        )
    if not os.access(parent, os.W_OK) or (path.exists() and not os.access(path, os.W_OK)):
        raise InputError(f"{option} {path}", "cannot write here (permission denied)")
    return path


def output_dir(option: str, path: Path | None) -> Path | None:
    """Make the folder the user named (and its parents) and check it is writable."""
    if path is None:
        return None
    if path.exists() and not path.is_dir():
        raise InputError(f"{option} {path}", "is a file, not a folder", "name a folder")
    try:
        path.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise InputError(f"{option} {path}", f"cannot make the folder: {exc.strerror}") from None
    if not os.access(path, os.W_OK):
        raise InputError(f"{option} {path}", "cannot write here (permission denied)")
    return path


def input_path(option: str, path: Path | None, *, folder: bool = False) -> Path | None:
    """Check that an input file (or folder) exists and is readable."""
    if path is None:
        return None
    if not path.exists():
        raise InputError(f"{option} {path}", "does not exist")
    if folder and not path.is_dir():
        raise InputError(f"{option} {path}", "is not a folder")
    if not folder and path.is_dir():
        raise InputError(f"{option} {path}", "is a folder, not a file")
    if not os.access(path, os.R_OK):
        raise InputError(f"{option} {path}", "cannot be read (permission denied)")
    return path
