"""``parastiff view`` and the Meshcat server's lifecycle, with a real server.

Every server started here must be gone when its command or session ends: normal
end, an error, Ctrl-C (SIGINT), SIGTERM and SIGKILL of ``parastiff view`` (then
the server goes by itself), its listening sockets with it. A busy web port moves
the server to the next free one.
"""

from __future__ import annotations

import contextlib
import math
import os
import re
import signal
import socket
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

import pytest

from parastiff.cli.main import main

from .conftest import python_stacks

POSE = "0,0,0.43,pi/9,pi/9,0"
WRENCH = "1,1,-1,1,1,1"
STOP_TIMEOUT = 60.0  # [s] a bound on a hang, not a speed: SIGTERM grace (5 s) plus a machine loaded by parallel suites
PID_LINE = re.compile(r"Meshcat server pid (\d+)")
LISTEN = "0A"  # TCP state "listening" in /proc/net/tcp and tcp6


pytestmark = pytest.mark.usefixtures("meshcat")  # every test here needs Meshcat (conftest.py)


def gone(pid: int, timeout: float = STOP_TIMEOUT) -> bool:
    """Whether process ``pid`` has exited (or is a zombie awaiting its parent) within ``timeout`` s."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        try:
            state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
        except OSError:
            return True
        if state == "Z":
            return True
        time.sleep(0.05)
    return False


def listening_sockets(pid: int) -> dict[str, tuple[str, str, int]]:
    """The TCP sockets process ``pid`` listens on: inode -> (table "tcp" or "tcp6", local address as /proc writes it, port).

    /proc/net/tcp writes an IPv4 address as 8 hex digits in host byte order
    (127.0.0.1 is 0100007F on a little-endian machine) and the port as 4 hex digits.
    """
    inodes = set()
    for fd in Path(f"/proc/{pid}/fd").iterdir():
        with contextlib.suppress(OSError):
            target = os.readlink(fd)
            if target.startswith("socket:["):
                inodes.add(target[len("socket:[") : -1])
    return {inode: entry for inode, entry in listening_table().items() if inode in inodes}


def listening_table() -> dict[str, tuple[str, str, int]]:
    """Every listening TCP socket of this network namespace: inode -> (table, local address, port)."""
    found = {}
    for table in ("tcp", "tcp6"):
        with contextlib.suppress(OSError):
            for line in Path(f"/proc/net/{table}").read_text().splitlines()[1:]:
                fields = line.split()
                address, port = fields[1].split(":")
                if fields[3] == LISTEN:
                    found[fields[9]] = (table, address, int(port, 16))
    return found


def still_listening(sockets: dict[str, tuple[str, str, int]], timeout: float = STOP_TIMEOUT) -> dict[str, tuple[str, str, int]]:
    """Those of ``sockets`` (from :func:`listening_sockets`) still listening after up to ``timeout`` s.

    A process killed by a signal shows as a zombie once its main thread has
    exited, a moment before its other threads (ZeroMQ's) are gone and its
    sockets closed: hence the wait.
    """
    deadline = time.monotonic() + timeout
    while True:
        left = {inode: sockets[inode] for inode in set(sockets) & set(listening_table())}
        if not left or time.monotonic() > deadline:
            return left
        time.sleep(0.05)


def test_static_html(tmp_path, capsys):
    out = tmp_path / "paper.html"
    assert main(["view", "paper_6sps", "--pose", POSE, "--wrench", WRENCH, "--static", str(out)]) == 0
    printed = capsys.readouterr().out
    assert "mm/N" in printed and f"wrote {out}" in printed
    page = out.read_text(encoding="utf-8")
    assert page.lstrip().lower().startswith("<!doctype html") or "<html" in page[:500].lower()
    assert "parastiff-legend" in page and "red = tension" in page
    assert list(tmp_path.iterdir()) == [out]  # no temporary file left by the atomic write


def test_live_page_for_a_while_then_stopped(capsys):
    assert main(["view", "--pose", POSE, "--wrench", WRENCH, "--duration", "0.5"]) == 0
    printed = capsys.readouterr().out
    assert re.search(r"open http://127\.0\.0\.1:\d+/static/", printed)
    pid = int(PID_LINE.search(printed).group(1))
    assert gone(pid)


def test_sweep_static(tmp_path, capsys):
    out = tmp_path / "sweep.html"
    assert main(["view", "--pose", "0,0,0.42,0,0,0", "--sweep", POSE, "--frames", "4", "--wrench", WRENCH, "--static", str(out)]) == 0
    assert "sweep of 4 poses" in capsys.readouterr().out and out.stat().st_size > 100_000
    poses = tmp_path / "poses.txt"
    poses.write_text("# x y z roll pitch yaw\n0,0,0.42,0,0,0\n0,0,0.44,0,0,0  # up\n0,0,0.44,0.1,0,0\n", encoding="utf-8")
    assert main(["view", "--sweep", str(poses), "--static", str(out)]) == 0
    assert "sweep of 3 poses" in capsys.readouterr().out


def test_sweep_poses_by_name():
    from parastiff.cli.commands.view import sweep_poses

    poses = sweep_poses({"roll": 0.0, "pitch": 0.0}, "roll=0.2,pitch=-0.1", 3)
    assert poses == [{"roll": 0.0, "pitch": 0.0}, {"roll": 0.1, "pitch": -0.05}, {"roll": 0.2, "pitch": -0.1}]


@pytest.mark.parametrize(
    "argv, message",
    [
        (["view", "--pose", "0,0,5,0,0,0", "--duration", "0"], "stroke"),  # unreachable pose: before any server starts
        (["view", "--sweep", "roll=0.1", "--duration", "0"], "same form as --pose"),
        (["view", "--sweep", POSE, "--frames", "1", "--duration", "0"], "--frames"),
        (["view", "--force-scale", "-1", "--duration", "0"], "force_scale"),
        (["view", "--duration", "-2"], "--duration"),
    ],
)
def test_bad_input_is_one_line(argv, message, capsys):
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert err.startswith("parastiff: error:") and message in err and err.count("\n") == 1


def start_view(**popen: object) -> subprocess.Popen:
    """``parastiff view`` of the default model at POSE under WRENCH, in a session of its own (text pipes)."""
    code = "import sys; from parastiff.cli.main import main; sys.exit(main(sys.argv[1:]))"
    return subprocess.Popen(
        [sys.executable, "-c", code, "view", "--pose", POSE, "--wrench", WRENCH],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        start_new_session=True,
        **popen,
    )


def test_sigint_stops_the_server_also_when_started_with_sigint_ignored():
    # A background job of a shell without job control (or nohup) starts with SIGINT ignored, and
    # Python then installs no KeyboardInterrupt; parastiff view takes SIGINT itself while serving.
    proc = start_view(preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_IGN))
    try:
        deadline = time.monotonic() + 120.0
        line = ""
        while not PID_LINE.search(line) and time.monotonic() < deadline:
            line = proc.stdout.readline()
            if not line:
                break
        assert PID_LINE.search(line), proc.stderr.read() if proc.poll() is not None else "no server pid printed"
        os.kill(proc.pid, signal.SIGINT)
        try:
            assert proc.wait(timeout=STOP_TIMEOUT) == 130
        except subprocess.TimeoutExpired:
            pytest.fail(f"parastiff view did not stop in {STOP_TIMEOUT:g} s; its stacks:\n{python_stacks(proc.pid)}")
        assert "interrupted" in proc.stderr.read()
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
        proc.stdout.close()
        proc.stderr.close()


@pytest.mark.parametrize(
    "sig, status",
    [  # SIGINT daily; the others are each a server process started, signalled and reaped
        (signal.SIGINT, 130),
        pytest.param(signal.SIGTERM, 130, marks=pytest.mark.slow),
        pytest.param(signal.SIGKILL, -signal.SIGKILL, marks=pytest.mark.slow),
    ],
    ids=["SIGINT", "SIGTERM", "SIGKILL"],
)
def test_signal_stops_the_server(sig, status):
    """The server and its listening sockets are gone after ``parastiff view`` is interrupted, terminated or killed.

    SIGINT and SIGTERM: parastiff stops the server on its way out. SIGKILL: parastiff
    does nothing; the server gets SIGTERM from the kernel (PR_SET_PDEATHSIG) and sees
    its standard input end. Sockets are told apart by inode, so another server that
    takes the same port meanwhile (tests run in parallel on this machine) does not count.
    """
    proc = start_view()
    try:
        pid = None
        deadline = time.monotonic() + 120.0
        while pid is None and time.monotonic() < deadline:
            line = proc.stdout.readline()
            if not line:
                break
            match = PID_LINE.search(line)
            pid = int(match.group(1)) if match else None
        assert pid is not None, proc.stderr.read() if proc.poll() is not None else "no server pid printed"
        served = int(re.search(r":(\d+)/static/", line).group(1))
        sockets = listening_sockets(pid)
        assert served in {port for _, _, port in sockets.values()}, sockets
        os.kill(proc.pid, sig)
        try:
            assert proc.wait(timeout=STOP_TIMEOUT) == status
        except subprocess.TimeoutExpired:
            pytest.fail(f"parastiff view did not stop in {STOP_TIMEOUT:g} s after {sig!r}; its stacks:\n{python_stacks(proc.pid)}")
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
        proc.stdout.close()
        outlived = pid is not None and not gone(pid)
        if outlived:
            os.kill(pid, signal.SIGKILL)  # the test fails below, and leaves nothing running
    assert not outlived, f"the Meshcat server (pid {pid}) outlived parastiff view by {STOP_TIMEOUT:g} s"
    assert not still_listening(sockets)
    if sig != signal.SIGKILL:
        assert "interrupted" in proc.stderr.read()
    proc.stderr.close()


def test_session_stopped_on_error():
    from parastiff.viewer import ViewerSession

    with pytest.raises(RuntimeError, match="boom"):
        with ViewerSession() as session:
            pid = session.process.pid
            raise RuntimeError("boom")
    assert gone(pid)
    session.close()  # idempotent


def test_busy_port_moves_to_a_free_one():
    from parastiff.viewer import ViewerSession

    blocker = socket.socket()
    port = 7000
    while True:  # the first port the server would try that is free now: hold it
        try:
            blocker.bind(("127.0.0.1", port))
            break
        except OSError:
            port += 1
    blocker.listen(1)
    try:
        with ViewerSession() as session:
            served = int(re.search(r":(\d+)/", session.url).group(1))
            assert served != port
            with urllib.request.urlopen(session.url, timeout=30) as reply:
                assert reply.status == 200 and b"meshcat" in reply.read().lower()
            pid = session.process.pid
    finally:
        blocker.close()
    assert gone(pid)


def test_show_reuses_the_default_viewer(paper_mech):
    from parastiff.viewer import close_default_session, default_session, show

    cfg = paper_mech.at([0.0, 0.0, 0.43, math.pi / 9, math.pi / 9, 0.0])
    try:
        first = show(cfg, cfg.analyze([1, 1, -1, 1, 1, 1]))
        session = default_session()
        second = show(cfg, cfg.analyze([0, 0, -10, 0, 0, 0]))
        assert default_session() is session and session.running
        assert first.paths() != second.paths() or first.limb_forces != second.limb_forces
        pid = session.process.pid
    finally:
        close_default_session()
    assert gone(pid)


def test_missing_meshcat_gives_the_install_hint():
    code = (
        "import sys; sys.modules['meshcat'] = None\n"
        "from parastiff.errors import OptionalDependencyError\n"
        "from parastiff.viewer import ViewerSession\n"
        "try:\n    ViewerSession()\nexcept OptionalDependencyError as exc:\n    print(exc)\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert "pip install parastiff[viewer]" in out.stdout, out.stderr
