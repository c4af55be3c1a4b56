"""The load-deflection curve as files: a CSV of the numbers and a PNG of linear against exact deflection."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from ..files import write_together
from ..loads.pose import LoadCurve
from .plot import _pyplot, figure_png

COMPONENTS = ("dx", "dy", "dz", "rx", "ry", "rz")
"""Columns of a deflection: translations [m] and rotation vector [rad]."""


def curve_csv(curve: LoadCurve, limb_names: tuple[str, ...]) -> str:
    """One row per load factor: lambda, the linear and the exact deflection, the legs' forces (SI; NaN past the limit)."""
    header = ["scale", *(f"linear_{c}" for c in COMPONENTS), *(f"exact_{c}" for c in COMPONENTS), *(f"force_{n}" for n in limb_names)]
    rows = [",".join(header)]
    for i, factor in enumerate(curve.scales):
        values = [factor, *curve.linear[i], *curve.nonlinear[i], *curve.tensions[i]]
        rows.append(",".join(repr(float(v)) for v in values))
    return "\n".join(rows) + "\n"


def curve_png(curve: LoadCurve, title: str) -> bytes:
    """|dp| and |theta| against the load factor, linear and exact."""
    plt = _pyplot()
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(6.4, 6.0), dpi=120, sharex=True)
    for ax, part, label in ((top, slice(0, 3), "|dp| [m]"), (bottom, slice(3, 6), "|theta| [rad]")):
        ax.plot(curve.scales, np.linalg.norm(curve.linear[:, part], axis=1), "--", color="#888888", label="linear K^-1 W")
        ax.plot(curve.scales, np.linalg.norm(curve.nonlinear[:, part], axis=1), "-", color="#1f5fa8", label="exact equilibrium")
        ax.set_ylabel(label)
        ax.grid(True, linewidth=0.3)
        ax.legend(fontsize=7)
    if curve.limit is not None:
        for ax in (top, bottom):
            ax.axvline(curve.limit, color="red", linewidth=0.8)
        bottom.text(curve.limit, 0, f" {curve.limit_kind} limit at {curve.limit:.4g}", color="red", fontsize=7)
    bottom.set_xlabel("load factor lambda (load = lambda W)")
    top.set_title(title, fontsize=8)
    fig.tight_layout()
    return figure_png(plt, fig)


def save_curve(curve: LoadCurve, base: Path, limb_names: tuple[str, ...], title: str, png: bool = True) -> list[Path]:
    """Write ``base``.csv (and ``base``.png) together: both whole or neither."""
    payloads: dict[Any, str | bytes] = {base.with_suffix(".csv"): curve_csv(curve, limb_names)}
    if png:
        payloads[base.with_suffix(".png")] = curve_png(curve, title)
    return write_together(payloads)
