"""A bench folder in the viewer (real headless Chromium): filter to failures, open one."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any


def test_filter_to_failures_and_open_one(
    tmp_path: Path, browser: Any, free_port: Callable[[], int], artifacts: Path
) -> None:
    from homebot.eval.bench import bench
    from homebot.viz.viewer.live import start_server
    from homebot.viz.viewer.sources import BenchSource

    # a real bench of the smoke suite: its uncertain scenarios fail some episodes
    result = bench("smoke", out=tmp_path, limit=30)
    failed = [r for r in result.rows if r.status != "success"]
    assert failed, "the smoke suite's first 30 episodes should include a failure"
    source = BenchSource(tmp_path)
    port = free_port()
    server, _ = start_server(source, "127.0.0.1", port, timeout=30)
    try:
        page = browser.new_page(viewport={"width": 1400, "height": 1000})
        page.goto(f"http://127.0.0.1:{port}/")
        rows = page.locator("#bench-table tbody tr")
        page.wait_for_function("document.querySelectorAll('#bench-table tbody tr').length > 0")
        assert rows.count() == len(result.rows)
        page.select_option("#f-status", "failed")
        assert rows.count() == len(failed)
        statuses = page.locator("#bench-table tbody tr td:nth-child(4)").all_inner_texts()
        assert all(s != "success" for s in statuses)
        # sort by sim time, descending after two clicks
        page.click("#bench-table th[data-key='sim_time']")
        page.click("#bench-table th[data-key='sim_time']")
        cells = page.locator("#bench-table tbody tr td:nth-child(9)").all_inner_texts()
        times = [float(t) for t in cells]
        assert times == sorted(times, reverse=True)
        page.screenshot(path=str(artifacts / "viewer_bench_failures.png"), full_page=True)
        first = page.locator("#bench-table tbody tr.has-trace").first
        scenario = first.locator("td").first.inner_text()
        first.click()
        page.wait_for_function("window.viewer.doc && !document.getElementById('run-view').hidden")
        doc: dict[str, Any] = page.evaluate("viewer.doc")
        row = next(r for r in failed if r.scenario == scenario)
        assert doc["outcome"]["status"] == row.status
        assert page.locator("#outcome").inner_text().startswith(row.status)
        page.screenshot(path=str(artifacts / "viewer_bench_replay.png"), full_page=True)
        page.click("#back")
        page.wait_for_function("!document.getElementById('bench-view').hidden")
    finally:
        server.should_exit = True
