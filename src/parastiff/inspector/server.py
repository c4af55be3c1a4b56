"""The inspector's HTTP server: the page, its assets, the JSON API and the Meshcat scene, on one port.

Tornado (which Meshcat brings) serves, on ``host`` (127.0.0.1 unless told otherwise):

========================  =====================================================================
``GET /``                 the page (``viewer/inspector.html``; its assets under ``/assets/``)
``GET /meshcat/viewer.js`` Meshcat's viewer script, from the installed package
``/meshcat/ws``           the scene: a WebSocket relayed to the Meshcat server, which listens on
                          127.0.0.1 only, whatever ``host`` is
``GET /api/model``        the model: coordinates, home pose, slider ranges, limbs, planes
``POST /api/analyze``     ``{"pose": [6], "wrench": [6]}`` -> the object ``parastiff analyze --json`` prints
``POST /api/inspect``     the same under ``"analysis"`` with the page's extras; draws the scene
``POST /api/map``         ``{"plane": "xy", "pose", "wrench", "range", "steps"}`` -> the VWI over the plane
``POST /api/mode``        ``{"pose", "wrench", "mode": 1..6, "amplitude"}`` -> one period of the mode as per-frame
                          placements of the scene's moving objects (:mod:`.mode_frames`), played by the page
``POST /api/static``      the current scene as one self-contained HTML page (a download)
``POST /api/heartbeat``   the page is alive (``--open``: the server stops when the page is gone)
========================  =====================================================================

A body the API does not accept gets status 400 and ``{"error": "<one line>"}``; a
pose the mechanism cannot take gets 422 and ``{"error", "reason", "limbs"}``; any
other fault 500 with one line. No answer ever holds a traceback, and the server
keeps serving. JSON answers follow :mod:`parastiff.reports.jsonout` (strict JSON).

:func:`serve` runs until Ctrl-C or SIGTERM (or ``duration`` seconds); with
``watch_page`` (``parastiff inspect --open``) also until the page is gone: no page
holds the scene's WebSocket for :data:`PAGE_GONE_GRACE` seconds after one did, or
no heartbeat came for :data:`HEARTBEAT_TIMEOUT` seconds. The Meshcat server is
stopped on the way out, however the loop ends.
"""

from __future__ import annotations

import asyncio
import contextlib
import json
import signal
import socket
import sys
import time
import webbrowser
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any
from urllib.parse import urlencode

import tornado.httpserver
import tornado.iostream
import tornado.netutil
import tornado.web
import tornado.websocket

from ..errors import InvalidInputError, ParastiffError
from ..model.builtin import frontend_dir
from ..reports.jsonout import strict
from ..viewer._deps import meshcat_viewer_script
from ..viewer.api import static_html
from ..viewer.origin_policy import LOOPBACK_NAMES, allowed_hosts, guard_application
from .drawing import SceneDrawer
from .mode_frames import mode_frames
from .requests import BadRequest, Request, parse_body
from .service import Inspector, PoseRefused

if TYPE_CHECKING:
    from ..viewer.session import ViewerSession
    from ..viewer.visual_model import VisualModel

DEFAULT_PORT = 8765
"""The page's port unless told otherwise; the next free one of :data:`PORT_ATTEMPTS` is taken when it is busy."""
PORT_ATTEMPTS = 20
HEARTBEAT_TIMEOUT = 150.0
"""Seconds without a heartbeat after which a watched page counts as gone (browsers slow the timers of hidden tabs to one a minute)."""
PAGE_GONE_GRACE = 3.0
"""Seconds without any page holding the scene's WebSocket (after one did) before a watched page counts as gone; a reload fits in."""
FIRST_CONTACT_TIMEOUT = 120.0
"""Seconds a watched server waits for its browser's first page."""
WATCH_PERIOD = 0.25
MAX_MAPS = 2
"""Maps computed at once, each on a thread of its own off the I/O loop; one more is answered 503."""
IDLE_TIMEOUT = 60.0
"""[s] a connection that sends no complete request header for this long is closed (Tornado's header and idle timeout)."""
BODY_TIMEOUT = 30.0
"""[s] the longest a request body may take to arrive."""
MAX_HEADER_SIZE = 64 * 1024
"""[bytes] of a request's header."""
MAX_CONNECTIONS = 128
"""Open connections at once; a connection past it is closed as it arrives (the page needs a few)."""
"""Seconds between two checks of the deadlines."""


