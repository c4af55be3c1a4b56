"""The paper's comparison (Table 2 poses and loads on ``paper_6sps``) and the effect of each non-ideal FE option."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..model.paper import TABLE2, TABLE3_FEA_MM, TABLE3_THEORY_MM
from .compare import NEAR_ZERO, Comparison, compare
from .options import FEOptions, FramePlatform, ShellPlatform

PAPER_MODEL = "paper_6sps"

EFFECT_VARIANTS: tuple[tuple[str, FEOptions], ...] = (
    ("shell plate h=30 mm", FEOptions(platform=ShellPlatform(0.03))),
    ("shell plate h=100 mm", FEOptions(platform=ShellPlatform(0.10))),
    ("shell plate h=300 mm", FEOptions(platform=ShellPlatform(0.30))),
    ("beam frame d=50 mm", FEOptions(platform=FramePlatform(0.05))),
    ("beam frame d=150 mm", FEOptions(platform=FramePlatform(0.15))),
    ("joints k_j=1e9 N/m", FEOptions(joint_stiffness=1e9)),
    ("joints k_j=2e11 N/m", FEOptions(joint_stiffness=2e11)),
)
"""FE models beyond the analytic model's assumptions, each with one assumption dropped."""


def paper_comparisons(options: FEOptions | None = None) -> list[Comparison]:
    """Analytic against FE for the five cases of Table 2 on ``paper_6sps`` (labels "pose 1".."pose 5")."""
    from .. import load

    mech = load(PAPER_MODEL)
    return [compare(mech.at(case.pose), case.wrench, options, label=f"pose {case.number}") for case in TABLE2]


@dataclass(frozen=True)
class PaperRow:
    """The paper's Table 3 for one pose, in SI (m, rad), and its relative errors.

    Attributes:
        number: pose number.
        theory, fea: (dx, dy, dz [m], dthx, dthy, dthz [rad]).
        relative_error: |fea - theory| / |theory| [-], NaN where the paper prints a dash.

    """

    number: int
    theory: np.ndarray
    fea: np.ndarray
    relative_error: np.ndarray


def paper_table3() -> list[PaperRow]:
    """Table 3 as printed (converted from mm to m), errors recomputed from its values."""
    rows = []
    to_si = np.array([1e-3] * 3 + [1.0] * 3)
    for number in sorted(TABLE3_THEORY_MM):
        theory = np.array(TABLE3_THEORY_MM[number]) * to_si
        fea = np.array(TABLE3_FEA_MM[number]) * to_si
        scale = np.array([1, 1, 1, 0.15, 0.15, 0.15]) * theory
        small = np.abs(scale) <= NEAR_ZERO * np.linalg.norm(scale)
        error = np.where(small, np.nan, np.abs(fea - theory) / np.where(small, 1.0, np.abs(theory)))
        rows.append(PaperRow(number, theory, fea, error))
    return rows


def effect_sizes(variants: tuple[tuple[str, FEOptions], ...] = EFFECT_VARIANTS) -> dict[str, list[Comparison]]:
    """For each variant, its comparison with the ideal analytic model at the paper's five cases."""
    return {name: paper_comparisons(options) for name, options in variants}


def error_range(check: Comparison) -> tuple[float, float]:
    """Smallest and largest relative deflection error over the components that are not near zero."""
    errors, small = check.deflection_errors
    kept = errors[~small]
    return float(kept.min()), float(kept.max())
