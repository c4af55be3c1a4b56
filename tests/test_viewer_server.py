"""The Meshcat server's addresses and its end, with real servers on loopback addresses only.

The web page listens on 127.0.0.1 unless told otherwise (Meshcat's own server
listens on 0.0.0.0 and ::); the ZeroMQ command port always on 127.0.0.1. The
server ends with the process that started it, through either of two mechanisms,
each tested alone here: the kernel's parent-death signal (Linux, main thread) and
the end of its standard input.
"""

from __future__ import annotations

import contextlib
import os
import re
import signal
import socket
import subprocess
import sys
import threading
import time
import urllib.request

import pytest

from parastiff.cli.main import main

from .test_cli_view import POSE, STOP_TIMEOUT, gone, listening_sockets, still_listening

LOOPBACK_HEX = "0100007F"  # 127.0.0.1 as /proc/net/tcp writes it (host byte order, little-endian machine)
SECOND_LOOPBACK = "127.0.0.2"  # also on the loopback interface (127.0.0.0/8): another address that stays on this machine
SECOND_LOOPBACK_HEX = "0200007F"
NOT_LOCAL = "203.0.113.7"  # TEST-NET-3 (RFC 5737): never an address of this machine
START_TIMEOUT = 120.0  # [s] a loaded, shared machine; a start takes ~1 s here


pytestmark = pytest.mark.usefixtures("meshcat")  # every test here needs Meshcat (conftest.py)


def web_port(url: str) -> int:
    return int(re.search(r":(\d+)/static/", url).group(1))


def non_loopback_addresses() -> list[str]:
    """This machine's IPv4 addresses that are not loopback ones (the interface a UDP socket would route through, its host name)."""
    found = set()
    with contextlib.suppress(OSError), socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as probe:
        probe.connect(("192.0.2.1", 9))  # UDP connect sends nothing: it only picks a route and a local address
        found.add(probe.getsockname()[0])
    with contextlib.suppress(OSError):
        found.update(socket.gethostbyname_ex(socket.gethostname())[2])
    return sorted(address for address in found if not address.startswith("127.") and address != "0.0.0.0")


def refused(address: str, port: int) -> bool:
    """Whether a TCP connection to ``address``:``port`` is refused (nothing listens there)."""
    with socket.socket(socket.AF_INET6 if ":" in address else socket.AF_INET) as client:
        client.settimeout(5.0)
        try:
            client.connect((address, port))
        except ConnectionRefusedError:
            return True
    return False


def ipv6_loopback() -> bool:
    """Whether ::1 is usable here (IPv6 may be disabled)."""
    try:
        with socket.socket(socket.AF_INET6) as probe:
            probe.bind(("::1", 0))
    except OSError:
        return False
    return True


def test_default_listens_on_loopback_only():
    from parastiff.viewer import ViewerSession

    with ViewerSession() as session:
        pid, port = session.process.pid, web_port(session.url)
        sockets = listening_sockets(pid)
        assert session.url.startswith("http://127.0.0.1:")
        with urllib.request.urlopen(session.url, timeout=30) as reply:
            assert reply.status == 200
        ipv6_refused = refused("::1", port) if ipv6_loopback() else True  # Meshcat's own server answers there
    print(f"server {pid} listens on {sorted(sockets.values())}")
    # two sockets, web page and ZeroMQ, both IPv4 127.0.0.1 and none on IPv6 (Meshcat's own server adds 0.0.0.0 and ::)
    assert len(sockets) == 2 and {(table, address) for table, address, _ in sockets.values()} == {("tcp", LOOPBACK_HEX)}, sockets
    assert port in {p for _, _, p in sockets.values()}
    assert ipv6_refused
    assert gone(pid)


def test_not_served_on_other_addresses():
    from parastiff.viewer import ViewerSession

    others = non_loopback_addresses()
    if not others:
        pytest.skip("this machine has no non-loopback IPv4 address to try the page from")
    with ViewerSession() as session:
        port = web_port(session.url)
        with urllib.request.urlopen(session.url, timeout=30) as reply:
            assert reply.status == 200  # served on 127.0.0.1 meanwhile
        # nothing else can listen on another address of this port while the server holds 127.0.0.1 (EADDRINUSE)
        answers = {address: refused(address, port) for address in others}
    print(f"port {port} from {answers} (True: refused)")
    assert all(answers.values()), answers


