"""The example notebooks run headless from a clean kernel, and the documentation site builds strict.

Notebooks: nbclient with the kernel ``python3`` of this venv, working directory the repository
root; a cell that raises fails the test. Site: ``python -m mkdocs build --strict`` (any
warning, a page that cannot be collected by mkdocstrings, a broken nav entry, fails it).
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted((ROOT / "examples" / "notebooks").glob("*.ipynb"))
RICH = {"first_look": "text/html", "loads_and_buckling": "text/html", "workspace_map": "image/png", "modes_and_dynamics": "image/png"}
"""Notebooks whose results must show themselves richly, and the MIME type they show."""


@pytest.mark.slow
@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_the_notebook_runs_from_a_clean_kernel(path):
    nbformat = pytest.importorskip("nbformat")
    nbclient = pytest.importorskip("nbclient")
    notebook = nbformat.read(path, as_version=4)
    nbclient.NotebookClient(notebook, timeout=600, kernel_name="python3", resources={"metadata": {"path": str(ROOT)}}).execute()
    code = [c for c in notebook.cells if c.cell_type == "code"]
    assert code[-1].get("outputs"), "the last cell shows nothing"
    kinds = {kind for c in code for o in c.get("outputs", []) for kind in o.get("data", {})}
    if path.stem in RICH:  # a result, a map: shown as tables or as its plot
        assert RICH[path.stem] in kinds, kinds


def test_there_are_ten_runnable_examples():
    scripts = sorted((ROOT / "examples").glob("*.py"))
    assert len(NOTEBOOKS) + len(scripts) >= 10, (NOTEBOOKS, scripts)


@pytest.mark.slow
def test_the_documentation_site_builds_strict(tmp_path):
    pytest.importorskip("mkdocs")
    pytest.importorskip("mkdocstrings")
    env = {**os.environ, "NO_MKDOCS_2_WARNING": "1"}
    out = subprocess.run(
        [sys.executable, "-m", "mkdocs", "build", "--strict", "-f", str(ROOT / "mkdocs.yml"), "-d", str(tmp_path / "site")],
        cwd=tmp_path, capture_output=True, text=True, env=env, timeout=600, check=False,
    )  # fmt: skip
    assert out.returncode == 0, out.stderr[-2000:]
    assert not (ROOT / ".cache").exists()  # the build's caches (mkdocs-jupyter's) in the working folder, tmp_path, not the checkout
    reference = (tmp_path / "site" / "reference" / "stiffness" / "index.html").read_text(encoding="utf-8")
    assert "virtual work stiffness index" in reference  # StiffnessResult's docstring, rendered by mkdocstrings
    assert (tmp_path / "site" / "guide" / "index.html").is_file() and (tmp_path / "site" / "design" / "index.html").is_file()
    for path in NOTEBOOKS:  # every example notebook rendered as a page (mkdocs-jupyter, through docs/hooks/examples.py)
        page = (tmp_path / "site" / "examples" / "notebooks" / path.stem / "index.html").read_text(encoding="utf-8")
        assert ">parastiff" in page  # its code, highlighted (import parastiff, from parastiff... import)
    assert not (tmp_path / "site" / "hooks").exists()
