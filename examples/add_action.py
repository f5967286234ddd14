"""Add an action to a domain and run it: the robot wipes the kitchen table.

The bundled ``kejia`` domain plus one fluent and one action. The symbolic
backend runs any action whose effects are predicates of its own by the
domain's semantics (its preconditions are checked against the truth); the
kinematic backend has no wiping skill and refuses the domain up front.

    python examples/add_action.py
"""

from __future__ import annotations

import tempfile
from importlib import resources
from pathlib import Path

import homebot

WIPE = """
# ---- added: wiping a surface clean ------------------------------------------
fluent clean(location)

action wipe(T: location)
    pre isNear(robot, T), isPlacement(T, true)
    add clean(T)
end
"""


def write_domain(folder: Path) -> Path:
    """The kejia domain with wipe(T), written to ``folder/kejia_wipe.hbd``."""
    base = (resources.files("homebot") / "data" / "domains" / "kejia.hbd").read_text()
    path = folder / "kejia_wipe.hbd"
    path.write_text(base.replace("domain kejia", "domain kejia_wipe", 1) + WIPE)
    return path


def main() -> str:
    with tempfile.TemporaryDirectory() as tmp:
        domain = write_domain(Path(tmp))
        run = homebot.run(goal="clean(kitchen_table)", domain=str(domain), backend="symbolic")
        print("plan:", " ".join(run.trace.plans[0]))
        print("outcome:", run.status)
        try:
            homebot.run(goal="clean(kitchen_table)", domain=str(domain), backend="kinematic")
        except homebot.InputError as exc:
            print("kinematic:", exc)
        return run.status


if __name__ == "__main__":
    main()
