"""A run watched live: the viewer served while the episode runs, paced to real time.

:func:`run_live` starts the viewer server in a thread, runs the episode with
the session's ``pace`` (the simulation waits for real time to catch up, at
``pace`` times real time) and its ``follow`` hook (the server reads the trace
as the executive fills it), and returns the run's result. The page follows
the run through server-sent events. Pacing only waits: the trace is the same
as without it.
"""

from __future__ import annotations

import sys
import threading
import time
from collections.abc import Callable
from typing import Any

from homebot.errors import InputError
from homebot.viz.viewer.app import serve_viewer
from homebot.viz.viewer.sources import LiveSource

__all__ = ["run_live", "open_live", "start_server"]


def start_server(
    source: Any, host: str, port: int, timeout: float = 10.0
) -> tuple[Any, threading.Thread]:
    """Start a viewer server for ``source`` in a daemon thread; wait until it listens.

    Raises:
        InputError: the server did not start (the port is taken, say).
    """
    server = serve_viewer(source, host, port)
    thread = threading.Thread(target=server.run, name="homebot-viewer", daemon=True)
    thread.start()
    deadline = time.monotonic() + timeout
    while not server.started:
        if not thread.is_alive() or time.monotonic() > deadline:
            raise InputError(
                "--port", f"the viewer could not listen on {host}:{port}", "try another --port"
            )
        time.sleep(0.02)
    return server, thread


def open_live(
    world: Any,
    *,
    pace: float,
    host: str = "127.0.0.1",
    port: int = 8010,
    announce: Callable[[str], None] | None = None,
) -> tuple[LiveSource, Any]:
    """A live source for a run in ``world`` and its server, listening.

    Pass ``source.attach`` as the session's ``follow`` and call
    ``source.finish()`` when the run ends.
    """
    if not pace > 0:
        raise InputError("--pace", f"expected a positive speed-up, got {pace}", "e.g. --pace 10")
    source = LiveSource(world, pace=pace)
    server, _ = start_server(source, host, port)
    url = f"http://{host}:{port}/"
    (announce or (lambda s: print(s, file=sys.stderr)))(
        f"viewer at {url} (the run is paced at {pace:g}x)"
    )
    return source, server


def run_live(
    episode: Any,
    *,
    pace: float,
    host: str = "127.0.0.1",
    port: int = 8010,
    announce: Callable[[str], None] | None = None,
) -> tuple[Any, Any, LiveSource, Any]:
    """Run ``episode`` while a viewer on ``host:port`` follows it.

    Returns:
        The run's result, the backend, the live source and the (still running)
        server; call ``server.should_exit = True`` to stop it.
    """
    from homebot.session import run_episode

    source, server = open_live(episode.world, pace=pace, host=host, port=port, announce=announce)
    try:
        result, backend = run_episode(episode, pace=pace, follow=source.attach)
    finally:
        source.finish()
    return result, backend, source, server