@dataclass
class Liveness:
    """What the server knows of its pages: open scene sockets and heartbeats (monotonic seconds)."""

    started: float = field(default_factory=time.monotonic)
    sockets: int = 0
    ever_connected: bool = False
    last_socket_closed: float | None = None
    last_heartbeat: float | None = None

    def page_gone(self, now: float) -> str | None:
        """Why the page counts as gone at ``now``, or None while it is there."""
        if self.sockets == 0 and self.ever_connected and self.last_socket_closed is not None:
            if now - self.last_socket_closed > PAGE_GONE_GRACE:
                return "the page was closed"
        if self.last_heartbeat is not None and now - self.last_heartbeat > HEARTBEAT_TIMEOUT:
            return f"no heartbeat from the page for {HEARTBEAT_TIMEOUT:g} s"
        if not self.ever_connected and self.last_heartbeat is None and now - self.started > FIRST_CONTACT_TIMEOUT:
            return f"no page connected within {FIRST_CONTACT_TIMEOUT:g} s"
        return None


@dataclass
class State:
    """What every handler shares: the inspector, the drawer, the page's liveness and the coalesced pending drawing."""

    inspector: Inspector
    drawer: SceneDrawer
    session: ViewerSession
    liveness: Liveness
    pending: tuple[Any, ...] | None = None
    scheduled: bool = False
    allowed_hosts: frozenset[str] = LOOPBACK_NAMES
    maps_running: int = 0
    map_pool: ThreadPoolExecutor = field(default_factory=lambda: ThreadPoolExecutor(MAX_MAPS, thread_name_prefix="parastiff-map"))

    def request_drawing(self, cfg: Any, result: Any, ellipsoids: dict[str, Any], show: dict[str, bool]) -> None:
        """Draw after the current answer is sent; of several requests in between, only the last is drawn."""
        self.pending = (cfg, result, ellipsoids, show)
        if not self.scheduled:
            self.scheduled = True
            asyncio.get_running_loop().call_soon(self.flush)

    def flush(self) -> None:
        """Draw the pending scene now, if any."""
        self.scheduled = False
        pending, self.pending = self.pending, None
        if pending is not None:
            try:
                self.drawer.draw(*pending)
            except ParastiffError as exc:
                sys.stderr.write(f"parastiff: warning: the scene was not drawn: {exc}\n")


def encoded(payload: Any) -> str:
    """``payload`` as strict JSON text (a number that does not exist is null)."""
    return json.dumps(strict(payload), allow_nan=False, separators=(",", ":"))


class ApiHandler(tornado.web.RequestHandler):
    """Base of the API's handlers: JSON answers, one-line errors, never a traceback."""

    def initialize(self, state: State) -> None:
        """Keep the shared state."""
        self.state = state

    def set_default_headers(self) -> None:
        """No caching: every answer is of the moment."""
        self.set_header("Cache-Control", "no-store")

    def answer(self, payload: Any, status: int = 200) -> None:
        """Write ``payload`` as strict JSON with ``status``."""
        self.set_status(status)
        self.set_header("Content-Type", "application/json; charset=utf-8")
        self.finish(encoded(payload))

    def checked(self) -> Request:
        """The request body, checked (:func:`~parastiff.inspector.requests.parse_body`)."""
        return parse_body(self.request.body, self.state.inspector.name)

    def guarded(self, action: Callable[[], None]) -> None:
        """Run ``action``, answering each kind of fault with its status and one line."""
        try:
            action()
        except Exception as exc:  # noqa: BLE001 - the kinds below are answered, any other is raised again
            self.answer_fault(exc)

    def answer_fault(self, exc: Exception) -> None:
        """Answer a fault of the analysis with its status and one line; raise any other again."""
        try:
            raise exc
        except BadRequest as exc:
            self.answer({"error": str(exc)}, 400)
        except PoseRefused as exc:
            self.answer(exc.as_dict(), 422)
        except InvalidInputError as exc:  # a value the analysis refuses (checked deeper than the request's own rules)
            self.answer({"error": str(exc)}, 400)
        except ParastiffError as exc:
            self.answer({"error": str(exc)}, 500)
        except MemoryError:
            self.answer({"error": "out of memory; ask for a smaller map"}, 500)

    def log_exception(self, typ: Any, value: Any, tb: Any) -> None:
        """One line on stderr for a fault of ours (Tornado's own would print a traceback); nothing for a 404 or 405."""
        if value is not None and not isinstance(value, tornado.web.HTTPError):
            sys.stderr.write(f"parastiff: error in {self.request.method} {self.request.path[:80]}: {type(value).__name__}: {value}\n")

    def write_error(self, status_code: int, **kwargs: Any) -> None:
        """Any other fault (or a 404/405 from Tornado) as one JSON line."""
        reason = self._reason
        exc = kwargs.get("exc_info", (None, None, None))[1]
        if exc is not None and not isinstance(exc, tornado.web.HTTPError):
            reason = f"internal error ({type(exc).__name__}); the server keeps serving"
        self.set_header("Content-Type", "application/json; charset=utf-8")
        self.finish(json.dumps({"error": f"{status_code} {reason}"}))


