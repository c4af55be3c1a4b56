"""The inspector and the Meshcat server it starts answer only their own pages: Host, Origin and body type.

A web page the user visits can send requests to 127.0.0.1, and through DNS rebinding with a
Host and an Origin of its own name. Each refusal is tested on the policy itself and on a real
``parastiff inspect`` (HTTP and WebSocket upgrades, on the inspector's port and on Meshcat's).
"""

from __future__ import annotations

import base64
import http.client
import json
import os
import re

import psutil
import pytest

from parastiff.viewer.origin_policy import allowed_hosts, refusal, same_origin

from .conftest import require_module
from .inspector_process import InspectorProcess

ALLOWED = allowed_hosts("127.0.0.1")
JSON = {"Content-Type": "application/json"}


@pytest.mark.parametrize(
    "host, served",
    [
        ("127.0.0.1:8765", True),
        ("localhost:8765", True),
        ("LOCALHOST", True),
        ("[::1]:8765", True),
        ("127.0.0.2:80", True),  # all of 127.0.0.0/8 is this machine
        ("evil.example:8765", False),
        ("evil.example", False),
        ("127.0.0.1.evil.example:8765", False),
        ("", False),
    ],
)
def test_the_host_must_be_a_name_of_this_server(host, served):
    assert (refusal("GET", "/api/model", {"Host": host}, ALLOWED) is None) is served
    assert (refusal("GET", "/", {"Host": host}, ALLOWED) is None) is served


def test_a_request_without_a_host_is_refused():
    assert refusal("GET", "/", {}, ALLOWED)[0] == 403


def test_a_post_or_an_upgrade_from_another_origin_is_refused():
    own = {"Host": "127.0.0.1:8765", **JSON}
    assert refusal("POST", "/api/analyze", {**own, "Origin": "http://127.0.0.1:8765"}, ALLOWED) is None
    assert refusal("POST", "/api/analyze", own, ALLOWED) is None  # no Origin: a script or curl
    for origin in ("http://evil.example", "http://127.0.0.1:9999", "https://127.0.0.1:8765", "null", "http://[::1"):
        assert refusal("POST", "/api/analyze", {**own, "Origin": origin}, ALLOWED)[0] == 403, origin
        upgrade = {"Host": "127.0.0.1:8765", "Upgrade": "websocket", "Origin": origin}
        assert refusal("GET", "/meshcat/ws", upgrade, ALLOWED)[0] == 403, origin
    assert same_origin("http://localhost", "localhost:80") and not same_origin("http://localhost", "localhost:8765")


@pytest.mark.parametrize("kind", ["text/plain", "application/x-www-form-urlencoded", "multipart/form-data; boundary=x", None])
def test_an_api_post_must_be_json(kind):
    headers = {"Host": "127.0.0.1:8765"} | ({} if kind is None else {"Content-Type": kind})
    assert refusal("POST", "/api/analyze", headers, ALLOWED)[0] == 415
    assert refusal("POST", "/api/analyze", {"Host": "127.0.0.1:8765", "Content-Type": "application/json; charset=utf-8"}, ALLOWED) is None


def test_the_address_given_and_a_wildcards_own_addresses_are_allowed():
    assert "192.0.2.7" in allowed_hosts("192.0.2.7") and "192.0.2.7" not in ALLOWED
    assert "0.0.0.0" not in allowed_hosts("0.0.0.0") and "localhost" in allowed_hosts("0.0.0.0")


@pytest.fixture(scope="module")
def inspector():
    require_module("meshcat", "pip install parastiff[viewer]")
    require_module("tornado", "pip install parastiff[viewer]")
    server = InspectorProcess()
    try:
        yield server
    finally:
        assert server.stop() == 0


