"""``parastiff inspect`` as a child process for the tests and the benchmark: started, asked, stopped, and checked gone.

The server runs as the command line runs it (``python -m parastiff inspect --port 0``);
its first line of output gives the page's URL. :meth:`InspectorProcess.stop` sends
SIGTERM and waits; :meth:`InspectorProcess.leftovers` lists the processes of the
server's tree (the Meshcat server included, recorded while it ran) still alive.
"""

from __future__ import annotations

import json
import os
import re
import selectors
import signal
import subprocess
import sys
import time
import urllib.error
import urllib.request
from pathlib import Path
from typing import Any

import psutil

from .conftest import python_stacks

SRC = Path(__file__).resolve().parents[1] / "src"
START_TIMEOUT = 90.0  # [s] loading, the Meshcat server and the batch kernel's compilation on a shared 2-core machine
STOP_TIMEOUT = 60.0  # [s] a bound on a hang, not a speed: a stop takes ~0.3 s, more on a machine loaded by parallel suites


class InspectorProcess:
    """A running ``parastiff inspect``."""

    def __init__(self, *args: str, env: dict[str, str] | None = None) -> None:
        environ = {**os.environ, "PYTHONPATH": os.pathsep.join([str(SRC), os.environ.get("PYTHONPATH", "")]), **(env or {})}
        self.process = subprocess.Popen(
            [sys.executable, "-m", "parastiff", "inspect", "--port", "0", *args],
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            env=environ,
            start_new_session=True,
        )
        self.first_line = self._read_line(START_TIMEOUT)
        match = re.search(r"http://\S+", self.first_line)
        if match is None:
            self.stop()
            raise RuntimeError(f"parastiff inspect printed no URL: {self.first_line!r} {self.output()[1][-500:]!r}")
        self.url = match.group(0)
        self.base = self.url.split("/?")[0].rstrip("/")
        self.tree = [psutil.Process(self.process.pid), *psutil.Process(self.process.pid).children(recursive=True)]

    def _read_line(self, timeout: float) -> str:
        assert self.process.stdout is not None
        fd = self.process.stdout.fileno()
        data = b""
        deadline = time.monotonic() + timeout
        with selectors.DefaultSelector() as selector:
            selector.register(fd, selectors.EVENT_READ)
            while b"\n" not in data and time.monotonic() < deadline:
                if selector.select(max(0.0, deadline - time.monotonic())):
                    chunk = os.read(fd, 1)
                    if not chunk:
                        break
                    data += chunk
        return data.decode("utf-8", "replace")

    def call(self, path: str, body: Any = None, raw: bytes | None = None) -> tuple[int, Any]:
        """(status, decoded JSON or text) of GET ``path`` (no body) or POST ``path`` with ``body`` as JSON or ``raw`` bytes."""
        data = raw if raw is not None else None if body is None else json.dumps(body).encode()
        headers = {} if data is None else {"Content-Type": "application/json"}  # the API takes JSON bodies only
        request = urllib.request.Request(self.base + path, data=data, method="GET" if data is None else "POST", headers=headers)
        try:
            with urllib.request.urlopen(request, timeout=60) as response:
                status, payload, kind = response.status, response.read(), response.headers.get("Content-Type", "")
        except urllib.error.HTTPError as exc:
            status, payload, kind = exc.code, exc.read(), exc.headers.get("Content-Type", "")
        text = payload.decode("utf-8")
        return status, json.loads(text) if kind.startswith("application/json") else text

    def stop(self, sig: int = signal.SIGTERM) -> int:
        """Send ``sig`` and wait for the exit status."""
        if self.process.poll() is None:
            self.process.send_signal(sig)
        try:
            return self.process.wait(timeout=STOP_TIMEOUT)
        except subprocess.TimeoutExpired as exc:
            stacks = python_stacks(self.process.pid)
            os.killpg(self.process.pid, signal.SIGKILL)
            self.process.wait()
            raise AssertionError(f"the process did not stop in {STOP_TIMEOUT:g} s after signal {sig}; its stacks:\n{stacks}") from exc

    def output(self) -> tuple[str, str]:
        """What the process printed (stdout after the first line, stderr); call after it stopped."""
        out, err = self.process.communicate(timeout=STOP_TIMEOUT)
        return out.decode("utf-8", "replace"), err.decode("utf-8", "replace")

    def leftovers(self, wait: float = 5.0) -> list[int]:
        """Pids of the server's recorded process tree still running (zombies count as gone) after up to ``wait`` s."""
        deadline = time.monotonic() + wait
        while True:
            alive = [p.pid for p in self.tree if _alive(p)]
            if not alive or time.monotonic() > deadline:
                return alive
            time.sleep(0.1)


def _alive(process: psutil.Process) -> bool:
    try:
        return process.is_running() and process.status() != psutil.STATUS_ZOMBIE
    except psutil.NoSuchProcess:
        return False