def test_host_chooses_the_web_address():
    from parastiff.viewer import ViewerSession

    try:
        with socket.socket() as probe:
            probe.bind((SECOND_LOOPBACK, 0))
    except OSError:
        pytest.skip(f"{SECOND_LOOPBACK} is not usable here (only Linux routes all of 127.0.0.0/8 to the loopback interface)")
    with ViewerSession(host=SECOND_LOOPBACK) as session:
        pid, port = session.process.pid, web_port(session.url)
        sockets = sorted(listening_sockets(pid).values(), key=lambda entry: entry[2] != port)  # the web page first
        assert session.url == f"http://{SECOND_LOOPBACK}:{port}/static/" and session.host == SECOND_LOOPBACK
        with urllib.request.urlopen(session.url, timeout=30) as reply:
            assert reply.status == 200 and b"meshcat" in reply.read().lower()
    assert len(sockets) == 2, sockets
    assert sockets[0] == ("tcp", SECOND_LOOPBACK_HEX, port)  # the page where asked
    assert sockets[1][:2] == ("tcp", LOOPBACK_HEX)  # ZeroMQ stays on 127.0.0.1
    assert gone(pid)


def test_cli_host(capsys):
    assert main(["view", "--host", "localhost", "--duration", "0.3"]) == 0
    captured = capsys.readouterr()
    assert re.search(r"open http://localhost:\d+/static/ .*on localhost", captured.out), captured.out
    assert "warning" not in captured.err  # a loopback name: no warning


