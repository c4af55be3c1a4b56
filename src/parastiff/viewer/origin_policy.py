"""Which requests a local server of parastiff answers: its own host names, its own origin, JSON bodies.

A page on any web site the user visits can send requests to 127.0.0.1: a cross-site POST
of ``text/plain`` needs no CORS preflight, and through DNS rebinding (a name that resolves
first to the attacker and then to 127.0.0.1) the page's requests carry a matching Host and
Origin of the attacker's name. So both the inspector and the Meshcat server it starts refuse:

- a ``Host`` that is not an allowed name (the loopback names and addresses, the address
  the server was told to listen on; for a wildcard address every address of this
  machine and its host name), whatever the port: 403;
- a POST, or a WebSocket upgrade, whose ``Origin`` is not the server's own (scheme
  ``http``, the same host and port as the ``Host`` header): 403. A request with no
  Origin (a script, curl) is served when its Host is allowed;
- a POST to ``/api/`` whose body is not ``application/json``: 415.

This module imports the standard library and tornado only: the Meshcat server process (a
script, with Meshcat's tornado) loads it by its path, and the inspector imports it.
"""

from __future__ import annotations

import ipaddress
import json
import socket
from collections.abc import Iterable, Mapping
from typing import Any
from urllib.parse import urlsplit

import tornado.web

LOOPBACK_NAMES = frozenset({"localhost", "127.0.0.1", "::1"})
"""Names of this machine that no other machine answers to."""
WILDCARDS = frozenset({"0.0.0.0", "::", ""})
"""Listening addresses that mean "every interface"."""


def allowed_hosts(listening: str, extra: Iterable[str] = ()) -> frozenset[str]:
    """The host names (lower case, IPv6 without brackets) a server listening on ``listening`` answers to."""
    names = set(LOOPBACK_NAMES) | {_bare(listening)} | {_bare(name) for name in extra}
    if listening in WILDCARDS:
        hostname = socket.gethostname()
        names |= {hostname.lower(), socket.getfqdn(hostname).lower()}
        try:
            names |= {str(info[4][0]).split("%")[0].lower() for info in socket.getaddrinfo(hostname, None)}
        except OSError:
            pass
    return frozenset(name for name in names if name not in WILDCARDS)


def refusal(method: str, path: str, headers: Mapping[str, str], allowed: frozenset[str]) -> tuple[int, str] | None:
    """(HTTP status, reason) to refuse a request with, or None to serve it; ``headers`` as received (any case)."""
    lowered = {key.lower(): value for key, value in headers.items()}
    host = lowered.get("host")
    if host is None or _host_name(host) not in allowed and not _is_loopback_address(_host_name(host)):
        return 403, f"the Host {str(host)[:80]!r} is not a name of this server; open the address parastiff printed"
    origin = lowered.get("origin")
    upgrade = lowered.get("upgrade", "").lower() == "websocket"
    if origin is not None and (method.upper() == "POST" or upgrade) and not same_origin(origin, host):
        return 403, f"a request from {origin[:80]!r}, another origin, is refused"
    if method.upper() == "POST" and path.startswith("/api/"):
        kind = lowered.get("content-type", "").split(";", 1)[0].strip().lower()
        if kind != "application/json":
            return 415, f"the body must be application/json, not {kind[:80] or 'untyped'}"
    return None


def same_origin(origin: str, host: str) -> bool:
    """Whether ``origin`` (a browser's Origin header) is ``http://`` + the ``host`` header (host and port)."""
    try:
        parts = urlsplit(origin.strip())
        port = parts.port
    except ValueError:
        return False
    if parts.scheme != "http" or parts.hostname is None:
        return False
    theirs = (parts.hostname.lower(), port or 80)
    ours = (_host_name(host), _port(host) or 80)
    return theirs == ours


def _bare(name: str) -> str:
    return name.strip().strip("[]").lower()


def _host_name(header: str) -> str:
    """The host of a Host header value, lower case, IPv6 without brackets and port."""
    value = header.strip().lower()
    if value.startswith("["):
        return value[1 : value.find("]")] if "]" in value else value
    return value.rsplit(":", 1)[0] if value.count(":") == 1 else value


def _port(header: str) -> int | None:
    value = header.strip()
    tail = value.rsplit("]", 1)[-1] if value.startswith("[") else (value if value.count(":") == 1 else "")
    if ":" not in tail:
        return None
    try:
        return int(tail.rsplit(":", 1)[1])
    except ValueError:
        return None


def _is_loopback_address(name: str) -> bool:
    """127.0.0.0/8 and ::1 (a name such as ``evil.example`` is not an address)."""
    try:
        return ipaddress.ip_address(name).is_loopback
    except ValueError:
        return False


class RefusedHandler(tornado.web.RequestHandler):
    """A request :func:`refusal` refuses: its status and one JSON line, whatever the method."""

    def initialize(self, status: int, reason: str) -> None:
        """Keep the refusal."""
        self.status, self.reason = status, reason

    def prepare(self) -> None:
        """Answer every method with the refusal."""
        self.set_status(self.status)
        self.set_header("Content-Type", "application/json; charset=utf-8")
        self.set_header("Cache-Control", "no-store")
        self.finish(json.dumps({"error": self.reason}))


def guard_application(app: tornado.web.Application, allowed: frozenset[str]) -> tornado.web.Application:
    """Route a request of ``app`` to its handler only when :func:`refusal` lets it pass, else to :class:`RefusedHandler`."""
    route = app.find_handler

    def find_handler(request: Any, **kwargs: Any) -> Any:
        refused = refusal(request.method or "", request.path, request.headers, allowed)
        if refused is not None:
            return app.get_handler_delegate(request, RefusedHandler, {"status": refused[0], "reason": refused[1]})
        return route(request, **kwargs)

    app.find_handler = find_handler  # type: ignore[method-assign]
    return app
