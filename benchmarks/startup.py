"""Start-up time of the ``homebot`` command, in fresh processes (#19 and #13).

Targets (wall time, on a quiet machine):

* ``homebot --help`` and non-language commands (``run --help``,
  ``world check kejia_home``, ``schema world``): ≤ 0.5 s (#19);
* ``homebot parse "..."``: ≤ 2 s (#13), spaCy included. spaCy loads in a
  forked helper meanwhile (:mod:`homebot.preload`), so its wall time can be
  below its CPU time (both processes counted) when a second core is free;
  the ``(no helper)`` row runs it with ``HOMEBOT_PRELOAD=0``.

Every command is run ``--runs`` times, each in a fresh process, and the
median (and the minimum) of its wall time and of its CPU time (user + system
of the child) is printed. CPU time is the figure to read on a loaded machine:
other processes stretch wall time, not the CPU a command needs. Also printed:
``python -X importtime -c "import homebot.cli"`` (the cumulative import of
``homebot.cli`` and its heaviest imports) and the load average before and
after. It asserts nothing: speed is reported, never tested (the tests check
*what* is imported, :file:`tests/test_startup_lazy.py`).

Each command runs as ``python -c "from homebot.console import entry; entry()"``,
which is what the installed ``homebot`` script does; the last row times that
script itself (the one beside this Python). Typed in a shell through a pyenv
shim (``~/.pyenv/shims/homebot``, a bash script that runs ``pyenv exec``), a
command pays ~0.1 s CPU (~0.3 s wall) more, which is pyenv's, not homebot's.

    python benchmarks/startup.py [--runs 7]
"""

from __future__ import annotations

import argparse
import os
import re
import resource
import shutil
import statistics
import subprocess
import sys
import time

ENTRY = "from homebot.console import entry; entry()"
PARSE_COMMAND = "go to the kitchen, take the cup from the kitchen table and bring it to jamie"
COMMANDS: tuple[tuple[list[str], float], ...] = (
    (["--help"], 0.5),
    (["run", "--help"], 0.5),
    (["world", "check", "kejia_home"], 0.5),
    (["schema", "world"], 0.5),
    (["parse", PARSE_COMMAND], 2.0),
)
"""(arguments, target in seconds)."""


def import_time() -> tuple[float, list[tuple[int, str]]]:
    """Seconds to import homebot.cli (-X importtime) and the heaviest imports (µs, name)."""
    r = subprocess.run(
        [sys.executable, "-X", "importtime", "-c", "import homebot.cli"],
        capture_output=True,
        text=True,
        check=True,
    )
    rows = []
    for line in r.stderr.splitlines():
        m = re.match(r"import time:\s+(\d+) \|\s+(\d+) \|(\s*)(\S+)", line)
        if m:
            rows.append((int(m.group(2)), m.group(4), len(m.group(3))))
    total = next(c for c, name, _ in rows if name == "homebot.cli")
    top = sorted(((c, n) for c, n, depth in rows if depth <= 3), reverse=True)[:6]
    return total / 1e6, top


def import_cpu() -> float:
    """CPU seconds a fresh process spends importing homebot.cli."""
    code = (
        "import time; t = time.process_time(); import homebot.cli; print(time.process_time() - t)"
    )
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    return float(r.stdout.strip())


def timed(cmd: list[str], env: dict[str, str] | None = None) -> tuple[float, float]:
    """(wall, cpu) seconds of one fresh process running ``cmd`` (its reaped helpers included)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=False, env=env)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu


def row(
    label: str, cmd: list[str], target: float, runs: int, env: dict[str, str] | None = None
) -> None:
    """Time ``cmd`` ``runs`` times and print one line."""
    timed(cmd, env)  # warm the file cache; not counted
    walls, cpus = zip(*(timed(cmd, env) for _ in range(runs)), strict=True)
    wall, cpu = statistics.median(walls), statistics.median(cpus)
    verdict = f"cpu {'ok' if cpu <= target else 'OVER'}, wall {'ok' if wall <= target else 'OVER'}"
    print(
        f"{label:<36} {wall:6.3f} {min(walls):6.3f}  {cpu:6.3f} {min(cpus):6.3f}"
        f"  {target:4.1f}  {verdict}"
    )


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--runs", type=int, default=7, help="fresh processes per command")
    args = ap.parse_args()
    load0 = os.getloadavg()[0]
    imp = statistics.median(import_time()[0] for _ in range(args.runs))
    _, top = import_time()
    cpu_imp = statistics.median(import_cpu() for _ in range(args.runs))
    print(
        f"import homebot.cli: {imp * 1000:.0f} ms (-X importtime, wall), "
        f"{cpu_imp * 1000:.0f} ms CPU (medians of {args.runs})"
    )
    for us, name in top:
        print(f"    {us / 1000:7.1f} ms  {name}")
    print(f"\n{'':<36} {'wall s':>13}  {'cpu s':>13}  target")
    print(f"{'homebot ...':<36} {'median':>6} {'min':>6}  {'median':>6} {'min':>6}  {'s':>4}")
    for argv, target in COMMANDS:
        shown = " ".join(argv) if argv[0] != "parse" else 'parse "go to the kitchen, ..."'
        row(shown, [sys.executable, "-c", ENTRY, *argv], target, args.runs)
    serial = dict(os.environ, HOMEBOT_PRELOAD="0")
    row(
        'parse "..."  (no helper)',
        [sys.executable, "-c", ENTRY, "parse", PARSE_COMMAND],
        2.0,
        args.runs,
        serial,
    )
    script = shutil.which("homebot", path=os.path.dirname(sys.executable))
    if script:
        row("--help  (console script)", [script, "--help"], 0.5, args.runs)
        row('parse "..."  (console script)', [script, "parse", PARSE_COMMAND], 2.0, args.runs)
        print(f"    console script = {script}")
    print(
        f"\nload average {load0:.1f} before, {os.getloadavg()[0]:.1f} after, "
        f"on {os.cpu_count()} CPUs; targets are wall times on a quiet machine"
    )


if __name__ == "__main__":
    main()
