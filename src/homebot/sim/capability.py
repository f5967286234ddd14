"""Which of a domain's actions a backend can carry out, checked before a run starts.

A backend may say so in one of two ways: ``bind_domain(domain)`` (the
symbolic backend: it learns the domain and returns the actions it cannot
run) or ``can_execute(name)`` (the kinematic backend: only actions it has a
skill for). A backend with neither is trusted to report what it cannot do
as an outcome.
"""

from __future__ import annotations

from homebot.errors import InputError
from homebot.planning.lang.ast import Domain
from homebot.sim.backend import Backend

__all__ = ["refused_actions", "check_backend_can_run"]


def refused_actions(backend: Backend, domain: Domain) -> list[tuple[str, str]]:
    """``(action, why)`` for each action of ``domain`` that ``backend`` cannot run."""
    can = getattr(backend, "can_execute", None)
    if callable(can):  # checked first: a body with skills may derive from the symbolic backend
        return [(a.name, "it has no skill for it") for a in domain.actions if not can(a.name)]
    bind = getattr(backend, "bind_domain", None)
    if callable(bind):
        return list(bind(domain))
    return []


def check_backend_can_run(backend: Backend, domain: Domain) -> None:
    """Raise one clear :class:`InputError` when ``backend`` cannot run all of ``domain``."""
    refused = refused_actions(backend, domain)
    if not refused:
        return
    what = "; ".join(f"{name} ({why})" for name, why in refused)
    hint = "the symbolic backend runs any action whose effects are new predicates"
    raise InputError(
        "--backend",
        f"the {backend.name} backend cannot run action(s) of domain {domain.name!r}: {what}",
        hint if backend.name != "symbolic" else "",
    )
