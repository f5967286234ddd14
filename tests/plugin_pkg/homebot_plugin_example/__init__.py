"""An example third-party homebot plug-in (a planner and a backend).

``CountingPlanner`` plans with homebot's ASP planner and counts its calls;
``QuietSymbolic`` is the symbolic backend under another name. Both are
found through the entry points in ``pyproject.toml``.
"""

from __future__ import annotations

from homebot.planning.clingo_planner import ClingoPlanner
from homebot.sim.symbolic import SymbolicBackend

__all__ = ["CountingPlanner", "QuietSymbolic"]


class CountingPlanner(ClingoPlanner):
    """The ASP planner under the plug-in's own name, counting the calls it answers."""

    name = "tp_asp"
    calls = 0

    def _plan(self, domain, problem, limits):  # type: ignore[no-untyped-def]
        type(self).calls += 1
        return super()._plan(domain, problem, limits)


class QuietSymbolic(SymbolicBackend):
    """The symbolic backend, registered by a third party."""

    name = "tp_symbolic"
