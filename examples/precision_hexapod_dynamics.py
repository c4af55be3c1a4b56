"""The precision hexapod's dynamics at home: compliance FRF, transmissibility and the actuator plant, as docs/dynamics.md shows them.

Run: ``.venv/bin/python examples/precision_hexapod_dynamics.py [OUT_DIR]`` writes
``dynamics_precision_frf.png`` (Bode plots of G's diagonal) and ``dynamics_precision_plant.png``
(|T_jj| and |P_11|, |P_21|) into OUT_DIR (default: the current folder) and prints the natural
frequencies [Hz] and damping ratios. Every leg damped 250 N s/m along its strut (the
precision hexapod's legs carry flexure joints: their damper acts along A_i B_i).
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

import parastiff
from parastiff.modes.frf import frequency_response
from parastiff.modes.plant import actuator_plant, transmissibility

DAMPING = 250.0  # N s/m, every leg
FREQUENCIES = np.geomspace(20.0, 2000.0, 300)  # Hz


def responses() -> tuple[object, np.ndarray, np.ndarray]:
    """(the FRF, T (F x 6 x 6), P (F x 6 x 6)) at home."""
    cfg = parastiff.load("precision_hexapod").home()
    response = frequency_response(cfg, FREQUENCIES, DAMPING)
    return response, transmissibility(response), actuator_plant(cfg, response)


def plant_png(t: np.ndarray, p: np.ndarray) -> bytes:
    """|T_jj| and the plant's |P_11|, |P_21| against frequency, as PNG bytes."""
    import io

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (left, right) = plt.subplots(1, 2, figsize=(10, 4))
    for j, name in enumerate(["x", "y", "z", "rx", "ry", "rz"]):
        left.loglog(FREQUENCIES, np.abs(t[:, j, j]), label=f"T_{name}{name}")
    left.set(xlabel="frequency [Hz]", ylabel="|T| [1]", title="transmissibility, base to platform")
    right.loglog(FREQUENCIES, np.abs(p[:, 0, 0]), label="P_11 (leg 1 on itself)")
    right.loglog(FREQUENCIES, np.abs(p[:, 1, 0]), label="P_21 (leg 1 to leg 2)")
    right.set(xlabel="frequency [Hz]", ylabel="|P| [m/N]", title="actuator force to leg stretch")
    for axes in (left, right):
        axes.grid(True, which="both", alpha=0.3)
        axes.legend(fontsize=7)
    fig.suptitle(f"precision_hexapod at home, legs' damping {DAMPING:g} N s/m")
    fig.tight_layout()
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=90)
    plt.close(fig)
    return buffer.getvalue()


def main(out: Path) -> None:
    from parastiff.files import write_together
    from parastiff.workspace.frf_plot import frf_png

    response, t, p = responses()
    write_together(
        {
            out / "dynamics_precision_frf.png": frf_png(
                response, f"precision_hexapod: compliance FRF about P, legs' damping {DAMPING:g} N s/m"
            ),
            out / "dynamics_precision_plant.png": plant_png(t, p),
        }
    )
    for f, zeta in zip(response.natural_frequencies, response.damping_ratios, strict=True):  # type: ignore[attr-defined]
        print(f"{f:10.3f} Hz   zeta = {zeta:.4f}")


if __name__ == "__main__":
    main(Path(sys.argv[1]) if len(sys.argv) > 1 else Path.cwd())
