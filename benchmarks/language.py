"""Language development set: exact-frame accuracy per source, and parse speed.

    python benchmarks/language.py              # accuracy per source and family, speed
    python benchmarks/language.py --failures   # also every command whose frames differ
    python benchmarks/language.py --no-cli     # skip the fresh-process timing

The set is ``tests/data/language/generated.yaml`` (commands of the RoboCup@Home
generators with frames derived from the grammar, see
``scripts/make_language_devset.py``) and ``tests/data/language/paraphrases.yaml``
(hand-written, by the six families of issue #13). A command counts as right
when its frames, printed in the paper's form, equal the expected ones exactly
(order included); a command the parser refuses counts as wrong.

Targets (printed next to the figures, never asserted in tests): generated
≥ 98 %, paraphrases ≥ 90 %; parse median ≤ 10 ms in process (CPU time);
``homebot parse "..."`` as a fresh process ≤ 2 s (wall time, median of 3).
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import time
from collections import defaultdict
from pathlib import Path
from typing import Any

import yaml

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))
DATA = ROOT / "tests" / "data" / "language"


def load_set() -> list[dict[str, Any]]:
    """Every command of the development set, each with its ``source`` (and ``family``)."""
    rows: list[dict[str, Any]] = yaml.safe_load((DATA / "generated.yaml").read_text())
    for r in yaml.safe_load((DATA / "paraphrases.yaml").read_text()):
        rows.append({**r, "source": "paraphrase"})
    return rows


def run(rows: list[dict[str, Any]]) -> tuple[list[dict[str, Any]], list[float]]:
    """Parse every row; returns (rows with ``got`` and ``ok``, CPU seconds per parse)."""
    from homebot.errors import HomebotError
    from homebot.language import parse_command
    from homebot.world.io import load_world

    worlds = {name: load_world(name) for name in sorted({r["world"] for r in rows})}
    for w in worlds.values():  # load the model and build the lexicons before timing
        parse_command("bring me " + w.objects[0].category, w)
    times: list[float] = []
    out = []
    for r in rows:
        t0 = time.process_time()
        try:
            got: list[str] | str = [str(f) for f in parse_command(r["text"], worlds[r["world"]])]
        except HomebotError as exc:
            got = f"error: {exc}"
        times.append(time.process_time() - t0)
        out.append({**r, "got": got, "ok": got == r["frames"]})
    return out, times


def cli_seconds(n: int = 3) -> list[tuple[float, float]]:
    """(wall, CPU) seconds of ``homebot parse`` as a fresh process, ``n`` times."""
    import resource

    exe = [sys.executable, "-m", "homebot.cli", "parse", "--world", "robocup_arena"]
    out = []
    for _ in range(n):
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        t0 = time.perf_counter()
        subprocess.run(
            [*exe, "go to the kitchen, find a pear and bring it to me"],
            check=True,
            capture_output=True,
            cwd=ROOT,
            env={**os.environ, "PYTHONPATH": str(ROOT / "src")},
        )
        wall = time.perf_counter() - t0
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
        out.append((wall, cpu))
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--failures", action="store_true", help="print every wrong command")
    ap.add_argument("--no-cli", action="store_true", help="skip the fresh-process timing")
    args = ap.parse_args(argv)
    rows, times = run(load_set())
    groups: dict[str, list[bool]] = defaultdict(list)
    for r in rows:
        kind = "generated" if r["source"] != "paraphrase" else "paraphrases"
        groups[kind].append(r["ok"])
        groups[f"  {r['source']} / {r['world']}"].append(r["ok"])
        if "family" in r:
            groups[f"  paraphrase family {r['family']}"].append(r["ok"])
    targets = {"generated": 98.0, "paraphrases": 90.0}
    print(f"{'source':44s} {'right':>6s} {'of':>5s} {'exact %':>8s}")
    for name in sorted(groups, key=lambda k: (k.strip().split()[0] != "generated", k)):
        oks = groups[name]
        pct = 100.0 * sum(oks) / len(oks)
        mark = ""
        if name in targets:
            mark = (
                f"  (target ≥ {targets[name]:.0f} %: {'met' if pct >= targets[name] else 'MISSED'})"
            )
        print(f"{name:44s} {sum(oks):6d} {len(oks):5d} {pct:8.1f}{mark}")
    ms = sorted(1000 * t for t in times)
    print(
        f"parse CPU time per command: median {statistics.median(ms):.2f} ms, "
        f"p95 {ms[int(0.95 * (len(ms) - 1))]:.2f} ms, max {ms[-1]:.2f} ms "
        f"over {len(ms)} commands (target median ≤ 10 ms)"
    )
    if not args.no_cli:
        runs = cli_seconds()
        wall = statistics.median(w for w, _ in runs)
        cpu = statistics.median(c for _, c in runs)
        print(
            f"`homebot parse` fresh process: median {wall:.2f} s wall, {cpu:.2f} s CPU "
            f"(runs: {', '.join(f'{w:.2f}/{c:.2f}' for w, c in runs)} s wall/CPU; target ≤ 2 s; "
            f"on a loaded machine wall time counts the waiting, CPU time does not)"
        )
    if args.failures:
        for r in rows:
            if not r["ok"]:
                print(
                    f"\n[{r['source']}/{r.get('family', r['world'])}] {r['text']!r} ({r['world']})"
                )
                print("  want:", r["frames"])
                print("  got: ", r["got"])
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
