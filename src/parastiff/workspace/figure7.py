"""The four panels of the paper's Figure 7 for ``paper_6sps``: VWI at z = 430 mm.

(a) over x-y, W = [0, 0, -1, 0, 0, 0]; (b) over x-y, W = [1, 1, 1, 1, 1, 1]/sqrt(6);
(c) over roll-pitch at x = y = 0, W vertical; (d) over roll-pitch, W normalised.
The paper gives neither the ranges nor its angle convention; these panels use
+-0.3 m and +-1.0 rad (URDF roll-pitch-yaw, yaw = 0) so that the stroke limits
(0.30-0.60 m) show as the masked region, and SI units (N, N m, VWI in 1/J).
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

from ..files import make_folder, write_together
from ..stiffness.indices import NORMALISED_WRENCH, VERTICAL_WRENCH
from .maps import WorkspaceMap, vwi_map
from .plot import png_bytes

if TYPE_CHECKING:
    from ..kinematics.mechanism import Mechanism

PANELS = {
    "a": ("xy", (-0.3, 0.3, -0.3, 0.3), VERTICAL_WRENCH),
    "b": ("xy", (-0.3, 0.3, -0.3, 0.3), NORMALISED_WRENCH),
    "c": ("roll-pitch", (-1.0, 1.0, -1.0, 1.0), VERTICAL_WRENCH),
    "d": ("roll-pitch", (-1.0, 1.0, -1.0, 1.0), NORMALISED_WRENCH),
}
HEIGHT = 0.43
"""z of every panel [m] (the paper's Z = 430 mm)."""


def figure7_maps(mech: Mechanism, steps: int = 201) -> dict[str, WorkspaceMap]:
    """The four maps, keyed "a" to "d"."""
    fixed = [0.0, 0.0, HEIGHT, 0.0, 0.0, 0.0]
    return {key: vwi_map(mech, plane, ranges, steps, wrench, fixed=fixed) for key, (plane, ranges, wrench) in PANELS.items()}


def render_figure7(mech: Mechanism, out_dir: str | Path, steps: int = 201) -> list[Path]:
    """Write ``figure7a.png`` ... ``figure7d.png`` into ``out_dir`` (made if missing), as one output."""
    pages: dict[Path, bytes | str] = {}
    for key, m in figure7_maps(mech, steps).items():
        load = "vertical load" if PANELS[key][2] is VERTICAL_WRENCH else "normalised wrench [1,1,1,1,1,1]/sqrt(6)"
        title = f"Figure 7({key}), {mech.name}, z = {HEIGHT} m: VWI over {m.plane}, {load}"
        pages[Path(out_dir) / f"figure7{key}.png"] = png_bytes(m, title=title)
    make_folder(out_dir)
    return write_together(pages)


if __name__ == "__main__":
    import sys

    import parastiff

    for path in render_figure7(parastiff.load("paper_6sps"), sys.argv[1] if len(sys.argv) > 1 else "docs"):
        print(f"wrote {path}")
