"""The inspector's JSON API over real HTTP: answers, refusals, and a clean stop.

One ``parastiff inspect`` process serves the module's tests (paper_6sps); each
bad request must be answered 400 with a one-line message while the server keeps
serving; at the end the server and its Meshcat server are gone.
"""

from __future__ import annotations

import asyncio
import contextlib
import io
import json
import signal
import time

import numpy as np
import pytest

from .conftest import require_module
from .inspector_process import InspectorProcess

POSE = [0.01, -0.02, 0.45, 0.1, -0.05, 0.2]
WRENCH = [1.0, 1.0, -1.0, 1.0, 1.0, 1.0]


@pytest.fixture(scope="module")
def server():
    require_module("meshcat", "pip install parastiff[viewer]")
    inspector = InspectorProcess()
    yield inspector
    status = inspector.stop()
    assert status == 0, inspector.output()
    assert inspector.leftovers() == [], "the inspector left processes running"


def cli_json(*args: str) -> dict:
    from parastiff.cli.main import main

    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        assert main(list(args)) == 0
    return json.loads(out.getvalue())


def test_analyze_answers_what_the_cli_prints(server):
    status, answer = server.call("/api/analyze", {"pose": POSE, "wrench": WRENCH})
    assert status == 200
    expected = cli_json("analyze", "--json", "--pose", ",".join(map(repr, POSE)), "--wrench", ",".join(map(repr, WRENCH)))
    assert answer == expected  # the same builder and JSON floats that round-trip: equal, not close


def test_inspect_adds_the_page_extras(server, paper_mech):
    from parastiff.stiffness.indices import translational_stiffness

    status, answer = server.call("/api/inspect", {"pose": POSE, "wrench": WRENCH, "ranges": True})
    assert status == 200
    result = paper_mech.at(POSE).analyze(WRENCH)
    assert answer["analysis"]["vwi"] == pytest.approx(result.vwi, rel=1e-12)  # same single-pose path, rounding only
    assert answer["stiffness"]["translational"]["z"] == pytest.approx(
        float(translational_stiffness(result.stiffness_matrix, [0, 0, 1])), rel=1e-12
    )
    shares = [limb["energy_share"] for limb in answer["limbs"]]
    assert sum(shares) == pytest.approx(1.0, rel=1e-12)  # U_i / sum U_i
    assert set(answer["ranges"]) == {"x", "y", "z", "roll", "pitch", "yaw"}
    for name, (low, high) in answer["ranges"].items():
        value = POSE["x y z roll pitch yaw".split().index(name)]
        assert low <= value <= high, (name, low, high)
    panel = answer["panels"]["breakdown"]
    assert panel["strain_energy"] == pytest.approx(0.5 * result.work, rel=1e-12)  # U = W.D/2, the same analysis
    assert panel["limb_shares"] == pytest.approx(result.limb_shares(), rel=1e-12)
    assert panel["weakest"]["limb"] == result.weakest_links()[0].limb
    assert [(r["limb"], r["component"]) for r in answer["analysis"]["breakdown"]] == [(r.limb, r.component) for r in result.weakest_links()]
    # The modes panel: the single-pose path's frequencies, through JSON's round-trip floats.
    assert answer["panels"]["modes"]["frequencies"] == paper_mech.at(POSE).modes().frequencies.tolist()


def test_slider_range_ends_are_reachable_and_just_beyond_is_not(server, paper_mech):
    from parastiff.errors import UnreachablePoseError

    _, model = server.call("/api/model")
    home = model["home_pose"]
    low, high = model["ranges"]["z"]
    for end, beyond in ((low, low - 2e-3), (high, high + 2e-3)):  # 2 mm: ten times the refinement step of the search
        paper_mech.at([*home[:2], end, *home[3:]])
        with pytest.raises(UnreachablePoseError):
            paper_mech.at([*home[:2], beyond, *home[3:]])


