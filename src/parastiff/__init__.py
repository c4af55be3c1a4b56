"""parastiff: elastostatic stiffness of US/UPS parallel manipulators.

    >>> import parastiff
    >>> mech = parastiff.load("paper_6sps")            # a built-in name or a URDF path
    >>> cfg = mech.at([0, 0, 0.43, 0, 0, 0])          # x, y, z [m], roll, pitch, yaw [rad]
    >>> res = cfg.analyze([0, 0, -1, 0, 0, 0])        # F [N], M [N m] at the platform reference
    >>> res.deflection, res.vwi, [l.force for l in res.limbs]

Conventions: SI units; twists (dp; dtheta) and wrenches (F; M) in base-frame axes
about the platform reference point; orientation as URDF roll-pitch-yaw.

``import parastiff`` is cheap: the kinematics and stiffness layers (numpy,
Pinocchio) are imported on first use of a name that needs them (PEP 562), so the
command line starts fast; ``from parastiff import Mechanism`` works as usual.
Subpackages (``parastiff.batch``, ``parastiff.fe``, ...) are imported on first
attribute access too.
"""

from __future__ import annotations

import importlib
import os
from collections.abc import Iterable
from pathlib import Path
from typing import TYPE_CHECKING, Any

from .builtin import DEFAULT_MODEL, builtin_names, resolve_model
from .errors import (
    AssemblyError,
    BuildError,
    ClosureFailedError,
    ClusterError,
    EquilibriumError,
    FEAnalysisError,
    InconsistentPoseError,
    InvalidInputError,
    LimbTypeError,
    MemoryLimitError,
    ModelFormatError,
    ModelRepairWarning,
    ModelTopologyError,
    OptionalDependencyError,
    OutputFileError,
    ParastiffError,
    ParastiffWarning,
    SingularConfigurationError,
    UnknownModelError,
    UnknownNameError,
    UnreachablePoseError,
    VisualGeometryWarning,
)

if TYPE_CHECKING:
    from .importing import load_mechanism, load_mechanism_from_string
    from .kinematics import Configuration, Limb, LimbKinematics, Mechanism
    from .payload import Payload
    from .spatial import Pose
    from .stiffness import LimbResult, StiffnessResult

__version__ = "0.1.0"

_LAZY = {
    "Configuration": ".kinematics",
    "Limb": ".kinematics",
    "LimbKinematics": ".kinematics",
    "Mechanism": ".kinematics",
    "load_mechanism": ".importing",
    "load_mechanism_from_string": ".importing",
    "Pose": ".spatial",
    "Payload": ".payload",
    "LimbResult": ".stiffness",
    "StiffnessResult": ".stiffness",
}
"""Public names imported on first use, and the module that defines each."""

_SUBMODULES = frozenset(
    {
        "batch",
        "build",
        "builtin",
        "cli",
        "conventions",
        "errors",
        "fe",
        "importing",
        "indices",
        "kinematics",
        "modelfile",
        "paper",
        "screws",
        "spatial",
        "stiffness",
        "validation",
        "viewer",
        "workspace",
    }
)
"""Modules and subpackages reachable as ``parastiff.<name>`` without importing them first."""


def load(model: str | Path = DEFAULT_MODEL, sidecar: str | Path | None = None, package_dirs: Iterable[str | Path] = ()) -> Mechanism:
    """Load a mechanism from a built-in model name or a URDF (or xacro) path.

    Args:
        model: a built-in name (see :func:`builtin_names`) or a URDF / xacro file.
        sidecar: a TOML file with the extension's content for a URDF without
            ``<loop_closure>``/``<limb>``/``<platform>`` elements.
        package_dirs: folders holding the packages that ``$(find pkg)`` and
            ``package://pkg/...`` name.

    """
    from .importing import load_mechanism

    if not isinstance(model, str | os.PathLike):
        raise InvalidInputError(f"model must be a built-in model name or a path to a URDF/xacro file, got {model!r:.80}")
    if sidecar is not None and not isinstance(sidecar, str | os.PathLike):
        raise InvalidInputError(f"sidecar must be a path to a TOML file or None, got {sidecar!r:.80}")
    dirs = tuple(package_dirs) if isinstance(package_dirs, Iterable) and not isinstance(package_dirs, str | os.PathLike) else None
    if dirs is None or not all(isinstance(d, str | os.PathLike) for d in dirs):
        raise InvalidInputError(f"package_dirs must be a list of folder paths, got {package_dirs!r:.80}")
    path = resolve_model(model)
    name = str(model) if str(model) in builtin_names() else path.stem
    return load_mechanism(path, sidecar=sidecar, name=name, package_dirs=dirs)


if not TYPE_CHECKING:  # type checkers read the imports above; a module __getattr__ would make every name Any to them

    def __getattr__(name: str) -> Any:
        """Import a lazily exported name (or a submodule) on first access and cache it in the module."""
        if name in _LAZY:
            value = getattr(importlib.import_module(_LAZY[name], __name__), name)
        elif name in _SUBMODULES:
            value = importlib.import_module(f".{name}", __name__)
        else:
            raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
        globals()[name] = value
        return value


def __dir__() -> list[str]:
    """The module's names, the lazy ones included."""
    return sorted(set(globals()) | set(__all__) | _SUBMODULES)


__all__ = [
    "AssemblyError",
    "BuildError",
    "ClosureFailedError",
    "ClusterError",
    "EquilibriumError",
    "FEAnalysisError",
    "Configuration",
    "DEFAULT_MODEL",
    "InconsistentPoseError",
    "InvalidInputError",
    "Limb",
    "LimbKinematics",
    "LimbResult",
    "LimbTypeError",
    "MemoryLimitError",
    "Mechanism",
    "ModelFormatError",
    "ModelTopologyError",
    "OptionalDependencyError",
    "OutputFileError",
    "ParastiffError",
    "ParastiffWarning",
    "VisualGeometryWarning",
    "Pose",
    "SingularConfigurationError",
    "StiffnessResult",
    "UnknownModelError",
    "UnknownNameError",
    "UnreachablePoseError",
    "Payload",
    "__version__",
    "builtin_names",
    "load",
    "load_mechanism",
    "load_mechanism_from_string",
    "ModelRepairWarning",
]
