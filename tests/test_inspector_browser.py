"""The inspector page in a real Chromium driven by Selenium (Debian's chromium and chromium-driver).

One ``parastiff inspect`` (paper_6sps) and one headless browser serve the module;
the tests move the page's controls as a user does (keys on a slider, typed values,
a click on the map) and compare what the page shows with ``mech.at(pose).analyze(W)``.
Pixel classes of the scene as in tests/test_viewer_browser.py: "tension" red exceeds
green and blue by more than 100 (8-bit), "compression" blue exceeds red and green by
more than 100. At the end neither the server (nor its Meshcat server) nor the browser
is left running. With PARASTIFF_SCREENSHOTS=DIR the page's screenshots are also saved
in DIR (docs/inspector.md shows them).
"""

from __future__ import annotations

import contextlib
import os
import time
from pathlib import Path

import numpy as np
import psutil
import pytest

from .conftest import require_module, require_program
from .inspector_process import InspectorProcess

pytestmark = pytest.mark.slow  # Chromium: slow by nature, outside the daily loop (-m 'not slow')

WINDOW = (1400, 1000)  # [px]
MARGIN = 100  # 8-bit channel margin of a pixel class
PRESENT = 2000  # [px] the limbs of one sign cover 5000+ pixels of the scene pane here
ABSENT = 300  # [px] Meshcat's axes and labels alone stay below this
WAIT = 20.0  # [s] for the page to answer (the machine is shared)
DRIVER = "/usr/bin/chromedriver"
DOCS_HEIGHT = 856  # [px] of the window kept in the docs' screenshots


@contextlib.contextmanager
def opened(model: str, profile: Path):
    """A ``parastiff inspect MODEL`` and a headless Chromium showing its page; afterwards no process of either is left."""
    require_module("meshcat", "pip install parastiff[viewer]")
    require_module("PIL", "pip install pillow")
    require_module("selenium", "pip install selenium (scripts/setup.sh installs it)")
    require_program("chromium", "apt-get install chromium (scripts/setup.sh installs it as root)")
    if not Path(DRIVER).is_file():
        require_program("chromedriver-is-missing", "apt-get install chromium-driver (scripts/setup.sh installs it as root)")
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    server = InspectorProcess(model)
    options = webdriver.ChromeOptions()
    for flag in (
        "--headless",
        "--no-sandbox",
        "--disable-gpu",
        "--enable-unsafe-swiftshader",
        "--disable-background-networking",
        "--disable-component-update",
        "--disable-sync",
        "--no-first-run",
        "--hide-scrollbars",
        f"--window-size={WINDOW[0]},{WINDOW[1]}",
    ):
        options.add_argument(flag)
    options.add_argument(f"--user-data-dir={profile}")
    service = Service(DRIVER)
    driver = None
    browser_tree: list[psutil.Process] = []
    try:
        driver = webdriver.Chrome(service=service, options=options)
        browser_tree = [psutil.Process(service.process.pid), *psutil.Process(service.process.pid).children(recursive=True)]
        driver.get(server.url)
        wait_for(driver, "return window.inspector && window.inspector.answers >= 1 && window.inspector.maps >= 1 && !window.inspector.busy")
        yield driver, server
    finally:
        if driver is not None:
            driver.quit()
        status = server.stop()
    assert status == 0
    assert server.leftovers() == [], "the inspector left processes running"
    deadline = time.monotonic() + 10
    while any(_alive(p) for p in browser_tree) and time.monotonic() < deadline:
        time.sleep(0.1)
    assert not any(_alive(p) for p in browser_tree), "the browser left processes running"


@pytest.fixture(scope="module")
def page(tmp_path_factory):
    with opened("paper_6sps", tmp_path_factory.mktemp("profile")) as opened_page:
        yield opened_page


def _alive(process: psutil.Process) -> bool:
    try:
        return process.is_running() and process.status() != psutil.STATUS_ZOMBIE
    except psutil.NoSuchProcess:
        return False


