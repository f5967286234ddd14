"""The fuzz harness over every input homebot reads (CI scale: 10,000 cases, slow).

0 tracebacks, 0 hangs over 10 s, 0 accepted-then-crashed and 0 messages that
are not one short line, over world YAML, facts, the map editor's text format,
map YAML with images, ``.hbd`` domains and commands. The targets and their
generators are in ``tests/fuzz_targets.py``; ``benchmarks/fuzz.py`` runs the
same targets at a larger scale and prints the figures in docs/benchmarks.md.
"""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parent))

from fuzz_targets import TARGETS, Crash, run_case, run_target  # noqa: E402
from homebot.errors import InputError  # noqa: E402

#: Cases per target at CI scale (the ``slow`` run): 10,000 in all, weighted to the cheap targets.
CI_CASES = {
    "world": 2500,
    "facts": 1500,
    "editor": 2500,
    "map": 1500,
    "domain": 800,
    "command": 1200,
}


def test_ci_scale_covers_every_target_with_ten_thousand_cases() -> None:
    assert set(CI_CASES) == set(TARGETS)
    assert sum(CI_CASES.values()) >= 10_000


#: The default run's share of that: a tenth of each target, the same generators and checks.
QUICK_CASES = {name: n // 10 for name, n in CI_CASES.items()}


def _fuzz(name: str, cases: int) -> None:
    tally = run_target(name, cases)
    assert tally["cases"] == cases
    shown = "; ".join(f"seed {seed}: {detail}" for _kind, detail, seed in tally["crashes"][:5])
    assert not tally["crashes"], f"{len(tally['crashes'])} broken cases: {shown}"
    # both sides are reached: the generators are not all garbage, nor all valid
    assert tally["accepted"] > 0 and tally["rejected"] > 0


@pytest.mark.parametrize("name", sorted(QUICK_CASES))
def test_fuzz_target_quick(name: str) -> None:
    _fuzz(name, QUICK_CASES[name])


@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(CI_CASES))
def test_fuzz_target(name: str) -> None:
    _fuzz(name, CI_CASES[name])


def test_the_harness_sees_a_traceback_a_late_crash_a_long_message_and_a_hang() -> None:
    def boom() -> None:
        raise TypeError("a loader bug")

    with pytest.raises(Crash, match="traceback: TypeError"):
        run_case(boom, lambda v: None)

    def late(value: object) -> None:
        raise OverflowError("grid too big")

    with pytest.raises(Crash, match="accepted-then-crashed: OverflowError"):
        run_case(lambda: 1, late)

    class Long(InputError):
        def __str__(self) -> str:
            return "x\n" * 400

    def long_message() -> None:
        raise Long("f", "p")

    with pytest.raises(Crash, match="bad message"):
        run_case(long_message, lambda v: None)

    import fuzz_targets

    old = fuzz_targets.HANG_SECONDS
    fuzz_targets.HANG_SECONDS = 0.2
    try:

        def spin() -> None:
            while True:
                pass

        with pytest.raises(Crash, match="hang"):
            run_case(spin, lambda v: None)
    finally:
        fuzz_targets.HANG_SECONDS = old
    assert run_case(lambda: 1, lambda v: None) == "accepted"
    assert run_case(lambda: (_ for _ in ()).throw(InputError("f", "p")), lambda v: None) == (
        "rejected"
    )
