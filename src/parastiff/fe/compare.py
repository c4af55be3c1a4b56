"""Analytic model against FE model: relative errors of deflection and limb forces.

A component much smaller than the rest of its vector (e.g. dx under a pure vertical
load, ~1e-25 m beside dz ~1e-9 m) has no meaningful relative error of its own: it
is reported against the norm of the vector instead, and flagged. The deflection's
rotations are multiplied by the mechanism's characteristic length l [m] for that
norm, so that translations [m] and rotations [rad] are weighed in one unit.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..errors import InvalidInputError
from ..readonly import read_only
from ..stiffness import StiffnessResult, analyze_limb_sets
from ..validation import finite_vector, positive_number
from .options import FEOptions
from .solve import FEResult, solve

if TYPE_CHECKING:
    from ..kinematics import Configuration

Vector = NDArray[np.float64]

NEAR_ZERO = 1e-3
"""A component below this fraction of its block's norm is compared against the norm."""


def relative_errors(analytic: ArrayLike, fe: ArrayLike, weights: ArrayLike | None = None) -> tuple[Vector, NDArray[np.bool_]]:
    """|fe - analytic| / |analytic| per component, or / ||analytic|| for near-zero components.

    Args:
        analytic: reference values.
        fe: compared values, same shape.
        weights: factors applied to both before comparing (e.g. (1, 1, 1, l, l, l) to
            give a twist one unit); default all 1.

    Returns:
        (relative errors [-], mask of the components reported against the norm).
        A vector that is zero in the analytic model gives 0 where FE is zero too, inf elsewhere.

    """
    w = np.ones(np.shape(analytic)) if weights is None else np.asarray(weights, dtype=float)
    a = np.asarray(analytic, dtype=float) * w
    diff = np.abs(np.asarray(fe, dtype=float) * w - a)
    norm = float(np.linalg.norm(a))
    small = np.abs(a) <= NEAR_ZERO * norm
    scale = np.where(small, norm, np.abs(a))
    if norm == 0.0:
        return np.where(diff > 0, np.inf, 0.0), small
    return diff / scale, small


@dataclass(frozen=True)
class Comparison:
    """One pose and wrench: the analytic model, the FE model and their relative errors.

    Attributes:
        label: what was compared (e.g. "pose 3").
        wrench: W = (F [N]; M [N m]) at the platform reference point.
        analytic_deflection, fe_deflection: (dp [m]; dtheta [rad]).
        limb_names: limb names in the mechanism's order.
        analytic_forces, fe_forces: axial limb forces [N], tension positive.
        options: the FE model compared.
        length_scale: l [m] weighing rotations against translations in the
            deflection's norm (the mechanism's characteristic length).

    """

    label: str
    wrench: Vector
    analytic_deflection: Vector
    fe_deflection: Vector
    limb_names: tuple[str, ...]
    analytic_forces: Vector
    fe_forces: Vector
    options: FEOptions
    length_scale: float = 1.0

    @property
    def deflection_errors(self) -> tuple[Vector, NDArray[np.bool_]]:
        """Relative errors of dx, dy, dz, dthx, dthy, dthz and their near-zero mask."""
        l = self.length_scale
        return relative_errors(self.analytic_deflection, self.fe_deflection, (1.0, 1.0, 1.0, l, l, l))

    @property
    def force_errors(self) -> tuple[Vector, NDArray[np.bool_]]:
        """Relative errors of the limb forces and their near-zero mask."""
        return relative_errors(self.analytic_forces, self.fe_forces)

    @property
    def max_deflection_error(self) -> float:
        """Largest relative error of the deflection components."""
        return float(self.deflection_errors[0].max())

    @property
    def max_force_error(self) -> float:
        """Largest relative error of the limb forces."""
        return float(self.force_errors[0].max())

    @property
    def max_error(self) -> float:
        """Largest relative error of all compared values."""
        return max(self.max_deflection_error, self.max_force_error)

    def agrees(self, tolerance: float) -> bool:
        """Whether every relative error is at most ``tolerance``."""
        return self.max_error <= tolerance

    def as_dict(self) -> dict[str, Any]:
        """JSON-ready mapping (SI; errors as fractions, not percent)."""
        d_err, d_small = self.deflection_errors
        f_err, f_small = self.force_errors
        return {
            "label": self.label,
            "fe_model": self.options.describe(),
            "wrench": self.wrench.tolist(),
            "deflection": {
                "components": ["dx", "dy", "dz", "dthx", "dthy", "dthz"],
                "analytic": self.analytic_deflection.tolist(),
                "fe": self.fe_deflection.tolist(),
                "relative_error": d_err.tolist(),
                "relative_to_norm": d_small.tolist(),
            },
            "limb_forces": {
                "limbs": list(self.limb_names),
                "analytic": self.analytic_forces.tolist(),
                "fe": self.fe_forces.tolist(),
                "relative_error": f_err.tolist(),
                "relative_to_norm": f_small.tolist(),
            },
            "length_scale": self.length_scale,
            "max_relative_error": self.max_error,
        }


