"""Load the spaCy pipeline in a forked helper while ``homebot parse`` reads its command line.

Start-up of ``homebot parse "..."`` (#13): importing spaCy and loading the
pipeline (:func:`homebot.language.nlp.load_model`) is ~80 % of a fresh
process, and it does not depend on anything the command line, the world or
the lexicon decide. :func:`start`, called first thing by the console script
for ``parse``, forks a helper that imports spaCy and loads the pipeline while
the main process builds the command, loads the world and builds the lexicon
(~0.2–0.4 s CPU) on the other core. :func:`homebot.language.nlp.analyse` then
sends its text to the helper and gets back the analysis spaCy gave there,
field by field, so the tokens are the ones an in-process pipeline gives
(``tests/test_language_preload.py``). The main process never imports spaCy.

What the user sees does not change: the helper writes nothing (its
standard output and error go to ``/dev/null``); if it fails in any way
(spaCy missing, a crash, a closed pipe) the next :func:`analyse` loads the
pipeline in process as before, and its error, if any, is the usual one line.
The helper is killed and reaped when the main process exits, whatever the
exit. There is no helper where ``os.fork`` does not exist, or with
``HOMEBOT_PRELOAD=0``.

Only plain values cross the pipe (:mod:`marshal`, framed by length), between
this process and its own child. The module sits outside :mod:`homebot.language`
so that starting the helper imports nothing of the language package first.
"""

from __future__ import annotations

import atexit
import marshal
import os
import signal
from collections.abc import Callable
from typing import Any

__all__ = ["Fields", "Preload", "start", "current", "ENV"]

ENV = "HOMEBOT_PRELOAD"
"""Environment variable: ``0`` turns the helper off."""

Fields = list[tuple[str, str, str, str, str, int, int]]
"""One text's non-space tokens: text, lemma (lower case), pos, tag, dep, head index, char offset."""

_HEADER = 4
_CURRENT: Preload | None = None


class Preload:
    """The main process's end of one helper: sends texts, receives their :data:`Fields`."""

    def __init__(self, pid: int, to_child: int, from_child: int) -> None:
        self.pid = pid
        self._out = to_child
        self._in = from_child
        self.alive = True

    def fields(self, text: str) -> Fields | None:
        """The helper's analysis of ``text``; ``None`` (and the helper gone) if it failed."""
        if not self.alive:
            return None
        try:
            _send(self._out, text)
            answer = _receive(self._in)
        except (OSError, EOFError, ValueError, TypeError):
            answer = None
        if not isinstance(answer, list):
            self.close()
            return None
        return answer

    def close(self) -> None:
        """Stop and reap the helper (idempotent)."""
        global _CURRENT
        if _CURRENT is self:
            _CURRENT = None
        if not self.alive:
            return
        self.alive = False
        for fd in (self._out, self._in):
            try:
                os.close(fd)
            except OSError:
                pass
        try:
            os.kill(self.pid, signal.SIGKILL)
        except OSError:
            pass
        try:
            os.waitpid(self.pid, 0)
        except OSError:
            pass


def current() -> Preload | None:
    """The running helper of this process, if any."""
    return _CURRENT if _CURRENT is not None and _CURRENT.alive else None


def start(server: Callable[[], Callable[[str], Fields]]) -> Preload | None:
    """Fork the helper; in it, ``server()`` gives the function that answers each text.

    ``server`` runs in the helper only, so what it imports (spaCy, the language
    package) is never imported by the main process on its account. Returns the
    main process's end, or ``None`` where there is no helper (see the module
    docstring). Call it before the work it should overlap.
    """
    global _CURRENT
    if current() is not None or os.environ.get(ENV, "1") == "0" or not hasattr(os, "fork"):
        return None
    down_r, down_w = os.pipe()
    up_r, up_w = os.pipe()
    try:
        pid = os.fork()
    except OSError:
        for fd in (down_r, down_w, up_r, up_w):
            os.close(fd)
        return None
    if pid == 0:  # pragma: no cover - runs in the helper (tests check it through its answers)
        os.close(down_w)
        os.close(up_r)
        _serve(down_r, up_w, server)
    os.close(down_r)
    os.close(up_w)
    _CURRENT = Preload(pid, down_w, up_r)
    atexit.register(_CURRENT.close)
    return _CURRENT


def _serve(
    requests: int, answers: int, server: Callable[[], Callable[[str], Fields]]
) -> None:  # pragma: no cover - runs in the helper
    """The helper: quiet, load, then answer each text until the pipe closes; never returns."""
    code = 0
    try:
        devnull = os.open(os.devnull, os.O_RDWR)
        os.dup2(devnull, 0)
        os.dup2(devnull, 1)
        os.dup2(devnull, 2)
        analyse_fields = server()
        analyse_fields("")  # import spaCy and load the pipeline now, before the first text
        while True:
            text = _receive(requests)
            if not isinstance(text, str):
                break
            _send(answers, analyse_fields(text))
    except BaseException:  # noqa: BLE001 - any failure: the main process falls back
        code = 1
    finally:
        os._exit(code)


def _send(fd: int, value: Any) -> None:
    data = marshal.dumps(value)
    view = memoryview(len(data).to_bytes(_HEADER, "big") + data)
    while view:
        view = view[os.write(fd, view) :]


def _receive(fd: int) -> object:
    size = int.from_bytes(_read_exactly(fd, _HEADER), "big")
    return marshal.loads(_read_exactly(fd, size))


def _read_exactly(fd: int, n: int) -> bytes:
    chunks: list[bytes] = []
    while n:
        chunk = os.read(fd, n)
        if not chunk:
            raise EOFError("the helper closed its pipe")
        chunks.append(chunk)
        n -= len(chunk)
    return b"".join(chunks)
