"""Reading and writing world files (YAML).

``load_world`` takes a bundled world's name (``kejia_home``) or a path. The
YAML is read with :func:`yaml.compose` so every key keeps its line number;
:mod:`homebot.world.schema` then validates it and builds the frozen
:class:`~homebot.world.model.World`. ``write_world`` writes atomically
(temporary file in the same folder, then :func:`os.replace`), and
load → write → load gives an equal world.
"""

from __future__ import annotations

import os
from dataclasses import replace
from pathlib import Path as FilePath
from typing import Any

import yaml

from homebot.errors import InputError
from homebot.fileio import atomic_write_text
from homebot.limits import MAX_INPUT_BYTES, MAX_YAML_DEPTH, MAX_YAML_VALUES, read_input_text
from homebot.world.bundled import UnknownWorldError, bundled_world_file, bundled_worlds
from homebot.world.describe import describe_world
from homebot.world.model import World
from homebot.world.schema import KeyPath, SourceMap, world_from_data, world_to_data

__all__ = [
    "parse_yaml",
    "loads_world",
    "load_world",
    "dumps_world",
    "write_world",
    "atomic_write_text",
    "describe_world",
]

_MAX_DEPTH = MAX_YAML_DEPTH

# libyaml's C parser and emitter when PyYAML has them (about 10x faster), else pure Python.
_Loader: type[yaml.SafeLoader] = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
_BaseDumper: type[yaml.SafeDumper] = getattr(yaml, "CSafeDumper", yaml.SafeDumper)


def _too_big(source: str, mark: Any, problem: str) -> InputError:
    where = f"{source}:{mark.line + 1}" if mark is not None else source
    return InputError(where, problem, "homebot's files are plain data, without alias trees")


class _Budget:
    """How many more values a document may build (aliases count at every use)."""

    def __init__(self, values: int, source: str) -> None:
        self.left = values
        self.source = source

    def spend(self, node: yaml.Node) -> None:
        self.left -= 1
        if self.left < 0:
            raise _too_big(
                self.source,
                node.start_mark,
                f"more than {MAX_YAML_VALUES} values once aliases are expanded",
            )


def _expanded_size(node: yaml.Node, memo: dict[int, int], source: str) -> int:
    """How many values ``node`` builds once its aliases are expanded, without building them.

    The composer shares an aliased node wherever it is used, so the size is
    counted once per distinct node (``memo``): a billion laughs is refused
    in microseconds. The depth is already bounded by :func:`_check_depth`.
    """
    key = id(node)
    if key in memo:
        return memo[key]
    total = 1
    if isinstance(node, yaml.SequenceNode):
        for item in node.value:
            total += _expanded_size(item, memo, source)
    elif isinstance(node, yaml.MappingNode):
        for k, v in node.value:
            total += _expanded_size(k, memo, source) + _expanded_size(v, memo, source)
    memo[key] = total
    if total > MAX_YAML_VALUES:
        raise _too_big(
            source, node.start_mark, f"more than {MAX_YAML_VALUES} values once aliases are expanded"
        )
    return total


def _build(
    loader: yaml.SafeLoader,
    node: yaml.Node,
    path: KeyPath,
    lines: dict[KeyPath, int],
    budget: _Budget,
) -> Any:
    """Turn a composed node into plain data, recording the line of every key and item.

    Aliases are expanded here (the composer shares their nodes), so every
    value built is paid from ``budget``: a few kilobytes of nested aliases
    cannot grow into gigabytes.
    """
    budget.spend(node)
    if len(path) > _MAX_DEPTH:
        raise _too_big(budget.source, node.start_mark, f"nesting deeper than {_MAX_DEPTH} levels")
    if isinstance(node, yaml.ScalarNode):
        return loader.construct_object(node, deep=True)
    if isinstance(node, yaml.SequenceNode):
        out: list[Any] = []
        for i, item in enumerate(node.value):
            lines[path + (i,)] = item.start_mark.line + 1
            out.append(_build(loader, item, path + (i,), lines, budget))
        return out
    if isinstance(node, yaml.MappingNode):
        result: dict[Any, Any] = {}
        for key_node, value_node in node.value:
            if not isinstance(key_node, yaml.ScalarNode):
                raise yaml.constructor.ConstructorError(
                    None, None, "a key must be plain text", key_node.start_mark
                )
            key = loader.construct_object(key_node, deep=True)
            if key in result:
                raise yaml.constructor.ConstructorError(
                    None, None, f"duplicate key {key!r}", key_node.start_mark
                )
            step = key if isinstance(key, str) else str(key)
            lines[path + (step,)] = key_node.start_mark.line + 1
            result[key] = _build(loader, value_node, path + (step,), lines, budget)
        return result
    raise yaml.constructor.ConstructorError(None, None, "unexpected YAML node", node.start_mark)


def _check_depth(text: str, source: str) -> None:
    """Refuse nesting deeper than the limit from the event stream, before composing.

    libyaml's composer builds nodes by recursion in C: ``[[[[…`` a hundred
    thousand deep would overflow the C stack (a segfault, not an exception).
    Its parser is a state machine, so walking the events first is safe.
    """
    loader = _Loader(text)
    depth = 0
    try:
        while (event := loader.get_event()) is not None:  # type: ignore[no-untyped-call]
            if isinstance(event, yaml.CollectionStartEvent):
                depth += 1
                if depth > _MAX_DEPTH:
                    raise _too_big(
                        source, event.start_mark, f"nesting deeper than {_MAX_DEPTH} levels"
                    )
            elif isinstance(event, yaml.CollectionEndEvent):
                depth -= 1
    finally:
        loader.dispose()


