"""The compliance FRF as files: a CSV of the diagonal and a PNG of its Bode plots (magnitude and phase)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..files import write_together
from ..modes.frf import FrequencyResponse
from .plot import _pyplot, figure_png

DIAGONAL = ("x", "y", "z", "rx", "ry", "rz")
"""The diagonal terms: G_xx [m/N] ... G_rzrz [rad/(N m)]."""


def frf_csv(response: FrequencyResponse) -> str:
    """One row a frequency: f [Hz], then |G_jj| and its phase [deg] for every diagonal term."""
    header = ["frequency", *(f"abs_{a}" for a in DIAGONAL), *(f"phase_deg_{a}" for a in DIAGONAL)]
    rows = [",".join(header)]
    diagonal = np.diagonal(response.compliance, axis1=1, axis2=2)
    for f, g in zip(response.frequencies, diagonal, strict=True):
        values = [f, *np.abs(g), *np.degrees(np.angle(g))]
        rows.append(",".join(repr(float(v)) for v in values))
    return "\n".join(rows) + "\n"


def frf_png(response: FrequencyResponse, title: str) -> bytes:
    """Bode plots of the diagonal: |G_jj| (log-log) and its phase, the natural frequencies marked."""
    plt = _pyplot()
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(6.4, 6.4), dpi=120, sharex=True)
    diagonal = np.diagonal(response.compliance, axis1=1, axis2=2)
    for j, name in enumerate(DIAGONAL):
        unit = "m/N" if j < 3 else "rad/(N m)"
        top.loglog(response.frequencies, np.abs(diagonal[:, j]), label=f"G_{name}{name} [{unit}]", linewidth=1.0)
        bottom.semilogx(response.frequencies, np.degrees(np.angle(diagonal[:, j])), linewidth=1.0)
    for f in response.natural_frequencies:
        if np.isfinite(f):
            for ax in (top, bottom):
                ax.axvline(f, color="#bbbbbb", linewidth=0.6, linestyle=":")
    top.set_ylabel("|G|")
    bottom.set_ylabel("phase [deg]")
    bottom.set_xlabel("frequency [Hz]")
    top.legend(fontsize=6, ncol=2)
    for ax in (top, bottom):
        ax.grid(True, which="both", linewidth=0.3)
    top.set_title(title, fontsize=8)
    fig.tight_layout()
    return figure_png(plt, fig)


def save_frf(response: FrequencyResponse, base: Path, title: str) -> list[Path]:
    """Write ``base``.csv and ``base``.png together: both whole or neither."""
    payloads: dict[Path, str | bytes] = {base.with_suffix(".csv"): frf_csv(response), base.with_suffix(".png"): frf_png(response, title)}
    return write_together(payloads)
