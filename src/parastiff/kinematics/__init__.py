"""The Pinocchio side of parastiff: loading, closing the loops, frames and Jacobians."""

from .configuration import Configuration, LimbKinematics
from .limb import SUPPORTED_TYPES, Limb
from .loader import load_mechanism, load_mechanism_from_string
from .mechanism import POSE_COORDINATES, Mechanism

__all__ = [
    "POSE_COORDINATES",
    "SUPPORTED_TYPES",
    "Configuration",
    "Limb",
    "LimbKinematics",
    "Mechanism",
    "load_mechanism",
    "load_mechanism_from_string",
]
