"""The exceptions parastiff raises: one base class, one subclass per kind of fault; and its warnings.

Every message names what was wrong, where, and what would have been accepted, so a
command-line user can act on the single line the CLI prints. Errors about a limb,
a pose or a matrix also carry that data as attributes (SI units), so a program can
act on them without reading the message.
"""

from __future__ import annotations

import warnings
from collections.abc import Callable, Mapping, Sequence
from typing import Any

__all__ = [
    "ParastiffError",
    "InvalidInputError",
    "ModelFormatError",
    "ModelTopologyError",
    "LimbTypeError",
    "AssemblyError",
    "UnknownModelError",
    "UnknownNameError",
    "UnreachablePoseError",
    "InconsistentPoseError",
    "ClosureFailedError",
    "SingularConfigurationError",
    "BuildError",
    "OptionalDependencyError",
    "FEAnalysisError",
    "OutputFileError",
    "EquilibriumError",
    "MemoryLimitError",
    "ClusterError",
    "ParastiffWarning",
    "ModelRepairWarning",
    "VisualGeometryWarning",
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
    """The model's zero configuration is not assembled: closure points do not coincide.

    Attributes:
        gaps: closure name -> distance between its two points [m], for every closure
            found open (may be empty when the message says why otherwise).

    """

    def __init__(self, message: str, gaps: dict[str, float] | None = None) -> None:
        super().__init__(message)
        self.gaps = dict(gaps or {})


class UnknownModelError(ParastiffError, LookupError):
    """No built-in model and no file goes by the given name."""


LISTED_NAMES = 40
"""Names an :class:`UnknownNameError` message lists before "and N more" (all are in ``available``)."""


class UnknownNameError(ParastiffError, KeyError):
    """A limb, frame or other part looked up by a name the model does not have.

    Attributes:
        name: the name asked for.
        available: the names that exist, in the model's order.

    """

    def __init__(self, kind: str, name: object, available: Sequence[str]) -> None:
        self.kind = kind
        self.name = name
        self.available = tuple(available)
        shown = ", ".join(self.available[:LISTED_NAMES]) + (
            f" and {len(self.available) - LISTED_NAMES} more" if len(self.available) > LISTED_NAMES else ""
        )
        super().__init__(f"no {kind} {name!r}; {kind}s: {shown or 'none'}")

    def __str__(self) -> str:  # KeyError's own __str__ would print the message with quotes around it
        return str(self.args[0])


class UnreachablePoseError(ParastiffError):
    """A limb cannot reach the requested pose (stroke limit or fixed length).

    Attributes:
        limb: the limb's name, or None when no single limb is to blame.
        length: the length |A B| [m] the pose would need of it, or None.
        stroke: its allowed [min, max] length [m] (equal values for a fixed length), or None.

    """

    def __init__(
        self, message: str, *, limb: str | None = None, length: float | None = None, stroke: Sequence[float] | None = None
    ) -> None:
        super().__init__(message)
        self.limb = limb
        self.length = length
        self.stroke = None if stroke is None else (float(stroke[0]), float(stroke[1]))


class InconsistentPoseError(ParastiffError):
    """A pose given in full violates the constraints of a mechanism with fewer than six DOF.

    Attributes:
        limb: the fixed-length limb the pose violates.
        length: the length [m] the pose would need of it.
        fixed_length: its length [m].

    """

    def __init__(self, message: str, *, limb: str | None = None, length: float | None = None, fixed_length: float | None = None) -> None:
        super().__init__(message)
        self.limb = limb
        self.length = length
        self.fixed_length = fixed_length


class ClosureFailedError(ParastiffError):
    """The loop-closure solver did not bring every residual below its tolerance.

    Attributes:
        residual: the largest residual left [m].
        iterations: the iterations spent.

    """

    def __init__(self, message: str, *, residual: float | None = None, iterations: int | None = None) -> None:
        super().__init__(message)
        self.residual = residual
        self.iterations = iterations


class SingularConfigurationError(ParastiffError):
    """The configuration is singular: a wrench system loses rank or K is ill-conditioned.

    Attributes:
        condition: the scaled condition number of K, or None when a limb is to blame.
        limit: the largest condition number accepted, or None.
        limbs: the names of the limbs whose wrench system or joints are singular.

    """

    def __init__(self, message: str, *, condition: float | None = None, limit: float | None = None, limbs: Sequence[str] = ()) -> None:
        super().__init__(message)
        self.condition = condition
        self.limit = limit
        self.limbs = tuple(limbs)


class EquilibriumError(ParastiffError):
    """No static equilibrium exists for the load (a free joint is driven, or the tangent stiffness is singular).

    Attributes:
        residual: how far the best attempt is from equilibrium (in the units the message states).

    """

    def __init__(self, message: str, *, residual: float = float("nan")) -> None:
        super().__init__(message)
        self.residual = residual


class BuildError(ParastiffError):
    """Xacro could not turn a template into a URDF."""


class OptionalDependencyError(ParastiffError, ImportError):
    """A feature needs a package from an optional extra that is not installed."""


class FEAnalysisError(ParastiffError):
    """The finite-element engine (OpenSees) failed to solve the model or gave non-finite results."""


class OutputFileError(ParastiffError, OSError):
    """An output file cannot be written where asked (not a regular file, read-only, missing folder...).

    Attributes:
        path: the path asked for.
        replaced: of an output made of several files that ended mixed, the files
            already replaced by their new content (empty otherwise).
        not_replaced: the files of that output that kept their old content or were not created.

    """

    def __init__(self, message: str, *, path: str | None = None, replaced: Sequence[str] = (), not_replaced: Sequence[str] = ()) -> None:
        super().__init__(message)
        self.path = path
        self.replaced = tuple(replaced)
        self.not_replaced = tuple(not_replaced)


class MemoryLimitError(ParastiffError, MemoryError):
    """The outputs of a call would not fit in the memory left (checked before allocating them).

    Attributes:
        required: the bytes the call would allocate [B].
        available: the bytes available: min(MemAvailable, cgroup limit - usage) [B].

    """

    def __init__(self, message: str, *, required: int, available: int) -> None:
        super().__init__(message)
        self.required = required
        self.available = available


class ClusterError(ParastiffError):
    """A Dask cluster cannot run the work: its scheduler is out of reach, no worker is left, or a task keeps being lost."""


class ParastiffWarning(UserWarning):
    """Base class of the warnings parastiff emits: part of a request was done otherwise, the rest stands.

    The command line prints each as one line, ``parastiff: warning: <message>``.
    """


class ModelRepairWarning(ParastiffWarning):
    """A model file was changed to load: what was filled in, ignored, converted or assembled (one line)."""


class VisualGeometryWarning(ParastiffWarning):
    """Part of a model's visual geometry cannot be drawn (a mesh not found...); primitives stand in for it."""


def renamed_names(module: str, renames: Mapping[str, str], namespace: Mapping[str, Any]) -> Callable[[str], Any]:
    """A module ``__getattr__`` that still answers the old names of ``renames`` (old -> new), with a DeprecationWarning.

    The old names keep working for one release; the warning names the new one.
    """

    def __getattr__(name: str) -> Any:
        if name in renames:
            warn_renamed(f"{module}.{name}", renames[name])
            return namespace[renames[name]]
        raise AttributeError(f"module {module!r} has no attribute {name!r}")

    return __getattr__


def renamed_argument_default(what: str, old: object, new: object) -> None:
    """Warn that the default of ``what`` changes from ``old`` to ``new`` in the next release (it is still ``old``)."""
    warnings.warn(
        f"{what} defaults to {old!r} in this release and to {new!r} in the next one: give it explicitly",
        DeprecationWarning,
        stacklevel=3,
    )


def warn_renamed(old: str, new: str) -> None:
    """Warn that attribute ``old`` (``Class.name``) is now ``new``; the old name works for one release."""
    warnings.warn(f"{old} is now {new}; the old name will be removed in the next release", DeprecationWarning, stacklevel=3)