def comparison_of(label: str, analytic: StiffnessResult, fe: FEResult) -> Comparison:
    """Pair an analytic result with an FE result of the same pose and wrench.

    Rotations are weighed by the analytic result's characteristic length.
    """
    names = tuple(limb.name for limb in analytic.limbs)
    if names != fe.limb_names:
        raise InvalidInputError(f"the FE result is of other limbs: analytic {names}, FE {fe.limb_names}")
    return Comparison(
        label=label,
        wrench=read_only(analytic.wrench),
        analytic_deflection=read_only(analytic.deflection),
        fe_deflection=fe.deflection,
        limb_names=names,
        analytic_forces=read_only(np.array([limb.force for limb in analytic.limbs])),
        fe_forces=fe.forces,
        options=fe.options,
        length_scale=analytic.characteristic_length,
    )


def compare(
    cfg: Configuration,
    wrench: ArrayLike,
    options: FEOptions | None = None,
    analytic: StiffnessResult | None = None,
    label: str = "",
) -> Comparison:
    """Compare the analytic model (eqs. 11-13) with the FE model at one configuration.

    Args:
        cfg: the closed-loop configuration.
        wrench: W = (F [N]; M [N m]) at the platform reference point, base-frame axes.
        options: the FE model (default: beam limbs, rigid platform, ideal joints).
        analytic: an analytic result to check instead of ``cfg.analyze(wrench)``.
        label: a name for the report.

    """
    from ..kinematics import Configuration

    if not isinstance(cfg, Configuration):
        raise InvalidInputError(f"cfg must be a Configuration (mech.at(pose)), got {type(cfg).__name__}")
    if options is not None and not isinstance(options, FEOptions):
        raise InvalidInputError(f"options must be an FEOptions or None, got {type(options).__name__}")
    if analytic is not None and not isinstance(analytic, StiffnessResult):
        raise InvalidInputError(f"analytic must be a StiffnessResult or None, got {type(analytic).__name__}")
    if not isinstance(label, str):
        raise InvalidInputError(f"label must be a string, got {type(label).__name__}")
    w = finite_vector(wrench, 6, "wrench")
    reference = analytic if analytic is not None else cfg.analyze(w)
    return comparison_of(label, reference, solve(cfg, w, options))


def analytic_with_joint_compliance(cfg: Configuration, wrench: ArrayLike, joint_stiffness: float) -> StiffnessResult:
    """The analytic model with two joint springs k_j [N/m] in series with every rod.

    For a two-force rod only the springs' axial parts work, so each limb's compliance
    becomes C_i = L_i / (E A) + 2 / k_j [m/N] (eq. 5 plus the joints); eqs. 11-13 are
    unchanged. This is the analytic counterpart of ``FEOptions(joint_stiffness=k_j)``.
    """
    k_j = positive_number(joint_stiffness, "joint stiffness")
    sets = [dataclasses.replace(s, compliances=s.compliances + 2.0 / k_j) for s in cfg.limb_sets]
    if any(s.compliances.shape[1] != 1 for s in sets):
        raise InvalidInputError("joint compliance is modelled for limbs with one line wrench (US/UPS) only")
    return analyze_limb_sets(sets, wrench, cfg.mechanism.characteristic_length)
