"""Results in a notebook: each ``_repr_html_`` holds the numbers it claims (as its own tables format them), ``__repr__`` one line."""

from __future__ import annotations

import re

import numpy as np
import pytest

import parastiff
from parastiff.display.tables import number
from parastiff.importing.load import load_mechanism_from_string
from parastiff.model.builtin import models_dir

WRENCH = [100.0, -50.0, -1000.0, 5.0, 0.0, 2.0]
POSE_OFFSET = np.array([0.01, -0.02, 0.01, 0.03, -0.02, 0.04])


@pytest.fixture(scope="module")
def mech():
    return parastiff.load("paper_6sps")


def cells(html: str) -> list[str]:
    return re.findall(r"<t[dh][^>]*>([^<]*)</t[dh]>", html)


def test_a_one_pose_result_shows_k_d_the_limbs_and_the_indices(mech):
    res = mech.at(np.asarray(mech.home_pose.as_vector()) + POSE_OFFSET).analyze(WRENCH)
    html = res._repr_html_()
    shown = cells(html)
    for value in np.asarray(res.stiffness_matrix).ravel():  # every entry of K, five significant digits
        assert number(value) in shown
    assert re.fullmatch(r"-?\d\.\d{4}e[+-]\d\d", number(res.stiffness_matrix[0, 0]))
    for value in res.deflection:
        assert number(value) in shown
    for limb in res.limbs:
        assert limb.name in shown and number(limb.force) in shown and number(limb.strain_energy) in shown
    states = ["tension" if limb.force > 0 else "compression" for limb in res.limbs]
    assert shown.count("tension") == states.count("tension") and shown.count("compression") == states.count("compression")
    assert number(res.vwi) in shown and number(res.condition_number) in shown
    assert "Fx [N]" in shown and "dθz [rad]" in shown and "force [N]" in shown  # units in the headers
    assert "\n" not in repr(res) and repr(res).startswith("StiffnessResult(vwi=") and len(repr(res)) < 200


def test_a_batch_result_shows_its_status_counts_and_a_summary(mech):
    home = np.asarray(mech.home_pose.as_vector())
    poses = np.vstack([home, home + POSE_OFFSET, home + np.array([0, 0, 5.0, 0, 0, 0])])  # the last unreachable
    res = mech.analyze_many(poses, WRENCH)
    shown = cells(res._repr_html_())
    assert ["ok", "2"] == shown[shown.index("ok") : shown.index("ok") + 2]
    assert "unreachable" in shown and shown[shown.index("unreachable") + 1] == "1"
    assert number(np.nanmin(res.vwi)) in shown and number(np.nanmax(res.vwi)) in shown
    assert "ok=2" in repr(res) and "\n" not in repr(res)


def test_modes_show_their_frequencies_and_effective_masses(mech):
    modes = mech.home().modes()
    shown = cells(modes._repr_html_())
    for f in modes.frequencies:
        assert number(f) in shown
    for value in np.asarray(modes.modal.effective_masses).ravel():
        assert number(value) in shown
    assert "f [Hz]" in shown and repr(modes).startswith("ModesResult(f1=")


def test_a_loaded_result_shows_its_deflections_forces_and_margins(mech):
    res = mech.home().analyze_loaded(WRENCH, gravity=True)
    shown = cells(res._repr_html_())
    for value in (*res.nonlinear_deflection, *res.forces_total, *np.asarray(res.tangent_stiffness).ravel()):
        assert number(value) in shown
    assert number(res.safety_factor) in shown and "safety factor" in shown
    assert repr(res).startswith("LoadedResult(safety_factor=")


def test_a_mechanism_shows_its_limbs_and_escapes_names_from_the_file():
    text = (
        (models_dir() / "hexapod_6ups.urdf")
        .read_text(encoding="utf-8")
        .replace('closure="leg1_s" name="leg1"', 'closure="leg1_s" name="leg&lt;b&gt;1"')
    )
    mech = load_mechanism_from_string(text, name="hexapod")
    html = mech._repr_html_()
    assert "leg&lt;b&gt;1" in html and "<b>" not in html  # a name is text, never markup
    shown = cells(html)
    for limb in mech.limbs[1:]:
        assert limb.name in shown and limb.type in shown
    assert repr(mech) == "Mechanism('hexapod', mobility=6, limbs=UPS/UPS/UPS/UPS/UPS/UPS)"


def test_a_map_shows_itself_as_its_plot(mech):
    from parastiff.workspace.maps import vwi_map

    m = vwi_map(mech, "xy", [-0.05, 0.05, -0.05, 0.05], 7, WRENCH)
    png = m._repr_png_()
    assert png is not None and png.startswith(b"\x89PNG\r\n\x1a\n") and len(png) > 10_000
    assert repr(m) == "WorkspaceMap('paper_6sps', plane='xy', index='vwi', grid=7x7, reachable=1)"


def test_a_load_curve_and_an_frf_show_themselves_as_their_plots(mech):
    from parastiff.modes.frf import frequency_response

    curve = mech.home().load_deflection_curve(WRENCH, np.linspace(0.0, 2.0, 3))
    assert curve._repr_png_().startswith(b"\x89PNG") and repr(curve).startswith("LoadCurve(3 load factors")
    response = frequency_response(mech.home(), np.geomspace(100.0, 3000.0, 20), 300.0)
    assert response._repr_png_().startswith(b"\x89PNG") and "modes" in repr(response) and "\n" not in repr(response)


def test_the_notebook_panel_analyses_what_its_sliders_and_fields_say(mech):
    pytest.importorskip("ipywidgets")
    from parastiff.inspector.panel import panel

    p = panel(mech, WRENCH)
    home = np.asarray(mech.home_pose.as_vector())
    np.testing.assert_allclose(p.result.deflection, mech.at(home).analyze(WRENCH).deflection, rtol=1e-12)
    p.pose_sliders[0].value = home[0] + 0.02  # x moved: the tables follow
    p.wrench_fields[2].value = -5000.0
    expected = mech.at(home + np.array([0.02, 0, 0, 0, 0, 0])).analyze([100.0, -50.0, -5000.0, 5.0, 0.0, 2.0])
    np.testing.assert_allclose(p.result.deflection, expected.deflection, rtol=1e-12)
    assert number(expected.vwi) in cells(p.tables.value)
    p.pose_sliders[0].value = home[0]
    p.pose_sliders[2].value = p.pose_sliders[2].max  # 0.1 m up and 0.5 rad of roll: leg3 beyond its stroke
    p.pose_sliders[3].value = p.pose_sliders[3].max
    assert p.result is None and "outside its stroke" in p.tables.value