@pytest.mark.parametrize("host", [NOT_LOCAL, "", "no such host name"])
def test_cli_bad_host_is_one_line(host, capsys):
    assert main(["view", "--pose", POSE, "--host", host, "--duration", "0"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("parastiff: error: --host ") and "not an address of this machine" in err and err.count("\n") == 1, err


def test_loopback_names():
    from parastiff.viewer.hosts import is_loopback

    assert all(is_loopback(host) for host in ("127.0.0.1", SECOND_LOOPBACK, "localhost"))
    assert not any(is_loopback(host) for host in ("0.0.0.0", "::", NOT_LOCAL, "", *non_loopback_addresses()))


def test_session_from_a_thread_outlives_the_thread():
    """The parent-death signal follows the thread that forked the server: none is asked for from a thread that ends."""
    from parastiff.viewer import ViewerSession

    started: list[ViewerSession] = []
    worker = threading.Thread(target=lambda: started.append(ViewerSession()))
    worker.start()
    worker.join(START_TIMEOUT)
    (session,) = started
    try:
        time.sleep(0.5)  # a parent-death signal would have arrived by now
        assert session.running
        with urllib.request.urlopen(session.url, timeout=30) as reply:
            assert reply.status == 200
        pid = session.process.pid
    finally:
        session.close()
    assert gone(pid)


# A program that starts a session, prints its server's pid and waits to be killed. In "thread" mode the
# session starts in a worker thread (no parent-death signal: the end of standard input alone stops the
# server); in "fork" mode a forked child keeps a copy of the pipe's write end open (the signal alone
# stops it: standard input does not end while that child lives).
KILLED_PROGRAM = """
import os, sys, threading, time
from parastiff.viewer import ViewerSession
if sys.argv[1] == "thread":
    box = []
    worker = threading.Thread(target=lambda: box.append(ViewerSession()))
    worker.start()
    worker.join()
    session = box[0]
else:
    session = ViewerSession()
    if os.fork() == 0:
        time.sleep(60)
        os._exit(0)
print(session.process.pid, flush=True)
time.sleep(120)
"""


@pytest.mark.parametrize(
    "mode", ["thread", pytest.param("fork", marks=pytest.mark.slow)]
)  # fork: a server process started, signalled and reaped
def test_server_goes_with_a_killed_process(mode):
    proc = subprocess.Popen([sys.executable, "-c", KILLED_PROGRAM, mode], stdout=subprocess.PIPE, text=True, start_new_session=True)
    pid = None
    try:
        line = proc.stdout.readline()
        assert line.strip().isdigit(), f"no server pid printed (status {proc.poll()})"
        pid = int(line)
        sockets = listening_sockets(pid)
        assert len(sockets) == 2
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait(timeout=STOP_TIMEOUT)
        assert gone(pid)
        assert not still_listening(sockets)
    finally:
        with contextlib.suppress(ProcessLookupError):
            os.killpg(proc.pid, signal.SIGKILL)  # the forked child of "fork" mode shares the group
        proc.wait()
        proc.stdout.close()
        if pid is not None and not gone(pid, timeout=1.0):
            os.kill(pid, signal.SIGKILL)  # the test failed: leave nothing running


def test_server_script_imports_only_meshcat():
    """The server runs as a script: no parastiff (nor numpy, Pinocchio) to import, so it starts as fast as Meshcat's own."""
    import ast

    from parastiff.viewer.session import SERVER_SCRIPT

    def imports(path):
        imported = set()
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.Import):
                imported |= {alias.name.split(".")[0] for alias in node.names}
            elif isinstance(node, ast.ImportFrom):
                assert node.level == 0, "a script has no package for a relative import"
                imported.add(str(node.module).split(".")[0])
        return imported - set(sys.stdlib_module_names)

    assert imports(SERVER_SCRIPT) == {"meshcat", "umsgpack"}  # umsgpack: Meshcat's own message format
    assert imports(SERVER_SCRIPT.with_name("origin_policy.py")) == {"tornado"}  # loaded by path: Meshcat's own tornado


def test_url_host():
    from parastiff.viewer.meshcat_server import url_host

    assert [url_host(h) for h in ("127.0.0.1", "0.0.0.0", "::", "::1", "localhost")] == [
        "127.0.0.1",
        "127.0.0.1",  # every interface: the URL names one that surely works here
        "[::1]",
        "[::1]",
        "localhost",
    ]


def test_ipv6_loopback_host():
    from parastiff.viewer import ViewerSession

    if not ipv6_loopback():
        pytest.skip("IPv6 is disabled here: ::1 is not usable")
    with ViewerSession(host="::1") as session:
        pid, port = session.process.pid, web_port(session.url)
        sockets = listening_sockets(pid)
        with urllib.request.urlopen(session.url, timeout=30) as reply:
            assert reply.status == 200
    assert session.url == f"http://[::1]:{port}/static/"
    # ::1 as /proc/net/tcp6 writes it: four 32-bit words, each in host byte order
    assert ("tcp6", "00000000000000000000000001000000", port) in sockets.values(), sockets
    assert gone(pid)


@pytest.mark.slow  # 4800 commands through a server process
def test_the_scene_a_new_page_receives_does_not_grow_with_property_updates():
    # Meshcat's own server appends every set_property to its node and replays the list to each new
    # page: the inspector recolours every limb at every move. Ours keeps the last message per
    # property, so after 400 recolourings of six nodes the replayed scene is the size it had after
    # 5 (within 5 %; the colours' digits differ, not their count).
    import meshcat.geometry as g

    from parastiff.viewer.meshcat_server import latest_per_property
    from parastiff.viewer.session import ViewerSession

    def scene_bytes(vis) -> int:
        vis.window.zmq_socket.send(b"get_scene")
        return len(vis.window.zmq_socket.recv())

    with ViewerSession() as session:
        vis = session.visualizer
        for i in range(6):
            vis[f"leg{i}"].set_object(g.Box([0.1, 0.1, 0.5]), g.MeshLambertMaterial(color=0x808080))
        sizes = []
        for move in range(400):
            for i in range(6):
                vis[f"leg{i}"].set_property("color", [move / 400, 0.2, 1 - move / 400, 1.0])
                vis[f"leg{i}"].set_property("visible", bool(move % 2))
            if move in (4, 399):
                sizes.append((scene_bytes(vis), len(vis.static_html())))
    (scene_early, page_early), (scene_late, page_late) = sizes
    assert abs(scene_late - scene_early) <= 0.05 * scene_early, sizes
    assert abs(page_late - page_early) <= 0.05 * page_early, sizes
    messages = [b"\x83\xa4type\xacset_property\xa8property\xa5color\xa5value\x01"] * 3
    assert latest_per_property(messages) == messages[:1]