def request(port: int, method: str, path: str, headers: dict[str, str], body: bytes | None = None) -> tuple[int, str]:
    connection = http.client.HTTPConnection("127.0.0.1", port, timeout=60)
    try:
        connection.putrequest(method, path, skip_host=True, skip_accept_encoding=True)
        for key, value in headers.items():
            connection.putheader(key, value)
        if body is not None:
            connection.putheader("Content-Length", str(len(body)))
        connection.endheaders(body)
        response = connection.getresponse()
        return response.status, response.read().decode("utf-8", "replace")
    finally:
        connection.close()


def upgrade(port: int, path: str, host: str, origin: str | None) -> int:
    headers = {
        "Host": host,
        "Upgrade": "websocket",
        "Connection": "Upgrade",
        "Sec-WebSocket-Version": "13",
        "Sec-WebSocket-Key": base64.b64encode(os.urandom(16)).decode(),
    } | ({} if origin is None else {"Origin": origin})
    connection = http.client.HTTPConnection("127.0.0.1", port, timeout=60)
    try:
        connection.putrequest("GET", path, skip_host=True, skip_accept_encoding=True)
        for key, value in headers.items():
            connection.putheader(key, value)
        connection.endheaders()
        return connection.getresponse().status  # 101 Switching Protocols when the upgrade is accepted
    finally:
        connection.close()


def meshcat_port(inspector: InspectorProcess) -> int:
    pid = int(re.search(r"Meshcat server pid (\d+)", inspector.first_line).group(1))
    ports = sorted(c.laddr.port for c in psutil.Process(pid).net_connections(kind="tcp") if c.status == psutil.CONN_LISTEN)
    web = [p for p in ports if 7000 <= p < 8000]  # Meshcat's web port counts from 7000, its ZeroMQ port from 6000
    assert web, ports
    return web[0]


def test_the_inspector_refuses_a_rebinding_page_and_a_cross_site_post(inspector):
    port = int(inspector.base.rsplit(":", 1)[1])
    own = f"127.0.0.1:{port}"
    body = json.dumps({"pose": [0, 0, 0.43, 0, 0, 0], "wrench": [0, 0, -1, 0, 0, 0]}).encode()
    assert request(port, "GET", "/api/model", {"Host": own})[0] == 200  # curl-like: an allowed Host, no Origin
    assert request(port, "GET", "/api/model", {"Host": f"evil.example:{port}"})[0] == 403  # DNS rebinding
    assert request(port, "GET", "/", {"Host": f"evil.example:{port}"})[0] == 403
    evil = {"Host": f"evil.example:{port}", "Origin": f"http://evil.example:{port}", **JSON}
    assert request(port, "POST", "/api/analyze", evil, body)[0] == 403
    status, text = request(port, "POST", "/api/analyze", {"Host": own, "Origin": "http://evil.example", "Content-Type": "text/plain"}, body)
    assert status == 403 and "another origin" in json.loads(text)["error"]
    status, text = request(port, "POST", "/api/analyze", {"Host": own, "Content-Type": "text/plain"}, body)
    assert status == 415 and "application/json" in json.loads(text)["error"]
    assert request(port, "POST", "/api/analyze", {"Host": own, "Origin": f"http://{own}", **JSON}, body)[0] == 200
    assert upgrade(port, "/meshcat/ws", own, f"http://{own}") == 101
    assert upgrade(port, "/meshcat/ws", own, "http://evil.example") == 403
    assert upgrade(port, "/meshcat/ws", f"evil.example:{port}", f"http://evil.example:{port}") == 403


def test_the_meshcat_server_refuses_another_sites_page(inspector):
    port = meshcat_port(inspector)
    own = f"127.0.0.1:{port}"
    assert request(port, "GET", "/static/", {"Host": own})[0] == 200
    assert request(port, "GET", "/static/", {"Host": f"evil.example:{port}"})[0] == 403
    assert upgrade(port, "/", own, f"http://{own}") == 101
    assert upgrade(port, "/", own, "http://evil.example") == 403
    assert upgrade(port, "/", f"evil.example:{port}", f"http://evil.example:{port}") == 403
