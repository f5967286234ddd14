"""Loading domains: bundled ones by name (``kejia``) or ``.hbd`` files by path."""

from __future__ import annotations

import os
from functools import lru_cache
from importlib import resources
from pathlib import Path

from homebot.errors import UnknownNameError
from homebot.planning.lang.ast import Domain
from homebot.planning.lang.check import checked
from homebot.planning.lang.parser import load_domain_text, parse_domain

__all__ = ["load_domain", "bundled_domains", "DOMAIN_SUFFIX"]

DOMAIN_SUFFIX = ".hbd"


def bundled_domains() -> list[str]:
    """Names of the domains shipped with homebot."""
    folder = resources.files("homebot") / "data" / "domains"
    return sorted(
        p.name[: -len(DOMAIN_SUFFIX)] for p in folder.iterdir() if p.name.endswith(DOMAIN_SUFFIX)
    )


def load_domain(name_or_path: str | Path = "kejia") -> Domain:
    """Parse and check a domain; raises :class:`~homebot.errors.InputError` on any problem."""
    text, label = _source(str(name_or_path))
    return _load(text, label)


def domain_source(name_or_path: str | Path) -> tuple[str, str]:
    """The text of a domain and the label used in messages."""
    return _source(str(name_or_path))


@lru_cache(maxsize=16)
def _load(text: str, label: str) -> Domain:
    return checked(parse_domain(text, label))


def _source(name_or_path: str) -> tuple[str, str]:
    p = Path(name_or_path)
    if p.suffix == DOMAIN_SUFFIX or "/" in name_or_path or os.path.isfile(p):
        return load_domain_text(p), str(p)
    names = bundled_domains()
    if name_or_path not in names:
        raise UnknownNameError("domain", "domain", name_or_path, names)
    f = resources.files("homebot") / "data" / "domains" / f"{name_or_path}{DOMAIN_SUFFIX}"
    return f.read_text(encoding="utf-8"), f"{name_or_path}{DOMAIN_SUFFIX}"
