"""The wheel ships the built-in models and templates, and finds them by name."""

from __future__ import annotations

import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

from . import reference

pytestmark = pytest.mark.slow  # the wheel build: slow by nature, outside the daily loop (-m 'not slow')

ROOT = Path(__file__).resolve().parents[1]


def test_wheel_finds_builtin_models_by_name(tmp_path):
    wheel_dir = tmp_path / "wheel"
    subprocess.run(
        [sys.executable, "-m", "pip", "wheel", "--no-deps", "--quiet", "-w", str(wheel_dir), str(ROOT)],
        check=True,
        timeout=300,
    )
    (wheel,) = wheel_dir.glob("parastiff-*.whl")
    names = zipfile.ZipFile(wheel).namelist()
    assert "parastiff/_data/models/paper_6sps.urdf" in names
    assert "parastiff/_data/xacro/models.toml" in names
    assert "parastiff/py.typed" in names
    for asset in ("inspector.html", "inspector.css", "js/main.js", "js/panels.js"):  # the browser front end, viewer/
        assert f"parastiff/_data/viewer/{asset}" in names, asset
    target = tmp_path / "site"
    subprocess.run(
        [sys.executable, "-m", "pip", "install", "--no-deps", "--quiet", "--target", str(target), str(wheel)], check=True, timeout=300
    )
    script = (
        "import sys; sys.path.insert(0, sys.argv[1]);"
        "import parastiff, parastiff.model.builtin as b;"
        "assert parastiff.__file__.startswith(sys.argv[1]), parastiff.__file__;"
        "print(b.data_root());"
        "assert (b.frontend_dir() / 'inspector.html').is_file();"
        "print(parastiff.load('paper_6sps').at([0, 0, 0.43, 0, 0, 0]).analyze([0, 0, -1, 0, 0, 0]).deflection[2].item())"
    )
    out = subprocess.run([sys.executable, "-c", script, str(target)], check=True, capture_output=True, text=True, timeout=120, cwd=tmp_path)
    root, dz = out.stdout.split()
    assert Path(root) == target / "parastiff" / "_data"
    # the installed wheel computes what the independent reference does (1e-9, as in test_paper_reference)
    expected = reference.analyse((0, 0, 0.43, 0, 0, 0), (0, 0, -1, 0, 0, 0))["D"][2]
    assert abs(float(dz) - expected) < 1e-9 * abs(expected)
