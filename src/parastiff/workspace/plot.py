"""PNG heatmap of a VWI map: colour bar with units, contour lines, unreachable region masked, best pose marked."""

from __future__ import annotations

import io
import sys
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import OptionalDependencyError
from ..files import write_bytes
from .grid import UNITS
from .maps import WorkspaceMap

LENGTH_SCALE = {"m": 1.0, "mm": 1e3}
VWI_SCALE = {"m": (1.0, "1/J"), "mm": (1e-3, "1/mJ")}
"""Display scales: in the paper's units (mm, unit of work 1 mJ) the VWI is 1e-3 times the SI value."""


def _pyplot() -> Any:
    """Pyplot on the Agg backend, unless a notebook's inline backend is already active (kept: a figure is closed once saved)."""
    try:
        import matplotlib

        if "matplotlib.pyplot" not in sys.modules or "inline" not in matplotlib.get_backend():
            matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as exc:
        raise OptionalDependencyError("plotting a map needs matplotlib: pip install parastiff[plot]") from exc
    return plt


def plot_map(m: WorkspaceMap, path: str | Path, unit: str = "m", title: str | None = None, contours: int = 10) -> Path:
    """Draw ``m`` into a PNG at ``path``, written whole or not at all (:mod:`parastiff.files`).

    Args:
        m: the map.
        path: the .png to write.
        unit: "m" (SI) or "mm" (display only: lengths in mm, VWI in 1/mJ as in the paper).
        title: plot title (default: model, plane, wrench).
        contours: number of contour lines.

    Raises:
        OptionalDependencyError: matplotlib is not installed.
        OutputFileError: the file cannot be written.

    """
    return write_bytes(path, png_bytes(m, unit=unit, title=title, contours=contours))


def png_bytes(m: WorkspaceMap, unit: str = "m", title: str | None = None, contours: int = 10) -> bytes:
    """The heatmap of ``m`` as the content of a PNG file (arguments as :func:`plot_map`).

    Raises:
        OptionalDependencyError: matplotlib is not installed.

    """
    plt = _pyplot()
    length = LENGTH_SCALE[unit]
    vwi_scale, vwi_unit = VWI_SCALE[unit]
    label = f"VWI [{vwi_unit}]"
    if m.index != "vwi":
        from .map_indices import map_index

        vwi_scale, vwi_unit, label = 1.0, map_index(m.index).unit, map_index(m.index).label

    def axis(name: str, values: np.ndarray) -> tuple[np.ndarray, str]:
        if UNITS[name] == "m":
            return values * length, f"{name} [{unit}]"
        return values, f"{name} [rad]"

    u, u_label = axis(m.u_name, m.u)
    v, v_label = axis(m.v_name, m.v)
    values = np.ma.masked_invalid(m.vwi * vwi_scale)
    fig, ax = plt.subplots(figsize=(6.4, 5.2), dpi=120)
    ax.set_facecolor("#d9d9d9")
    mesh = ax.pcolormesh(u, v, values, shading="nearest", cmap="viridis")
    bar = fig.colorbar(mesh, ax=ax)
    bar.set_label(label)
    if values.count() > 4 and float(values.max() - values.min()) > 0:
        lines = ax.contour(u, v, values, levels=contours, colors="white", linewidths=0.6)
        ax.clabel(lines, fontsize=6, fmt="%.3g")
    if values.count():
        bu, bv, best = m.best()
        bu = bu * length if UNITS[m.u_name] == "m" else bu
        bv = bv * length if UNITS[m.v_name] == "m" else bv
        ax.plot(
            [bu],
            [bv],
            marker="*",
            markersize=14,
            color="red",
            markeredgecolor="black",
            linestyle="none",
            label=f"best: {'VWI' if m.index == 'vwi' else m.index} {best * vwi_scale:.4g} {vwi_unit}",
        )
        ax.legend(loc="upper right", fontsize=7, framealpha=0.8)
    masked = int((~np.isfinite(m.vwi)).sum())
    ax.set_xlabel(u_label)
    ax.set_ylabel(v_label)
    w = ", ".join(f"{x:.4g}" for x in m.wrench)
    what = "VWI" if m.index == "vwi" else m.index
    ax.set_title(title or f"{m.model}: {what} over {m.plane}, W = [{w}] (N, N m)", fontsize=8)
    if masked:
        ax.text(0.01, 0.01, f"grey: unreachable or singular ({masked} of {m.vwi.size} points)", transform=ax.transAxes, fontsize=6)
    ax.set_aspect("equal" if UNITS[m.u_name] == UNITS[m.v_name] else "auto")
    fig.tight_layout()
    return figure_png(plt, fig)


def figure_png(plt: Any, fig: Any) -> bytes:
    """The PNG bytes of ``fig``, which is closed afterwards (also when saving fails)."""
    buffer = io.BytesIO()
    try:
        fig.savefig(buffer, format="png")
    finally:
        plt.close(fig)
    return buffer.getvalue()
