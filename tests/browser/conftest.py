"""What every browser test shares: Debian's Chromium driven by Playwright.

Fixtures: ``browser`` (a launched headless Chromium, one per test), ``free_port``
(a function giving an unused local port) and ``artifacts`` (the folder the
screenshots go to, ``test-artifacts/`` at the repository root). Without
/usr/bin/chromium the tests are skipped with a message, except in CI
(``CI=true``), where a missing browser is a failure.
"""

from __future__ import annotations

import os
import socket
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import pytest

CHROMIUM = Path("/usr/bin/chromium")
ARGS = [
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
]


def pytest_collection_modifyitems(items: list[pytest.Item]) -> None:
    """Mark every test in this folder ``browser`` (``-m "not browser"`` leaves them out)."""
    here = Path(__file__).parent
    for item in items:
        if here in Path(str(item.fspath)).parents:
            item.add_marker(pytest.mark.browser)


@pytest.fixture()
def browser() -> Iterator[Any]:
    """A headless Chromium for one test, closed after it."""
    if not CHROMIUM.exists():
        if os.environ.get("CI") == "true":
            pytest.fail("CI must install chromium (apt-get install -y chromium)")
        pytest.skip("no /usr/bin/chromium (apt-get install chromium)")
    from playwright.sync_api import sync_playwright

    with sync_playwright() as pw:
        b = pw.chromium.launch(executable_path=str(CHROMIUM), args=ARGS, headless=True)
        try:
            yield b
        finally:
            b.close()


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port: int = s.getsockname()[1]
        return port


@pytest.fixture()
def free_port() -> Callable[[], int]:
    """A function that returns a local TCP port nothing listens on right now."""
    return _free_port


@pytest.fixture()
def artifacts() -> Path:
    """The screenshots' folder (made when missing), kept by CI as test artifacts."""
    folder = Path(__file__).resolve().parents[2] / "test-artifacts"
    folder.mkdir(exist_ok=True)
    return folder