class ModelHandler(ApiHandler):
    """GET /api/model."""

    def get(self) -> None:
        """The model description."""
        self.answer(self.state.inspector.describe())


class AnalyzeHandler(ApiHandler):
    """POST /api/analyze."""

    def post(self) -> None:
        """The analyze object."""
        self.guarded(lambda: self.answer(self.state.inspector.analyze(self.checked())))


class InspectHandler(ApiHandler):
    """POST /api/inspect: answer first, draw after."""

    def post(self) -> None:
        """The page's answer; the scene follows."""

        def run() -> None:
            request = self.checked()
            answer, cfg, result = self.state.inspector.inspect(request)
            answer["drawing"] = self.state.drawer.drawn + 1
            self.answer(answer)
            self.state.request_drawing(cfg, result, answer["ellipsoids"], request.show)

        self.guarded(run)


class MapHandler(ApiHandler):
    """POST /api/map: checked and placed on the I/O loop, computed on a thread of :attr:`State.map_pool`."""

    async def post(self) -> None:
        """The VWI over a plane; 503 while :data:`MAX_MAPS` maps are being computed."""
        plan: list[Callable[[], dict[str, Any]]] = []
        self.guarded(lambda: plan.append(self.state.inspector.map_plan(self.checked())))
        if not plan:
            return
        state = self.state
        if state.maps_running >= MAX_MAPS:
            self.set_header("Retry-After", "1")
            self.answer({"error": f"{MAX_MAPS} maps are being computed; ask again when one is done"}, 503)
            return
        state.maps_running += 1
        compute = plan[0]
        try:  # the map and its JSON (a 401 x 401 map is 160 000 numbers) off the loop
            body = await asyncio.get_running_loop().run_in_executor(state.map_pool, lambda: encoded(compute()))
        except Exception as exc:  # noqa: BLE001 - answered by kind, as on the loop
            self.answer_fault(exc)
            return
        finally:
            state.maps_running -= 1
        self.set_header("Content-Type", "application/json; charset=utf-8")
        self.finish(body)


class ModeHandler(ApiHandler):
    """POST /api/mode."""

    def post(self) -> None:
        """The frames of a natural mode; nothing is drawn (the page plays them)."""
        drawer = self.state.drawer
        self.guarded(lambda: self.answer(mode_frames(self.state.inspector, self.checked(), drawer.visuals, drawer.options)))


class StaticHandler(ApiHandler):
    """POST /api/static: the scene of the request as one HTML file (Meshcat's static page)."""

    def post(self) -> None:
        """Draw the request's scene now and answer the page."""

        def run() -> None:
            request = self.checked()
            answer, cfg, result = self.state.inspector.inspect(request)
            self.state.pending = None
            self.state.drawer.draw(cfg, result, answer["ellipsoids"], request.show)
            page = static_html(self.state.session, legend=f"{self.state.inspector.name}: {self.state.drawer.legend}")
            self.set_header("Content-Type", "text/html; charset=utf-8")
            self.set_header("Content-Disposition", f'attachment; filename="{self.state.inspector.name}_inspector.html"')
            self.finish(page)

        self.guarded(run)


class HeartbeatHandler(ApiHandler):
    """POST /api/heartbeat."""

    def post(self) -> None:
        """Note the page is alive; answer what was drawn."""
        self.state.liveness.last_heartbeat = time.monotonic()
        self.answer({"drawn": self.state.drawer.drawn})


class UnknownApiHandler(ApiHandler):
    """Any other path under /api/: 404 as JSON."""

    def prepare(self) -> None:
        """Refuse every method."""
        raise tornado.web.HTTPError(404)


class PageHandler(tornado.web.RequestHandler):
    """GET /: the page, never cached (its assets change with the installed version)."""

    def get(self) -> None:
        """The inspector page."""
        self.set_header("Cache-Control", "no-store")
        self.set_header("Content-Type", "text/html; charset=utf-8")
        self.finish((frontend_dir() / "inspector.html").read_bytes())


