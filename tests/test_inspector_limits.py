"""The inspector's limits: maps off the I/O loop and bounded, a cap on open connections.

The server here is the inspector's own Tornado application classes (``MapHandler``,
``ModelHandler``, ``CappedHTTPServer``) around a real :class:`Inspector` of paper_6sps, on
127.0.0.1 in a thread of the test; no Meshcat server is needed for these routes. A map
is held at a gate (the real computation runs once the gate opens), so what the loop
answers while maps are running is decided by order, not by timing.
"""

from __future__ import annotations

import asyncio
import json
import socket
import threading
import urllib.error
import urllib.request
from collections.abc import Iterator
from typing import Any

import pytest
import tornado.web

import parastiff
from parastiff.inspector import server as inspector_server
from parastiff.inspector.server import CappedHTTPServer, Liveness, MapHandler, ModelHandler, State
from parastiff.inspector.service import Inspector

WAIT = 120.0  # [s] a bound on a hang, not a speed: a map of paper_6sps takes well under a second


class Gate:
    """Holds every map computation until :meth:`open`, counting the ones waiting."""

    def __init__(self) -> None:
        self.opened = threading.Event()
        self.waiting = threading.Semaphore(0)

    def wrap(self, inspector: Inspector) -> None:
        plan = inspector.map_plan

        def gated_plan(request: Any) -> Any:
            compute = plan(request)

            def gated() -> Any:
                self.waiting.release()
                assert self.opened.wait(WAIT)
                return compute()

            return gated

        inspector.map_plan = gated_plan  # type: ignore[method-assign]


@pytest.fixture
def server(monkeypatch) -> Iterator[tuple[str, Gate]]:  # type: ignore[no-untyped-def]
    monkeypatch.setattr(inspector_server, "MAX_CONNECTIONS", 4)
    inspector = Inspector(parastiff.load("paper_6sps"), "paper_6sps")
    gate = Gate()
    gate.wrap(inspector)
    state = State(inspector, None, None, Liveness())  # type: ignore[arg-type]  # the map and model routes draw nothing
    ready: dict[str, Any] = {}
    stopped = threading.Event()

    def run() -> None:
        async def main() -> None:
            app = tornado.web.Application([(r"/api/model", ModelHandler, {"state": state}), (r"/api/map", MapHandler, {"state": state})])
            http = CappedHTTPServer(app, idle_connection_timeout=inspector_server.IDLE_TIMEOUT)
            sock = socket.socket()
            sock.bind(("127.0.0.1", 0))
            sock.listen(16)
            sock.setblocking(False)
            http.add_sockets([sock])
            ready["port"] = sock.getsockname()[1]
            ready["loop"] = asyncio.get_running_loop()
            ready["done"] = asyncio.get_running_loop().create_future()
            await ready["done"]
            http.stop()
            await http.close_all_connections()

        asyncio.run(main())
        stopped.set()

    thread = threading.Thread(target=run, daemon=True)
    thread.start()
    while "done" not in ready:
        assert thread.is_alive()
        threading.Event().wait(0.01)
    yield f"http://127.0.0.1:{ready['port']}", gate
    gate.opened.set()
    ready["loop"].call_soon_threadsafe(ready["done"].set_result, None)
    assert stopped.wait(WAIT)
    state.map_pool.shutdown(wait=True)


def post_map(base: str, results: list[Any]) -> None:
    body = json.dumps({"plane": "xy", "steps": 41}).encode()
    request = urllib.request.Request(f"{base}/api/map", data=body, headers={"Content-Type": "application/json"})
    try:
        with urllib.request.urlopen(request, timeout=WAIT) as answer:
            results.append((answer.status, json.loads(answer.read())))
    except urllib.error.HTTPError as exc:
        results.append((exc.code, json.loads(exc.read())))


def test_the_loop_answers_while_maps_run_and_one_map_too_many_is_refused(server) -> None:  # type: ignore[no-untyped-def]
    base, gate = server
    results: list[Any] = []
    threads = [threading.Thread(target=post_map, args=(base, results)) for _ in range(inspector_server.MAX_MAPS)]
    for t in threads:
        t.start()
    for _ in threads:  # every allowed map is now computing, on a thread of the pool
        assert gate.waiting.acquire(timeout=WAIT)
    with urllib.request.urlopen(f"{base}/api/model", timeout=WAIT) as answer:  # the I/O loop is free
        assert answer.status == 200 and json.loads(answer.read())["model"] == "paper_6sps"
    refused: list[Any] = []
    post_map(base, refused)
    assert refused[0][0] == 503 and "maps are being computed" in refused[0][1]["error"]
    gate.opened.set()
    for t in threads:
        t.join(WAIT)
    assert sorted(status for status, _ in results) == [200] * inspector_server.MAX_MAPS
    assert all(len(answer["vwi"]) == 41 for _, answer in results)
    again: list[Any] = []
    post_map(base, again)  # the slots are free again
    assert again[0][0] == 200


def test_a_connection_past_the_cap_is_closed_as_it_arrives(server) -> None:  # type: ignore[no-untyped-def]
    base, _ = server
    port = int(base.rsplit(":", 1)[1])
    kept = [socket.create_connection(("127.0.0.1", port), timeout=WAIT) for _ in range(inspector_server.MAX_CONNECTIONS)]
    try:
        with urllib.request.urlopen(f"{base}/api/model", timeout=WAIT) as answer:
            pytest.fail(f"a connection past the cap was served ({answer.status})")
    except (urllib.error.URLError, ConnectionError, OSError):
        pass
    for s in kept:
        s.close()
    for _ in range(50):  # the server notices the closed connections as their reads end
        try:
            with urllib.request.urlopen(f"{base}/api/model", timeout=WAIT) as answer:
                assert answer.status == 200
                break
        except (urllib.error.URLError, ConnectionError, OSError):
            threading.Event().wait(0.1)
    else:
        pytest.fail("the server did not serve again after the connections closed")
