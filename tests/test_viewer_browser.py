"""The viewer in a real browser: Debian's Chromium renders the page headless.

A real Meshcat server and a real Chromium (software WebGL through SwiftShader,
flags from DESIGN.md); the test reads the screenshot's pixels. Load case:
paper_6sps at [0, 0, 0.43, pi/9, pi/9, 0] [m, rad] under W = [1, 1, -1, 1, 1, 1]
[N, N m], which has limbs in tension (red) and in compression (blue).

Pixel classes (8-bit RGB): "tension" is a pixel whose red exceeds both green and
blue by more than 100, "compression" one whose blue exceeds both red and green by
more than 100. The URDF's own colours (grey tubes and rods, dark base, the
platform's muted blue 0.36/0.52/0.72 with blue - green = 51) and the page
background stay below that margin: an all-tension and an unloaded scene are the
controls. Meshcat's axes at the origin (1-pixel red and blue lines) leave a
few hundred pixels at most, hence ABSENT.
"""

from __future__ import annotations

import math
import os
import signal
import subprocess
import time
from pathlib import Path

import numpy as np
import pytest

from .conftest import require_module, require_program

pytestmark = pytest.mark.slow  # Chromium: slow by nature, outside the daily loop (-m 'not slow')

POSE = [0.0, 0.0, 0.43, math.pi / 9, math.pi / 9, 0.0]
WRENCH = [1.0, 1.0, -1.0, 1.0, 1.0, 1.0]
WINDOW = (1000, 750)  # [px]
MARGIN = 100  # 8-bit channel margin of a pixel class (see the module docstring)
PRESENT = 2500  # [px] a colour is "present": the limbs and arrows of one sign cover 4000-10000 here
ABSENT = 400  # [px] a colour is "absent": the axes lines alone stay below this
CHROMIUM_TIMEOUT = 45.0  # [s] one screenshot takes ~3 s here; the machine is shared
CHROMIUM_ATTEMPTS = 3  # headless Chromium now and then stalls for good on a page (seen once in ~30 runs of the sweep page);
# a stalled attempt is killed and the page loaded again in a fresh profile, so a real failure still fails every attempt

CHROMIUM_FLAGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--enable-unsafe-swiftshader",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
    "--hide-scrollbars",
    "--virtual-time-budget=5000",
    f"--window-size={WINDOW[0]},{WINDOW[1]}",
]


@pytest.fixture(scope="module")
def chromium() -> str:
    require_module("meshcat", "pip install parastiff[viewer]")
    require_module("PIL", "pip install pillow")
    return require_program("chromium", "apt-get install chromium (installed by .ci/run)")


def processes_mentioning(marker: str) -> list[int]:
    """Pids of live processes whose command line contains ``marker``."""
    pids = []
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            cmdline = (entry / "cmdline").read_bytes().replace(b"\0", b" ").decode("utf-8", "replace")
        except OSError:
            continue
        if marker in cmdline and int(entry.name) != os.getpid():
            pids.append(int(entry.name))
    return pids


def screenshot(chromium: str, url: str, out: Path, profile: Path) -> str:
    """Load ``url`` in headless Chromium (fresh profile), save a PNG, return the browser's log (console included).

    An attempt that stalls past CHROMIUM_TIMEOUT is killed (its process group) and
    the page is loaded again in a fresh profile, at most CHROMIUM_ATTEMPTS times.
    """
    for attempt in range(1, CHROMIUM_ATTEMPTS + 1):
        attempt_profile = profile if attempt == 1 else profile.with_name(f"{profile.name}-retry{attempt}")
        log = _screenshot_once(chromium, url, out, attempt_profile)
        if log is not None:
            return log
    pytest.fail(f"chromium stalled {CHROMIUM_ATTEMPTS} times (over {CHROMIUM_TIMEOUT} s each) on {url}")


