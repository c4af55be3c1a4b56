"""Fuzz the inspector over HTTP on 127.0.0.1: malformed and hostile requests, each answered, none a fault.

    python scripts/fuzz.py --http 400 --seed 1     # 400 requests (the HTTP mode of fuzz.py)

Starts ``python -m parastiff inspect paper_6sps --port 0`` (no browser), then sends
``count`` requests drawn at random from the kinds of :data:`KINDS`, on raw sockets (so
that any byte can be sent): bodies that are not JSON, JSON of the wrong shape, numbers
of hundreds of digits and beyond the float range, wrong content types, foreign Host
and Origin headers, unknown and traversing paths, wrong methods, oversized headers and
bodies, and slow clients that send half a request and stop. Every tenth request the
server is asked ``GET /api/model``, which must answer 200.

A request misbehaves when its answer is a 500 (a fault of ours), when an error body is
not one line of JSON, when no answer comes within :data:`ANSWER_TIMEOUT` (a slow client
excepted: its connection must simply stay harmless; an oversized request may be refused
by closing the connection, as Tornado does), or when the server dies. Prints
one line per kind and exits 1 on any misbehaviour.
"""

from __future__ import annotations

import json
import os
import random
import re
import socket
import subprocess
import sys
import time
from collections import Counter
from collections.abc import Callable
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
START_TIMEOUT = 120.0
"""[s] the inspector's start: loading, the Meshcat server, the batch kernel's compilation."""
ANSWER_TIMEOUT = 30.0
"""[s] a bound on a hang, not a speed: the inspector answers these in milliseconds."""
ALLOWED = {200, 400, 403, 404, 405, 413, 415, 422, 431, 503}
"""Statuses a hostile request may get; 500 is a fault."""

Request = tuple[str, bool]  # (the raw request, whether it is a slow client's half request)


def _request(method: str, path: str, body: bytes = b"", headers: dict[str, str] | None = None, host: str = "127.0.0.1") -> str:
    lines = [f"{method} {path} HTTP/1.1", f"Host: {host}", "Connection: close"]
    all_headers = {"Content-Type": "application/json", **(headers or {})}
    if body or method == "POST":
        all_headers["Content-Length"] = str(len(body))
    lines += [f"{k}: {v}" for k, v in all_headers.items()]
    return "\r\n".join(lines) + "\r\n\r\n" + body.decode("latin-1")


def _random_json(rng: random.Random, depth: int = 0) -> object:
    choice = rng.randrange(8 if depth < 3 else 5)
    if choice == 0:
        return rng.choice([None, True, False])
    if choice == 1:
        return rng.choice([0, -1, 10**400, -(10**30), 2**63, 1e308])
    if choice == 2:
        return rng.choice(["", "x" * rng.randrange(1, 2000), "../../etc/passwd", "\u0000", "1e999"])
    if choice == 3:
        return rng.uniform(-1e6, 1e6)
    if choice == 4:
        return rng.choice(["NaN", "Infinity", "-0"])
    if choice == 5:
        return [_random_json(rng, depth + 1) for _ in range(rng.randrange(0, 8))]
    keys = ["pose", "wrench", "show", "plane", "range", "steps", "mode", "amplitude", "model", "ranges", "zzz"]
    return {rng.choice(keys): _random_json(rng, depth + 1) for _ in range(rng.randrange(0, 6))}


def _api_path(rng: random.Random) -> str:
    return rng.choice(["/api/analyze", "/api/inspect", "/api/map", "/api/mode", "/api/heartbeat", "/api/static"])


def bad_json(rng: random.Random) -> Request:
    body = rng.choice([b"{", b"[1,2", b"\xff\xfe", b"null", b'{"pose": [1,2,3,4,5,6,]}', os.urandom(rng.randrange(1, 300))])
    return _request("POST", _api_path(rng), body), False


def wrong_shape(rng: random.Random) -> Request:
    return _request("POST", _api_path(rng), json.dumps(_random_json(rng)).encode()), False


def huge_numbers(rng: random.Random) -> Request:
    digits = "9" * rng.choice([30, 400, 5000])
    field = rng.choice(["pose", "wrench", "steps", "range"])
    value = f"[{digits}, 0, 0.4, 0, 0, 0]" if field != "steps" else digits
    body = f'{{"{field}": {value}}}'.encode() if rng.random() < 0.5 else f'{{"pose": [0, 0, 1e{digits[:3]}, 0, 0, 0]}}'.encode()
    return _request("POST", _api_path(rng), body), False


def content_type(rng: random.Random) -> Request:
    kind = rng.choice(["text/plain", "application/x-www-form-urlencoded", "multipart/form-data; boundary=x", ""])
    return _request("POST", _api_path(rng), b'{"pose": [0, 0, 0.43, 0, 0, 0]}', {"Content-Type": kind}), False


def foreign_site(rng: random.Random) -> Request:
    host = rng.choice(["evil.example", "127.0.0.1.evil.example", "localhost:1@evil.example", "[::ffff:7f00:1]x"])
    origin = rng.choice(["http://evil.example", "null", "http://127.0.0.1.evil.example"])
    if rng.random() < 0.5:
        return _request("POST", _api_path(rng), b"{}", {"Origin": origin}), False
    return _request(rng.choice(["GET", "POST"]), rng.choice(["/api/model", "/", "/meshcat/ws"]), b"", host=host), False


