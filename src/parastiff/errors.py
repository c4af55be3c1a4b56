"""The exceptions parastiff raises: one base class, one subclass per kind of fault.

Every message names what was wrong, where, and what would have been accepted, so a
command-line user can act on the single line the CLI prints.
"""

from __future__ import annotations

__all__ = [
    "ParastiffError",
    "InvalidInputError",
    "ModelFormatError",
    "ModelTopologyError",
    "LimbTypeError",
    "AssemblyError",
    "UnknownModelError",
    "UnreachablePoseError",
    "InconsistentPoseError",
    "ClosureFailedError",
    "SingularConfigurationError",
    "BuildError",
    "OptionalDependencyError",
]


class ParastiffError(Exception):
    """Base class of every error parastiff raises on purpose."""


class InvalidInputError(ParastiffError, ValueError):
    """A number, vector or option given by the caller is not acceptable (NaN, wrong length...)."""


class ModelFormatError(ParastiffError):
    """A model file (URDF, extension elements, TOML sidecar) cannot be read as written."""


class ModelTopologyError(ParastiffError):
    """The model reads, but its tree, closures or limbs do not form a US/UPS manipulator."""


class LimbTypeError(ModelTopologyError):
    """A limb's joints are not one of the supported limb types (US, UPS, SS, SPS)."""


class AssemblyError(ModelTopologyError):
    """The model's zero configuration is not assembled: closure points do not coincide."""


class UnknownModelError(ParastiffError, LookupError):
    """No built-in model and no file goes by the given name."""


class UnreachablePoseError(ParastiffError):
    """A limb cannot reach the requested pose (stroke limit or fixed length)."""


class InconsistentPoseError(ParastiffError):
    """A pose given in full violates the constraints of a mechanism with fewer than six DOF."""


class ClosureFailedError(ParastiffError):
    """The loop-closure solver did not bring every residual below its tolerance."""


class SingularConfigurationError(ParastiffError):
    """The configuration is singular: a wrench system loses rank or K is ill-conditioned."""


class BuildError(ParastiffError):
    """Xacro could not turn a template into a URDF."""


class OptionalDependencyError(ParastiffError, ImportError):
    """A feature needs a package from an optional extra that is not installed."""
