"""A configuration's scene in a notebook cell: the offline view renders in Chromium from the saved HTML alone.

The cell's HTML (``cfg.show(W).html``, what a saved notebook keeps) is written into a page on
its own and loaded by headless Chromium from the file, with no Meshcat server running: the
screenshot must hold the limbs' tension (red) and compression (blue) colours, as the viewer's
static page does (the pixel classes of tests/test_viewer_browser.py). The unloaded
``cfg._repr_html_()`` shows neither colour.
"""

from __future__ import annotations

import math

import pytest

import parastiff

from .test_viewer_browser import ABSENT, PRESENT, chromium, pixel_counts, screenshot  # noqa: F401

pytestmark = pytest.mark.slow  # Chromium

POSE = [0.0, 0.0, 0.43, math.pi / 9, math.pi / 9, 0.0]
WRENCH = [1.0, 1.0, -1.0, 1.0, 1.0, 1.0]  # limbs in tension and in compression at POSE


def page_of(cell_html: str) -> str:
    return f'<!DOCTYPE html><html><body style="margin:0;background:#fff">{cell_html}</body></html>'


def test_the_offline_view_renders_from_the_saved_cell_alone(chromium, tmp_path):  # noqa: F811
    cfg = parastiff.load("paper_6sps").at(POSE)
    view = cfg.show(WRENCH, height=750)
    assert "<iframe srcdoc=" in view.html and 'src="http' not in view.page  # the scene and its viewer inside, no network
    counts = {}
    for name, html in (("loaded", view.html), ("unloaded", cfg._repr_html_())):
        path = tmp_path / f"{name}.html"
        path.write_text(page_of(html), encoding="utf-8")
        png = tmp_path / f"{name}.png"
        screenshot(chromium, path.as_uri(), png, tmp_path / f"profile-{name}")
        counts[name] = pixel_counts(png)
    assert counts["loaded"]["tension"] >= PRESENT and counts["loaded"]["compression"] >= PRESENT, counts
    assert counts["unloaded"]["tension"] <= ABSENT and counts["unloaded"]["compression"] <= ABSENT, counts
    assert counts["unloaded"]["dark"] > 2000, counts  # the unloaded scene is drawn, only grey


def test_the_live_view_is_meshcats_own_cell_on_a_running_server():
    pytest.importorskip("meshcat")
    pytest.importorskip("IPython")
    from parastiff.viewer import close_default_session, default_session

    cfg = parastiff.load("paper_6sps").at(POSE)
    try:
        view = cfg.show(WRENCH, live=True)
        url = default_session().url
        assert "<iframe" in view.html and url.rstrip("/") in view.html and view.page == ""  # an iframe on the live server
        with pytest.raises(ValueError, match="live view has no page"):
            view.save("unused.html")
    finally:
        close_default_session()
