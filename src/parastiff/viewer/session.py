"""A Meshcat server started as a child process, and stopped for sure.

:class:`ViewerSession` starts ``meshcat.servers.zmqserver`` in its own process
group, reads its ZeroMQ and web URLs with a time limit, and connects a
``meshcat.Visualizer`` to it (``vis.window.server_proc`` is that process). Leaving
the ``with`` block, calling :meth:`ViewerSession.close`, or the interpreter exiting
stops the process group (SIGTERM, then SIGKILL after a grace period). The server
picks free ports itself (7000 and up for the web page, 6000 and up for ZeroMQ), so
a busy port moves it to the next free one.
"""

from __future__ import annotations

import atexit
import contextlib
import os
import selectors
import signal
import subprocess
import sys
import tempfile
import time
from types import TracebackType
from typing import Any

from ..errors import ParastiffError
from ._deps import import_meshcat

START_TIMEOUT = 30.0
"""Seconds the server may take to print its URLs."""
REPLY_TIMEOUT_MS = 30_000
"""Milliseconds the server may take to answer one command."""
STOP_GRACE = 5.0
"""Seconds between SIGTERM and SIGKILL when stopping the server."""


class ViewerServerError(ParastiffError):
    """The Meshcat server did not start, or stopped answering."""


class ViewerSession:
    """A running Meshcat server and a visualizer connected to it.

    Use it as a context manager::

        with ViewerSession() as session:
            show(cfg, result, viewer=session)
            print(session.url)

    Attributes:
        visualizer: the ``meshcat.Visualizer``.
        process: the server process (``visualizer.window.server_proc``).
        url: the page to open in a browser.

    """

    def __init__(self, start_timeout: float = START_TIMEOUT) -> None:
        meshcat = import_meshcat()
        self._log = tempfile.TemporaryFile()
        self.process = subprocess.Popen(
            [sys.executable, "-u", "-m", "meshcat.servers.zmqserver"],
            stdout=subprocess.PIPE,
            stderr=self._log,
            stdin=subprocess.DEVNULL,
            start_new_session=True,  # its own process group: a Ctrl-C in a notebook does not kill it, close() does
        )
        atexit.register(self.close)
        try:
            zmq_url, web_url = self._read_urls(start_timeout)
            self.visualizer = meshcat.Visualizer(window=_Window(self.process, zmq_url, web_url))
        except BaseException:
            self.close()
            raise
        self.url = web_url

    def _read_urls(self, timeout: float) -> tuple[str, str]:
        assert self.process.stdout is not None
        fd = self.process.stdout.fileno()  # read the pipe unbuffered: select() sees only what is not yet read
        found: dict[str, str] = {}
        pending = b""
        deadline = time.monotonic() + timeout
        with selectors.DefaultSelector() as selector:
            selector.register(fd, selectors.EVENT_READ)
            while len(found) < 2:
                left = deadline - time.monotonic()
                if left <= 0:
                    raise ViewerServerError(f"the Meshcat server printed no URL within {timeout:g} s{self._log_tail()}")
                if not selector.select(left):
                    continue
                chunk = os.read(fd, 4096)
                if not chunk:
                    self.process.wait(timeout=STOP_GRACE)
                    status = self.process.returncode
                    raise ViewerServerError(f"the Meshcat server exited with status {status} before it was ready{self._log_tail()}")
                pending += chunk
                *lines, pending = pending.split(b"\n")
                for line in lines:
                    key, sep, value = line.decode("utf-8", "replace").strip().partition("=")
                    if sep and key in ("zmq_url", "web_url"):
                        found[key] = value
        return found["zmq_url"], found["web_url"]

    def _log_tail(self) -> str:
        with contextlib.suppress(OSError, ValueError):
            self._log.seek(0)
            text = self._log.read().decode("utf-8", "replace").strip().splitlines()
            if text:
                return ": " + " | ".join(text[-3:])
        return ""

    @property
    def running(self) -> bool:
        """Whether the server process is alive."""
        return self.process.poll() is None

    def close(self) -> None:
        """Stop the server's process group (idempotent)."""
        atexit.unregister(self.close)
        window = getattr(getattr(self, "visualizer", None), "window", None)
        socket = getattr(window, "zmq_socket", None)
        if socket is not None:
            socket.close(linger=0)
        stop_process_group(self.process, STOP_GRACE)
        if self.process.stdout is not None:
            self.process.stdout.close()
        self._log.close()

    def __enter__(self) -> ViewerSession:
        return self

    def __exit__(self, kind: type[BaseException] | None, value: BaseException | None, tb: TracebackType | None) -> None:
        self.close()


def stop_process_group(process: subprocess.Popen[Any], grace: float) -> None:
    """SIGTERM the process group led by ``process``, SIGKILL it after ``grace`` s, reap the leader."""
    if process.poll() is None:
        with contextlib.suppress(ProcessLookupError, PermissionError):
            os.killpg(process.pid, signal.SIGTERM)
        try:
            process.wait(timeout=grace)
        except subprocess.TimeoutExpired:
            with contextlib.suppress(ProcessLookupError, PermissionError):
                os.killpg(process.pid, signal.SIGKILL)
            process.wait(timeout=grace)
    with contextlib.suppress(ProcessLookupError, PermissionError):  # anything the server left in its group
        os.killpg(process.pid, signal.SIGKILL)


def _window_class() -> type:
    from meshcat.visualizer import ViewerWindow

    class Window(ViewerWindow):  # type: ignore[misc]
        """A ViewerWindow on a server this module started, with time limits on every reply."""

        def __init__(self, process: subprocess.Popen[Any], zmq_url: str, web_url: str) -> None:
            self.server_proc = process
            self.zmq_url = zmq_url
            self.web_url = web_url
            self.connect_zmq()

        def connect_zmq(self) -> None:
            import zmq

            self.zmq_socket = self.context.socket(zmq.REQ)
            self.zmq_socket.setsockopt(zmq.RCVTIMEO, REPLY_TIMEOUT_MS)
            self.zmq_socket.setsockopt(zmq.SNDTIMEO, REPLY_TIMEOUT_MS)
            self.zmq_socket.setsockopt(zmq.LINGER, 0)
            self.zmq_socket.connect(self.zmq_url)

    return Window


def _Window(process: subprocess.Popen[Any], zmq_url: str, web_url: str) -> Any:  # noqa: N802 - reads as the class it builds
    return _window_class()(process, zmq_url, web_url)