class MeshcatScriptHandler(tornado.web.RequestHandler):
    """GET /meshcat/viewer.js: Meshcat's browser viewer from the installed package."""

    def get(self) -> None:
        """The script."""
        self.set_header("Content-Type", "application/javascript; charset=utf-8")
        self.set_header("Cache-Control", "max-age=3600")
        self.finish(meshcat_viewer_script().read_bytes())


class SceneSocket(tornado.websocket.WebSocketHandler):
    """/meshcat/ws: relays Meshcat's scene commands to the page (and its rare messages back)."""

    def initialize(self, state: State, upstream_url: str) -> None:
        """Keep the shared state and the Meshcat server's WebSocket address."""
        self.state = state
        self.upstream_url = upstream_url
        self.upstream: Any = None

    async def open(self) -> None:
        """Connect to the Meshcat server, which replays the whole scene to a new connection."""
        live = self.state.liveness
        live.sockets += 1
        live.ever_connected = True
        try:
            self.upstream = await tornado.websocket.websocket_connect(self.upstream_url, on_message_callback=self._from_meshcat)
        except OSError as exc:
            sys.stderr.write(f"parastiff: warning: cannot reach the Meshcat server ({exc})\n")
            self.close()

    def _from_meshcat(self, message: str | bytes | None) -> None:
        if message is None:
            self.close()
            return
        with contextlib.suppress(tornado.websocket.WebSocketClosedError):
            self.write_message(message, binary=isinstance(message, bytes))

    def on_message(self, message: str | bytes) -> None:
        """Pass the page's message on (Meshcat's image capture)."""
        if self.upstream is not None:
            self.upstream.write_message(message, binary=isinstance(message, bytes))

    def on_close(self) -> None:
        """Close the relay; note when the last page left."""
        if self.upstream is not None:
            self.upstream.close()
            self.upstream = None
        live = self.state.liveness
        live.sockets = max(0, live.sockets - 1)
        live.last_socket_closed = time.monotonic()


class CappedHTTPServer(tornado.httpserver.HTTPServer):
    """Tornado's server, closing a connection that arrives while :data:`MAX_CONNECTIONS` are open."""

    def handle_stream(self, stream: tornado.iostream.IOStream, address: tuple[Any, ...]) -> None:
        """Serve the connection, or close it at once past the cap."""
        if len(self._connections) >= MAX_CONNECTIONS:
            stream.close()
            return
        super().handle_stream(stream, address)


def make_application(state: State) -> tornado.web.Application:
    """The Tornado application of the module docstring's table."""
    web = state.session.url.split("/static")[0]
    upstream = "ws://" + web.split("://", 1)[1] + "/"
    shared = {"state": state}
    app = tornado.web.Application(
        [
            (r"/", PageHandler),
            (r"/assets/(.*)", tornado.web.StaticFileHandler, {"path": str(frontend_dir())}),
            (r"/meshcat/viewer\.js", MeshcatScriptHandler),
            (r"/meshcat/ws", SceneSocket, {"state": state, "upstream_url": upstream}),
            (r"/api/model", ModelHandler, shared),
            (r"/api/analyze", AnalyzeHandler, shared),
            (r"/api/inspect", InspectHandler, shared),
            (r"/api/map", MapHandler, shared),
            (r"/api/mode", ModeHandler, shared),
            (r"/api/static", StaticHandler, shared),
            (r"/api/heartbeat", HeartbeatHandler, shared),
            (r"/api/.*", UnknownApiHandler, shared),
        ],
        default_handler_class=tornado.web.ErrorHandler,
        default_handler_args={"status_code": 404},
        websocket_max_message_size=16 * 1024 * 1024,
        log_function=lambda handler: None,  # no access log: the terminal shows the URL and warnings only
    )
    return guard_application(app, state.allowed_hosts)


def bind(host: str, port: int | None) -> list[socket.socket]:
    """Listening sockets on ``host``: ``port`` (0: any free port), or the first free one from :data:`DEFAULT_PORT` when None."""
    ports = [port] if port is not None else [DEFAULT_PORT + k for k in range(PORT_ATTEMPTS)]
    last: OSError | None = None
    for candidate in ports:
        try:
            return tornado.netutil.bind_sockets(candidate, address=host)
        except OSError as exc:
            last = exc
    where = f"port {port}" if port is not None else f"ports {ports[0]}-{ports[-1]}"
    raise InvalidInputError(
        f"--port: cannot listen on {host} {where} ({last.strerror if last else 'no port'}); give another port, or --port 0 for any free one"
    )