def odd_path(rng: random.Random) -> Request:
    path = rng.choice(
        [
            "/assets/../../etc/passwd",
            "/assets/%2e%2e/%2e%2e/etc/passwd",
            "/api/" + "x" * 3000,
            "/%00",
            "/assets//etc/passwd",
            "/api/model?" + "a=1&" * 500,
        ]
    )
    return _request(rng.choice(["GET", "POST", "PUT", "DELETE", "PATCH"]), path, b"{}" if rng.random() < 0.5 else b""), False


def oversized(rng: random.Random) -> Request:
    if rng.random() < 0.5:
        return _request("GET", "/api/model", b"", {"X-Fill": "y" * 100_000}), False
    return _request("POST", _api_path(rng), b"[" + b"0," * 700_000 + b"0]"), False


def slow_client(rng: random.Random) -> Request:
    full = _request("POST", "/api/analyze", b'{"pose": [0, 0, 0.43, 0, 0, 0]}')
    return full[: rng.randrange(5, len(full) - 2)], True


KINDS: dict[str, Callable[[random.Random], Request]] = {
    "bad_json": bad_json,
    "wrong_shape": wrong_shape,
    "huge_numbers": huge_numbers,
    "content_type": content_type,
    "foreign_site": foreign_site,
    "odd_path": odd_path,
    "oversized": oversized,
    "slow_client": slow_client,
}


def send(port: int, raw: str, slow: bool) -> tuple[int | None, bytes]:
    """Send ``raw``; the status and body of the answer (None: no answer; for a slow client, the connection is left open briefly)."""
    with socket.create_connection(("127.0.0.1", port), timeout=ANSWER_TIMEOUT) as s:
        s.sendall(raw.encode("latin-1"))
        if slow:
            time.sleep(0.05)
            return None, b""
        data = b""
        try:
            while chunk := s.recv(65536):
                data += chunk
        except (ConnectionResetError, TimeoutError):
            pass
    match = re.match(rb"HTTP/1\.[01] (\d{3})", data)
    if match is None:
        return None, data
    return int(match.group(1)), data.split(b"\r\n\r\n", 1)[-1]


CLOSED_IS_AN_ANSWER = {"oversized"}
"""Kinds the server may refuse by closing the connection (Tornado does for a header or body past its limits)."""


def misbehaviour(status: int | None, body: bytes, slow: bool, may_close: bool = False) -> str | None:
    """Why an answer is wrong, or None."""
    if slow or (status is None and may_close):
        return None
    if status is None:
        return "no answer" if not body else "closed without an HTTP answer"
    if status not in ALLOWED:
        return f"status {status}: {body[:120]!r}"
    if status >= 400 and body.lstrip().startswith(b"{"):
        try:
            json.loads(body)
        except ValueError:
            return f"status {status} with a body that is not JSON: {body[:120]!r}"
        if b"\n" in body.strip():
            return f"status {status} with a multi-line error body"
    return None


def alive(port: int) -> bool:
    status, body = send(port, _request("GET", "/api/model"), False)
    return status == 200 and b'"model"' in body


def run_http(count: int, seed: int) -> int:
    """Fuzz a fresh inspector with ``count`` requests; return the exit status (1 on any misbehaviour)."""
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(ROOT / "src"), os.environ.get("PYTHONPATH", "")])}
    server = subprocess.Popen(
        [sys.executable, "-m", "parastiff", "inspect", "paper_6sps", "--port", "0"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        env=env,
        start_new_session=True,
    )
    try:
        line = _first_line(server, START_TIMEOUT)
        match = re.search(r"http://127\.0\.0\.1:(\d+)/", line)
        if match is None:
            print(f"the inspector printed no URL: {line!r}")
            return 1
        port = int(match.group(1))
        rng = random.Random(seed)
        names = sorted(KINDS)
        counts: Counter[str] = Counter()
        problems: list[str] = []
        for i in range(count):
            kind = rng.choice(names)
            raw, slow = KINDS[kind](rng)
            counts[kind] += 1
            try:
                status, body = send(port, raw, slow)
            except OSError as exc:
                status, body = None, str(exc).encode()
            why = misbehaviour(status, body, slow, kind in CLOSED_IS_AN_ANSWER)
            if why is not None:
                problems.append(f"request {i} ({kind}): {why}")
            if i % 10 == 9 and not alive(port):
                problems.append(f"after request {i} ({kind}): GET /api/model did not answer 200")
                break
        survived = server.poll() is None and alive(port)
        for kind in names:
            print(f"{kind:<14}{counts[kind]:>6}")
        print(f"http: {count} requests, seed {seed}, {len(problems)} misbehaved, server {'alive' if survived else 'DEAD'}")
        for line in problems[:40]:
            print(line)
        return 1 if problems or not survived else 0
    finally:
        server.terminate()
        try:
            server.wait(30)
        except subprocess.TimeoutExpired:
            server.kill()


def _first_line(process: subprocess.Popen[bytes], timeout: float) -> str:
    import selectors

    assert process.stdout is not None
    deadline, data = time.monotonic() + timeout, b""
    with selectors.DefaultSelector() as selector:
        selector.register(process.stdout.fileno(), selectors.EVENT_READ)
        while b"\n" not in data and time.monotonic() < deadline:
            if selector.select(timeout=0.5):
                chunk = os.read(process.stdout.fileno(), 4096)
                if not chunk:
                    break
                data += chunk
    return data.decode(errors="replace").split("\n", 1)[0]