BAD_REQUESTS = {
    "malformed JSON": b'{"pose": [0, 0',
    "not an object": b"[1, 2, 3]",
    "not UTF-8": b"\xff\xfe{}",
    "short pose": json.dumps({"pose": [0, 0, 0.43]}).encode(),
    "long wrench": json.dumps({"wrench": [0] * 7}).encode(),
    "NaN": b'{"pose": [0, 0, NaN, 0, 0, 0]}',
    "Infinity": b'{"wrench": [0, 0, -Infinity, 0, 0, 0]}',
    "overflow to infinity": b'{"wrench": [0, 0, 1e400, 0, 0, 0]}',
    "huge wrench": json.dumps({"wrench": [0, 0, -1e200, 0, 0, 0]}).encode(),
    "huge pose": json.dumps({"pose": [1e30, 0, 0.43, 0, 0, 0]}).encode(),
    "integer of 400 digits": b'{"wrench": [1' + b"0" * 400 + b", 0, 0, 0, 0, 0]}",  # was 500 (OverflowError)
    "integer of 5000 digits": b'{"steps": [1' + b"0" * 5000 + b", 17]}",  # was 500 (ValueError: int's digit limit)
    "string number": json.dumps({"pose": ["0", 0, 0.43, 0, 0, 0]}).encode(),
    "boolean number": json.dumps({"pose": [True, 0, 0.43, 0, 0, 0]}).encode(),
    "unknown model": json.dumps({"model": "no_such_model"}).encode(),
    "unknown field": json.dumps({"poses": [0] * 6}).encode(),
    "deep nesting": b"[" * 100_000 + b"]" * 100_000,
    "oversized body": b'{"pose": [' + b" " * 70_000 + b"]}",
}


@pytest.mark.parametrize("case", list(BAD_REQUESTS))
def test_bad_requests_get_400_and_one_line(server, case):
    for path in ("/api/analyze", "/api/inspect", "/api/map", "/api/mode"):
        status, answer = server.call(path, raw=BAD_REQUESTS[case])
        assert status == 400, (case, path, answer)
        assert isinstance(answer["error"], str) and "\n" not in answer["error"] and "Traceback" not in answer["error"]
        assert len(answer["error"]) < 300, answer["error"]
    status, _ = server.call("/api/analyze", {"pose": POSE})
    assert status == 200  # still serving


def test_bad_map_requests(server):
    for body in (
        {"plane": "xq"},
        {"plane": "xy", "steps": 1},
        {"plane": "xy", "steps": 10_000},
        {"plane": "xy", "range": [1, 0, 0, 1]},
        {},
    ):
        status, answer = server.call("/api/map", body)
        assert status == 400 and answer["error"], (body, answer)


MODE_DIGITS = 5e-8  # [m] the frames' positions are sent with 7 decimals


