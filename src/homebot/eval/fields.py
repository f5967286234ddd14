"""Typed reading of parsed YAML data with error messages that name the file, line and key.

A small helper shared by the scenario and suite loaders: every accessor
takes a key path, checks the type or range, and raises
:class:`~homebot.errors.InputError` with ``file:LINE: key.path`` and a hint
on anything else. Unknown keys are rejected with a "did you mean".
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from typing import Any

from homebot.errors import InputError, did_you_mean
from homebot.world.schema import KeyPath, SourceMap

__all__ = ["Fields"]


@dataclass(frozen=True)
class Fields:
    """One mapping of a parsed document, with where it came from."""

    data: Mapping[str, Any]
    path: KeyPath
    smap: SourceMap

    @classmethod
    def root(cls, data: Any, smap: SourceMap, what: str) -> Fields:
        """The document's top mapping (an error when the document is not a mapping)."""
        if not isinstance(data, dict):
            raise InputError(smap.where(()), f"a {what} must be a mapping of keys to values")
        return cls(data, (), smap)

    def where(self, *keys: str | int) -> str:
        """``file:LINE: key.path`` of a key below this mapping."""
        return self.smap.where(self.path + tuple(keys))

    def only(self, allowed: Iterable[str]) -> None:
        """Reject keys outside ``allowed``, naming the first unknown one."""
        allowed = list(allowed)
        for key in self.data:
            if key not in allowed:
                raise InputError(
                    self.where(str(key)),
                    f"unknown key {key!r}",
                    did_you_mean(str(key), allowed) or "known keys: " + ", ".join(allowed),
                )

    def has(self, key: str) -> bool:
        """True when ``key`` is given."""
        return key in self.data

    def sub(self, key: str) -> Fields:
        """The mapping under ``key`` (empty when absent)."""
        value = self.data.get(key, {})
        if value is None:
            value = {}
        if not isinstance(value, dict):
            raise InputError(self.where(key), "expected a mapping of keys to values")
        return Fields(value, self.path + (key,), self.smap)

    def items(self, key: str) -> list[Fields]:
        """The list of mappings under ``key`` (empty when absent)."""
        value = self.data.get(key, [])
        if not isinstance(value, list):
            raise InputError(self.where(key), "expected a list")
        out = []
        for i, item in enumerate(value):
            if not isinstance(item, dict):
                raise InputError(self.where(key, i), "expected a mapping of keys to values")
            out.append(Fields(item, self.path + (key, i), self.smap))
        return out

    def raw(self, key: str, default: Any = None) -> Any:
        """The value under ``key`` as parsed."""
        return self.data.get(key, default)

    def text(self, key: str, default: str | None = None) -> str:
        """A non-empty string."""
        value = self.data.get(key, default)
        if value is None:
            raise InputError(self.where(key), f"missing {key!r}", f"add '{key}: ...'")
        if not isinstance(value, str) or not value.strip():
            raise InputError(self.where(key), "expected non-empty text")
        return value

    def texts(self, key: str, default: tuple[str, ...] = ()) -> tuple[str, ...]:
        """A string or a list of strings."""
        value = self.data.get(key)
        if value is None:
            return default
        if isinstance(value, str):
            value = [value]
        if not isinstance(value, list) or not all(isinstance(v, str) and v for v in value):
            raise InputError(self.where(key), "expected text or a list of text")
        return tuple(value)

    def integer(self, key: str, default: int | None = None, low: int | None = None) -> int:
        """An integer, at least ``low``."""
        value = self.data.get(key, default)
        if value is None:
            raise InputError(self.where(key), f"missing {key!r}", f"add '{key}: ...'")
        if isinstance(value, bool) or not isinstance(value, int):
            raise InputError(self.where(key), f"expected a whole number, got {value!r}")
        if low is not None and value < low:
            raise InputError(self.where(key), f"{value} is below {low}")
        return value

    def number(self, key: str, default: float | None = None, low: float = 0.0) -> float:
        """A number, at least ``low``."""
        return self.check_number(self.data.get(key, default), key, low)

    def check_number(self, value: Any, key: str | int, low: float = 0.0) -> float:
        """``value`` as a float at least ``low`` (the error names ``key``)."""
        if value is None:
            raise InputError(self.where(key), f"missing {key!r}")
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise InputError(self.where(key), f"expected a number, got {value!r}")
        if value != value or value < low:
            raise InputError(self.where(key), f"{value} is below {low:g}")
        return float(value)

    def probability(self, key: str | int, value: Any = None) -> float:
        """A probability in [0, 1] under ``key`` (or ``value`` when given)."""
        if value is None:
            value = self.data.get(key, 0.0) if isinstance(key, str) else None
        p = self.check_number(value, key)
        if p > 1.0:
            raise InputError(
                self.where(key), f"probability {value} is greater than 1", "use 0 to 1"
            )
        return p

    def probabilities(self, key: str) -> dict[str, float]:
        """A mapping of names to probabilities."""
        sub = self.sub(key)
        return {str(k): sub.probability(str(k), v) for k, v in sub.data.items()}