def page_url(host: str, port: int, pose: Any = None, wrench: Any = None) -> str:
    """The page's address, with the initial pose and wrench in its query (as the page writes it)."""
    shown = {"0.0.0.0": "127.0.0.1", "::": "::1"}.get(host, host)
    shown = f"[{shown}]" if ":" in shown else shown
    query = {}
    if pose is not None:
        query["pose"] = ",".join(f"{float(v):.9g}" for v in pose)
    if wrench is not None:
        query["wrench"] = ",".join(f"{float(v):.9g}" for v in wrench)
    return f"http://{shown}:{port}/" + (f"?{urlencode(query, safe=',')}" if query else "")


def serve(
    inspector: Inspector,
    session: ViewerSession,
    visuals: VisualModel,
    *,
    host: str,
    port: int | None,
    pose: Any = None,
    wrench: Any = None,
    open_browser: bool = False,
    duration: float | None = None,
    announce: Callable[[str], None] = print,
) -> str:
    """Serve until stopped (see the module docstring); return why it stopped."""
    drawer = SceneDrawer(session, visuals, inspector.ellipsoid_factors)
    state = State(inspector, drawer, session, Liveness(), allowed_hosts=allowed_hosts(host))
    first, cfg_result = Request(pose=None if pose is None else tuple(pose), wrench=None if wrench is None else tuple(wrench)), None
    with contextlib.suppress(PoseRefused):
        answer, cfg, result = inspector.inspect(first)
        cfg_result = (cfg, result, answer["ellipsoids"])
    if cfg_result is None:
        answer, cfg, result = inspector.inspect(Request())
        cfg_result = (cfg, result, answer["ellipsoids"])
    drawer.draw(*cfg_result, first.show)
    inspector.describe()  # the batch kernel compiles here, before the first page asks
    sockets = bind(host, port)
    try:
        return asyncio.run(_run(state, sockets, host, pose, wrench, open_browser, duration, announce))
    finally:
        for s in sockets:
            s.close()


async def _run(
    state: State,
    sockets: list[socket.socket],
    host: str,
    pose: Any,
    wrench: Any,
    open_browser: bool,
    duration: float | None,
    announce: Callable[[str], None],
) -> str:
    loop = asyncio.get_running_loop()
    stopped = asyncio.get_running_loop().create_future()

    def stop(reason: str) -> None:
        if not stopped.done():
            stopped.set_result(reason)

    with contextlib.suppress(NotImplementedError, RuntimeError, ValueError):  # not the main thread, or no signals here
        loop.add_signal_handler(signal.SIGINT, stop, "interrupted")
        loop.add_signal_handler(signal.SIGTERM, stop, "terminated")
    server = CappedHTTPServer(
        make_application(state),
        max_body_size=1024 * 1024,
        idle_connection_timeout=IDLE_TIMEOUT,
        body_timeout=BODY_TIMEOUT,
        max_header_size=MAX_HEADER_SIZE,
    )
    server.add_sockets(sockets)
    url = page_url(host, sockets[0].getsockname()[1], pose, wrench)
    announce(f"open {url}  (Meshcat server pid {state.session.process.pid} on 127.0.0.1; Ctrl-C stops both)")
    if open_browser:
        webbrowser.open(url, new=2)
    deadline = None if duration is None else time.monotonic() + duration

    async def watch() -> None:
        while not stopped.done():
            now = time.monotonic()
            if deadline is not None and now >= deadline:
                stop("duration over")
            elif not state.session.running:
                stop("the Meshcat server stopped")
            elif open_browser:
                gone = state.liveness.page_gone(now)
                if gone is not None:
                    stop(gone)
            await asyncio.sleep(WATCH_PERIOD)

    watcher = asyncio.ensure_future(watch())
    try:
        return await stopped
    finally:
        watcher.cancel()
        server.stop()
        with contextlib.suppress(asyncio.TimeoutError):
            await asyncio.wait_for(server.close_all_connections(), timeout=2.0)
        for sig in (signal.SIGINT, signal.SIGTERM):
            with contextlib.suppress(NotImplementedError, RuntimeError, ValueError):
                loop.remove_signal_handler(sig)
        state.map_pool.shutdown(wait=False, cancel_futures=True)