def _screenshot_once(chromium: str, url: str, out: Path, profile: Path) -> str | None:
    """One Chromium run; None when it stalled and was killed."""
    proc = subprocess.Popen(
        [chromium, *CHROMIUM_FLAGS, "--enable-logging=stderr", "--v=0", f"--user-data-dir={profile}", f"--screenshot={out}", url],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        start_new_session=True,
    )
    try:
        _, err = proc.communicate(timeout=CHROMIUM_TIMEOUT)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.communicate()
        return None
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
    assert out.is_file(), f"chromium wrote no screenshot (status {proc.returncode}): {err.decode(errors='replace')[-500:]}"
    deadline = time.monotonic() + 10.0  # the browser's helpers leave shortly after the main process
    while processes_mentioning(str(profile)) and time.monotonic() < deadline:
        time.sleep(0.1)
    assert processes_mentioning(str(profile)) == [], "chromium left processes running"
    return err.decode("utf-8", "replace")


def pixel_counts(png: Path) -> dict[str, int]:
    """Pixels of each class (tension, compression) and of everything that is not page background."""
    from PIL import Image

    rgb = np.asarray(Image.open(png).convert("RGB")).astype(int)
    r, g, b = rgb[..., 0], rgb[..., 1], rgb[..., 2]
    assert rgb.shape[:2] == (WINDOW[1], WINDOW[0])
    # The background is a vertical grey gradient: compare each pixel with the left edge of its row.
    background = np.abs(rgb - rgb[:, :1, :]).sum(axis=-1) < 24
    return {
        "tension": int(((r - np.maximum(g, b)) > MARGIN).sum()),
        "compression": int(((b - np.maximum(r, g)) > MARGIN).sum()),
        "dark": int((rgb.max(axis=-1) < 110).sum()),  # the base plate (0.25, 0.27, 0.30) and shadows
        "not_background": int((~background).sum()),
    }


@pytest.fixture(scope="module")
def paper_cfg(paper_mech):
    return paper_mech.at(POSE)


def test_static_html_in_chromium(chromium, paper_cfg, tmp_path):
    from parastiff.viewer import write_static_html

    started = time.monotonic()
    pages = {
        "mixed": WRENCH,
        "all_tension": [0.0, 0.0, 100.0, 0.0, 0.0, 0.0],  # pulling the platform up: every limb in tension
        "unloaded": [0.0] * 6,
    }
    counts = {}
    for name, wrench in pages.items():
        html = tmp_path / f"{name}.html"
        write_static_html(html, paper_cfg, paper_cfg.analyze(wrench))
        text = html.read_text(encoding="utf-8")
        assert "<script" in text and 'src="http' not in text  # self-contained: no script from the network
        png = tmp_path / f"{name}.png"
        screenshot(chromium, html.as_uri(), png, tmp_path / f"profile-{name}")
        counts[name] = pixel_counts(png)
    elapsed = time.monotonic() - started
    print(f"static pages: {counts}; {elapsed:.1f} s")
    mixed = counts["mixed"]
    assert mixed["tension"] >= PRESENT and mixed["compression"] >= PRESENT, mixed
    assert mixed["not_background"] > 0.05 * WINDOW[0] * WINDOW[1] and mixed["dark"] > 2000, mixed  # not blank
    assert counts["all_tension"]["tension"] >= PRESENT and counts["all_tension"]["compression"] <= ABSENT, counts
    assert counts["unloaded"]["tension"] <= ABSENT and counts["unloaded"]["compression"] <= ABSENT, counts
    assert counts["unloaded"]["dark"] > 2000  # the unloaded scene is drawn too, only grey


def test_served_page_in_chromium(chromium, paper_cfg, tmp_path):
    from parastiff.viewer import ViewerSession, show

    with ViewerSession() as session:
        pid = session.process.pid
        assert session.visualizer.window.server_proc is session.process
        show(paper_cfg, paper_cfg.analyze(WRENCH), viewer=session)
        png = tmp_path / "served.png"
        screenshot(chromium, session.url, png, tmp_path / "profile-served")
    assert not Path(f"/proc/{pid}").exists() or _is_zombie(pid), "the Meshcat server outlived its session"
    counts = pixel_counts(png)
    print(f"served page: {counts}")
    assert counts["tension"] >= PRESENT and counts["compression"] >= PRESENT, counts
    assert counts["not_background"] > 0.05 * WINDOW[0] * WINDOW[1], counts