def wait_for(driver, script: str, timeout: float = WAIT):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        value = driver.execute_script(script)
        if value:
            return value
        time.sleep(0.05)
    state = driver.execute_script("return [document.getElementById('message').textContent, window.inspector && window.inspector.answers]")
    pytest.fail(f"the page did not get there in {timeout} s ({script}); message and answers: {state}")


def settled(driver, answers_before: int) -> None:
    """Wait until the page has answered after ``answers_before`` answers or refusals and has nothing under way."""
    wait_for(driver, f"const s = window.inspector; return s.answers + s.refusals > {answers_before} && !s.busy && !s.queued && !s.mapBusy")


def count(driver) -> int:
    return driver.execute_script("return window.inspector.answers + window.inspector.refusals")


def type_into(driver, element_id: str, text: str) -> None:
    from selenium.webdriver.common.keys import Keys

    field = driver.find_element("id", element_id)
    field.send_keys(Keys.CONTROL, "a")
    field.send_keys(text, Keys.ENTER)


def set_wrench(driver, wrench) -> None:
    for name, value in zip(("fx", "fy", "fz", "mx", "my", "mz"), wrench, strict=True):
        before = count(driver)
        current = float(driver.find_element("id", f"wrench-{name}").get_attribute("value"))
        if current != value:
            type_into(driver, f"wrench-{name}", repr(float(value)))
            settled(driver, before)


def shown(driver, element_id: str) -> float:
    return float(driver.find_element("id", element_id).text)


def assert_printed(text_value: float, exact: float) -> None:
    """``text_value`` is ``exact`` printed with 6 significant digits: within half a unit of the 6th digit."""
    assert abs(text_value - exact) <= 0.5e-5 * abs(exact) * (1 + 1e-9), (text_value, exact)