def test_mode_answers_one_period_of_the_mode(server, paper_mech):
    from parastiff.spatial import rotation_vector_to_matrix

    status, answer = server.call("/api/mode", {"pose": POSE, "wrench": WRENCH, "mode": 2})
    assert status == 200, answer
    cfg = paper_mech.at(POSE)
    modes = cfg.modes()
    assert answer["frequency"] == modes.frequencies[1]  # the single-pose path, through JSON's round-trip floats
    assert answer["period"] == pytest.approx(1.0 / modes.frequencies[1], rel=1e-15)
    assert answer["amplitude"] == pytest.approx(0.1 * paper_mech.characteristic_length, rel=1e-15)  # the default: a tenth of L
    shape = modes.modal.mode_shapes[1]
    arms = np.array([limb.platform_point for limb in cfg.limbs]) - cfg.reference_point
    largest = np.linalg.norm(shape[:3] + np.cross(shape[3:], arms), axis=1).max()
    assert answer["factor"] == pytest.approx(answer["amplitude"] / largest, rel=1e-12)  # c |dp + dtheta x b|max = amplitude
    assert "mm" in answer["caption"] and answer["motion"] in answer["caption"]
    tracks, frames = answer["tracks"], answer["frames"]
    assert frames >= 8 and all(len(t["position"]) == frames for t in tracks.values())
    assert not any(path.startswith("/parastiff/model/base") for path in tracks)  # the base stays put: not sent
    legs = [path for path in tracks if path.startswith("/parastiff/model/") and "platform" not in path]
    assert len(legs) >= 6, list(tracks)  # every leg follows the platform
    # Every object rigidly fixed to the platform moves as the mode says: frame k is the twist
    # a_k phi from the pose, a_k = c sin(2 pi k / n): x_k = p + a_k dp + exp(a_k [dtheta]x) (x_0 - p).
    platform = tracks["/parastiff/model/platform_0"]
    p = np.asarray(cfg.reference_point)
    for k in range(frames):
        a = answer["factor"] * np.sin(2 * np.pi * k / frames)
        expected = p + a * shape[:3] + rotation_vector_to_matrix(a * shape[3:]) @ (np.array(platform["position"][0]) - p)
        assert np.abs(np.array(platform["position"][k]) - expected).max() <= 2 * MODE_DIGITS, k
    quarter = np.array(platform["position"][frames // 4]) - np.array(platform["position"][0])
    assert np.linalg.norm(quarter) > 0.1 * answer["amplitude"]  # it visibly moves


@pytest.mark.parametrize("mode", [0, 7, -1, 1.5, "1", True, [1], None])
def test_bad_mode_numbers_get_400(server, mode):
    body = {"pose": POSE} if mode is None else {"pose": POSE, "mode": mode}
    status, answer = server.call("/api/mode", body)
    assert status == 400, answer
    assert "mode" in answer["error"] and "1 to 6" in answer["error"] and "\n" not in answer["error"], answer


@pytest.mark.parametrize("amplitude", [0, -0.01, "1", 1e9, True])
def test_bad_mode_amplitudes_get_400(server, amplitude):
    status, answer = server.call("/api/mode", {"mode": 1, "amplitude": amplitude})
    assert status == 400 and "amplitude" in answer["error"], answer


def test_mode_swing_beyond_the_workspace_is_refused(server):
    status, answer = server.call("/api/mode", {"mode": 1, "amplitude": 0.3})  # 0.3 m: twice the platform's radius
    assert status == 422 and answer["reason"] == "mode" and "smaller amplitude" in answer["error"], answer
    assert answer["limbs"] and answer["limbs"][0] in answer["error"]
    status, answer = server.call("/api/mode", {"mode": 1, "pose": [0, 0, 0.9, 0, 0, 0]})
    assert status == 422 and answer["reason"] == "unreachable", answer
    assert server.call("/api/mode", {"mode": 1})[0] == 200  # still serving


def test_unreachable_pose_names_the_limb(server):
    status, answer = server.call("/api/analyze", {"pose": [0, 0, 0.9, 0, 0, 0]})
    assert status == 422
    assert answer["reason"] == "unreachable" and answer["limbs"] and answer["limbs"][0] in answer["error"]


def test_unknown_paths_and_methods_answer_json(server):
    assert server.call("/api/nothing")[0] == 404
    status, answer = server.call("/api/analyze")  # GET
    assert status == 405 and "error" in answer


def test_map_matches_the_batch_path(server, paper_mech):
    from parastiff.workspace.maps import vwi_map

    pose = [0.0, 0.0, 0.45, 0.0, 0.0, 0.0]
    body = {"plane": "xy", "pose": pose, "wrench": WRENCH, "range": [-0.1, 0.1, -0.08, 0.08], "steps": [21, 17]}
    status, answer = server.call("/api/map", body)
    assert status == 200
    expected = vwi_map(paper_mech, "xy", [-0.1, 0.1, -0.08, 0.08], (21, 17), WRENCH, fixed=pose)
    vwi = np.array([[np.nan if v is None else v for v in row] for row in answer["vwi"]])
    assert vwi.shape == (17, 21) and answer["u_name"] == "x" and answer["v_name"] == "y"
    # The same call in another process: the server's numba kernels may come from the cache or be compiled
    # anew for its CPU, and a compiled kernel may differ from a cached one in the last digit (1 ulp seen):
    # 1e-12 relative, NaN where the map is NaN.
    np.testing.assert_allclose(vwi, expected.vwi, rtol=1e-12, atol=0)
    assert answer["pose_status"] == expected.status.tolist()


def test_default_map_spans_the_slider_ranges(server):
    status, answer = server.call("/api/map", {"plane": "roll-pitch", "pose": POSE, "wrench": WRENCH})
    assert status == 200 and len(answer["u"]) == 101 and len(answer["v"]) == 101
    _, inspected = server.call("/api/inspect", {"pose": POSE, "wrench": WRENCH, "ranges": True})
    assert [answer["u"][0], answer["u"][-1]] == pytest.approx(inspected["ranges"]["roll"], abs=1e-12)


def test_static_page_is_self_contained(server):
    status, page = server.call("/api/static", {"pose": POSE, "wrench": WRENCH})
    assert status == 200 and "<script" in page and 'src="http' not in page


def test_page_and_assets_are_served_offline(server):
    status, page = server.call("/")
    assert status == 200 and "/assets/js/main.js" in page and "http://" not in page and "https://" not in page
    for path in ("/assets/js/main.js", "/assets/inspector.css", "/meshcat/viewer.js"):
        assert server.call(path)[0] == 200, path
    assert server.call("/assets/../pyproject.toml")[0] in (403, 404)  # the static handler stays inside viewer/


def test_liveness_rules():
    from parastiff.inspector.server import FIRST_CONTACT_TIMEOUT, HEARTBEAT_TIMEOUT, PAGE_GONE_GRACE, Liveness

    live = Liveness(started=0.0)
    assert live.page_gone(FIRST_CONTACT_TIMEOUT - 1) is None
    assert "no page" in live.page_gone(FIRST_CONTACT_TIMEOUT + 1)
    live.sockets, live.ever_connected = 1, True
    assert live.page_gone(1e3) is None
    live.sockets, live.last_socket_closed = 0, 10.0
    assert live.page_gone(10.0 + PAGE_GONE_GRACE / 2) is None  # a reload reconnects within the grace
    assert live.page_gone(10.0 + PAGE_GONE_GRACE + 0.1) == "the page was closed"
    live = Liveness(started=0.0, last_heartbeat=5.0)
    assert live.page_gone(5.0 + HEARTBEAT_TIMEOUT + 1).startswith("no heartbeat")


@pytest.mark.slow  # a server process started, signalled and reaped, and a wait for the page that never comes
def test_open_stops_when_the_page_is_gone(tmp_path):
    """With --open (the browser a no-op here), the server stops once the page's scene socket closes."""
    require_module("meshcat", "pip install parastiff[viewer]")
    import tornado.websocket

    from parastiff.inspector.server import PAGE_GONE_GRACE

    inspector = InspectorProcess("--open", env={"BROWSER": "true"})
    try:

        async def visit() -> None:
            socket = await tornado.websocket.websocket_connect(inspector.base.replace("http://", "ws://") + "/meshcat/ws")
            assert await asyncio.wait_for(socket.read_message(), 10) is not None  # Meshcat replays the scene
            socket.close()

        asyncio.run(visit())
        closed = time.monotonic()
        status = inspector.process.wait(timeout=PAGE_GONE_GRACE + 15)
        assert status == 0 and time.monotonic() - closed >= PAGE_GONE_GRACE - 0.5
        out, _ = inspector.output()
        assert "stopped: the page was closed" in out
    finally:
        if inspector.process.poll() is None:
            inspector.stop()
    assert inspector.leftovers() == []


@pytest.mark.slow  # a server process started, signalled and reaped
def test_sigint_stops_cleanly():
    require_module("meshcat", "pip install parastiff[viewer]")
    inspector = InspectorProcess()
    assert inspector.call("/api/model")[0] == 200
    assert inspector.stop(signal.SIGINT) == 0
    out, err = inspector.output()
    assert "stopped: interrupted" in out and "Traceback" not in err
    assert inspector.leftovers() == []


def test_cli_refuses_bad_options_in_one_line(capsys):
    from parastiff.cli.main import main

    for argv, word in (
        (["inspect", "no_such_model"], "no_such_model"),
        (["inspect", "--port", "70000"], "--port"),
        (["inspect", "--host", "203.0.113.7"], "--host"),
    ):
        assert main(argv) == 2
        err = capsys.readouterr().err
        assert err.count("\n") == 1 and word in err, err


def test_zero_wrench_answers_strict_json(server):
    status, answer = server.call("/api/inspect", {"pose": POSE, "wrench": [0.0] * 6})
    assert status == 200
    assert answer["analysis"]["vwi"] is None and "zero wrench" in answer["analysis"]["status"]["vwi"]
    panel = answer["panels"]["breakdown"]
    assert panel["weakest"] is None and set(panel["limb_shares"].values()) == {None}, panel
    assert "zero wrench" in panel["status"]["limb_shares"]
    status, answer = server.call("/api/map", {"plane": "xy", "pose": POSE, "wrench": [0.0] * 6, "steps": 5})
    assert status == 200 and answer["vwi_range"] is None


@pytest.mark.slow  # 200 moves through a server process
def test_the_saved_page_does_not_grow_with_moves(server):
    # Every move recolours the limbs; the Meshcat server keeps one colour message per node (not one per
    # move), so the static page after 200 moves is the size it had after 5 (within 5 %: digits differ).
    def move(k: int) -> None:
        status, _ = server.call("/api/inspect", {"pose": POSE, "wrench": [0, 0, -1 - k, 0.1 * (k % 7), 0, 0]})
        assert status == 200

    def page_size() -> int:
        server.call("/api/heartbeat", {})  # after the coalesced drawing of the last move
        status, text = server.call("/api/static", {"pose": POSE, "wrench": WRENCH})
        assert status == 200
        return len(text)

    for k in range(5):
        move(k)
    early = page_size()
    for k in range(5, 200):
        move(k)
    late = page_size()
    assert abs(late - early) <= 0.05 * early, (early, late)
