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
import importlib.abc
import importlib.util
import os
import sys
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import TYPE_CHECKING, Any

from .display.views import register as _register_view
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
    warn_renamed,
)
from .model.builtin import DEFAULT_MODEL, builtin_names, resolve_model

if TYPE_CHECKING:
    from .importing import load_mechanism_from_string
    from .kinematics import Configuration, Limb, LimbKinematics, Mechanism
    from .payload import Payload
    from .spatial import Pose
    from .stiffness import LimbResult, StiffnessResult
    from .synthesis import design

__version__ = "0.1.0"

# Configuration.show and Configuration._repr_html_ draw with the viewer, a layer above the kinematics,
# and a load curve or an FRF shows itself as the plot workspace draws: lent by name here (resolved
# on first use; nothing of the viewer or of matplotlib is imported before).
_register_view("configuration", "parastiff.viewer.notebook:notebook_view")
_register_view("configuration_html", "parastiff.viewer.notebook:configuration_html")
_register_view("load_curve_png", "parastiff.workspace.curve_plot:curve_png")  # the plots of loads and modes, drawn by workspace
_register_view("frf_png", "parastiff.workspace.frf_plot:frf_png")

_LAZY = {
    "Configuration": ".kinematics",
    "Limb": ".kinematics",
    "LimbKinematics": ".kinematics",
    "Mechanism": ".kinematics",
    "load_mechanism_from_string": ".importing",
    "Pose": ".spatial",
    "Payload": ".payload",
    "LimbResult": ".stiffness",
    "StiffnessResult": ".stiffness",
    "design": ".synthesis",
}
"""Public names imported on first use, and the module that defines each."""

_SUBMODULES = frozenset(
    {
        "batch",
        "cli",
        "conventions",
        "errors",
        "fe",
        "importing",
        "kinematics",
        "loads",
        "model",
        "modes",
        "screws",
        "spatial",
        "stiffness",
        "synthesis",
        "validation",
        "viewer",
        "workspace",
    }
)
"""Modules and subpackages reachable as ``parastiff.<name>`` without importing them first."""


MOVED_MODULES = {
    "parastiff.kinematics.loads": "parastiff.loads.pose",
    "parastiff.kinematics.statics": "parastiff.loads.statics",
    "parastiff.kinematics.loaded_batch": "parastiff.loads.batch",
    "parastiff.batch.loaded": "parastiff.loads.batch_arrays",
    "parastiff.stiffness.tangent": "parastiff.loads.tangent",
    "parastiff.stiffness.equilibrium": "parastiff.loads.equilibrium",
    "parastiff.stiffness.buckling": "parastiff.loads.buckling",
    "parastiff.stiffness.buckling_curve": "parastiff.loads.buckling_curve",
    "parastiff.stiffness.strength": "parastiff.loads.strength",
    "parastiff.batch._loaded_kernel": "parastiff.batch.kernels.compiled_loaded",
    "parastiff.kinematics.mass_matrix": "parastiff.modes.mass_matrix",
    "parastiff.kinematics.body_inertia": "parastiff.modes.body_inertia",
    "parastiff.kinematics.modes": "parastiff.modes.pose",
    "parastiff.kinematics.modes_batch": "parastiff.modes.batch",
    "parastiff.stiffness.modal": "parastiff.modes.modal",
    "parastiff.kinematics.visuals": "parastiff.viewer.visual_model",
    "parastiff.kinematics.visual_parts": "parastiff.viewer.visual_parts",
    "parastiff.kinematics.visual_primitives": "parastiff.viewer.visual_primitives",
    "parastiff.kinematics.visual_reader": "parastiff.viewer.visual_reader",
    "parastiff.batch._compiled_kernels": "parastiff.batch.kernels.compiled",
    "parastiff.batch._compiled_flexure": "parastiff.batch.kernels.compiled_flexure",
    "parastiff.batch.kernel_numba": "parastiff.batch.kernels.numba_backend",
    "parastiff.batch.kernel_numpy": "parastiff.batch.kernels.numpy_reference",
    "parastiff.batch.status": "parastiff.batch.kernels.status",
    "parastiff.batch.rotations": "parastiff.batch.kernels.rotations",
    "parastiff.indices": "parastiff.stiffness.indices",
    "parastiff.modelfile.limb_data": "parastiff.model.limb_data",
    "parastiff.modelfile.limits": "parastiff.model.limits",
    "parastiff.modelfile.quantities": "parastiff.model.quantities",
    "parastiff.modelfile.sidecar": "parastiff.model.sidecar",
    "parastiff.modelfile.spec": "parastiff.model.spec",
    "parastiff.modelfile.xml_extension": "parastiff.model.xml_extension",
    "parastiff.modelfile": "parastiff.model",
    "parastiff.builtin": "parastiff.model.builtin",
    "parastiff.build": "parastiff.model.build",
    "parastiff.paper": "parastiff.model.paper",
    "parastiff.xacro_expand": "parastiff.model.xacro_expand",
    "parastiff.package_paths": "parastiff.model.package_paths",
    "parastiff.native_output": "parastiff.model.native_output",
    "parastiff.kinematics.inverse_geometry": "parastiff.batch.two_axis",
}
"""The module paths of the previous release and where each module is now; the old path works for one release."""


