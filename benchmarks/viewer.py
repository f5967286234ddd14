"""Measure the viewer and the recordings; prints one JSON object.

Run: ``PYTHONPATH=src python benchmarks/viewer.py [--bench DIR] [--episodes 2000]``.
Needs Debian's chromium (``/usr/bin/chromium``) and Playwright. Figures:

* ``replay_doc_cpu_s``: CPU time to build the replay document of the kinematic
  demo (re-cast scans included); ``mcap_cpu_s`` / ``mcap_bytes``: writing its
  MCAP recording.
* ``page_load_s``: wall time from opening the page of the demo to its first
  drawn frame.
* ``play_10x``: the demo played at 10× for ``--play-seconds`` of wall time:
  frames drawn, frames whose gap from the one before exceeded 25 ms
  (``dropped``: at 60 Hz at least one refresh was missed), those over 50 ms
  (``long_gaps``: three or more missed) and the longest gap; ``max_render_ms`` /
  ``mean_render_ms``: the page's own work per frame (drawing and panels), the
  part that does not depend on what else the machine runs: under 16.7 ms a
  frame fits a 60 Hz refresh.
* ``bench_load_s``: wall time from opening a bench folder of ``--episodes``
  rows to the table drawn with every row (``bench_rows``). Without ``--bench``
  the folder is made once with the real bench (symbolic backend, the
  ``standard`` suite with as many seeds as it takes) under
  ``/tmp/homebot-viewer-bench``.

Targets: a 2000-episode bench folder in under 2 s; no frame dropped at 10×.
"""

from __future__ import annotations

import argparse
import json
import math
import socket
import sys
import time
from pathlib import Path
from typing import Any

ARGS = [
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
]


def _port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def _bench_folder(episodes: int) -> Path:
    from homebot.eval.bench import bench
    from homebot.eval.suites import load_suite

    folder = Path("/tmp/homebot-viewer-bench")
    if (folder / "results.csv").is_file():
        rows = sum(1 for _ in (folder / "results.csv").open()) - 1
        if rows >= episodes:
            return folder
    suite = load_suite("smoke")
    per_seed = max(1, len(suite.scenarios) * max(1, len(suite.planners)))
    seeds = math.ceil(episodes / per_seed)
    bench("smoke", workers=2, out=folder, seeds=seeds, backend="symbolic", limit=episodes)
    return folder


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bench", type=Path, help="a bench --out folder (default: make one)")
    ap.add_argument("--episodes", type=int, default=2000)
    ap.add_argument("--play-seconds", type=float, default=10.0)
    a = ap.parse_args()

    from playwright.sync_api import sync_playwright

    from homebot.session import DEMO_COMMAND, Episode, run_episode
    from homebot.viz.mcap_record import write_mcap
    from homebot.viz.replay import replay_document
    from homebot.viz.viewer.live import start_server
    from homebot.viz.viewer.sources import BenchSource, TraceSource
    from homebot.world.io import load_world

    world = load_world("kejia_home")
    result, _ = run_episode(Episode(world=world, command=DEMO_COMMAND, backend="kinematic"))
    trace = json.loads(json.dumps(result.trace.to_json()))
    tmp = Path("/tmp/homebot-viewer-bench-demo")
    tmp.mkdir(exist_ok=True)
    (tmp / "demo.json").write_text(json.dumps(trace), encoding="utf-8")
    t0 = time.process_time()
    replay_document(trace, world)
    doc_cpu = time.process_time() - t0
    t0 = time.process_time()
    write_mcap(trace, world, tmp / "demo.mcap")
    mcap_cpu = time.process_time() - t0
    out: dict[str, Any] = {
        "replay_doc_cpu_s": round(doc_cpu, 3),
        "mcap_cpu_s": round(mcap_cpu, 3),
        "mcap_bytes": (tmp / "demo.mcap").stat().st_size,
    }
    folder = a.bench or _bench_folder(a.episodes)
    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path="/usr/bin/chromium", args=ARGS, headless=True)
        page = browser.new_page(viewport={"width": 1400, "height": 1000})
        port = _port()
        server, _ = start_server(TraceSource(tmp / "demo.json"), "127.0.0.1", port, timeout=60)
        page.goto(f"http://127.0.0.1:{port}/")  # warm the server's document once
        page.wait_for_function("window.viewer && viewer.stats.renders > 0", timeout=120_000)
        t0 = time.perf_counter()
        page.goto(f"http://127.0.0.1:{port}/")
        page.wait_for_function("window.viewer && viewer.stats.renders > 0", timeout=120_000)
        out["page_load_s"] = round(time.perf_counter() - t0, 3)
        page.evaluate("viewer.speed = 10; viewer.seek(0); viewer.play()")
        time.sleep(a.play_seconds)
        stats = page.evaluate("({...viewer.stats, t: viewer.t})")
        page.evaluate("viewer.pause()")
        out["play_10x"] = {
            "frames": stats["frames"],
            "dropped": stats["dropped"],
            "long_gaps": stats["long"],
            "max_gap_ms": round(stats["maxGap"] * 1000, 1),
            "max_render_ms": round(stats["maxRenderMs"], 2),
            "mean_render_ms": round(stats["renderMsTotal"] / max(1, stats["renders"]), 3),
            "sim_s_played": round(stats["t"], 1),
        }
        server.should_exit = True
        port = _port()
        source = BenchSource(folder)  # the CSV is read by the first request, inside the timing
        server, _ = start_server(source, "127.0.0.1", port, timeout=60)
        n = sum(1 for _ in (folder / "results.csv").open(encoding="utf-8")) - 1
        t0 = time.perf_counter()
        page.goto(f"http://127.0.0.1:{port}/")
        page.wait_for_function(
            f"document.querySelectorAll('#bench-table tbody tr').length === {n}", timeout=120_000
        )
        out["bench_load_s"] = round(time.perf_counter() - t0, 3)
        out["bench_rows"] = n
        server.should_exit = True
        browser.close()
    json.dump(out, sys.stdout, indent=2)
    sys.stdout.write("\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