def save(driver, name: str, tmp_path: Path) -> Path:
    png = tmp_path / f"{name}.png"
    driver.save_screenshot(str(png))
    target = os.environ.get("PARASTIFF_SCREENSHOTS")
    if target:  # for the docs: the top of the page at three quarters of its size, 128 colours (~70 kB)
        from PIL import Image

        Path(target).mkdir(parents=True, exist_ok=True)
        image = Image.open(png).convert("RGB")
        image = image.crop((0, 0, image.width, min(image.height, DOCS_HEIGHT)))
        image = image.resize((image.width * 3 // 4, image.height * 3 // 4), Image.LANCZOS)
        image.quantize(colors=128).save(Path(target) / f"inspector_{name}.png", optimize=True)
    return png


def scene_colours(driver, tmp_path: Path) -> dict[str, int]:
    from PIL import Image

    element = driver.find_element("id", "meshcat")
    png = tmp_path / "scene.png"
    element.screenshot(str(png))
    rgb = np.asarray(Image.open(png).convert("RGB")).astype(int)
    r, g, b = rgb[..., 0], rgb[..., 1], rgb[..., 2]
    return {"tension": int(((r - np.maximum(g, b)) > MARGIN).sum()), "compression": int(((b - np.maximum(r, g)) > MARGIN).sum())}


def test_slider_and_wrench_update_the_results(page, paper_mech, tmp_path):
    from selenium.webdriver.common.keys import Keys

    driver, _ = page
    wrench = [2.0, -1.0, -3.0, 0.5, 0.2, -0.1]
    set_wrench(driver, wrench)
    slider = driver.find_element("id", "pose-z")
    before = count(driver)
    slider.send_keys(*[Keys.ARROW_RIGHT] * 12)  # twelve slider steps up
    settled(driver, before)
    before = count(driver)
    driver.find_element("id", "pose-roll").send_keys(Keys.ARROW_LEFT, Keys.ARROW_LEFT)
    settled(driver, before)
    pose = driver.execute_script("return window.inspector.pose")
    typed = [float(driver.find_element("id", f"pose-{c}-value").get_attribute("value")) for c in ("x", "y", "z", "roll", "pitch", "yaw")]
    assert pose[2] > 0.43 and pose[3] < 0 and typed == pytest.approx(pose, abs=1e-8)  # the entries show the pose (9 digits)
    assert "pose=" in driver.current_url and "wrench=2,-1,-3,0.5,0.2,-0.1" in driver.current_url
    result = paper_mech.at(pose).analyze(wrench)
    assert_printed(shown(driver, "vwi"), result.vwi)
    assert_printed(shown(driver, "condition"), result.condition_number)
    for k in range(6):
        assert_printed(shown(driver, f"d-{k}"), result.deflection[k])
    for limb in result.limbs:
        row = driver.find_element("id", f"limb-{limb.name}")
        assert_printed(float(row.find_element("class name", "force").text), limb.force)
        assert_printed(float(row.find_element("class name", "length").text), limb.length)
    save(driver, "moved", tmp_path)
    assert driver.find_element("id", "message").get_attribute("hidden") is not None  # no message


def test_reversing_the_load_turns_limbs_from_compression_to_tension(page, tmp_path):
    driver, _ = page
    before = count(driver)
    driver.find_element("id", "reset").click()
    settled(driver, before)
    found = {}
    for name, fz in (("pushed", -100.0), ("pulled", 100.0)):  # down: every leg in compression; up: every leg in tension
        set_wrench(driver, [0.0, 0.0, fz, 0.0, 0.0, 0.0])
        wanted = "compression" if fz < 0 else "tension"
        other = "tension" if fz < 0 else "compression"
        deadline = time.monotonic() + WAIT  # the scene follows the answer through Meshcat's socket
        while True:
            colours = scene_colours(driver, tmp_path)
            if (colours[wanted] >= PRESENT and colours[other] <= ABSENT) or time.monotonic() > deadline:
                break
            time.sleep(0.2)
        found[name] = colours
    print(f"scene pixels: {found}")
    assert found["pushed"]["compression"] >= PRESENT and found["pushed"]["tension"] <= ABSENT, found
    assert found["pulled"]["tension"] >= PRESENT and found["pulled"]["compression"] <= ABSENT, found


def test_unreachable_value_shows_why_and_keeps_the_last_pose(page, tmp_path):
    driver, server = page
    before = count(driver)
    driver.find_element("id", "reset").click()
    settled(driver, before)
    pose = driver.execute_script("return window.inspector.pose")
    drawn = server.call("/api/heartbeat", {})[1]["drawn"]
    before = count(driver)
    type_into(driver, "pose-z-value", "0.9")
    settled(driver, before)
    text = driver.find_element("id", "message").text
    assert "unreachable" in text and "leg" in text and "Traceback" not in text, text
    assert driver.execute_script("return window.inspector.pose") == pose
    assert "refused" in driver.find_element("id", "row-z").get_attribute("class")
    assert server.call("/api/heartbeat", {})[1]["drawn"] == drawn  # nothing new drawn
    save(driver, "refused", tmp_path)
    before = count(driver)
    type_into(driver, "pose-z-value", "0.45")  # back to a pose the mechanism takes: the mark and the message go
    settled(driver, before)
    assert "refused" not in driver.find_element("id", "row-z").get_attribute("class")
    assert driver.find_element("id", "message").get_attribute("hidden") is not None


def test_clicking_the_map_moves_the_platform(page, paper_mech, tmp_path):
    from selenium.webdriver.common.action_chains import ActionChains

    driver, _ = page
    before = count(driver)
    driver.find_element("id", "reset").click()
    settled(driver, before)
    wait_for(driver, "return window.inspector.maps >= 1 && !window.inspector.mapBusy")
    canvas = driver.find_element("id", "map-canvas")
    width = canvas.size["width"]
    before = count(driver)
    # a point a quarter of the width right of the centre and an eighth above it (offsets from the canvas centre)
    ActionChains(driver).move_to_element_with_offset(canvas, width // 4, -width // 8).click().perform()
    settled(driver, before)
    pose = driver.execute_script("return window.inspector.pose")
    grid = driver.execute_script("const m = window.inspector.mapData; return [m.u, m.v]")
    home = paper_mech.home_pose.as_vector()
    assert pose[0] > home[0] + 0.05 and pose[1] > home[1] + 0.02, pose  # right and up on the xy map: +x, +y
    assert pose[2:] == pytest.approx(home[2:].tolist(), abs=1e-12)  # the other coordinates held
    i, j = (int(np.argmin(np.abs(np.array(axis) - value))) for axis, value in zip(grid, pose[:2], strict=True))
    assert abs(grid[0][i] - pose[0]) < 1e-8 and abs(grid[1][j] - pose[1]) < 1e-8  # on a grid node (the entries keep 9 digits)
    result = paper_mech.at(pose).analyze(driver.execute_script("return window.inspector.wrench"))
    assert_printed(shown(driver, "vwi"), result.vwi)
    map_vwi = driver.execute_script(f"return window.inspector.mapData.vwi[{j}][{i}]")
    assert map_vwi == pytest.approx(result.vwi, rel=1e-6)  # the batch path at that node: rounding, and the pose's 9 digits
    save(driver, "map", tmp_path)


LABEL_TOLERANCE = 1.5  # [px] a label is centred on its point; its box is placed to sub-pixel precision
LEG_REACH = 3  # [px] a leg-coloured pixel lies within this distance of every label's centre (the legs are 10+ px wide here)
BORDER = 3  # [px] no leg pixel this close to the scene pane's border

PROJECT = """
// world point -> pixel of #meshcat, through the camera and the rectangle of the canvas Meshcat renders into
const v = window.inspector.viewer, THREE = MeshCat.THREE;
const pane = document.getElementById("meshcat").getBoundingClientRect();
const canvas = v.renderer.domElement.getBoundingClientRect();
v.scene.updateMatrixWorld(true);
v.camera.updateMatrixWorld();
v.camera.matrixWorldInverse.copy(v.camera.matrixWorld).invert();
const pixel = (p) => { const q = p.clone().project(v.camera);
  return [canvas.left - pane.left + (q.x + 1) / 2 * canvas.width, canvas.top - pane.top + (1 - q.y) / 2 * canvas.height]; };
"""


def toggle(driver, key: str, on: bool) -> None:
    box = driver.find_element("id", f"toggle-{key}")
    if box.is_selected() != on:
        before = count(driver)
        box.click()
        settled(driver, before)


def pushed_down(driver) -> None:
    """Home pose, 100 N down: every leg in compression, drawn in saturated blue; the camera fitted."""
    before = count(driver)
    driver.find_element("id", "reset").click()
    settled(driver, before)
    set_wrench(driver, [0.0, 0.0, -100.0, 0.0, 0.0, 0.0])
    wait_for(driver, "return window.inspector.framer.fits >= 1")
    time.sleep(0.3)  # a few animation frames: the labels follow the answer, the scene its socket


def scene_pixels(driver, tmp_path: Path) -> np.ndarray:
    from PIL import Image

    element = driver.find_element("id", "meshcat")
    png = tmp_path / "scene.png"
    element.screenshot(str(png))
    return np.asarray(Image.open(png).convert("RGB")).astype(int)


def compression_mask(rgb: np.ndarray) -> np.ndarray:
    r, g, b = rgb[..., 0], rgb[..., 1], rgb[..., 2]
    return (b - np.maximum(r, g)) > MARGIN


def test_labels_sit_at_the_middle_of_their_legs(page, tmp_path):
    driver, _ = page
    pushed_down(driver)
    found = driver.execute_script(
        PROJECT
        + """
const root = v.scene_tree.find(["parastiff"]).object;
return window.inspector.answer.analysis.limbs.map((limb) => {
  const a = limb.base_point, b = limb.platform_point;
  const mid = new THREE.Vector3((a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2).applyMatrix4(root.matrixWorld);
  const r = document.getElementById(`label-${limb.name}`).getBoundingClientRect();
  return {name: limb.name, expected: pixel(mid), label: [r.left - pane.left + r.width / 2, r.top - pane.top + r.height / 2], size: [pane.width, pane.height]};
});"""
    )
    assert len(found) == 6
    for item in found:
        (x, y), (lx, ly), (w, h) = item["expected"], item["label"], item["size"]
        assert 0 < x < w and 0 < y < h, item  # the leg's mid-point is in the pane
        assert abs(lx - x) <= LABEL_TOLERANCE and abs(ly - y) <= LABEL_TOLERANCE, item
    toggle(driver, "labels", False)  # the picture without the labels: each label's centre is on a leg
    time.sleep(0.3)
    rgb = scene_pixels(driver, tmp_path)
    scale = rgb.shape[1] / found[0]["size"][0]  # image pixels per CSS pixel
    legs = compression_mask(rgb)
    toggle(driver, "labels", True)
    for item in found:
        i, j = (round(c * scale) for c in reversed(item["label"]))
        window = legs[max(0, i - LEG_REACH) : i + LEG_REACH + 1, max(0, j - LEG_REACH) : j + LEG_REACH + 1]
        assert window.any(), f"no leg pixel within {LEG_REACH} px of the label of {item['name']} at {item['label']}"


def test_the_camera_frames_the_whole_mechanism(page, tmp_path):
    driver, _ = page
    pushed_down(driver)
    for key in ("arrows", "labels", "ellipsoids"):  # leave the legs alone in blue
        toggle(driver, key, False)
    time.sleep(0.3)
    try:
        rgb = scene_pixels(driver, tmp_path)
        corners, legend = driver.execute_script(
            PROJECT
            + """
const box = new THREE.Box3().setFromObject(v.scene_tree.find(["parastiff", "model"]).object);
const corners = [];
for (const x of [box.min.x, box.max.x]) for (const y of [box.min.y, box.max.y]) for (const z of [box.min.z, box.max.z])
  corners.push(pixel(new THREE.Vector3(x, y, z)));
return [corners, document.getElementById("scene-legend").getBoundingClientRect().top - pane.top];"""
        )
    finally:
        for key in ("arrows", "labels", "ellipsoids"):
            toggle(driver, key, True)
    height, width = rgb.shape[:2]
    rows, cols = np.nonzero(compression_mask(rgb))
    assert rows.size >= PRESENT, rows.size
    assert cols.min() >= BORDER and cols.max() <= width - 1 - BORDER, (cols.min(), cols.max(), width)
    assert rows.min() >= BORDER and rows.max() <= height - 1 - BORDER, (rows.min(), rows.max(), height)
    scale = width / driver.find_element("id", "meshcat").size["width"]
    assert rows.max() < legend * scale, (rows.max(), legend)  # not under the legend's strip
    for x, y in corners:  # the bounding box of the drawn mechanism, projected: inside the pane, above the legend
        assert 0 <= x <= width / scale and 0 <= y <= legend, (x, y, legend)
    # the mechanism fills the pane: its box spans at least half of the height left above the legend
    ys = [y for _, y in corners]
    assert max(ys) - min(ys) >= 0.5 * legend, (min(ys), max(ys), legend)


@pytest.fixture(scope="module")
def hexapod_page(tmp_path_factory):
    with opened("machining_hexapod", tmp_path_factory.mktemp("profile")) as opened_page:
        yield opened_page


@pytest.fixture(scope="module")
def spherical_page(tmp_path_factory):
    with opened("spherical_3ups_3us", tmp_path_factory.mktemp("profile")) as opened_page:
        yield opened_page


def assert_percent(text: str, share: float) -> None:
    """``text`` is ``share`` printed as a percentage with two decimals ("5.15 %"): within half a unit of the last one."""
    assert text.endswith(" %"), text
    assert abs(float(text[:-2]) - 100 * share) <= 0.005 * (1 + 1e-9), (text, share)


def move(driver, coordinate: str, key: str, steps: int) -> None:
    from selenium.webdriver.common.keys import Keys

    before = count(driver)
    driver.find_element("id", f"pose-{coordinate}").send_keys(*[getattr(Keys, key)] * steps)
    settled(driver, before)


def test_breakdown_panel_shows_the_weakest_links(hexapod_page, tmp_path):
    import parastiff

    driver, _ = hexapod_page
    mech = parastiff.load("machining_hexapod")
    wrench = [300.0, -200.0, -1500.0, 40.0, 25.0, -10.0]  # a cutting load [N, N m]
    set_wrench(driver, wrench)
    move(driver, "x", "ARROW_RIGHT", 20)
    move(driver, "roll", "ARROW_LEFT", 10)
    shown_before = None
    for state in ("moved", "moved again"):
        if state == "moved again":
            move(driver, "pitch", "ARROW_RIGHT", 15)
        pose = driver.execute_script("return window.inspector.pose")
        result = mech.at(pose).analyze(wrench)
        assert driver.find_element("id", "panel-breakdown").is_displayed()
        rows = driver.execute_script(
            "return [...document.querySelectorAll('#breakdown-table tbody tr')].map((r) => [...r.cells].map((c) => c.textContent))"
        )
        expected = result.weakest_links()
        assert len(rows) == len(expected) == 36  # six legs of six components in series (segments, springs, joints)
        for (limb, component, energy, share), row in zip(rows, expected, strict=True):
            assert (limb, component) == (row.limb, row.component or "-"), (state, limb, component, row)
            assert_printed(float(energy), row.energy)
            assert_percent(share, row.share)
        for name, share in result.limb_shares().items():
            assert_percent(driver.find_element("css selector", f"#limb-share-{name} .value").text, share)
        weakest = max(result.limb_shares().items(), key=lambda item: item[1])[0]
        assert "weakest" in driver.find_element("id", f"limb-share-{weakest}").get_attribute("class")
        assert "weakest" in driver.find_element("id", f"label-{weakest}").get_attribute("class")
        assert rows != shown_before, state  # the panel follows every move
        shown_before = rows
    save(driver, "breakdown", tmp_path)


def test_fewer_dof_only_the_free_coordinates_get_sliders(spherical_page):
    import parastiff

    driver, _ = spherical_page
    mech = parastiff.load("spherical_3ups_3us")  # 3-DOF: the platform turns about a fixed centre
    sliders = driver.execute_script("return [...document.querySelectorAll('#pose-controls input[type=range]')].map((e) => e.id)")
    assert sliders == ["pose-roll", "pose-pitch", "pose-yaw"]
    planes = driver.execute_script("return [...document.getElementById('map-plane').options].map((o) => o.value)")
    assert planes == ["roll-pitch", "roll-yaw", "pitch-yaw"]
    wrench = [5.0, -3.0, -20.0, 0.4, -0.2, 0.1]
    set_wrench(driver, wrench)
    move(driver, "pitch", "ARROW_RIGHT", 10)
    move(driver, "yaw", "ARROW_LEFT", 6)
    pose = driver.execute_script("return window.inspector.pose")
    assert pose[4] > 0 and pose[5] < 0, pose
    cfg = mech.at({"roll": pose[3], "pitch": pose[4], "yaw": pose[5]})  # the others solved, as the server does
    assert pose[:3] == pytest.approx(cfg.pose.as_vector()[:3].tolist(), abs=1e-12)  # the same closure: rounding only
    result = cfg.analyze(wrench)
    assert_printed(shown(driver, "vwi"), result.vwi)
    for limb in result.limbs:
        assert_printed(float(driver.find_element("id", f"limb-{limb.name}").find_element("class name", "force").text), limb.force)
    assert driver.find_element("id", "message").get_attribute("hidden") is not None


CHANGED = 40  # 8-bit: a pixel counts as changed when a channel differs by more than this
MOVED = 4000  # [px] a swing of +-1 amplitude (+-15 mm at the platform joints) changed ~14000 pixels of the canvas here
FROZEN = 10  # [px] two pictures of a still scene (0 measured: the same placements drawn the same way)
SHOWN_PERIOD = 4.0  # [s] one period, as typed into the page (slowed down from milliseconds)
PLAYER = "window.inspector.modePlayer"
# The scene's canvas as drawn at a phase: the player is held at that phase (its test hook, seek) and the
# canvas is read in the browser frame after the one that drew it. Stepping by frames keeps the test off
# wall-clock playback: while a mode plays on the wall clock, software WebGL draws the 1400 x 1000 canvas
# at every frame and a WebDriver click waits 10-18 s for the renderer here.
CAPTURE = f"""
const [phase, done] = arguments;
const player = {PLAYER};
const drawnBefore = player.ticks;
if (phase !== null) player.seek(phase);
const check = () => {{
  if (phase === null || player.ticks > drawnBefore) done([player.phase, window.inspector.viewer.capture_image()]);
  else requestAnimationFrame(check);
}};
requestAnimationFrame(check);"""

# Three frames drawn on the wall clock after the mode started, each at a later phase; then held at 0.
WALL_CLOCK = f"""
const done = arguments[0];
const player = {PLAYER};
const phases = [];
const check = () => {{
  if (player.playing === 1 && player.ticks > 0 && (phases.length === 0 || player.phase !== phases[phases.length - 1])) {{
    phases.push(player.phase);
  }}
  if (phases.length === 3) {{ player.seek(0); done(phases); }}
  else requestAnimationFrame(check);
}};
requestAnimationFrame(check);"""


def changed_pixels(a: np.ndarray, b: np.ndarray) -> int:
    return int((np.abs(a - b).max(axis=2) > CHANGED).sum())


def drawn(driver, phase: float | None = None) -> tuple[np.ndarray, float | None]:
    """(the scene's canvas [rgb], the phase it shows) with the mode playing held at ``phase``; the scene as it is when None."""
    import base64
    import io as bytes_io

    from PIL import Image

    driver.set_script_timeout(WAIT)
    shown_phase, url = driver.execute_async_script(CAPTURE, phase)
    image = Image.open(bytes_io.BytesIO(base64.b64decode(url.split(",", 1)[1]))).convert("RGB")
    return np.asarray(image).astype(int), shown_phase


def test_a_chosen_mode_swings_the_platform_until_stopped(page, tmp_path):
    driver, _ = page
    before = count(driver)
    driver.find_element("id", "reset").click()
    settled(driver, before)
    wait_for(driver, "return window.inspector.framer.fits >= 1")
    time.sleep(0.3)
    reference, _ = drawn(driver)
    type_into(driver, "mode-period", repr(SHOWN_PERIOD))
    driver.find_element("id", "mode-play-1").click()
    # On the wall clock the phase advances by itself, frame after frame; then the player is held at
    # phase 0 in the same script (one WebDriver round trip while the renderer is busy).
    driver.set_script_timeout(WAIT)
    phases = driver.execute_async_script(WALL_CLOCK)
    assert len(set(phases)) == 3 and all(0 <= p < 1 for p in phases), phases
    caption = driver.find_element("id", "mode-caption").text
    assert "mode 1" in caption and "Hz" in caption and "shape drawn x" in caption and "mm" in caption, caption  # the exaggeration
    assert f"shown in {SHOWN_PERIOD:g} s" in caption, caption
    assert "playing" in driver.find_element("id", "mode-1").get_attribute("class")
    # Half a period apart: the platform at +1 and -1 of its amplitude.
    high, when_high = drawn(driver, 0.25)
    low, when_low = drawn(driver, 0.75)
    assert (when_high, when_low) == (0.25, 0.75)
    swung, left = changed_pixels(high, low), changed_pixels(high, reference)
    print(f"changed pixels: {swung} half a period apart (phases {when_high:.3f}, {when_low:.3f}), {left} against the reference")
    assert swung >= MOVED and left >= MOVED / 2, (swung, left)
    figure(driver, high, tmp_path)
    driver.find_element("id", "mode-stop").click()  # stopped while held at +1 of the amplitude
    wait_for(driver, f"return {PLAYER}.playing === null")
    driver.execute_script(f"{PLAYER}.seek(null)")  # back on the wall clock: a player still running would move the platform now
    stopped, phase = drawn(driver)
    assert phase is None
    time.sleep(SHOWN_PERIOD / 4)  # a quarter of the period: a swing would have moved the platform by its amplitude
    later, _ = drawn(driver)
    frozen, back = changed_pixels(stopped, later), changed_pixels(stopped, reference)
    print(f"changed pixels after the stop: {frozen} in a quarter period, {back} against the reference pose")
    assert frozen <= FROZEN and back <= FROZEN, (frozen, back)  # still, and at the pose shown before: the reference
    assert driver.find_element("id", "mode-caption").text == ""
    assert driver.find_element("id", "message").get_attribute("hidden") is not None


def test_another_mode_or_a_slider_stops_the_swing(page):
    from selenium.webdriver.common.keys import Keys

    driver, _ = page
    driver.execute_script(f"{PLAYER}.seek(0)")  # every mode held at its first frame: the clicks do not wait on playback
    try:
        driver.find_element("id", "mode-play-2").click()
        wait_for(driver, f"return {PLAYER}.playing === 2 && {PLAYER}.ticks > 0")
        driver.find_element("id", "mode-3").click()  # the row itself: another mode replaces the one playing
        wait_for(driver, f"return {PLAYER}.playing === 3 && {PLAYER}.ticks > 0")
        assert "playing" not in driver.find_element("id", "mode-2").get_attribute("class")
        before = count(driver)
        driver.find_element("id", "pose-z").send_keys(Keys.ARROW_RIGHT)
        settled(driver, before)
        assert driver.execute_script(f"return {PLAYER}.playing") is None
        driver.find_element("id", "mode-play-1").click()
        wait_for(driver, f"return {PLAYER}.playing === 1")
        driver.find_element("id", "mode-1").click()  # the row playing: a second click stops it
        wait_for(driver, f"return {PLAYER}.playing === null")
    finally:
        driver.execute_script(f"{PLAYER}.seek(null)")


def test_a_mode_that_rigid_legs_cannot_draw_is_refused_in_one_line(spherical_page):
    driver, _ = spherical_page
    driver.find_element("id", "mode-play-1").click()
    wait_for(driver, "return !document.getElementById('message').hidden && !window.inspector.modeBusy")
    text = driver.find_element("id", "message").text
    assert text.startswith("mode 1 not animated:") and "fixed" in text and "Traceback" not in text and "\n" not in text, text
    assert driver.execute_script(f"return {PLAYER}.playing") is None


def figure(driver, scene: np.ndarray, tmp_path: Path) -> None:
    """For the docs (PARASTIFF_SCREENSHOTS=DIR): the scene while the mode plays above the modes panel, at 3/4 size, 128 colours."""
    target = os.environ.get("PARASTIFF_SCREENSHOTS")
    if not target:
        return
    from PIL import Image

    png = tmp_path / "modes_panel.png"
    driver.find_element("id", "panel-modes").screenshot(str(png))
    panel = Image.open(png).convert("RGB")
    top = Image.fromarray(scene.astype(np.uint8))
    width = max(top.width, panel.width)
    image = Image.new("RGB", (width, top.height + panel.height), (244, 245, 247))
    image.paste(top, (0, 0))
    image.paste(panel, (0, top.height))
    image = image.resize((image.width * 3 // 4, image.height * 3 // 4), Image.LANCZOS)
    Path(target).mkdir(parents=True, exist_ok=True)
    image.quantize(colors=128).save(Path(target) / "inspector_mode.png", optimize=True)
