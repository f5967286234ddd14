"""The viewer works from the installed package: a built wheel carries its page.

Builds the project's wheel (pip, with build isolation) from a copy of the
tracked files, unpacks it, and serves
a bench folder from the unpacked copy in a fresh process, with nothing of the
source tree on the path: the page, its script and style, and the bench's rows
all answer. Slow: building a wheel takes tens of seconds.
"""

from __future__ import annotations

import json
import os
import shutil
import socket
import subprocess
import sys
import time
import urllib.request
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]

pytestmark = pytest.mark.slow


def _port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port: int = s.getsockname()[1]
        return port


def _get(url: str) -> tuple[int, bytes]:
    with urllib.request.urlopen(url, timeout=10) as r:  # noqa: S310 - a local test server
        return int(r.status), r.read()


def test_the_wheel_serves_the_viewer(tmp_path: Path) -> None:
    from homebot.eval.bench import bench

    # a clean copy of the tracked files, as a user's checkout: no build/ or egg-info
    # left by an earlier build can add files the package data does not name
    listed = subprocess.run(
        ["git", "-C", str(ROOT), "ls-files", "-z"], check=True, capture_output=True
    ).stdout.decode()
    source = tmp_path / "source"
    for rel in filter(None, listed.split("\0")):
        if (ROOT / rel).is_file():
            (source / rel).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(ROOT / rel, source / rel)
    subprocess.run(
        [sys.executable, "-m", "pip", "wheel", "--no-deps", "-q", "-w", str(tmp_path), str(source)],
        check=True, capture_output=True, text=True, timeout=600,
    )  # fmt: skip
    (wheel,) = tmp_path.glob("homebot-*.whl")
    site = tmp_path / "site"
    with zipfile.ZipFile(wheel) as z:
        names = z.namelist()
        z.extractall(site)
    for asset in ("index.html", "viewer.js", "viewer.css"):
        assert f"homebot/viz/viewer/static/{asset}" in names
    folder = tmp_path / "bench"
    bench("smoke", out=folder, limit=4)
    port = _port()
    env = dict(os.environ, PYTHONPATH=str(site))
    args = ["view", str(folder), "--port", str(port)]
    code = f"import sys; from homebot.cli import main; sys.exit(main({args!r}))"
    proc = subprocess.Popen(
        [sys.executable, "-c", code], env=env, cwd=tmp_path,
        stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
    )  # fmt: skip
    try:
        where = subprocess.run(
            [sys.executable, "-c", "import homebot; print(homebot.__file__)"],
            env=env, cwd=tmp_path, capture_output=True, text=True, check=True,
        ).stdout.strip()  # fmt: skip
        assert Path(where).is_relative_to(site), where  # the unpacked wheel, not the source tree
        base = f"http://127.0.0.1:{port}"
        deadline = time.monotonic() + 60
        while True:
            try:
                status, page = _get(base + "/")
                break
            except OSError:
                assert proc.poll() is None, proc.stdout.read() if proc.stdout else ""
                assert time.monotonic() < deadline, "the viewer did not start"
                time.sleep(0.2)
        assert status == 200 and b"/static/viewer.js" in page
        status, script = _get(base + "/static/viewer.js")
        assert status == 200 and b"function render()" in script
        status, style = _get(base + "/static/viewer.css")
        assert status == 200 and len(style) > 100
        status, rows = _get(base + "/api/bench")
        assert status == 200 and len(json.loads(rows)["rows"]) == 4
    finally:
        proc.terminate()
        proc.wait(timeout=10)
