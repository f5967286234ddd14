"""The CLI's plain values coerced without importing pydantic (start-up of every command, #19).

typer ≥ 0.24 coerces each parameter value through a pydantic ``TypeAdapter``:
importing pydantic and building the adapters took ~0.1–0.2 s CPU of a
command such as ``homebot world check kejia_home`` whose own work is ~0.05 s.
Every parameter of homebot's CLI is plain: ``str``, ``Path``, ``list[str]``,
``bool`` flags and ``int``/``float`` with bounds. :func:`install` gives each
such parameter a coercion that computes what typer's adapter computes,
without pydantic itself:

* a ``str`` (one from the command line) is itself, a ``list[str]`` the list of
  its strings, a ``bool`` itself: what typer's adapters return for those;
* a ``Path`` is ``Path(text)`` (pydantic's path validator for a string) and
  then typer's own ``coerce_cli_path`` checks, unchanged;
* an ``int`` or ``float`` goes through pydantic-core's validator for the same
  schema the adapter compiles (``{"type": "int", "ge": 0}``), so values and
  messages ("Input should be greater than or equal to 0") are the same.

Any other value (not a string, say) or any other annotation keeps typer's own
coercion, built when first needed. ``tests/test_cli_coerce.py`` checks both
give the same value or the same message on a table of inputs, parameter by
parameter of the real CLI. The hook uses typer's private parameter fields
(``type_descriptor``, ``_runtime_param``); if a typer release renames them,
:func:`install` finds nothing to replace and typer works as it ships.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from pathlib import Path
from typing import Any, get_args, get_origin

__all__ = ["install", "plain_kind"]


def plain_kind(descriptor: Any) -> str | None:
    """``str``, ``bool``, ``path``, ``str_list``, ``int`` or ``float`` for a plain parameter.

    None for any other annotation, or a parameter with a parser, a click type,
    choices, a file or clamping: those keep typer's own coercion.
    """
    info = getattr(descriptor, "parameter_info", None)
    annotation = getattr(descriptor, "annotation", None)
    if info is None or getattr(info, "parser", None) is not None:
        return None
    if getattr(info, "click_type", None) is not None or getattr(info, "clamp", False):
        return None
    if getattr(descriptor, "is_choice", True) or getattr(descriptor, "is_file", True):
        return None
    if annotation is str or annotation is bool:
        return annotation.__name__
    if annotation is Path and getattr(info, "path_type", None) is None:
        return "path"
    if annotation is int or annotation is float:
        return annotation.__name__
    if get_origin(annotation) is list and get_args(annotation) == (str,):
        return "str_list"
    return None


@functools.cache
def _number_validator(kind: str, ge: float | None, le: float | None) -> Any:
    """pydantic-core's validator for ``int``/``float`` with typer's bounds (``min``/``max``)."""
    from pydantic_core import SchemaValidator

    schema: dict[str, Any] = {"type": kind}
    if ge is not None:
        schema["ge"] = ge
    if le is not None:
        schema["le"] = le
    return SchemaValidator(schema)


def _runtime_param_class() -> tuple[type, type] | None:
    """A subclass of typer's ``RuntimeParam`` doing the plain coercions, and click's Context.

    None if typer's internals are not the ones this was written for.
    """
    try:
        from typer._click.core import Context
        from typer._click.exceptions import BadParameter
        from typer._coercion import RuntimeParam, build_runtime_param, resolve_type_descriptor
        from typer._display import get_error_msg
        from typer._param_types import coerce_cli_path
    except ImportError:  # pragma: no cover - another typer: keep its own coercion
        return None

    @dataclass(frozen=True)
    class PlainRuntimeParam(RuntimeParam):
        """typer's coercion for a plain parameter, computed without pydantic."""

        kind: str

        def _coerce_value(self, value: Any, param: Any, ctx: Any) -> Any:
            kind, info = self.kind, self.parameter_info
            if (kind == "str" and type(value) is str) or (kind == "bool" and type(value) is bool):
                return value
            if kind == "str_list" and isinstance(value, (list, tuple)):
                if all(type(v) is str for v in value):
                    return list(value)
            if kind == "path" and isinstance(value, (str, Path)):
                as_path = Path(value) if isinstance(value, str) else value
                return coerce_cli_path(as_path, info, path_type=Path, param=param, ctx=ctx)
            if kind in ("int", "float"):
                from pydantic_core import ValidationError

                validator = _number_validator(kind, info.min, info.max)
                try:
                    return validator.validate_python(value)
                except ValidationError as exc:
                    raise BadParameter(get_error_msg(exc), ctx=ctx, param=param) from exc
            # anything else: typer's own coercion (pydantic), exactly as it ships
            own = build_runtime_param(resolve_type_descriptor(self.annotation, info))
            return own._coerce_value(value, param=param, ctx=ctx)

    return PlainRuntimeParam, Context


def install(command: Any) -> int:
    """Give every plain parameter of ``command`` and its subcommands the plain coercion.

    The ``--help`` option of each command is included: click makes it on first
    use and keeps it (``get_help_option``), so it is made here, from the same
    context settings (homebot's CLI names it ``--help`` everywhere). Returns
    how many parameters were given the plain coercion (0 if typer's internals
    are not the ones this was written for).
    """
    found = _runtime_param_class()
    if found is None:
        return 0
    cls, context = found
    done = 0
    stack = [command]
    while stack:
        cmd = stack.pop()
        stack.extend(getattr(cmd, "commands", {}).values())
        help_option = cmd.get_help_option(context(cmd, info_name=cmd.name))
        for param in (*getattr(cmd, "params", ()), help_option):
            descriptor = getattr(param, "type_descriptor", None)
            if getattr(param, "_runtime_param", False) is not None or descriptor is None:
                continue
            kind = plain_kind(descriptor)
            if kind is None:
                continue
            param._runtime_param = cls(
                parameter_info=descriptor.parameter_info,
                annotation=descriptor.annotation,
                kind=kind,
            )
            done += 1
    return done