class _MovedModuleFinder(importlib.abc.MetaPathFinder, importlib.abc.Loader):
    """Imports an old module path as the module it names now, with a DeprecationWarning."""

    def find_spec(self, fullname: str, path: object = None, target: object = None) -> importlib.machinery.ModuleSpec | None:
        return importlib.util.spec_from_loader(fullname, self) if fullname in MOVED_MODULES else None

    def create_module(self, spec: importlib.machinery.ModuleSpec) -> None:
        return None  # a placeholder module, replaced in sys.modules by exec_module

    def exec_module(self, module: object) -> None:
        old = getattr(module, "__name__", "")
        warn_renamed(old, MOVED_MODULES[old])
        sys.modules[old] = importlib.import_module(MOVED_MODULES[old])


if not any(isinstance(finder, _MovedModuleFinder) for finder in sys.meta_path):
    sys.meta_path.insert(0, _MovedModuleFinder())  # before the path finder: a stale folder of an old install must not win


def load(
    model: str | Path = DEFAULT_MODEL,
    sidecar: str | Path | None = None,
    package_dirs: Iterable[str | Path] = (),
    name: str | None = None,
    xacro_args: Mapping[str, str | float] | None = None,
) -> Mechanism:
    """Load a mechanism from a built-in model name or a robot description (URDF, xacro, SDF, MJCF).

    Args:
        model: a built-in name (see :func:`builtin_names`) or a description file.
        sidecar: a TOML file with the extension's content for a URDF without
            ``<loop_closure>``/``<limb>``/``<platform>`` elements (by default
            ``<stem>.parastiff.toml`` beside the file, when it exists).
        package_dirs: folders holding the packages that ``$(find pkg)`` and
            ``package://pkg/...`` name.
        name: the mechanism's name (default: the built-in name, or the file's stem).
        xacro_args: a xacro file's arguments, name -> value (``{"height": 0.5}`` is
            ``height:=0.5`` on xacro's command line); numbers are written with repr.

    """
    from .importing import load_mechanism

    if not isinstance(model, str | os.PathLike):
        raise InvalidInputError(f"model must be a built-in model name or a path to a URDF/xacro file, got {model!r:.80}")
    if sidecar is not None and not isinstance(sidecar, str | os.PathLike):
        raise InvalidInputError(f"sidecar must be a path to a TOML file or None, got {sidecar!r:.80}")
    dirs = tuple(package_dirs) if isinstance(package_dirs, Iterable) and not isinstance(package_dirs, str | os.PathLike) else None
    if dirs is None or not all(isinstance(d, str | os.PathLike) for d in dirs):
        raise InvalidInputError(f"package_dirs must be a list of folder paths, got {package_dirs!r:.80}")
    if name is not None and not isinstance(name, str):
        raise InvalidInputError(f"name must be a string or None, got {name!r:.80}")
    arguments = _xacro_arguments(xacro_args)
    path = resolve_model(model)
    if name is None:
        name = str(model) if str(model) in builtin_names() else path.stem
    return load_mechanism(path, sidecar=sidecar, name=name, package_dirs=dirs, xacro_args=arguments)


def _xacro_arguments(xacro_args: object) -> dict[str, str] | None:
    """``xacro_args`` checked: a mapping of argument names to strings or real numbers (None: none)."""
    if xacro_args is None:
        return None
    if not isinstance(xacro_args, Mapping):
        raise InvalidInputError(f"xacro_args must be a mapping of argument names to values, got {xacro_args!r:.80}")
    out = {}
    for key, value in xacro_args.items():
        if not isinstance(key, str) or not key.isidentifier():
            raise InvalidInputError(f"xacro_args: an argument name must be an identifier, got {key!r:.80}")
        if isinstance(value, bool) or not isinstance(value, str | int | float):
            raise InvalidInputError(f"xacro_args: {key} must be a string or a number, got {value!r:.80}")
        out[key] = value if isinstance(value, str) else repr(value)
    return out


def _load_mechanism(
    path: str | Path, sidecar: str | Path | None = None, name: str | None = None, package_dirs: Iterable[str | Path] = ()
) -> Mechanism:
    """The previous release's file loader: :func:`load` with the same arguments."""
    return load(path, sidecar=sidecar, package_dirs=package_dirs, name=name)


if not TYPE_CHECKING:  # type checkers read the imports above; a module __getattr__ would make every name Any to them

    def __getattr__(name: str) -> Any:
        """Import a lazily exported name (or a submodule) on first access and cache it in the module."""
        if name in _LAZY:
            value = getattr(importlib.import_module(_LAZY[name], __name__), name)
        elif name == "load_mechanism":  # the old name of load, for one release (not cached: it warns every time)
            warn_renamed("parastiff.load_mechanism", "parastiff.load")
            return _load_mechanism
        elif name in _SUBMODULES:
            value = importlib.import_module(f".{name}", __name__)
        elif f"{__name__}.{name}" in MOVED_MODULES:  # an old module path: the finder above warns
            value = importlib.import_module(f"{__name__}.{name}")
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
    "design",
    "load",
    "load_mechanism_from_string",
    "ModelRepairWarning",
]