def parse_yaml(text: str, source: str = "<string>") -> tuple[Any, SourceMap]:
    """Parse one YAML document safely, keeping the line of every key path.

    Returns:
        The plain data (as :func:`yaml.safe_load` would give) and its :class:`SourceMap`.

    Raises:
        InputError: malformed YAML, naming ``source:LINE``; a text longer than
            :data:`~homebot.limits.MAX_INPUT_BYTES`, more than
            :data:`~homebot.limits.MAX_YAML_VALUES` values once aliases are
            expanded, or nesting deeper than :data:`~homebot.limits.MAX_YAML_DEPTH`.
    """
    if len(text) > MAX_INPUT_BYTES:
        raise InputError(source, f"more than {MAX_INPUT_BYTES} characters of YAML")
    loader = _Loader(text)
    lines: dict[KeyPath, int] = {}
    try:
        _check_depth(text, source)
        node = loader.get_single_node()
        data = None
        if node is not None:
            _expanded_size(node, {}, source)
            lines[()] = node.start_mark.line + 1
            data = _build(loader, node, (), lines, _Budget(MAX_YAML_VALUES, source))
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        where = f"{source}:{mark.line + 1}" if mark is not None else source
        problem = exc.problem or exc.context or "unreadable"
        raise InputError(
            where, f"malformed YAML: {problem}", "check indentation and quoting"
        ) from None
    except yaml.YAMLError as exc:
        raise InputError(source, f"malformed YAML: {exc}") from None
    except ValueError as exc:  # e.g. an integer of more than 4300 digits
        raise InputError(source, f"unreadable value: {exc}") from None
    except RecursionError:  # the composer nests by recursion: [[[[...]]]] a few thousand deep
        raise InputError(source, f"YAML nested deeper than {_MAX_DEPTH} levels") from None
    finally:
        loader.dispose()
    return data, SourceMap(source, lines)


def loads_world(text: str, source: str = "<string>") -> World:
    """Build a world from YAML text; errors name ``source``, the line and the key path."""
    data, smap = parse_yaml(text, source)
    return world_from_data(data, smap)


def _read(path: FilePath) -> str:
    return read_input_text(
        path, "world file", missing="no such world file", hint="give a bundled name or a path"
    )


def _looks_like_path(text: str) -> bool:
    return text.endswith((".yaml", ".yml")) or "/" in text or os.sep in text


def load_world(name_or_path: str | os.PathLike[str]) -> World:
    """Load a bundled world by name (``"kejia_home"``) or a world file by path.

    Raises:
        UnknownWorldError: a bare name that is no bundled world (the hint lists them).
        InputError: an unreadable, malformed or invalid file.
    """
    if isinstance(name_or_path, str) and not _looks_like_path(name_or_path):
        if name_or_path in bundled_worlds():
            text = bundled_world_file(name_or_path).read_text(encoding="utf-8")
            return loads_world(text, f"{name_or_path}.yaml")
        if not os.path.isfile(name_or_path):
            raise UnknownWorldError(name_or_path, bundled_worlds())
    path = FilePath(name_or_path)
    return loads_world(_read(path), str(path))


class _Dumper(_BaseDumper):  # type: ignore[valid-type,misc]
    """Block style for structure, flow style for short lists of numbers and names."""

    def ignore_aliases(self, data: Any) -> bool:
        return True


def _represent_list(dumper: yaml.SafeDumper, data: list[Any]) -> yaml.Node:
    flat = all(not isinstance(v, dict | list) for v in data)
    return dumper.represent_sequence("tag:yaml.org,2002:seq", data, flow_style=flat)


def _represent_dict(dumper: yaml.SafeDumper, data: dict[str, Any]) -> yaml.Node:
    def flat(v: object) -> bool:
        return not isinstance(v, dict | list) or all(not isinstance(x, dict | list) for x in v)

    one_line = all(flat(v) for v in data.values())
    return dumper.represent_mapping("tag:yaml.org,2002:map", data, flow_style=one_line)


_Dumper.add_representer(list, _represent_list)
_Dumper.add_representer(dict, _represent_dict)


def dumps_world(world: World) -> str:
    """The YAML text of a world file for ``world``."""
    body = yaml.dump(
        world_to_data(world),
        Dumper=_Dumper,
        sort_keys=False,
        allow_unicode=True,
        default_flow_style=False,
        width=200,
    )
    return f"# homebot world file (written by homebot.world.io.write_world)\n{body}"


def write_world(world: World, path: str | os.PathLike[str]) -> None:
    """Write ``world`` as a YAML world file, atomically; ``load_world(path) == world``.

    A world's map is named relative to the file written.
    """
    if world.grid_map is not None:
        folder = os.path.dirname(os.path.abspath(path))
        world = replace(world, grid_map=world.grid_map.relative_to(folder))
    atomic_write_text(path, dumps_world(world))
