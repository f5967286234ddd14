"""The editor server's gate: who may talk to it, and how much they may send.

The editor listens on 127.0.0.1, but a web page in the same browser can
still reach it: a cross-site ``text/plain`` POST needs no CORS preflight
(CSRF), and a page whose DNS name is re-pointed at 127.0.0.1 reads the
answers as its own (DNS rebinding). :class:`Gate` is a plain ASGI
middleware in front of the whole app that refuses, with 403 and before
the app sees anything:

* a ``Host`` header that is not the address the server was started on
  (``127.0.0.1:PORT`` or ``localhost:PORT``), on every request;
* on every request that is not ``GET``/``HEAD``: an ``Origin`` other than
  that address, a missing or wrong per-session token (header
  :data:`TOKEN_HEADER`; the page gets it in a ``<meta>`` tag), and a body
  that is not ``application/json`` (415).

Bodies are read here, chunk by chunk: a ``Content-Length`` over the limit is
refused (413) before a byte is read, a body that grows past it is cut off
there, and JSON nested deeper than :data:`MAX_JSON_DEPTH` is refused (422)
before the parser (whose recursion would end in a 500) runs.
"""

from __future__ import annotations

import hmac
import json
from collections.abc import Awaitable, Callable, Iterable, MutableMapping
from typing import Any

__all__ = ["Gate", "TOKEN_HEADER", "MAX_JSON_DEPTH", "json_depth_exceeds", "allowed_hosts"]

TOKEN_HEADER = "x-homebot-token"
"""The request header every write carries (lower case, as ASGI gives headers)."""

MAX_JSON_DEPTH = 32
"""Deepest nesting of a request's JSON (the editor's entities nest three deep)."""

Scope = MutableMapping[str, Any]
Message = MutableMapping[str, Any]
Receive = Callable[[], Awaitable[Message]]
Send = Callable[[Message], Awaitable[None]]
ASGIApp = Callable[[Scope, Receive, Send], Awaitable[None]]

_SAFE_METHODS = frozenset({"GET", "HEAD"})


def allowed_hosts(host: str, port: int) -> frozenset[str]:
    """The ``Host`` values of a server bound to ``host:port`` (loopback names are aliases).

    >>> sorted(allowed_hosts("127.0.0.1", 8000))
    ['127.0.0.1:8000', 'localhost:8000']
    """
    names = {host}
    if host in ("127.0.0.1", "localhost"):
        names |= {"127.0.0.1", "localhost"}
    return frozenset(f"{n}:{port}" for n in names)


def json_depth_exceeds(raw: bytes, limit: int = MAX_JSON_DEPTH) -> bool:
    """True when the JSON text ``raw`` nests arrays and objects deeper than ``limit``.

    Brackets inside strings do not count. Runs in one pass over the bytes,
    without recursion, so a hostile body cannot exhaust the stack here.

    >>> json_depth_exceeds(b'{"a": [[1]]}', 2), json_depth_exceeds(b'{"a": "[[[["}', 2)
    (True, False)
    """
    depth = 0
    in_string = False
    escaped = False
    for byte in raw:
        if in_string:
            if escaped:
                escaped = False
            elif byte == 0x5C:  # backslash
                escaped = True
            elif byte == 0x22:  # quote
                in_string = False
        elif byte == 0x22:
            in_string = True
        elif byte in (0x5B, 0x7B):  # [ {
            depth += 1
            if depth > limit:
                return True
        elif byte in (0x5D, 0x7D):  # ] }
            depth -= 1
    return False


class _Refuse(Exception):
    def __init__(self, status: int, message: str) -> None:
        super().__init__(message)
        self.status = status
        self.message = message


class Gate:
    """ASGI middleware: Host, Origin, token and content type checked; bodies bounded.

    Args:
        app: the application behind the gate.
        hosts: the accepted ``Host`` header values (see :func:`allowed_hosts`).
        token: the per-session secret every non-GET request must carry.
        max_body: the largest body read (bytes).
    """

    def __init__(self, app: ASGIApp, hosts: Iterable[str], token: str, max_body: int) -> None:
        self.app = app
        self.hosts = frozenset(h.lower() for h in hosts)
        self.origins = frozenset(f"http://{h}" for h in self.hosts)
        self.token = token
        self.max_body = max_body

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        headers = {k.decode("latin-1").lower(): v.decode("latin-1") for k, v in scope["headers"]}
        try:
            self._check(scope, headers)
            if scope["method"] in _SAFE_METHODS:
                await self.app(scope, receive, send)
                return
            body = await self._read(receive, headers)
        except _Refuse as r:
            await _answer(send, r.status, r.message)
            return
        replayed = False

        async def replay() -> Message:
            nonlocal replayed
            if not replayed:
                replayed = True
                return {"type": "http.request", "body": body, "more_body": False}
            return await receive()  # a disconnect, when the client goes away

        await self.app(scope, replay, send)

    def _check(self, scope: Scope, headers: dict[str, str]) -> None:
        host = headers.get("host", "").lower()
        if host not in self.hosts:
            raise _Refuse(403, "wrong Host header: this editor serves only its own address")
        if scope["method"] in _SAFE_METHODS:
            return
        origin = headers.get("origin")
        if origin is not None and origin.lower() not in self.origins:
            raise _Refuse(403, "cross-origin request refused")
        given = headers.get(TOKEN_HEADER, "")
        if not hmac.compare_digest(given.encode("latin-1"), self.token.encode("latin-1")):
            raise _Refuse(403, "missing or wrong session token (reload the editor page)")
        kind = headers.get("content-type", "").split(";")[0].strip().lower()
        if kind != "application/json":
            raise _Refuse(415, "expected Content-Type: application/json")

    async def _read(self, receive: Receive, headers: dict[str, str]) -> bytes:
        length = headers.get("content-length")
        if length is not None:
            try:
                declared = int(length)
            except ValueError:
                raise _Refuse(400, "bad Content-Length") from None
            if declared > self.max_body:
                raise _Refuse(413, f"request larger than {self.max_body} bytes")
        chunks: list[bytes] = []
        size = 0
        while True:
            message = await receive()
            if message["type"] == "http.disconnect":
                raise _Refuse(400, "the client went away")
            chunk = message.get("body", b"")
            size += len(chunk)
            if size > self.max_body:
                raise _Refuse(413, f"request larger than {self.max_body} bytes")
            chunks.append(chunk)
            if not message.get("more_body", False):
                break
        body = b"".join(chunks)
        if json_depth_exceeds(body):
            raise _Refuse(422, f"JSON nested deeper than {MAX_JSON_DEPTH} levels")
        return body


async def _answer(send: Send, status: int, message: str) -> None:
    payload = json.dumps({"error": message, "problems": []}).encode()
    await send(
        {
            "type": "http.response.start",
            "status": status,
            "headers": [
                (b"content-type", b"application/json"),
                (b"content-length", str(len(payload)).encode()),
                (b"connection", b"close"),
            ],
        }
    )
    await send({"type": "http.response.body", "body": payload})
