"""The stiffness layer: plain numpy, no Pinocchio (paper eqs. 2-17)."""

from .assembly import MAX_CONDITION, LimbStiffnessInput, analyze_limbs, scaled_condition_number, stiffness_matrix
from .compliance import RodElasticity, axial_compliance, axial_strain_energy, limb_compliance
from .results import LimbResult, StiffnessResult

__all__ = [
    "MAX_CONDITION",
    "LimbResult",
    "LimbStiffnessInput",
    "RodElasticity",
    "StiffnessResult",
    "analyze_limbs",
    "axial_compliance",
    "axial_strain_energy",
    "limb_compliance",
    "scaled_condition_number",
    "stiffness_matrix",
]
