"""Lazy access to OpenSeesPy, the finite-element engine of the cross-check (extra ``[fe]``)."""

from __future__ import annotations

from types import ModuleType

from ..errors import OptionalDependencyError

INSTALL_HINT = (
    "install the FE extra with `pip install parastiff[fe]` (OpenSeesPy); on Debian/Ubuntu its binary "
    "also needs `apt-get install libblas3 liblapack3` for libblas.so.3"
)


def opensees() -> ModuleType:
    """Return ``openseespy.opensees``, imported on first use.

    Raises:
        OptionalDependencyError: when OpenSeesPy is missing or its binary cannot load
            (a missing ``libblas.so.3`` shows up as an ImportError or RuntimeError).

    """
    try:
        import openseespy.opensees as ops
    except Exception as exc:  # ImportError, or RuntimeError/OSError from the binary wheel
        message = f"the finite-element check needs OpenSeesPy, which is not usable here ({exc}); {INSTALL_HINT}"
        raise OptionalDependencyError(message) from exc
    return ops
