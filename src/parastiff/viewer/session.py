"""A Meshcat server started as a child process, and stopped for sure.

:class:`ViewerSession` runs the script ``meshcat_server.py`` next to this module (Meshcat's
bridge, its web page listening on one address: 127.0.0.1 unless told otherwise)
in its own process group, reads its ZeroMQ and web URLs with a time limit, and
connects a ``meshcat.Visualizer`` to it (``vis.window.server_proc`` is that
process). Leaving the ``with`` block, calling :meth:`ViewerSession.close`, or the
interpreter exiting stops the process group (SIGTERM, then SIGKILL after a grace
period). The server also goes when this process goes without stopping it (SIGKILL,
a crash): it exits at the end of its standard input, a pipe only this process
writes to, and on Linux the kernel sends it SIGTERM when the thread that started
it ends (``PR_SET_PDEATHSIG``; used only from the main thread, whose end is the
process's). The server picks free ports itself (7000 and up for the web page,
6000 and up for ZeroMQ), so a busy port moves it to the next free one.
"""

from __future__ import annotations

import atexit
import contextlib
import ctypes
import os
import selectors
import signal
import site
import subprocess
import sys
import tempfile
import threading
import time
from collections.abc import Callable
from pathlib import Path
from types import ModuleType, TracebackType
from typing import Any

from ..errors import ParastiffError
from ._deps import import_meshcat
from .hosts import LOOPBACK, check_host

START_TIMEOUT = 30.0
"""Seconds the server may take to print its URLs."""
REPLY_TIMEOUT_MS = 30_000
"""Milliseconds the server may take to answer one command."""
STOP_GRACE = 5.0
"""Seconds between SIGTERM and SIGKILL when stopping the server."""
SERVER_SCRIPT = Path(__file__).with_name("meshcat_server.py")
"""The server's program, run as a script (``-P``: its folder is not put on sys.path), so it imports Meshcat and nothing of parastiff."""
PR_SET_PDEATHSIG = 1
"""prctl(2) option: the signal the calling process gets when the thread that created it ends (Linux)."""


class ViewerServerError(ParastiffError):
    """The Meshcat server did not start, or stopped answering."""


class ViewerSession:
    """A running Meshcat server and a visualizer connected to it.

    Use it as a context manager::

        with ViewerSession() as session:
            show(cfg, result, viewer=session)
            print(session.url)

    Args:
        start_timeout: seconds the server may take to print its URLs.
        host: the address the web page (and its WebSocket) listens on. The default,
            127.0.0.1, serves this machine only; any other address (``"0.0.0.0"``:
            every interface) serves whoever reaches it, without authentication.
            The ZeroMQ command port always listens on 127.0.0.1.

    Attributes:
        visualizer: the ``meshcat.Visualizer``.
        process: the server process (``visualizer.window.server_proc``).
        url: the page to open in a browser.
        host: the address the web page listens on.

    Raises:
        InvalidInputError: ``host`` is not an address of this machine.
        ViewerServerError: the server did not print its URLs in time, or exited.

    """

    def __init__(self, start_timeout: float = START_TIMEOUT, host: str = LOOPBACK) -> None:
        meshcat = import_meshcat()
        check_host(host)
        self.host = host
        self._log = tempfile.TemporaryFile()
        self.process = subprocess.Popen(
            [sys.executable, "-P", "-u", str(SERVER_SCRIPT), "--host", host],
            stdout=subprocess.PIPE,
            stderr=self._log,
            stdin=subprocess.PIPE,  # never written: its end of file tells the server that this process is gone
            env=_server_environment(meshcat),
            start_new_session=True,  # its own process group: a Ctrl-C in a notebook does not kill it, close() does
            preexec_fn=_die_with_parent(),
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
        if self.process.stdin is not None:
            with contextlib.suppress(OSError):
                self.process.stdin.close()  # end of input: the server stops by itself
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


def _server_environment(meshcat: ModuleType) -> dict[str, str]:
    """The environment of the server: ours, and the folder holding this ``meshcat`` first on PYTHONPATH.

    The folder is added only when the server (the same interpreter) would not search
    it anyway, i.e. when a program put it on ``sys.path`` itself; as Meshcat's own launcher does.
    """
    env = dict(os.environ)
    root = Path(str(meshcat.__file__)).resolve().parents[1]
    path = [folder for folder in env.get("PYTHONPATH", "").split(os.pathsep) if folder]
    searched = {Path(folder).resolve() for folder in [*site.getsitepackages(), site.getusersitepackages(), *path]}
    if root not in searched:
        env["PYTHONPATH"] = os.pathsep.join([str(root), *path])
    return env


def _die_with_parent() -> Callable[[], None] | None:
    """A ``preexec_fn`` that has the kernel SIGTERM the child when this process ends (Linux, main thread), else None.

    The signal comes when the *thread* that forked the child ends, so it is asked
    for only from the main thread; from other threads the end of the server's
    standard input alone stops it. Right after ``prctl`` the child checks that
    its parent is still the process that started it: had the parent died
    between the fork and ``prctl``, no signal would come, and the child exits.
    """
    if not sys.platform.startswith("linux") or threading.current_thread() is not threading.main_thread():
        return None
    try:
        prctl = ctypes.CDLL(None, use_errno=True).prctl
    except (OSError, AttributeError):
        return None
    prctl.argtypes = [ctypes.c_int, ctypes.c_ulong, ctypes.c_ulong, ctypes.c_ulong, ctypes.c_ulong]
    prctl.restype = ctypes.c_int
    parent, sigterm = os.getpid(), int(signal.SIGTERM)

    def preexec() -> None:  # runs in the child between fork and exec: nothing but these two calls
        prctl(PR_SET_PDEATHSIG, sigterm, 0, 0, 0)
        if os.getppid() != parent:
            os._exit(1)

    return preexec


def _window_class() -> type:
    from meshcat.visualizer import ViewerWindow

    class Window(ViewerWindow):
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
