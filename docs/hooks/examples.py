"""MkDocs hook: the example notebooks of examples/notebooks/ as pages of the site (rendered by mkdocs-jupyter), without copying them into docs/."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from mkdocs.plugins import event_priority
from mkdocs.structure.files import File, Files

ROOT = Path(__file__).resolve().parents[2]
NOTEBOOKS = ROOT / "examples" / "notebooks"


@event_priority(100)  # before mkdocs-jupyter's own on_files, which makes the notebooks pages
def on_files(files: Files, config: Any) -> Files:
    """Add every notebook as ``examples/notebooks/NAME.ipynb`` of the site."""
    for path in sorted(NOTEBOOKS.glob("*.ipynb")):
        files.append(File(f"examples/notebooks/{path.name}", str(ROOT), config["site_dir"], config["use_directory_urls"]))
    return files
