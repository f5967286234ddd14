"""Start-up time of the ``homebot`` command (#19: ``--help``, non-language commands ≤ 0.5 s).

Measures, each as the best of N runs in fresh processes:

* ``python -X importtime -c "import homebot.cli"``: the import cost (the
  cumulative microseconds of ``homebot.cli``), and the five heaviest imports;
* ``homebot --help``, ``homebot world check kejia_home`` and ``homebot schema world``:
  wall time and CPU time (user + system of the child, which a loaded machine
  does not inflate the way it does wall time).

Prints the figures and whether each is within the 0.5 s target; it asserts
nothing (speed is reported, never tested).

    python benchmarks/startup.py [--runs 5]
"""

from __future__ import annotations

import argparse
import os
import re
import resource
import subprocess
import sys
import time

TARGET = 0.5
COMMANDS = (["--help"], ["world", "check", "kejia_home"], ["schema", "world"])
CLI = "import sys; from homebot.cli import main; sys.exit(main(sys.argv[1:]))"


def import_time() -> tuple[float, list[tuple[int, str]]]:
    """Seconds to import homebot.cli and the five heaviest imports (cumulative µs, name)."""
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
    """CPU seconds this process spends importing homebot.cli (in a fresh process)."""
    code = (
        "import time; t = time.process_time(); import homebot.cli; print(time.process_time() - t)"
    )
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    return float(r.stdout.strip())


def timed(argv: list[str]) -> tuple[float, float]:
    """(wall, cpu) seconds of one ``homebot ARGV`` in a fresh process."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    subprocess.run(
        [sys.executable, "-c", CLI, *argv],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        check=False,
        env=dict(os.environ),
    )
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--runs", type=int, default=5)
    args = ap.parse_args()
    imp = min(import_time()[0] for _ in range(args.runs))
    _, top = import_time()
    cpu_imp = min(import_cpu() for _ in range(args.runs))
    print(
        f"import homebot.cli: {imp * 1000:.0f} ms wall (-X importtime), "
        f"{cpu_imp * 1000:.0f} ms CPU (best of {args.runs})"
    )
    for us, name in top:
        print(f"    {us / 1000:7.1f} ms  {name}")
    print(f"{'command':<34} {'wall s':>7} {'cpu s':>7}  target {TARGET} s (cpu)")
    for argv in COMMANDS:
        runs = [timed(argv) for _ in range(args.runs)]
        wall = min(w for w, _ in runs)
        cpu = min(c for _, c in runs)
        ok = "ok" if cpu <= TARGET else "OVER"
        print(f"homebot {' '.join(argv):<26} {wall:7.3f} {cpu:7.3f}  {ok}")
    print(f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} CPUs")


if __name__ == "__main__":
    main()