def _is_zombie(pid: int) -> bool:
    try:
        return Path(f"/proc/{pid}/stat").read_text().split(")")[-1].split()[0] == "Z"
    except OSError:
        return True


def test_sweep_animation_in_chromium(chromium, paper_mech, tmp_path):
    """A two-frame sweep ends on the second pose: its last frame matches that pose's own page."""
    from parastiff.viewer import build_sweep, write_static_html, write_static_sweep

    start, end = [0.0, 0.0, 0.43, 0.0, 0.0, 0.0], POSE
    sweep = build_sweep(paper_mech, [start, end], WRENCH, fps=10.0)  # 0.1 s long: over well within the 5 s budget
    assert sweep.scenes[1].force_scale == pytest.approx(
        sweep.scenes[1].limb_arrows["leg2"].length / abs(sweep.scenes[1].limb_forces["leg2"])
    )
    write_static_sweep(tmp_path / "sweep.html", sweep)
    cfg = paper_mech.at(end)
    write_static_html(tmp_path / "end.html", cfg, cfg.analyze(WRENCH))  # same scales: the end pose has the path's largest force
    log = screenshot(chromium, (tmp_path / "sweep.html").as_uri(), tmp_path / "sweep.png", tmp_path / "profile-sweep")
    screenshot(chromium, (tmp_path / "end.html").as_uri(), tmp_path / "end.png", tmp_path / "profile-end")
    assert "PropertyBinding" not in log  # every track (placements and material colours) found its object
    animated, direct = pixel_counts(tmp_path / "sweep.png"), pixel_counts(tmp_path / "end.png")
    print(f"sweep end: {animated}; end pose page: {direct}")
    for key in ("tension", "compression"):
        # same scene drawn by the same renderer; 3 % allows for the legend text (longer on the sweep page)
        assert animated[key] == pytest.approx(direct[key], rel=0.03), (animated, direct)


def limb_box(png: Path) -> tuple[int, int, int, int]:
    """The bounding box (left, top, right, bottom) [px] of the tension and compression pixels (the loaded legs and arrows)."""
    from PIL import Image

    rgb = np.asarray(Image.open(png).convert("RGB")).astype(int)
    r, g, b = rgb[..., 0], rgb[..., 1], rgb[..., 2]
    coloured = ((r - np.maximum(g, b)) > MARGIN) | ((b - np.maximum(r, g)) > MARGIN)
    rows, cols = np.flatnonzero(coloured.any(axis=1)), np.flatnonzero(coloured.any(axis=0))
    return int(cols[0]), int(rows[0]), int(cols[-1]), int(rows[-1])


def test_a_tall_hexapod_is_framed_whole_in_chromium(chromium, tmp_path):
    """A 2 m hexapod (1 m base radius): every loaded leg inside the picture, none cut by its edges."""
    import parastiff
    from parastiff.model.build import render_template
    from parastiff.model.builtin import xacro_dir
    from parastiff.viewer import write_static_html

    text = render_template(
        xacro_dir() / "stewart_gough.urdf.xacro",
        {"height": "2.0", "base_radius": "1.0", "platform_radius": "0.7", "min_length": "1.0", "max_length": "3.0"},
    )
    cfg = parastiff.load_mechanism_from_string(text, name="tall").home()
    html, png = tmp_path / "tall.html", tmp_path / "tall.png"
    write_static_html(html, cfg, cfg.analyze(WRENCH))
    screenshot(chromium, html.as_uri(), png, tmp_path / "profile-tall")
    left, top, right, bottom = limb_box(png)
    border = 10  # [px]
    assert left > border and top > border and right < WINDOW[0] - border and bottom < WINDOW[1] - border, (left, top, right, bottom)
    assert right - left > 0.2 * WINDOW[0]  # and not a speck: the loaded legs span 235 px of 1000 here (the old camera: cut at 3 edges)
