"""The Meshcat server process: meshcat's ZeroMQ-to-WebSocket bridge with its web page on one address.

:class:`~parastiff.viewer.session.ViewerSession` runs this file as a script,
``python -P -u meshcat_server.py --host HOST``: it imports Meshcat and the standard
library only (a test checks), so that it starts as fast as Meshcat's. It prints
``zmq_url=...`` and ``web_url=...`` as ``python -m meshcat.servers.zmqserver``
does, and differs from it (meshcat 0.3.2) in two ways:

- the web page (HTTP and its WebSocket share one port) listens on HOST only.
  Meshcat's own server calls ``app.listen(port)`` with no address, which binds
  every interface (0.0.0.0 and ::); its ``host`` argument only names the URL.
  The ZeroMQ port that takes drawing commands listens on 127.0.0.1 whatever HOST is:
  only this machine sends commands, a browser needs the web port alone;
- it answers only requests of its own: a Host that is a name of this server and, for a
  WebSocket upgrade, an Origin of its own (:mod:`parastiff.viewer.origin_policy`, loaded
  by path: this file runs as a script); a page on another site cannot drive the scene;
- it keeps one message per property of a scene node, the last. Meshcat's server appends
  every ``set_property`` to the node and sends the whole list to each new page: a slider
  moved 2000 times in the inspector (a colour per limb per move) grew what a new page
  receives from 39 KB to 7.9 MB, and the saved static page with it;
- it exits when its standard input reaches end of file. The process that started
  it holds the write end of that pipe and never writes, so the end of file comes
  when that process closes it or is gone, however it ended (SIGKILL included).

Ports: the first free one from 7000 (web) and 6000 (ZeroMQ) upwards, as in Meshcat.
"""

from __future__ import annotations

import argparse
import errno
import importlib.util
import os
import sys
from pathlib import Path
from typing import Any

import umsgpack
from meshcat.servers.tree import find_node
from meshcat.servers.zmqserver import ZMQWebSocketBridge


def _origin_policy() -> Any:
    """The module :mod:`parastiff.viewer.origin_policy` beside this file (standard library and tornado), loaded by its path."""
    spec = importlib.util.spec_from_file_location("parastiff_origin_policy", Path(__file__).with_name("origin_policy.py"))
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


POLICY = _origin_policy()


LOOPBACK = "127.0.0.1"
"""The address of the ZeroMQ port, and the default one of the web page."""
WILDCARDS = {"0.0.0.0": LOOPBACK, "::": "::1"}
"""Addresses that mean "every interface", and the address the printed URL uses for each."""


def url_host(host: str) -> str:
    """The host part of a URL for a page listening on ``host``: wildcards become loopback, IPv6 goes in brackets."""
    shown = WILDCARDS.get(host, host)
    return f"[{shown}]" if ":" in shown else shown


class HostBridge(ZMQWebSocketBridge):  # meshcat has no type information
    """Meshcat's bridge with ZeroMQ on 127.0.0.1 and the web page listening on ``web_host`` only."""

    def __init__(self, web_host: str) -> None:
        self.web_host = web_host  # read by make_app(), which the base __init__ calls first
        super().__init__(host=LOOPBACK)  # the base binds ZeroMQ to tcp://{host}:port
        self.web_url = f"http://{url_host(web_host)}:{self.fileserver_port}/static/"

    def handle_zmq(self, frames: list[bytes]) -> None:
        """Meshcat's handling of a command; then, for a ``set_property``, only the last message per property stays."""
        super().handle_zmq(frames)
        if len(frames) == 3 and frames[0] == b"set_property":
            path = [part for part in frames[1].decode("utf-8").split("/") if part]
            node = find_node(self.tree, path)
            node.properties = latest_per_property(node.properties)

    def make_app(self) -> Any:
        """Meshcat's application, whose ``listen(port)`` binds ``web_host`` instead of every interface."""
        app = super().make_app()
        listen_everywhere = app.listen
        POLICY.guard_application(app, POLICY.allowed_hosts(self.web_host))

        def listen(port: int, **kwargs: Any) -> Any:
            try:
                return listen_everywhere(port, address=self.web_host, **kwargs)
            except OSError as exc:
                if exc.errno == errno.EADDRINUSE:
                    raise  # meshcat's port search tries the next port
                raise RuntimeError(f"cannot listen on {self.web_host!r} port {port}: {exc}") from exc  # ends the search

        app.listen = listen
        return app


def latest_per_property(messages: list[bytes]) -> list[bytes]:
    """The last ``set_property`` message (msgpack) of each property, in the order of those last messages."""
    latest: dict[str, bytes] = {}
    for message in messages:
        try:
            key = str(umsgpack.unpackb(message).get("property"))
        except Exception:  # a message we cannot read is kept as it is
            key = f"unread {len(latest)}"
        latest.pop(key, None)
        latest[key] = message
    return list(latest.values())


def stop_at_end_of_input(bridge: HostBridge) -> None:
    """Stop the bridge's event loop when standard input reaches end of file (what arrives before is ignored)."""
    fd = sys.stdin.fileno()

    def readable(fd: int, events: int) -> None:
        if not os.read(fd, 4096):
            bridge.ioloop.remove_handler(fd)
            bridge.ioloop.stop()

    bridge.ioloop.add_handler(fd, readable, bridge.ioloop.READ)


def main(argv: list[str] | None = None) -> int:
    """Serve until standard input ends (or SIGTERM); print the two URLs first."""
    parser = argparse.ArgumentParser(description="Serve the Meshcat page on one address; stop when stdin ends")
    parser.add_argument("--host", default=LOOPBACK, help=f"address the web page listens on (default {LOOPBACK})")
    args = parser.parse_args(argv)
    bridge = HostBridge(args.host)
    print(f"zmq_url={bridge.zmq_url}")
    print(f"web_url={bridge.web_url}", flush=True)
    stop_at_end_of_input(bridge)
    try:
        bridge.run()
    except KeyboardInterrupt:
        pass
    return 0


if __name__ == "__main__":
    sys.exit(main())
